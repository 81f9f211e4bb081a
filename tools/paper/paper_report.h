// The paper's experiments as sweeps, and REPORT.md: Tables I and II beside
// the paper's values (mean +- std over seeds, and ratios), the k_d sweep as a
// table, and what agrees and what does not.
#pragma once

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

#include "tools/experiment/sweep.h"

namespace vfsim {

// Runs every experiment into out_dir, renders the figures and videos (if
// `figures`) and writes out_dir/REPORT.md. Returns false if any run ended in
// a fault. Throws RenderError after writing the report if this machine could
// not render. The renders run this program again as `vfsim render`
// (/proc/self/exe): the figures need the calling program to be vfsim.
// With `posterior`, the prediction bands' study (scenarios/paper/posterior.yaml)
// runs first into out_dir/posterior/ (resumed if `resume`; with a shard of
// several, only that shard runs and no report is written); without it the
// report reads the committed results/posterior/people.csv.
struct PosteriorRun {
  bool run = false, resume = false;
  Shard shard;
};
bool ReproducePaper(const std::string& out_dir, int trials, int jobs, bool progress,
                    const std::atomic<bool>* stop, std::ostream& log, bool figures = true,
                    const PosteriorRun& posterior = {});

// REPORT.md's calibration section: the committed fit (paper_dir/fitted.yaml)
// and the cross-checks beside it, values and residuals.
void WriteCalibration(std::ostream& md, const std::string& paper_dir);

}  // namespace vfsim
