// Offscreen rendering speed, printed. In one run:
//  1. MuJoCo's sample recorder (record.cc built with -DMJ_OSMESA) against our
//     OffscreenRenderer drawing the same model, look and size, frame for frame
//     the same work: update the scene, render, a text overlay, read the pixels.
//     The sample also reads depth and draws it into the frame; we do not. Its
//     frames per second are taken from two durations, so start-up cancels.
//     Target: ours >= 0.9x the sample.
//  2. What the look costs: shadows, reflections, multisampling, each alone.
//  3. The real-time factor of `vfsim render --video` at 720p / 30 fps, in the
//     default look and with shadows (scene, decor, text, ffmpeg encoding; 8 s
//     of a paper run).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/render/offscreen_renderer.h"
#include "tests/source_tree.h"
#include "tools/experiment/experiment.h"

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

double Seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
  return s;
}

// models/ copied to dir with the offscreen size set and the look of vfsim's
// default applied in the model itself (no shadow-casting light, no reflective
// floor), so that the sample, which cannot switch them off, draws what we draw.
std::string ModelVariant(const fs::path& dir, int w, int h) {
  fs::create_directories(dir);
  fs::copy(vfsim::testing::SourceTree() + "/models", dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::ifstream in(dir / "pa10.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  xml = Replace(xml, "<global offwidth=\"1280\" offheight=\"720\"/>",
                "<global offwidth=\"" + std::to_string(w) + "\" offheight=\"" + std::to_string(h) + "\"/>");
  xml = Replace(xml, " castshadow=\"false\"", "");
  xml = Replace(xml, "<light ", "<light castshadow=\"false\" ");
  xml = Replace(xml, "reflectance=\"0.05\"", "reflectance=\"0\"");
  std::ofstream(dir / "pa10.xml") << xml;
  return (dir / "pa10.xml").string();
}

// How many frames record.cc renders in `duration`: its own loop, replayed
// (it renders when more than 1/fps has passed, or while frametime is 0).
long SampleFrames(double duration, double fps, double dt) {
  long n = 0;
  double frametime = 0;
  for (double t = 0; t < duration; t += dt)
    if (t - frametime > 1 / fps || frametime == 0) {
      ++n;
      frametime = t;
    }
  return n;
}

// MuJoCo's sample recorder, built beside this benchmark (tests/bench/CMakeLists.txt).
std::string SampleRecorder() {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "mujoco_sample_record").string();
}

// The sample's frames per second: the difference of two runs.
double SampleFps(const std::string& model, double fps, double dt) {
  const auto run = [&](double duration) {
    const std::string cmd = SampleRecorder() + " " + model + " " + std::to_string(duration) + " " +
                            std::to_string(fps) + " /dev/null >/dev/null";
    const auto t0 = Clock::now();
    const int status = std::system(cmd.c_str());
    // The sample's main returns 1 when it is done; anything else is a failure.
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 1) {
      std::fprintf(stderr, "%s failed (status %d)\n", cmd.c_str(), status);
      std::exit(1);
    }
    return Seconds(t0);
  };
  double best = 0;
  for (int rep = 0; rep < 5; ++rep) {
    const double t_short = run(1), t_long = run(5);
    best = std::max(best, (SampleFrames(5, fps, dt) - SampleFrames(1, fps, dt)) / (t_long - t_short));
  }
  return best;
}

