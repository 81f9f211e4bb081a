// The path plot: a white backdrop and decor lines in an empty scene, then
// the heading, legend and tick labels in 2-D, as the line plots have them.
#include "sim/render/path_plot.h"

#include "controller/number_format.h"
#include "controller/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/render/plot.h"

namespace vfsim {

namespace {

// A scene point's pixel (x right, y up from the bottom), through the
// scene's OpenGL camera as mjr_render sets it up (glFrustum).
Eigen::Vector2d Project(const mjvGLCamera& c, const Vec3& p, int width, int height) {
  const Vec3 f(c.forward[0], c.forward[1], c.forward[2]), u(c.up[0], c.up[1], c.up[2]);
  const Vec3 right = f.cross(u), rel = p - Vec3(c.pos[0], c.pos[1], c.pos[2]);
  const double depth = rel.dot(f), n = c.frustum_near;
  const double half_h = 0.5 * (c.frustum_top - c.frustum_bottom);
  const double half_w = half_h * width / height;
  const double x = (n * rel.dot(right) / depth - c.frustum_center) / half_w;
  const double y = (n * rel.dot(u) / depth - 0.5 * (c.frustum_top + c.frustum_bottom)) / half_h;
  return {(x + 1) / 2 * width, (y + 1) / 2 * height};
}

}  // namespace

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
  cam.distance = 2.3 * side;
  cam.azimuth = -60;
  cam.elevation = -20;
  r->BeginScene(d, &cam);
  r->scene()->ngeom = 0;  // the arm is not in this figure, only the scene's lights
  const auto unlit = [](mjvGeom* g) {
    if (g) g->emission = 1, g->specular = 0, g->shininess = 0;
  };
  {  // white behind everything: a wide sheet across the view, beyond the box
    const double az = DegToRad(cam.azimuth), el = DegToRad(cam.elevation);
    const Vec3 forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const Vec3 z = forward, x = z.unitOrthogonal(), y = z.cross(x);
    Mat3 R;
    R << x, y, z;
    const float white[4] = {1, 1, 1, 1};
    unlit(r->AddShape(mjGEOM_BOX, Vec3(20 * side, 20 * side, 1e-3), Vec3::Constant(side / 2) + 3 * side * forward, R,
                      white));
  }
  const float box_rgba[4] = {0.45f, 0.45f, 0.48f, 1};
  for (int e = 0; e < 12; ++e) {  // the box's 12 edges
    const int axis = e / 4, a = (axis + 1) % 3, b = (axis + 2) % 3;
    Vec3 p0 = lo, p1 = lo;
    p0[a] = p1[a] = (e & 1) ? hi[a] : lo[a];
    p0[b] = p1[b] = (e & 2) ? hi[b] : lo[b];
    p1[axis] = hi[axis];
    unlit(r->AddConnector(mjGEOM_LINE, 1.2, at(p0), at(p1), box_rgba));
  }
  // The paths in the line plots' colours and styles: dashes and dots by arc
  // length in the box (its side is 1).
  for (std::size_t l = 0; l < paths.size(); ++l) {
    const float* c = PlotColour(static_cast<int>(l));
    const float rgba[4] = {c[0], c[1], c[2], 1};
    const LineStyle style = PlotStyle(static_cast<int>(l));
    const double period = style == LineStyle::kDashed ? 0.04 : 0.02, on = style == LineStyle::kDashed ? 0.6 : 0.3;
    double arc = 0;
    for (std::size_t i = 1; i < paths[l].size(); ++i) {
      const Vec3 a = at(paths[l][i - 1]), b = at(paths[l][i]);
      const bool draw = style == LineStyle::kSolid || std::fmod(arc / side / period, 1.0) < on;
      arc += (b - a).norm();
      if (draw) unlit(r->AddConnector(mjGEOM_LINE, 2.5, a, b, rgba));
    }
  }
  r->DrawScene();

  // 2-D on top: the heading and legend as the line plots draw them, and tick
  // labels at round values, outside the box (pushed away from its centre on
  // screen), none within 12 % of a corner, where two axes meet.
  std::vector<Series> legend(plot.legend.size());
  for (std::size_t l = 0; l < legend.size(); ++l) {
    legend[l].name = plot.legend[l];
    std::copy(PlotColour(static_cast<int>(l)), PlotColour(static_cast<int>(l)) + 3, legend[l].rgb);
    legend[l].style = PlotStyle(static_cast<int>(l));
  }
  DrawHeading(r, plot.caption, legend);
  const mjrContext& con = r->context();
  const int W = r->width(), H = r->height();
  // The two eyes' cameras sit ipd/2 either side; a mono render uses their mean.
  const mjvGLCamera gl = mjv_averageCamera(&r->scene()->camera[0], &r->scene()->camera[1]);
  const Eigen::Vector2d centre = Project(gl, at((lo + hi) / 2), W, H);
  const int em = con.charWidth[static_cast<int>('x')];
  const auto text = [&](const Vec3& mm, const std::string& s, double push_em) {
    const Eigen::Vector2d p = Project(gl, at(mm), W, H);
    const Eigen::Vector2d out = (p - centre).normalized() * push_em * em;
    const int w = static_cast<int>(s.size() + 2) * em, h = con.charHeight + 4;
    // A label centred on its point, on a transparent ground.
    mjr_label({static_cast<int>(p.x() + out.x()) - w / 2, static_cast<int>(p.y() + out.y()) - h / 2, w, h},
              mjFONT_NORMAL, s.c_str(), 1, 1, 1, 0, 0.1f, 0.1f, 0.1f, &con);
  };
  // Each axis labelled on its edge the viewer reads it on: x and y on the
  // lowest of their four edges on screen, z on the leftmost vertical one.
  Vec3 edge_start[3];
  for (int axis = 0; axis < 3; ++axis) {
    double best = INFINITY;
    for (int e = 0; e < 4; ++e) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      Vec3 p = lo;
      p[a] = (e & 1) ? hi[a] : lo[a];
      p[b] = (e & 2) ? hi[b] : lo[b];
      Vec3 mid = p;
      mid[axis] = (lo[axis] + hi[axis]) / 2;
      const Eigen::Vector2d q = Project(gl, at(mid), W, H);
      const double key = axis == 2 ? q.x() : q.y();
      if (key < best) best = key, edge_start[axis] = p;
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    const double span = hi[axis] - lo[axis];
    const std::vector<double> ticks = RoundTicks(lo[axis] + 0.12 * span, hi[axis] - 0.12 * span, 5);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : span;
    const int decimals = std::clamp(-static_cast<int>(std::floor(std::log10(step) + 1e-9)), 0, 4);
    for (double v : ticks) {
      Vec3 p = edge_start[axis];
      p[axis] = v;
      text(p, Fixed(v, decimals).c_str(), 2);
    }
    Vec3 mid = edge_start[axis];
    mid[axis] = lo[axis] + 0.5 * span;
    text(mid, plot.axis_names[axis], 6);
  }
  return r->ReadPixels();
}

}  // namespace vfsim
