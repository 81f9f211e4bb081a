// 2-D line plots drawn offscreen with MuJoCo's own figure renderer
// (mjr_figure), into the same OSMesa context as the scenes: no plotting
// library to install. A plot is one or more panels stacked top to bottom.
#pragma once

#include <string>
#include <vector>

#include "sim/render/offscreen_renderer.h"

namespace vfsim {

// Lines differ by style as well as colour: in print, in grey, and where one
// lies on another (a dashed line over a solid one shows both).
enum class LineStyle { kSolid, kDashed, kDotted };

struct Series {
  std::string name;  // in the legend
  std::vector<double> x, y;
  float rgb[3] = {0, 0, 0};
  LineStyle style = LineStyle::kSolid;
  // A band drawn under the line, filled in a light tint of its colour (e.g.
  // mean +- std over seeds): lo and hi at each x; empty, none.
  std::vector<double> lo, hi;
};

struct Panel {
  std::string title;   // above the panel
  std::string xlabel;  // under the x axis, with its unit
  std::string ylabel;  // beside the y axis, with its unit
  std::vector<Series> series;
  bool legend = true;  // the first panel's series make the figure's legend
  bool from_zero = false;  // a magnitude: the y axis starts at 0 (a band's lower edge is cut there)
};

// A series as (x, y) points, at most MuJoCo's 1000 a line: longer ones keep
// each stretch's minimum and maximum, in order, so no peak is lost.
std::vector<std::pair<double, double>> ThinSeries(const Series& s);

// The plot's colours for up to 8 series, readable on white and in grey, and
// a style for each of the first three (solid, dashed, dotted).
const float* PlotColour(int i);
LineStyle PlotStyle(int i);

// The figure lines MuJoCo draws for a panel's series (mjr_figure draws solid
// polylines only, at most mjMAXLINE of mjMAXLINEPNT points, line 0 on top):
// the series, last first, a dashed or dotted one cut into pieces along x;
// then the bands, each a dense zigzag between lo and hi in a tint. Lines
// beyond mjMAXLINE are dropped.
struct FigureLine {
  float rgb[3];
  std::vector<std::pair<double, double>> points;
};
std::vector<FigureLine> FigureLines(const std::vector<Series>& series);
// A panel's lines as drawn: a magnitude's (Panel::from_zero) cut at 0.
std::vector<FigureLine> PanelLines(const Panel& panel);

// A panel's x range: the data's own [lo, hi] when a round step divides it
// within 2 % into 4 to 17 intervals (the grid then falls on round values);
// otherwise ended at the round value just past hi that overshoots least.
// Returns the grid lines' count.
int XAxis(double lo, double hi, float range[2], char* fmt);

// Round values inside [lo, hi], about `about` intervals apart.
std::vector<double> RoundTicks(double lo, double hi, int about);

// A figure's heading (big, dark on white) and, for two or more series, its
// legend under it (colour and style of each); returns the height they take.
int DrawHeading(OffscreenRenderer* r, const std::string& heading, const std::vector<Series>& legend);

// Draws the panels into r's whole frame, heading on top, and returns the
// pixels (RGB, top row first). Series are thinned by ThinSeries. The legend
// (the first panel's series) shows each line's colour and style.
const std::vector<std::uint8_t>& DrawPlot(OffscreenRenderer* r, const std::string& heading,
                                          const std::vector<Panel>& panels);

}  // namespace vfsim
