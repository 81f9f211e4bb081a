// "No allocation in a tick": this program replaces the global operator new to
// count heap allocations, and runs ticks of every law between two readings.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "controller/admittance_controller.h"
#include "controller/path.h"

namespace {
long g_allocations = 0;
}  // namespace

// These replace the global operators as a pair, malloc with free. Once
// inlined (-O1 and up) GCC 12 reads a std::free of what `new` returned as a
// mismatch; it is not one here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace vfsim {
namespace {

TEST(NoAllocation, ControllerTickOfEveryLaw) {
  const VirtualFixture fixture({{UnitKind::kLinear, UnitFrame::kBase, Vec3(0, 1, 0), "l1"},
                                {UnitKind::kAngular, UnitFrame::kTarget, Vec3(0, 0, 1), "a1"}});
  for (int variant = 0; variant < 5; ++variant) {
    const CompensationMode mode = variant == 4 ? CompensationMode::kManual : static_cast<CompensationMode>(variant);
    ControllerConfig config;
    config.mode = mode;
    if (variant == 4) config.manual_coupling = ManualCoupling::kPerBlock;
    AdmittanceController ctrl(fixture, config);
    const Pose target{Vec3(0.6, 0, 0.5), Quat(Eigen::AngleAxisd(0.3, Vec3(1, 0, 0)))};
    Pose tcp{target.p_B + Vec3(0.001, 0.02, -0.003),
             target.q_B * Quat(Eigen::AngleAxisd(0.05, Vec3(0, 1, 1).normalized()))};
    Vec6 wrench;
    wrench << 1, 5, -2, 0.1, 0.2, -0.3;
    const long before = g_allocations;
    double sink = 0;
    for (int i = 0; i < 100; ++i) {
      tcp.p_B.z() += 1e-5 * (i % 2 ? 1 : -1) * i;  // cross the supervisor's thresholds
      sink += ctrl.Tick({tcp, target, wrench}).twist_cmd_C.sum();
    }
    EXPECT_EQ(g_allocations - before, 0) << ToString(mode) << (variant == 4 ? ", per block" : "");
    EXPECT_TRUE(std::isfinite(sink));
  }
  {  // A path fixture: the closest point and its tangent every tick.
    PathSpec spec;
    spec.waypoints_m = {Vec3(0.6, -0.1, 0.5), Vec3(0.6, 0.1, 0.5), Vec3(0.6, 0.1, 0.6)};
    spec.smooth = true;
    AdmittanceController ctrl(VirtualFixture({}, Quat::Identity(), std::make_shared<Path>(spec)), ControllerConfig{});
    const Pose target{Vec3(0.6, 0, 0.5), Quat::Identity()};
    Vec6 wrench;
    wrench << 1, 5, -2, 0.1, 0.2, -0.3;
    const long before = g_allocations;
    double sink = 0;
    for (int i = 0; i < 100; ++i)
      sink += ctrl.Tick({Pose{Vec3(0.601, -0.1 + 0.002 * i, 0.5), Quat::Identity()}, target, wrench}).twist_cmd_C.sum();
    EXPECT_EQ(g_allocations - before, 0) << "path fixture";
    EXPECT_TRUE(std::isfinite(sink));
  }
  // The counter works: a vector allocates.
  const long before = g_allocations;
  std::vector<int>* v = new std::vector<int>(10);
  delete v;
  EXPECT_GE(g_allocations - before, 2);
}

}  // namespace
}  // namespace vfsim
