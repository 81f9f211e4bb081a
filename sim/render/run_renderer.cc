#include "sim/render/run_renderer.h"

#include "controller/number_format.h"
#include "controller/units.h"

#include "controller/boundary.h"
#include "controller/path.h"
#include "controller/surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vfsim {

namespace {

constexpr float kTargetAxisLength = 0.08f;   // m
constexpr float kFixtureHalfLength = 0.25f;  // m, an allowed line or axis either side of the target
constexpr float kSurfacePatchHalfSize = 0.02f;  // m, a surface fixture's tangent plane either side of its point
constexpr float kForceScale = 0.015f;        // m of arrow per N of hand force
constexpr double kTraceStep = 2e-3;          // m: a new trace point once the TCP moved this far

// The run's decor glows a little, to read against the lit arm.
void Connector(mjvScene* r, int type, double width, const Vec3& a, const Vec3& b, const float rgba[4]) {
  if (mjvGeom* g = AddConnector(r, type, width, a, b, rgba)) g->emission = 0.3f;
}

void Shape(mjvScene* r, int type, const Vec3& size, const Vec3& pos, const Mat3& R, const float rgba[4]) {
  if (mjvGeom* g = AddShape(r, type, size, pos, R, rgba)) g->emission = 0.3f;
}

// A rotation whose z column is n (unit).
Mat3 FrameWithZ(const Vec3& n) {
  const Vec3 x = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  Mat3 R;
  R << x, n.cross(x), n;
  return R;
}

}  // namespace

namespace {

// The decor's colours, one meaning each; the key in the frame's corner names them.
constexpr float kAxisRgba[3][4] = {{0.9f, 0.15f, 0.15f, 1}, {0.15f, 0.8f, 0.15f, 1}, {0.2f, 0.3f, 0.95f, 1}};
constexpr float kLineRgba[4] = {0.1f, 0.85f, 0.95f, 0.7f};
constexpr float kPlaneRgba[4] = {0.1f, 0.85f, 0.95f, 0.25f};
constexpr float kAxisFixRgba[4] = {0.95f, 0.25f, 0.85f, 0.8f};
constexpr float kTraceRgba[4] = {1.0f, 0.85f, 0.1f, 1};
// Not red: red is the target's x axis. Black: no other decor, link or wall is.
constexpr float kForceRgba[4] = {0.05f, 0.05f, 0.05f, 1};
// Boundaries: rose where the tool may not go (not the handle's orange), green where it must stay.
constexpr float kKeepOutRgba[4] = {0.95f, 0.2f, 0.3f, 0.25f};
constexpr float kKeepInRgba[4] = {0.3f, 0.9f, 0.3f, 0.2f};
constexpr float kBoundaryHalfSize = 0.2f;  // m of an infinite plane or cylinder drawn either side of the target

}  // namespace

std::vector<SceneDecor::KeyEntry> SceneDecor::Key(const VirtualFixture& fixture) {
  std::vector<KeyEntry> key{{"target x", kAxisRgba[0]}, {"target y", kAxisRgba[1]}, {"target z", kAxisRgba[2]}};
  const int p = fixture.num_linear(), k = fixture.num_angular();
  if (fixture.path()) key.push_back({"the path", kLineRgba});
  else if (fixture.surface()) key.push_back({"the surface's tangent plane", kLineRgba});
  else if (p == 0) key.push_back({"the fixture's point", kLineRgba});
  else if (p == 1) key.push_back({"the allowed line", kLineRgba});
  else if (p == 2) key.push_back({"the allowed plane", kLineRgba});
  if (k > 0 && k < 3) key.push_back({"allowed rotation axes", kAxisFixRgba});
  bool keep_out = false, keep_in = false;
  for (const Boundary& b : fixture.boundaries()) (b.spec().side == BoundarySide::kKeepOut ? keep_out : keep_in) = true;
  if (keep_out) key.push_back({"keep-out boundary", kKeepOutRgba});
  if (keep_in) key.push_back({"keep-in boundary", kKeepInRgba});
  key.push_back({"TCP trace", kTraceRgba});
  key.push_back({"hand force", kForceRgba});
  return key;
}

