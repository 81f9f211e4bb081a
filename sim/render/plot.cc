#include "sim/render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace vfsim {

namespace {

// Colour-blind-safe (Okabe-Ito), in an order that also differs in grey.
constexpr float kColours[8][3] = {
    {0.00f, 0.45f, 0.70f}, {0.84f, 0.37f, 0.00f}, {0.00f, 0.62f, 0.45f}, {0.80f, 0.47f, 0.65f},
    {0.34f, 0.71f, 0.91f}, {0.90f, 0.62f, 0.00f}, {0.10f, 0.10f, 0.10f}, {0.60f, 0.60f, 0.60f},
};

}  // namespace

std::vector<std::pair<double, double>> ThinSeries(const Series& s) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  std::vector<std::pair<double, double>> out;
  if (n <= mjMAXLINEPNT) {
    for (std::size_t i = 0; i < n; ++i) out.emplace_back(s.x[i], s.y[i]);
    return out;
  }
  const std::size_t buckets = mjMAXLINEPNT / 2 - 1;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      if (s.y[i] < s.y[imin]) imin = i;
      if (s.y[i] > s.y[imax]) imax = i;
    }
    for (std::size_t i : {std::min(imin, imax), std::max(imin, imax)}) out.emplace_back(s.x[i], s.y[i]);
  }
  return out;
}

namespace {

// A round axis: [lo, hi] widened to multiples of a 1-2-2.5-5 step, about
// `ticks` intervals; the grid lines and the tick label format to match.
void NiceAxis(double lo, double hi, int ticks, float range[2], int* gridsize, char* fmt) {
  const double raw = (hi - lo) / ticks, mag = std::pow(10, std::floor(std::log10(raw)));
  double step = 10 * mag;
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  const double a = std::floor(lo / step + 1e-9) * step, b = std::ceil(hi / step - 1e-9) * step;
  range[0] = static_cast<float>(a);
  range[1] = static_cast<float>(b);
  *gridsize = std::min(static_cast<int>(std::lround((b - a) / step)) + 1, 21);
  const int decimals = std::clamp(-static_cast<int>(std::floor(std::log10(step) + 1e-9)) + (step / mag == 2.5), 0, 6);
  std::snprintf(fmt, 20, "%%.%df", decimals);
}

}  // namespace

const float* PlotColour(int i) { return kColours[((i % 8) + 8) % 8]; }

const std::vector<std::uint8_t>& DrawPlot(OffscreenRenderer* r, const std::string& heading,
                                          const std::vector<Panel>& panels) {
  r->Clear(1, 1, 1);
  const mjrContext& con = r->context();
  const int W = r->width(), H = r->height();
  const int line = con.charHeight + 6;
  const int em = con.charWidth[static_cast<int>('x')];  // a character's width, near enough
  int head = heading.empty() ? 0 : 2 * line;
  if (!heading.empty())
    mjr_label({0, H - head, W, head}, mjFONT_BIG, heading.c_str(), 1, 1, 1, 1, 0.1f, 0.1f, 0.1f, &con);
  if (panels.empty()) return r->ReadPixels();
  // One legend for the figure, under the heading: MuJoCo's own sits over the
  // data, in bright text meant for a dark screen.
  const std::vector<Series>& named = panels.front().series;
  if (panels.front().legend && named.size() > 1) {
    int total = 0;
    for (const Series& s : named) total += (static_cast<int>(s.name.size()) + 6) * em;
    int x = std::max(0, (W - total) / 2);
    for (const Series& s : named) {
      const int w = (static_cast<int>(s.name.size()) + 2) * em;
      mjr_rectangle({x, H - head - line / 2 - 2, 3 * em, 5}, s.rgb[0], s.rgb[1], s.rgb[2], 1);
      mjr_label({x + 3 * em, H - head - line, w, line}, mjFONT_NORMAL, s.name.c_str(), 1, 1, 1, 1,
                0.1f, 0.1f, 0.1f, &con);
      x += w + 4 * em;
    }
    head += line;
  }
  const int ph = (H - head) / static_cast<int>(panels.size());
  auto fig = std::make_unique<mjvFigure>();  // ~800 kB: not on the stack
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    const mjrRect rect{0, H - head - static_cast<int>(p + 1) * ph, W, ph - line};
    mjv_defaultFigure(fig.get());
    fig->flg_legend = 0;
    fig->flg_extend = 0;
    fig->linewidth = 2.5f;
    fig->gridwidth = 1;
    const float white[4] = {1, 1, 1, 1}, legend[4] = {0.2f, 0.2f, 0.22f, 0.9f};  // MuJoCo's legend text is bright
    std::memcpy(fig->figurergba, white, sizeof white);
    std::memcpy(fig->panergba, white, sizeof white);
    std::memcpy(fig->legendrgba, legend, sizeof legend);
    const float text[3] = {0.1f, 0.1f, 0.1f}, grid[3] = {0.82f, 0.82f, 0.82f};
    std::memcpy(fig->textrgb, text, sizeof text);
    std::memcpy(fig->gridrgb, grid, sizeof grid);
    std::snprintf(fig->title, sizeof fig->title, "%s", panel.title.c_str());
    std::snprintf(fig->xlabel, sizeof fig->xlabel, "%s", panel.xlabel.c_str());
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    const int nl = std::min<int>(static_cast<int>(panel.series.size()), mjMAXLINE);
    for (int l = 0; l < nl; ++l) {
      const Series& s = panel.series[l];
      const auto pts = ThinSeries(s);
      fig->linepnt[l] = static_cast<int>(pts.size());
      for (std::size_t i = 0; i < pts.size(); ++i) {
        fig->linedata[l][2 * i] = static_cast<float>(pts[i].first);
        fig->linedata[l][2 * i + 1] = static_cast<float>(pts[i].second);
        xmin = std::min(xmin, pts[i].first), xmax = std::max(xmax, pts[i].first);
        ymin = std::min(ymin, pts[i].second), ymax = std::max(ymax, pts[i].second);
      }
      std::memcpy(fig->linergb[l], s.rgb, sizeof s.rgb);
      std::snprintf(fig->linename[l], sizeof fig->linename[l], "%s", s.name.c_str());
    }
    if (!(xmax > xmin)) xmin -= 0.5, xmax += 0.5;
    if (!(ymax > ymin)) ymin -= 1e-3, ymax += 1e-3;
    NiceAxis(xmin, xmax, 8, fig->range[0], &fig->gridsize[0], fig->xformat);
    NiceAxis(ymin, ymax, std::clamp(rect.height / (4 * con.charHeight), 2, 6), fig->range[1], &fig->gridsize[1],
             fig->yformat);
    std::snprintf(fig->minwidth, sizeof fig->minwidth, "%s", "-00.0000");
    mjr_figure(rect, fig.get(), &con);
    // MuJoCo's figures have no y label: it goes in a strip above the panel's
    // top left, over the y axis, as a unit label does in print.
    if (!panel.ylabel.empty()) {
      const int w = std::min(W / 2, static_cast<int>(panel.ylabel.size() + 2) * em);
      mjr_label({8, rect.bottom + rect.height - line + 2, w, line}, mjFONT_NORMAL, panel.ylabel.c_str(), 1, 1, 1, 0,
                0.1f, 0.1f, 0.1f, &con);
    }
  }
  return r->ReadPixels();
}

}  // namespace vfsim
