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

// A round step of about (hi - lo) / ticks: 1, 2, 2.5 or 5 times a power of ten.
double RoundStep(double lo, double hi, int ticks) {
  const double raw = (hi - lo) / ticks, mag = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * mag >= raw) return m * mag;
  return 10 * mag;
}

// The tick labels' format for a step: as many decimals as it needs.
void Format(double step, char* fmt) {
  const double mag = std::pow(10, std::floor(std::log10(step) + 1e-9));
  const int decimals = std::clamp(-static_cast<int>(std::floor(std::log10(step) + 1e-9)) + (step / mag == 2.5), 0, 6);
  std::snprintf(fmt, 20, "%%.%df", decimals);
}

// A round axis: [lo, hi] widened to multiples of a round step, about
// `ticks` intervals; the grid lines and the tick label format to match.
void NiceAxis(double lo, double hi, int ticks, float range[2], int* gridsize, char* fmt) {
  const double step = RoundStep(lo, hi, ticks);
  const double a = std::floor(lo / step + 1e-9) * step, b = std::ceil(hi / step - 1e-9) * step;
  range[0] = static_cast<float>(a);
  range[1] = static_cast<float>(b);
  *gridsize = std::min(static_cast<int>(std::lround((b - a) / step)) + 1, 21);
  Format(step, fmt);
}

}  // namespace

const float* PlotColour(int i) { return kColours[((i % 8) + 8) % 8]; }

LineStyle PlotStyle(int i) {
  constexpr LineStyle kStyles[3] = {LineStyle::kSolid, LineStyle::kDashed, LineStyle::kDotted};
  return kStyles[((i % 3) + 3) % 3];
}

std::vector<double> RoundTicks(double lo, double hi, int about) {
  const double step = RoundStep(lo, hi, about);
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    ticks.push_back(std::abs(v) < 1e-9 * step ? 0 : v);
  return ticks;
}

int XAxis(double lo, double hi, float range[2], char* fmt) {
  // Round steps (1, 2, 2.5, 3, 4, 5, 6 times a power of ten) with 4 to 17
  // intervals: the first, coarse to fine, that ends within 2 % of hi ends the
  // axis at hi (a 51 s run: 17 steps of 3 s); else the one that overshoots hi
  // least ends it at its next multiple (25.6 s: at 26, in steps of 2).
  const double mag = std::pow(10, std::floor(std::log10((hi - lo) / 8)));
  double best_step = 0, best_over = INFINITY;
  for (double step : {10 * mag, 6 * mag, 5 * mag, 4 * mag, 3 * mag, 2.5 * mag, 2 * mag, mag, mag / 2}) {
    const double a = std::floor(lo / step + 1e-9) * step, n = (hi - a) / step;
    if (std::ceil(n - 0.02) < 4 || std::ceil(n - 0.02) > 17) continue;
    if (std::abs(n - std::round(n)) <= 0.02) {
      range[0] = static_cast<float>(a);
      range[1] = static_cast<float>(hi);
      Format(step, fmt);
      return static_cast<int>(std::round(n)) + 1;
    }
    const double over = std::ceil(n) * step - (hi - a);
    if (over < best_over) best_over = over, best_step = step;
  }
  if (best_step == 0) {  // a span no round step fits: MuJoCo's own widening
    int grid = 0;
    NiceAxis(lo, hi, 8, range, &grid, fmt);
    return grid;
  }
  const double a = std::floor(lo / best_step + 1e-9) * best_step, n = std::ceil((hi - a) / best_step);
  range[0] = static_cast<float>(a);
  range[1] = static_cast<float>(a + n * best_step);
  Format(best_step, fmt);
  return static_cast<int>(n) + 1;
}

std::vector<FigureLine> PanelLines(const Panel& panel) {
  std::vector<FigureLine> lines = FigureLines(panel.series);
  if (panel.from_zero)  // a band's lower edge below 0 means nothing for a magnitude
    for (FigureLine& l : lines)
      for (auto& p : l.points) p.second = std::max(0.0, p.second);
  return lines;
}

