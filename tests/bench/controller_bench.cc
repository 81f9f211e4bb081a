// Cost of one 200 Hz controller tick for each law (the paper's budget is 5 ms;
// our target is under 1 us). Prints figures; run build/tests/bench/vfsim_controller_bench.
#include <benchmark/benchmark.h>

#include "controller/admittance_controller.h"

namespace vfsim {
namespace {

// The two fixtures of the paper's experiments (Sec. 5.2).
VirtualFixture Fixture(bool pivot) {
  if (pivot) return VirtualFixture({{UnitKind::kAngular, UnitFrame::kBase, Vec3(0, 0, 1), "a1"}});
  return VirtualFixture({{UnitKind::kLinear, UnitFrame::kTarget, Vec3(0, 1, 0), "l1"}});
}

void BM_Tick(benchmark::State& state) {
  const auto mode = static_cast<CompensationMode>(state.range(0));
  const bool pivot = state.range(1) != 0;
  ControllerConfig config;
  config.mode = mode;
  AdmittanceController ctrl(Fixture(pivot), config);
  const Pose target{Vec3(0.621, 0, 0.548), Quat(Eigen::AngleAxisd(-1.5708, Vec3(0, 0, 1)))};
  TickInput in{Pose{target.p_B + Vec3(0.0005, 0.01, 0.0008),
                    target.q_B * Quat(Eigen::AngleAxisd(0.01, Vec3(1, 0.5, 0).normalized()))},
               target, Vec6::Zero()};
  in.wrench_C << 0.5, 6.0, -1.0, 0.05, 0.02, -0.1;
  for (auto _ : state) {
    in.wrench_C[1] = -in.wrench_C[1];  // keep the compiler from hoisting the tick
    TickOutput out = ctrl.Tick(in);
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(std::string(ToString(mode)) + (pivot ? ", pivot fixture" : ", line fixture"));
}
BENCHMARK(BM_Tick)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->ArgNames({"mode", "pivot"});

}  // namespace
}  // namespace vfsim
