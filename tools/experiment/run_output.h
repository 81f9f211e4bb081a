// What a run writes: its ticks as it goes (tick_log.h), the metrics of
// Tables I-II accumulated on the way (run_metrics.h), and summary.json at the
// end (summary.h). One include for code that handles all three.
#pragma once

#include "tools/experiment/run_metrics.h"
#include "tools/experiment/summary.h"
#include "tools/experiment/tick_log.h"
