// The path plot: decor geoms in an empty scene, then 2-D labels.
#include "sim/render/path_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/render/plot.h"

namespace vfsim {

const std::vector<std::uint8_t>& DrawPathPlot(OffscreenRenderer* r, const mjData* d, const PathPlot& plot) {
  const std::vector<std::vector<Vec3>>& paths = plot.paths;
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  for (const std::vector<Vec3>& p : paths)
    for (const Vec3& v : p) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  // Each axis scaled to the same box side, as 3-D plots do: the drift is
  // mostly along z, and x and y would otherwise be lines.
  for (int i = 0; i < 3; ++i) {
    const double pad = std::max(0.05, 0.05 * (hi[i] - lo[i]));
    lo[i] -= pad;
    hi[i] += pad;
  }
  const double side = 0.1;  // scene metres
  const auto at = [&](const Vec3& mm) { return Vec3(side * (mm - lo).cwiseQuotient(hi - lo)); };
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  for (int i = 0; i < 3; ++i) cam.lookat[i] = side / 2;
  cam.distance = 2.5 * side;
  cam.azimuth = -60;
  cam.elevation = -20;
  r->BeginScene(d, &cam);
  r->scene()->ngeom = 0;  // the arm is not in this figure, only the scene's lights
  const float box_rgba[4] = {0.75f, 0.75f, 0.78f, 1};
  for (int e = 0; e < 12; ++e) {  // the box's 12 edges
    const int axis = e / 4, a = (axis + 1) % 3, b = (axis + 2) % 3;
    Vec3 p0 = lo, p1 = lo;
    p0[a] = p1[a] = (e & 1) ? hi[a] : lo[a];
    p0[b] = p1[b] = (e & 2) ? hi[b] : lo[b];
    p1[axis] = hi[axis];
    r->AddConnector(mjGEOM_LINE, 1.5, at(p0), at(p1), box_rgba);
  }
  const float label_rgba[4] = {1, 1, 1, 0};  // invisible markers carrying the labels
  const auto label = [&](const Vec3& mm, const std::string& text) {
    if (mjvGeom* g = r->AddShape(mjGEOM_SPHERE, Vec3::Constant(1e-4), at(mm), Mat3::Identity(), label_rgba))
      std::snprintf(g->label, sizeof g->label, "%s", text.c_str());
  };
  // Ticks on the edges nearest the camera (it looks from -x, +y, above): x
  // along (y hi, z lo), y along (x lo, z lo), z up the corner (x hi, y hi).
  const std::array<std::string, 3>& names = plot.axis_names;
  const Vec3 edge_start[3] = {Vec3(lo.x(), hi.y(), lo.z()), Vec3(lo.x(), lo.y(), lo.z()), Vec3(hi.x(), hi.y(), lo.z())};
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k <= 4; ++k) {
      Vec3 p = edge_start[axis];
      p[axis] = lo[axis] + k * (hi[axis] - lo[axis]) / 4;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2f", p[axis]);
      if ((axis == 1 && k == 4) || (axis == 2 && k == 0)) continue;  // corners another axis labels
      label(p, k == 2 ? std::string(buf) + "   " + names[axis] : buf);
    }
  }
  for (std::size_t l = 0; l < paths.size(); ++l) {
    float rgba[4] = {PlotColour(static_cast<int>(l))[0], PlotColour(static_cast<int>(l))[1],
                     PlotColour(static_cast<int>(l))[2], 1};
    for (int i = 0; i < 3; ++i) rgba[i] = 0.35f + 0.65f * rgba[i];  // lifted for the dark background
    for (std::size_t i = 1; i < paths[l].size(); ++i)
      r->AddConnector(mjGEOM_LINE, 2.5, at(paths[l][i - 1]), at(paths[l][i]), rgba);
  }
  r->DrawScene();
  const mjrContext& con = r->context();
  const int line = con.charHeight + 6;
  const int em = con.charWidth[static_cast<int>('x')];
  mjr_label({0, r->height() - 2 * line, r->width(), 2 * line}, mjFONT_BIG,
            plot.caption.c_str(), 0.1f, 0.1f, 0.1f, 1, 1, 1, 1,
            &con);
  for (int l = 0; l < static_cast<int>(plot.legend.size()); ++l) {  // the legend, in the paths' colours
    const float* c = PlotColour(l);
    mjr_label({r->width() - 16 * em, (static_cast<int>(plot.legend.size()) - l) * line, 14 * em, line}, mjFONT_NORMAL,
              ("- " + plot.legend[l]).c_str(), 0, 0, 0, 1, 0.35f + 0.65f * c[0], 0.35f + 0.65f * c[1],
              0.35f + 0.65f * c[2], &con);
  }
  return r->ReadPixels();
}

}  // namespace vfsim
