// What the closed loop costs over MuJoCo's own stepping: a paper run (the
// translational autonomous scenario, metrics kept, no tick file) against a bare
// mj_step loop of the same model stepping the same physics: the loop's ctrl and
// xfrc_applied of every step, recorded, replayed from the same start state.
// Prints figures (best of 5 of each); the target ratio is at most 1.0.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "tests/source_tree.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/run_output.h"
#include "tools/scenario/scenario.h"

using Clock = std::chrono::steady_clock;

namespace {

struct Recorder : vfsim::TickLog {
  Recorder(int nu, int nbody) : TickLog(""), nu(nu), nbody(nbody) {}
  void OnStepInputs(const mjData* d) override {
    inputs.insert(inputs.end(), d->ctrl, d->ctrl + nu);
    inputs.insert(inputs.end(), d->xfrc_applied, d->xfrc_applied + 6 * nbody);
  }
  int nu, nbody;
  std::vector<double> inputs;
};

}  // namespace

int main() {
  using namespace vfsim;
  const Scenario s = LoadScenario(vfsim::testing::SourceTree() + "/scenarios/paper/translational.yaml", "autonomous", {});
  const auto robot = LoadRobot(s);
  const mjModel* m = robot->m();
  // The bare loop steps the model as shipped: the file's own flags, MuJoCo's
  // whole pipeline (the loop's model skips a collision pass that finds nothing).
  vfsim::ModelPtr shipped(mj_copyModel(nullptr, m));
  shipped->opt.disableflags = robot->shipped_disableflags();
  double best_loop = 1e9, best_bare = 1e9;
  long steps = 0;
  for (int rep = 0; rep < 5; ++rep) {
    Recorder rec(m->nu, m->nbody);
    rec.inputs.reserve(static_cast<std::size_t>(s.duration_s * 1600) * (m->nu + 6 * m->nbody));
    ClosedLoop loop = MakeClosedLoop(s, *robot);
    DataPtr d(mj_makeData(shipped.get()));
    mj_copyData(d.get(), shipped.get(), loop.data());  // the state the loop starts from
    const auto t0 = Clock::now();
    loop.Run(s.duration_s, &rec);
    best_loop = std::min(best_loop, std::chrono::duration<double>(Clock::now() - t0).count());

    // The same physics without the controller, sensor chain, hand and servo:
    // every step's ctrl and xfrc_applied, settle and tare included, replayed.
    const std::size_t stride = m->nu + 6 * m->nbody;
    steps = static_cast<long>(rec.inputs.size() / stride);
    const auto t1 = Clock::now();
    for (long n = 0; n < steps; ++n) {
      const double* in = rec.inputs.data() + n * stride;
      std::memcpy(d->ctrl, in, sizeof(double) * m->nu);
      std::memcpy(d->xfrc_applied, in + m->nu, sizeof(double) * 6 * m->nbody);
      mj_step(shipped.get(), d.get());
    }
    best_bare = std::min(best_bare, std::chrono::duration<double>(Clock::now() - t1).count());
  }
  std::printf("closed loop (%s): %ld steps in %.3f s (%.2f us/step)\n", s.name.c_str(), steps,
              best_loop, 1e6 * best_loop / steps);
  std::printf("bare mj_step, same inputs replayed: %ld steps in %.3f s (%.2f us/step)\n", steps, best_bare,
              1e6 * best_bare / steps);
  std::printf("ratio closed loop / mj_step: %.3f (target <= 1.0)\n", best_loop / best_bare);
  return 0;
}