void SceneDecor::Add(mjvScene* r, const VirtualFixture& fixture, const TickRecord& rec,
                     const std::vector<Vec3>& trace, const Vec3& grip_B) {

  // The target frame: red, green, blue for x, y, z.
  const Vec3 p_tar = rec.target_B.p_B;
  const Mat3 R_tar = rec.target_B.q_B.toRotationMatrix();
  for (int i = 0; i < 3; ++i)
    Connector(r, mjGEOM_ARROW, 0.003, p_tar, p_tar + kTargetAxisLength * R_tar.col(i), kAxisRgba[i]);

  // The fixture where it stands: D's columns in the base, drawn at the target.
  const Mat3 R_tcp = rec.tcp_B.q_B.toRotationMatrix();
  const VirtualFixture::DMatrix D = fixture.D_C(rec.tcp_B.q_B, rec.target_B.q_B);
  const int p = fixture.num_linear(), k = fixture.num_angular();
  if (const Path* path = fixture.path()) {  // the path, as capsules between its vertices
    const std::vector<Vec3>& v = path->vertices();
    const bool moves = path->frame() == UnitFrame::kTarget;
    for (std::size_t i = 1; i < v.size(); ++i)
      Connector(r, mjGEOM_CAPSULE, 0.0015, moves ? Vec3(p_tar + R_tar * v[i - 1]) : v[i - 1],
                moves ? Vec3(p_tar + R_tar * v[i]) : v[i], kLineRgba);
  } else if (const Surface* surface = fixture.surface()) {  // the tangent plane at the closest point
    const SurfacePoint c = surface->Closest(rec.tcp_B.p_B, rec.target_B);
    Shape(r, mjGEOM_BOX, Vec3(kSurfacePatchHalfSize, kSurfacePatchHalfSize, 0.0005), c.point_B,
          FrameWithZ(c.normal_B), kPlaneRgba);
  } else if (p == 0) {  // the point is fixed: a small sphere at the target
    Shape(r, mjGEOM_SPHERE, Vec3::Constant(0.006), p_tar, Mat3::Identity(), kPlaneRgba);
  } else if (p == 1) {  // an allowed line
    const Vec3 u = R_tcp * D.col(0).head<3>();
    Connector(r, mjGEOM_CAPSULE, 0.0015, p_tar - kFixtureHalfLength * u, p_tar + kFixtureHalfLength * u,
              kLineRgba);
  } else if (p == 2) {  // an allowed plane
    const Vec3 n = (R_tcp * D.col(0).head<3>()).cross(R_tcp * D.col(1).head<3>()).normalized();
    Shape(r, mjGEOM_BOX, Vec3(kFixtureHalfLength, kFixtureHalfLength, 0.0005), p_tar, FrameWithZ(n),
          kPlaneRgba);
  }  // p == 3: translation is free, nothing to draw
  for (int j = 0; j < k && k < 3; ++j) {  // allowed rotation axes through the target
    const Vec3 a = R_tcp * D.col(p + j).tail<3>();
    Connector(r, mjGEOM_CAPSULE, 0.0012, p_tar - 0.6f * kFixtureHalfLength * a,
              p_tar + 0.6f * kFixtureHalfLength * a, kAxisFixRgba);
  }

  // Every boundary, translucent, where it stands now: a plane as a square
  // about the target's foot on it, a ball, a cylinder about the target's foot
  // on its axis (the region is infinite; kBoundaryHalfSize of it is drawn).
  // A mesh is its model's geom, which the scene draws (where the model puts
  // it: a mesh that moves with the target is drawn where it started).
  for (const Boundary& b : fixture.boundaries()) {
    const BoundarySpec& s = b.spec();
    if (s.shape == BoundaryShape::kMesh) continue;
    const bool moves = s.frame == UnitFrame::kTarget;
    const Vec3 point = moves ? Vec3(p_tar + R_tar * s.point_m) : s.point_m;
    const float* rgba = s.side == BoundarySide::kKeepOut ? kKeepOutRgba : kKeepInRgba;
    if (s.shape == BoundaryShape::kHalfSpace) {
      const Vec3 n = (moves ? Vec3(R_tar * s.normal) : s.normal).normalized();
      const Vec3 foot = p_tar - (p_tar - point).dot(n) * n;
      Shape(r, mjGEOM_BOX, Vec3(kBoundaryHalfSize, kBoundaryHalfSize, 0.0008), foot, FrameWithZ(n), rgba);
    } else if (s.shape == BoundaryShape::kSphere) {
      Shape(r, mjGEOM_SPHERE, Vec3::Constant(s.radius_m), point, Mat3::Identity(), rgba);
    } else {
      const Vec3 a = (moves ? Vec3(R_tar * s.axis) : s.axis).normalized();
      const Vec3 foot = point + (p_tar - point).dot(a) * a;
      Shape(r, mjGEOM_CYLINDER, Vec3(s.radius_m, s.radius_m, kBoundaryHalfSize), foot, FrameWithZ(a), rgba);
    }
  }

  for (std::size_t i = 1; i < trace.size(); ++i)
    Connector(r, mjGEOM_LINE, 3, trace[i - 1], trace[i], kTraceRgba);

  const Vec3 f = rec.hand_wrench_B.head<3>();
  if (f.norm() > 0.05) Connector(r, mjGEOM_ARROW, 0.006, grip_B, grip_B + kForceScale * f, kForceRgba);
}

void SceneDecor::Text(const TickRecord& rec, const std::string& title, std::string* labels,
                      std::string* values, std::string* caption) {
  *labels = "t\nlaw\n|e_Vp|\n|e_Vr|\nhand force";
  *values = Fixed(rec.t_s < 0 ? 0.0 : rec.t_s, 3) + " s\n" + ToString(rec.control.law) + "\n" +
            Fixed(rec.error.pos_m * 1e3, 4) + " mm\n" + Fixed(RadToDeg(rec.error.ori_rad), 4) +
            " deg\n" + Fixed(rec.hand_wrench_B.head<3>().norm(), 2) + " N";
  *caption = "vfsim" + (title.empty() ? std::string() : "  " + title);
}

