// Mean and sample standard deviation over seeds, and the numbers' format in
// tables (sweep tables, REPORT.md).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "controller/number_format.h"

namespace vfsim {

struct Stat {
  double mean = 0, std = 0;
  int n = 0;
};

inline Stat Of(const std::vector<double>& v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= s.n;
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = s.n > 1 ? std::sqrt(s.std / (s.n - 1)) : 0;
  return s;
}

// "mean ± std", each with `decimals` decimals.
inline std::string PlusMinus(const Stat& s, int decimals) {
  return Fixed(s.mean, decimals) + " ± " + Fixed(s.std, decimals);
}

}  // namespace vfsim
