// Refusing a bad parameter with one message format for every library:
// "key = value (allowed: ...)", as std::invalid_argument.
#pragma once

#include <cmath>
#include <string>

namespace vfsim {

// Throws std::invalid_argument("key = value (allowed: allowed)") unless ok.
void RequireParameter(bool ok, const std::string& key, double value, const std::string& allowed);

inline bool IsPositive(double v) { return std::isfinite(v) && v > 0; }
inline bool IsNonNegative(double v) { return std::isfinite(v) && v >= 0; }

}  // namespace vfsim