// Ours, the sample's loop: step, and every 1/fps of simulated time a frame.
double OurFps(const std::string& model, int w, int h, const vfsim::RenderLook& look, int frames) {
  char err[1000] = "";
  mjModel* m = mj_loadXML(model.c_str(), nullptr, err, sizeof err);
  if (!m) {
    std::fprintf(stderr, "%s\n", err);
    std::exit(1);
  }
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  double best = 0;
  {
    vfsim::OffscreenRenderer r(m, w, h, look);
    mjvCamera cam = r.Camera("free");
    const long steps_per_frame = std::lround(1 / (30 * m->opt.timestep));
    for (int rep = 0; rep < 5; ++rep) {
      const auto t0 = Clock::now();
      for (int f = 0; f < frames; ++f) {
        r.BeginScene(d, &cam);
        r.DrawScene();
        char stamp[50];
        std::snprintf(stamp, sizeof stamp, "Time = %.3f", d->time);
        mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, r.viewport(), stamp, nullptr, &r.context());
        r.ReadPixels();
        for (long n = 0; n < steps_per_frame; ++n) mj_step(m, d);
      }
      best = std::max(best, frames / Seconds(t0));
    }
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return best;
}

}  // namespace

int main() {
  const fs::path tmp = fs::temp_directory_path() / ("vfsim_render_bench_" + std::to_string(getpid()));
  std::printf("Offscreen rendering, OSMesa (llvmpipe), frames per second; best of 5.\n\n");
  std::printf("%-10s %14s %14s %8s\n", "size", "sample rec.", "vfsim", "ratio");
  for (auto [w, h] : {std::pair{640, 480}, std::pair{1280, 720}}) {
    const std::string model = ModelVariant(tmp / (std::to_string(w) + "x" + std::to_string(h)), w, h);
    char err[1000] = "";
    mjModel* m = mj_loadXML(model.c_str(), nullptr, err, sizeof err);
    const double dt = m ? m->opt.timestep : 0;
    mj_deleteModel(m);
    const double sample = SampleFps(model, 30, dt);
    const double ours = OurFps(model, w, h, {}, 120);
    std::printf("%4dx%-5d %14.1f %14.1f %7.2fx\n", w, h, sample, ours, ours / sample);
  }

  std::printf("\nWhat the look costs, vfsim at 1280x720 (the default look: none of these):\n");
  const std::string full = vfsim::testing::SourceTree() + "/models/pa10.xml";  // shadow-casting light, reflective floor
  const double base = OurFps(full, 1280, 720, {}, 60);
  std::printf("  %-28s %6.1f fps\n", "default", base);
  vfsim::RenderLook look;
  look.shadows = true;
  const double shadows = OurFps(full, 1280, 720, look, 30);
  std::printf("  %-28s %6.1f fps (%.2fx the time)\n", "+ shadows", shadows, base / shadows);
  look = {};
  look.reflections = true;
  const double refl = OurFps(full, 1280, 720, look, 30);
  std::printf("  %-28s %6.1f fps (%.2fx the time)\n", "+ floor reflection", refl, base / refl);
  look = {};
  look.msaa_samples = 4;
  const double msaa = OurFps(full, 1280, 720, look, 30);
  std::printf("  %-28s %6.1f fps (%.2fx the time)\n", "+ 4x multisampling", msaa, base / msaa);

  // 3. End to end: a paper run rendered to an MP4, default look and shadowed.
  vfsim::Scenario s = vfsim::LoadScenario(vfsim::testing::SourceTree() + "/scenarios/paper/translational.yaml", "autonomous",
                                          {"duration_s=8"});
  const auto robot = vfsim::LoadRobot(s);
  std::printf("\n`vfsim render --video`, 1280x720 at 30 fps, %.0f s of a paper run (>= 1: faster than real time):\n",
              s.duration_s);
  for (bool shadowed : {false, true}) {
    vfsim::RenderRequest req;
    req.video_path = (tmp / "bench.mp4").string();
    req.frame.camera = "translational";
    req.frame.look.shadows = shadowed;
    const auto t0 = Clock::now();
    {
      auto renderer = vfsim::PrepareRender(s, *robot, &req);
      vfsim::RenderScenario(s, *robot, renderer.get(), req, nullptr);
    }
    const double wall = Seconds(t0);
    std::printf("  %-28s %.1f s, real-time factor %.2f\n", shadowed ? "shadows (--shadows)" : "default look", wall,
                s.duration_s / wall);
  }
  fs::remove_all(tmp);
  return 0;
}