RunRenderer::RunRenderer(const RobotModel& robot, const VirtualFixture& fixture, const FrameOptions& options)
    : robot_(robot),
      fixture_(fixture),
      options_(options),
      renderer_(robot.m(), options.width, options.height, options.look),
      camera_(renderer_.Camera(options.camera)) {
  if (options.view) {
    camera_.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = options.view->lookat[i];
    camera_.distance = options.view->distance_m;
    camera_.azimuth = options.view->azimuth_deg;
    camera_.elevation = options.view->elevation_deg;
  }
}

void RunRenderer::StartVideo(const std::string& mp4_path, double fps) {
  if (!(fps >= 1 && fps <= 240)) throw std::invalid_argument("fps " + std::to_string(fps) + " (allowed: 1 to 240)");
  fps_ = fps;
  video_ = std::make_unique<VideoEncoder>(mp4_path, options_.width, options_.height, fps);
}

void RunRenderer::RequestStill(const std::string& png_path, double at_s) {
  still_path_ = png_path;
  still_at_s_ = at_s;
}

void RunRenderer::OnTick(const TickRecord& rec) {
  last_ = rec;
  have_tick_ = true;
  const Vec3& p = rec.tcp_B.p_B;
  if (trace_.empty() || (p - trace_.back()).norm() >= kTraceStep) {
    if (trace_.size() >= SceneDecor::kMaxTracePoints)  // keep the newest, in amortised O(1)
      trace_.erase(trace_.begin(), trace_.begin() + SceneDecor::kMaxTracePoints / 10);
    trace_.push_back(p);
  }
}

void RunRenderer::OnState(double t_run, const mjData* d) {
  if (!have_tick_ || !error_.empty()) return;  // the decor needs the first tick
  const bool frame_due = video_ && t_run * fps_ >= static_cast<double>(next_frame_) - 1e-9;
  const bool still_due = still_at_s_ >= 0 && !still_done_ && t_run >= still_at_s_ - 1e-9;
  if (!frame_due && !still_due) return;
  try {
    RenderFrame(d);
    const std::vector<std::uint8_t>& rgb = renderer_.ReadPixels();
    if (frame_due) {
      video_->AddFrame(rgb);
      // One frame per due time: after a gap (never, at 1538 Hz physics) skip ahead.
      next_frame_ = static_cast<long>(std::floor(t_run * fps_ + 1e-9)) + 1;
    }
    if (still_due) {
      WritePng(still_path_, renderer_.width(), renderer_.height(), rgb);
      still_done_ = true;
    }
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void RunRenderer::RenderFrame(const mjData* d) {
  renderer_.BeginScene(d, &camera_);
  const int g = robot_.grip_site();
  SceneDecor::Add(renderer_.scene(), fixture_, last_, trace_,
                  Vec3(d->site_xpos[3 * g], d->site_xpos[3 * g + 1], d->site_xpos[3 * g + 2]));
  renderer_.DrawScene();
  std::string labels, values, caption;
  SceneDecor::Text(last_, options_.title, &labels, &values, &caption);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, renderer_.viewport(), labels.c_str(), values.c_str(),
              &renderer_.context());
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, renderer_.viewport(), caption.c_str(), nullptr,
              &renderer_.context());
  SceneDecor::DrawKey(fixture_, renderer_.context(), renderer_.width(), renderer_.height());
}

void SceneDecor::DrawKey(const VirtualFixture& fixture, const mjrContext& con, int width, int height) {
  const std::vector<SceneDecor::KeyEntry> key = SceneDecor::Key(fixture);
  const int line = con.charHeight + 4, em = con.charWidth[static_cast<int>('x')];
  int text_w = 0;  // the longest name: the key must hold it in a small frame too
  for (const SceneDecor::KeyEntry& k : key) text_w = std::max(text_w, TextWidth(con, k.name));
  const int w = text_w + 6 * em, h = static_cast<int>(key.size()) * line + 8;
  const int x0 = width - w - 8, y0 = height - h - 8;
  mjr_rectangle({x0, y0, w, h}, 0.93f, 0.93f, 0.93f, 0.85f);
  for (std::size_t i = 0; i < key.size(); ++i) {
    const int y = y0 + h - 4 - static_cast<int>(i + 1) * line;
    mjr_rectangle({x0 + em, y + line / 2 - 3, 2 * em, 6}, key[i].rgba[0], key[i].rgba[1], key[i].rgba[2], 1);
    mjr_label({x0 + 4 * em, y, w - 5 * em, line}, mjFONT_NORMAL, key[i].name, 0.93f, 0.93f, 0.93f, 0, 0.1f, 0.1f,
              0.1f, &con);
  }
}

void RunRenderer::Finish() {
  if (video_ && error_.empty()) {
    try {
      video_->Close();
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  if (!still_path_.empty() && !still_done_ && error_.empty())
    error_ = still_path_ + ": the run ended before t = " + std::to_string(still_at_s_) + " s";
  if (!error_.empty()) throw RenderError(error_);
}

}  // namespace vfsim
