// vfsim live's window: GLFW's events into the view's camera and the hand's
// hold, the view (sim/render/window_view.h) drawn at the frame rate, the keys.
#pragma once

#include <GLFW/glfw3.h>

#include <string>

#include "sim/render/window_view.h"
#include "tools/live/live_options.h"
#include "tools/live/paced_loop.h"
#include "tools/scenario/scenario.h"

namespace vfsim::live {

// The window: GLFW's events into the view's camera and hold, the view
// (sim/render/window_view.h) drawn at the frame rate.
class Window {
 public:
  Window(const Scenario& s, const RobotModel& robot, Shared* shared, const LiveOptions& o)
      : s_(s), shared_(shared), options_(o), window_(MakeWindow(s, o)),
        view_(robot, s.fixture, s.q0, WorkspacePoints(s, robot), static_cast<double>(o.width) / o.height) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int act, int mods) {
      static_cast<Window*>(glfwGetWindowUserPointer(w))->Key(key, act, mods);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int act, int mods) {
      static_cast<Window*>(glfwGetWindowUserPointer(w))->Button(button, act, mods);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      static_cast<Window*>(glfwGetWindowUserPointer(w))->Move(x, y);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
      static_cast<Window*>(glfwGetWindowUserPointer(w))->Scroll(dy);
    });
  }
  ~Window() = default;  // the view frees its context first, then the window goes (Owned)

  // Frames until the window closes or the run ends; the last frame kept for
  // the screenshot.
  void Loop() {
    auto next = Clock::now();
    int frames = 0;
    auto fps_from = Clock::now();
    while (!glfwWindowShouldClose(window_) && !shared_->done && !(options_.interrupt && *options_.interrupt)) {
      glfwPollEvents();
      Draw();
      glfwSwapBuffers(window_);
      ++frames;
      const double since = std::chrono::duration<double>(Clock::now() - fps_from).count();
      if (since >= 1) fps_ = frames / since, frames = 0, fps_from = Clock::now();
      next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kFrameS));
      if (next < Clock::now()) next = Clock::now();  // frames drop, the physics does not
      std::this_thread::sleep_until(next);
    }
    shared_->restart = false;  // the window closed: no run after this one
    shared_->stop = true;
    if (!options_.screenshot.empty()) {
      Draw();
      int w = 0, h = 0;
      glfwGetFramebufferSize(window_, &w, &h);
      WritePng(options_.screenshot, w, h, view_.ReadPixels(w, h));
    }
  }
  double fps() const { return fps_; }

 private:
  // The window and its GL context, current on this thread, before the view.
  static GLFWwindow* MakeWindow(const Scenario& s, const LiveOptions& o) {
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    GLFWwindow* w = glfwCreateWindow(o.width, o.height, ("vfsim live: " + s.name).c_str(), nullptr, nullptr);
    if (!w) throw InputError("live: cannot open a window on DISPLAY=" + std::string(std::getenv("DISPLAY")));
    glfwMakeContextCurrent(w);
    glfwSwapInterval(0);  // paced by the loop below, not the display
    return w;
  }

  void Draw() {
    WindowFrame f;
    double t = 0, wall = 0;
    std::vector<double> qpos;
    std::string note;
    {
      std::lock_guard<std::mutex> lock(shared_->mutex);
      qpos = shared_->qpos;
      f.rec = shared_->last;
      f.trace = shared_->trace;
      f.lines[0] = shared_->chart_error, f.lines[1] = shared_->chart_force;
      t = shared_->t_run, wall = shared_->wall_s;
      f.holding = shared_->dragging || shared_->twisting;
      f.hold_point = shared_->drag_p;
      note = shared_->note;
    }
    if (!qpos.empty()) view_.SetPositions(qpos);
    std::string caption;
    SceneDecor::Text(f.rec, s_.name, &f.labels, &f.values, &caption);
    const double rtf = wall > 0 ? t / wall : 0;
    f.labels += "\nreal time\nmissed ticks\nframes/s\ndevice";
    f.values += "\n" + Fixed(rtf, 2) + " x\n" + std::to_string(shared_->missed.load()) + " of " +
                std::to_string(shared_->ticks.load()) + "\n" + Fixed(fps_, 1) + "\n" + options_.device +
                (shared_->paused ? " (paused)" : "") + (shared_->recording ? ", recording" : "");
    f.caption = note.empty() ? caption : caption + "   " + note;
    f.top_right = help_ ? LiveBindings() : nullptr;
    // |e_Vp| (mm) and the hand's force (N) over the last kChartS.
    f.chart_title = "last " + Fixed(kChartS, 0) + " s";
    f.line_names[0] = "|e_Vp| mm", f.line_names[1] = "hand force N";
    f.t_end = t, f.window_s = kChartS;
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    view_.Draw(w, h, f);
  }

  void Key(int key, int act, int) {
    if (act != GLFW_PRESS) return;
    if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q) glfwSetWindowShouldClose(window_, 1);
    if (key == GLFW_KEY_SPACE) shared_->paused = !shared_->paused;
    if (key == GLFW_KEY_F1) help_ = !help_;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_4) {  // the law's mode, from its next tick (recorded with the input)
      const auto mode = static_cast<CompensationMode>(key - GLFW_KEY_1);
      shared_->mode_key = static_cast<int>(mode);
      std::lock_guard<std::mutex> lock(shared_->mutex);
      shared_->note = std::string("mode: ") + ToString(mode) + (s_.law_name == "paper" ? "" : " (this law has no modes)");
    }
    if (key == GLFW_KEY_R) {  // stop recording (this take is complete), or start a new take from the start
      std::lock_guard<std::mutex> lock(shared_->mutex);
      if (options_.record_dir.empty()) {
        shared_->note = "to record, start vfsim live with --record DIR";
      } else {
        shared_->toggle_record = true;
        shared_->restart = true;
        shared_->stop = true;
        shared_->note = shared_->recording ? "recording stopped" : "recording a new take";
      }
    }
    if (key == GLFW_KEY_BACKSPACE) {  // start over: a new run from the start (and a new recording)
      shared_->restart = true;
      shared_->stop = true;
      std::lock_guard<std::mutex> lock(shared_->mutex);
      shared_->note = "back to the start";
    }
  }

  void Button(int button, int act, int mods) {
    glfwGetCursorPos(window_, &x_, &y_);
    left_ = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    right_ = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    std::lock_guard<std::mutex> lock(shared_->mutex);
    if (act == GLFW_PRESS && ctrl && button == GLFW_MOUSE_BUTTON_LEFT) {  // take hold of the handle
      const Pose held = view_.TakeHold((mods & GLFW_MOD_SHIFT) != 0);
      shared_->drag_p = held.p_B, shared_->drag_q = held.q_B;
      shared_->dragging = !view_.turning();
      shared_->twisting = view_.turning();
    }
    if (act == GLFW_RELEASE && button == GLFW_MOUSE_BUTTON_LEFT) {
      view_.LetGo();
      shared_->dragging = shared_->twisting = false;
    }
  }

  void Move(double x, double y) {
    const double dx = x - x_, dy = y - y_;
    x_ = x, y_ = y;
    if (!left_ && !right_) return;
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    const bool shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    if (view_.holding()) {  // the handle's point (or orientation) follows the cursor in the view's plane
      const Pose held = view_.MoveHold(dx / h, dy / h);
      std::lock_guard<std::mutex> lock(shared_->mutex);
      shared_->drag_p = held.p_B, shared_->drag_q = held.q_B;
      return;
    }
    using M = WindowView::CameraMove;
    const M move = right_ ? (shift ? M::kMoveHorizontal : M::kMoveVertical)
                          : (shift ? M::kRotateHorizontal : M::kRotateVertical);
    view_.MoveCamera(move, dx / h, dy / h);
  }

  void Scroll(double dy) { view_.MoveCamera(WindowView::CameraMove::kZoom, 0, -0.05 * dy); }

  // The GLFW window, destroyed after the view (members go in reverse order).
  struct Owned {
    GLFWwindow* w;
    Owned(GLFWwindow* window) : w(window) {}  // NOLINT: a plain holder
    ~Owned() { glfwDestroyWindow(w); }
    operator GLFWwindow*() const { return w; }  // NOLINT
  };

  const Scenario& s_;
  Shared* shared_;
  LiveOptions options_;
  Owned window_;
  WindowView view_;
  double x_ = 0, y_ = 0, fps_ = 0;
  bool left_ = false, right_ = false, help_ = false;
};

}  // namespace vfsim::live
