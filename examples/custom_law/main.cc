// vfsim as a library: register a law, load a scenario that picks it, run it
// through vfsim's closed loop, and read the ticks in memory.
//   spring_law SCENARIO.yaml [key=value ...]
// Exits 0 when the run completed and the law did what it promises: the TCP,
// started off the fixture, came back onto it no faster than the spring's cap.
#include <cstdio>
#include <string>
#include <vector>

#include "spring_params.h"
#include "spring_to_path.h"
#include "tools/experiment/experiment.h"
#include "tools/scenario/law_registry.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: spring_law SCENARIO.yaml [key=value ...]\n");
    return 2;
  }
  vfsim::RegisterLaw<SpringParams, SpringToPath>("spring_to_path", "guidance plus a capped spring to the fixture");
  const std::vector<std::string> sets(argv + 2, argv + argc);
  vfsim::Scenario s;
  try {
    s = vfsim::LoadScenario(argv[1], "", sets);
  } catch (const vfsim::InputError& e) {
    std::fprintf(stderr, "spring_law: %s\n", e.what());
    return 2;
  }

  // The ticks, in memory.
  struct Ticks : vfsim::TickSink {
    std::vector<double> t, err_mm;
    void OnTick(const vfsim::TickRecord& r) override {
      t.push_back(r.t_s);
      err_mm.push_back(r.error.pos_m * 1e3);
    }
  } ticks;
  vfsim::ClosedLoop loop = vfsim::MakeClosedLoop(s, *vfsim::LoadRobot(s));
  const vfsim::RunResult r = loop.Run(s.duration_s, &ticks);
  const double cap_mm_s = s.resolved["control"]["spring_to_path"]["max_pull_mps"].as<double>() * 1e3;

  // The fastest approach over 0.1 s windows (a tick is 5 ms: 20 ticks).
  double fastest_mm_s = 0;
  for (std::size_t i = 20; i < ticks.t.size(); ++i)
    fastest_mm_s = std::max(fastest_mm_s, (ticks.err_mm[i - 20] - ticks.err_mm[i]) / (ticks.t[i] - ticks.t[i - 20]));
  const double first = ticks.err_mm.empty() ? 0 : ticks.err_mm.front();
  const double last = ticks.err_mm.empty() ? 0 : ticks.err_mm.back();
  std::printf("%s (law %s): %s, %zu ticks; position error %.3f mm -> %.3f mm, fastest approach %.2f mm/s (cap %.2f)\n",
              s.name.c_str(), s.law_name.c_str(), vfsim::ToString(r.status), ticks.t.size(), first, last,
              fastest_mm_s, cap_mm_s);
  const bool ok = r.status == vfsim::RunStatus::kCompleted && s.law_name == "spring_to_path" && first > 1 &&
                  last < 0.1 * first && fastest_mm_s < 1.1 * cap_mm_s;
  if (!ok) std::fprintf(stderr, "spring_law: the law did not hold what it promises\n");
  return ok ? 0 : 1;
}
