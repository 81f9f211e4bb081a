// Pictures of a run as it happens: a TickSink that renders the arm with the
// virtual fixture, the target frame, the TCP's trace, the hand's force and the
// controller's mode and errors, at its own frame rate in simulated time. It
// only reads the simulation: a run gives the same numbers with or without it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/virtual_fixture.h"
#include "sim/closed_loop.h"
#include "sim/render/camera_view.h"
#include "sim/render/offscreen_renderer.h"

namespace vfsim {

struct FrameOptions {
  int width = 1280, height = 720;
  std::string camera = "overview";  // a camera of the model, or "free"
  std::optional<FreeView> view;     // a free camera's view (camera "free"); none: MuJoCo's default
  RenderLook look;
  std::string title;                // shown top left, e.g. the scenario's name
};

// The decor of one frame, drawn in the base (= world) frame.
struct SceneDecor {
  static constexpr std::size_t kMaxTracePoints = 1500;
  // Adds the target frame, the fixture at the target, the TCP trace and the
  // hand's force arrow (at the grip) to the renderer's scene.
  static void Add(mjvScene* scn, const VirtualFixture& fixture, const TickRecord& rec,
                  const std::vector<Vec3>& trace, const Vec3& grip_B);
  // The mode and the errors, as the two columns of a text overlay, and a
  // caption line with the title.
  static void Text(const TickRecord& rec, const std::string& title, std::string* labels,
                   std::string* values, std::string* caption);
  // The colour key of what Add draws for this fixture, in the frame's corner.
  struct KeyEntry {
    const char* name;
    const float* rgba;
  };
  static std::vector<KeyEntry> Key(const VirtualFixture& fixture);
  // Draws that key in the top right corner of a width x height frame.
  static void DrawKey(const VirtualFixture& fixture, const mjrContext& con, int width, int height);
};

// Renders frames of a run: a video at `fps` (frame k at the first physics step
// with t >= k / fps) and/or one still at time `still_at_s`.
class RunRenderer : public TickSink {
 public:
  // Throws RenderError (no OSMesa, no ffmpeg) or std::invalid_argument (a bad
  // size or camera) before the run starts.
  RunRenderer(const RobotModel& robot, const VirtualFixture& fixture, const FrameOptions& options);

  void StartVideo(const std::string& mp4_path, double fps);
  void RequestStill(const std::string& png_path, double at_s);

  void OnTick(const TickRecord& rec) override;
  void OnState(double t_run, const mjData* d) override;

  // Closes the video (it appears under its name only now) and reports the
  // first rendering failure of the run, if there was one (RenderError).
  void Finish();
  long frames() const { return video_ ? video_->frames() : 0; }
  bool still_written() const { return still_done_; }

 private:
  void RenderFrame(const mjData* d);

  const RobotModel& robot_;
  VirtualFixture fixture_;
  FrameOptions options_;
  OffscreenRenderer renderer_;
  mjvCamera camera_;
  std::unique_ptr<VideoEncoder> video_;
  double fps_ = 30;
  long next_frame_ = 0;
  std::string still_path_;
  double still_at_s_ = -1;
  bool still_done_ = false;
  TickRecord last_;
  bool have_tick_ = false;
  std::vector<Vec3> trace_;
  std::string error_;  // the first failure; rendering stops, the run goes on
};

}  // namespace vfsim
