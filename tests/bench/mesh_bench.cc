// What a mesh boundary costs (issue: anatomy): one signed-distance query of a
// closed mesh of 1 k, 10 k and 100 k triangles (a UV sphere of R 30 mm, its
// hierarchy built once), at points that wander within 5 mm of its surface as
// a tool near a boundary does (random jumps over the whole mesh beside them),
// against a tick of the drill-guide run (its
// canal mesh of 672 triangles, everything else of the loop included),
// measured in the same process: the share a query adds to a run. The query
// is the region's walk over FCL's hierarchy; FCL's own distance() over the
// same hierarchy beside it, the baseline. Prints figures (the median of 7
// repeats); the target is under 10 % at 100 k.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sim/mesh_region.h"
#include "tests/sim/uv_sphere.h"
#include "tests/source_tree.h"
#include "tools/experiment/experiment.h"

using Clock = std::chrono::steady_clock;

namespace {

vfsim::MeshRegion Sphere(int triangles) {
  const int stacks = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
  const vfsim::testing::TriangleMesh m = vfsim::testing::UvSphere(stacks, 2 * stacks, [](double, double) { return 0.03; });
  return vfsim::MeshRegion(m.vertices, m.faces, "sphere");
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Seconds per query, the median of 7 repeats of 20 000 queries along a
// tool's path: a random walk of 0.5 mm steps (0.1 m/s at 200 Hz) that stays
// within 5 mm of the surface.
double QueryCost(const vfsim::MeshRegion& mesh, bool jumps, bool fcl) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<vfsim::Vec3> points;
  vfsim::Vec3 p(0.03, 0, 0);
  for (int k = 0; k < 20000; ++k) {
    if (jumps) p = vfsim::Vec3(u(rng), u(rng), u(rng));
    else p += 0.0005 * vfsim::Vec3(u(rng), u(rng), u(rng)).normalized();
    p *= std::clamp(p.norm(), 0.025, 0.035) / p.norm();
    points.push_back(p);
  }
  std::vector<double> times;
  double sink = 0;
  for (int r = 0; r < 7; ++r) {
    const auto t0 = Clock::now();
    for (const vfsim::Vec3& p : points) {
      vfsim::Vec3 n;
      sink += fcl ? mesh.SignedDistanceFcl(p, &n) : mesh.SignedDistance(p, &n);
    }
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / points.size());
  }
  if (sink == 12345) std::puts("");  // keep the queries
  return Median(times);
}

}  // namespace

int main() {
  const vfsim::Scenario s = vfsim::LoadScenario(
      vfsim::testing::SourceTree() + "/scenarios/examples/anatomy/drill_guide.yaml", "none", {"record.ticks=false"});
  std::vector<double> tick;
  long ticks = 0;
  for (int r = 0; r < 7; ++r) {
    vfsim::ClosedLoop loop = vfsim::MakeClosedLoop(s, *vfsim::LoadRobot(s));
    const auto t0 = Clock::now();
    const vfsim::RunResult result = loop.Run(s.duration_s, nullptr);
    ticks = result.ticks;
    tick.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / ticks);
  }
  const double per_tick = Median(tick);
  std::printf("drill_guide/none: %ld ticks, %.1f us per tick (the whole loop, 7.7 physics steps each)\n", ticks,
              per_tick * 1e6);
  for (const int n : {1000, 10000, 100000}) {
    const auto t0 = Clock::now();
    const vfsim::MeshRegion mesh = Sphere(n);
    const double build = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("mesh of %6d triangles, built in %6.1f ms:\n", mesh.triangles(), build * 1e3);
    for (const bool fcl : {false, true}) {
      const double q = QueryCost(mesh, false, fcl), jump = QueryCost(mesh, true, fcl);
      std::printf("  %-16s %5.2f us per query along a path: %4.1f %% of a tick (%5.2f us, %4.1f %% at random points)\n",
                  fcl ? "fcl::distance()" : "the walk", q * 1e6, 100 * q / per_tick, jump * 1e6,
                  100 * jump / per_tick);
    }
  }
  return 0;
}
