// `vfsim plot`: any runs' ticks as line plots with the paper figures'
// renderer (sim/render/plot.h): run folders overlaid, and a sweep folder as
// the mean +- std band over the seeds of each of its points.
#pragma once

#include <string>
#include <vector>

namespace vfsim {

struct PlotRequest {
  std::vector<std::string> dirs;  // run folders (ticks.csv) or sweep folders (sweep.json)
  std::string out_png;
  std::string kind = "error";  // PlotKinds()
  std::string title;           // empty: from the kind
  int width = 1400, height = 860;
};

// position (TCP - target, mm, x/y/z), orientation (e_Vr about the tool's
// axes, deg), error (|e_Vp| mm, |e_Vr| deg), force (the hand's |f| N, |tau|
// N m), mode (the law at each tick).
const std::vector<std::string>& PlotKinds();

// Reads and checks every folder first (InputError naming it and what is
// allowed; nothing written), then draws and writes out_png. RenderError if
// this machine cannot render. Returns the number of series drawn.
int PlotRuns(const PlotRequest& request);

}  // namespace vfsim
