// Heat maps: coloured cells with their numbers.
#include "sim/render/heat_map.h"

#include "controller/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/render/plot.h"

namespace vfsim {

void HeatColour(double v, double full, float rgb[3]) {
  if (!std::isfinite(v)) {
    rgb[0] = rgb[1] = rgb[2] = 0.85f;
    return;
  }
  const float t = static_cast<float>(std::clamp(std::abs(v) / full, 0.0, 1.0)) * 0.85f;
  if (v >= 0)
    rgb[0] = 1, rgb[1] = rgb[2] = 1 - t;
  else
    rgb[0] = rgb[1] = 1 - t, rgb[2] = 1;
}

const std::vector<std::uint8_t>& DrawHeatMap(OffscreenRenderer* r, const HeatMap& map) {
  r->Clear(1, 1, 1);
  const mjrContext& con = r->context();
  const int W = r->width(), H = r->height();
  const int line = con.charHeight + 6;
  const int em = con.charWidth[static_cast<int>('x')];
  const int head = DrawHeading(r, map.heading, {});
  int left = 0;
  for (const std::string& s : map.rows) left = std::max(left, TextWidth(con, s));
  left += 2 * em;
  const int foot = map.note.empty() ? line : 2 * line;
  const int columns = std::max<int>(1, static_cast<int>(map.columns.size()));
  const int rows = std::max<int>(1, static_cast<int>(map.rows.size()));
  const int cw = (W - left - em) / columns;
  // A column label "a / b / c" on lines of its own, its parts above each other.
  std::vector<std::vector<std::string>> parts(map.columns.size());
  std::size_t lines = 1;
  for (std::size_t c = 0; c < map.columns.size(); ++c) {
    std::string rest = map.columns[c];
    for (std::size_t cut; (cut = rest.find(" / ")) != std::string::npos; rest = rest.substr(cut + 3))
      parts[c].push_back(rest.substr(0, cut));
    parts[c].push_back(rest);
    lines = std::max(lines, parts[c].size());
  }
  const int top = H - head - static_cast<int>(lines) * line;
  const int ch = std::min(2 * line, (top - foot) / rows);
  for (std::size_t c = 0; c < parts.size(); ++c)
    for (std::size_t k = 0; k < parts[c].size(); ++k)
      mjr_label({left + static_cast<int>(c) * cw, top + static_cast<int>(lines - 1 - k) * line, cw, line}, mjFONT_NORMAL,
                parts[c][k].c_str(), 1, 1, 1, 1, 0.1f, 0.1f, 0.1f, &con);
  for (int rw = 0; rw < static_cast<int>(map.rows.size()); ++rw) {
    const int y = top - (rw + 1) * ch;
    mjr_label({0, y, left - em, ch}, mjFONT_NORMAL, map.rows[rw].c_str(), 1, 1, 1, 1, 0.1f, 0.1f, 0.1f, &con);
    for (int c = 0; c < static_cast<int>(map.columns.size()); ++c) {
      const double v = rw < static_cast<int>(map.values.size()) && c < static_cast<int>(map.values[rw].size())
                           ? map.values[rw][c]
                           : NAN;
      float rgb[3];
      HeatColour(v, map.full, rgb);
      const std::string text = std::isfinite(v) ? SignedFixed(v, 2) : "n/a";
      mjr_label({left + c * cw + 1, y + 1, cw - 2, ch - 2}, mjFONT_NORMAL, text.c_str(), rgb[0], rgb[1], rgb[2], 1, 0.1f, 0.1f,
                0.1f, &con);
    }
  }
  if (!map.note.empty())
    mjr_label({0, 0, W, foot}, mjFONT_NORMAL, map.note.c_str(), 1, 1, 1, 1, 0.25f, 0.25f, 0.25f, &con);
  return r->ReadPixels();
}

}  // namespace vfsim