std::vector<FigureLine> FigureLines(const std::vector<Series>& series) {
  // mjr_figure draws line 0 last, on top: the list is top first, so the last
  // series lies over the first (a dashed line over a solid one) and the bands
  // under all of them.
  std::vector<FigureLine> lines;
  double xmin = INFINITY, xmax = -INFINITY;
  for (const Series& s : series)
    for (double x : s.x) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
  // MuJoCo's line budget shared out: a solid series and a band take one line,
  // a dashed or dotted one a line per piece, up to 24 dashes or 48 dots.
  int fixed = 0, styled = 0;
  for (const Series& s : series) {
    fixed += 1 + !s.lo.empty();
    styled += s.style != LineStyle::kSolid;
    fixed -= s.style != LineStyle::kSolid;
  }
  const int share = styled ? std::max(4, (mjMAXLINE - fixed) / styled - 1) : 0;
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    const Series& s = *it;
    const std::vector<std::pair<double, double>> pts = ThinSeries(s);
    FigureLine line;
    std::copy(s.rgb, s.rgb + 3, line.rgb);
    if (s.style == LineStyle::kSolid || pts.size() < 2 || !(xmax > xmin)) {
      line.points = pts;
      lines.push_back(line);
      continue;
    }
    // Pieces along x: dashes on 60 % of each period, dots on 25 %.
    const bool dashed = s.style == LineStyle::kDashed;
    const double period = (xmax - xmin) / std::min(dashed ? 24 : 48, share), on = dashed ? 0.6 : 0.25;
    const auto phase = [&](double x) { return std::fmod((x - xmin) / period, 1.0); };
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (phase(pts[i].first) < on) {
        line.points.push_back(pts[i]);
      } else if (!line.points.empty()) {
        if (line.points.size() == 1) line.points.push_back(pts[i]);  // a dot needs two points
        lines.push_back(line);
        line.points.clear();
      }
    }
    if (line.points.size() >= 2) lines.push_back(line);
  }
  for (const Series& s : series) {  // bands under everything
    const std::size_t n = std::min({s.x.size(), s.lo.size(), s.hi.size()});
    if (n == 0) continue;
    FigureLine band;
    for (int c = 0; c < 3; ++c) band.rgb[c] = 0.78f + 0.22f * s.rgb[c];  // a light tint
    const std::size_t m = std::min<std::size_t>(n, mjMAXLINEPNT / 2);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = m > 1 ? k * (n - 1) / (m - 1) : 0;
      band.points.emplace_back(s.x[i], k % 2 ? s.hi[i] : s.lo[i]);
      band.points.emplace_back(s.x[i], k % 2 ? s.lo[i] : s.hi[i]);
    }
    lines.push_back(band);
  }
  if (lines.size() > mjMAXLINE) lines.resize(mjMAXLINE);
  return lines;
}

int DrawHeading(OffscreenRenderer* r, const std::string& heading, const std::vector<Series>& legend) {
  const mjrContext& con = r->context();
  const int W = r->width(), H = r->height();
  const int line = con.charHeight + 6;
  const int em = con.charWidth[static_cast<int>('x')];  // a character's width, near enough
  int head = heading.empty() ? 0 : 2 * line;
  if (!heading.empty())
    mjr_label({0, H - head, W, head}, mjFONT_BIG, heading.c_str(), 1, 1, 1, 1, 0.1f, 0.1f, 0.1f, &con);
  if (legend.size() < 2) return head;
  // One legend for the figure, under the heading: MuJoCo's own sits over the
  // data, in bright text meant for a dark screen. Rows as wide as the figure
  // allows, each centred.
  const auto width_of = [&](const Series& s) { return TextWidth(con, s.name) + 7 * em; };
  std::size_t first = 0;
  while (first < legend.size()) {
    std::size_t last = first;
    int total = width_of(legend[first]);
    while (last + 1 < legend.size() && total + width_of(legend[last + 1]) <= W - 4 * em) total += width_of(legend[++last]);
    int x = std::max(0, (W - total) / 2);
    for (std::size_t i = first; i <= last; ++i) {
      const Series& s = legend[i];
      const int w = TextWidth(con, s.name) + em;
      const int y = H - head - line / 2 - 2;
      if (s.style == LineStyle::kSolid) {
        mjr_rectangle({x, y, 3 * em, 5}, s.rgb[0], s.rgb[1], s.rgb[2], 1);
      } else {  // the line's own pattern
        const int pieces = s.style == LineStyle::kDashed ? 3 : 5, len = s.style == LineStyle::kDashed ? em * 3 / 5 : 4;
        for (int k = 0; k < pieces; ++k)
          mjr_rectangle({x + k * 3 * em / pieces, y, len, 5}, s.rgb[0], s.rgb[1], s.rgb[2], 1);
      }
      mjr_label({x + 3 * em, H - head - line, w, line}, mjFONT_NORMAL, s.name.c_str(), 1, 1, 1, 1, 0.1f, 0.1f, 0.1f,
                &con);
      x += 3 * em + w + 3 * em;
    }
    head += line;
    first = last + 1;
  }
  return head;
}

const std::vector<std::uint8_t>& DrawPlot(OffscreenRenderer* r, const std::string& heading,
                                          const std::vector<Panel>& panels) {
  r->Clear(1, 1, 1);
  const mjrContext& con = r->context();
  const int W = r->width(), H = r->height();
  const int line = con.charHeight + 6;
  const int em = con.charWidth[static_cast<int>('x')];
  const bool legend = !panels.empty() && panels.front().legend;
  const int head = DrawHeading(r, heading, legend ? panels.front().series : std::vector<Series>{});
  if (panels.empty()) return r->ReadPixels();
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
    const std::vector<FigureLine> lines = PanelLines(panel);
    for (std::size_t l = 0; l < lines.size(); ++l) {
      const auto& pts = lines[l].points;
      fig->linepnt[l] = static_cast<int>(pts.size());
      for (std::size_t i = 0; i < pts.size(); ++i) {
        fig->linedata[l][2 * i] = static_cast<float>(pts[i].first);
        fig->linedata[l][2 * i + 1] = static_cast<float>(pts[i].second);
        xmin = std::min(xmin, pts[i].first), xmax = std::max(xmax, pts[i].first);
        ymin = std::min(ymin, pts[i].second), ymax = std::max(ymax, pts[i].second);
      }
      std::memcpy(fig->linergb[l], lines[l].rgb, sizeof lines[l].rgb);
    }
    if (panel.from_zero) ymin = 0;
    if (!(xmax > xmin)) xmin -= 0.5, xmax += 0.5;
    if (!(ymax > ymin)) ymin -= 1e-3, ymax += 1e-3;
    fig->gridsize[0] = XAxis(xmin, xmax, fig->range[0], fig->xformat);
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
