// The paper's figures from a reproduction's runs, drawn offscreen: Fig. 5
// (k_d sweep), Figs. 6-8 (translational VF), Figs. 10-11 (pivot), renders of
// the set-up like Figs. 1, 4 and 9, and one short video per experiment.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace vfsim {

// What WritePaperFigures made, relative to the results folder, for REPORT.md.
struct FigureFiles {
  std::vector<std::pair<std::string, std::string>> figures;  // (caption, png)
  std::vector<std::pair<std::string, std::string>> videos;   // (caption, mp4)
};

// Reads results_dir's runs (the first seed of each row) and writes
// results_dir/figures/*.png and results_dir/videos/*.mp4. Throws RenderError
// if this machine cannot render (then nothing of it is left behind).
FigureFiles WritePaperFigures(const std::string& results_dir, std::ostream& log);

}  // namespace vfsim
