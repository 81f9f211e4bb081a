// The one error for a refused parameter.
#include "controller/parameter_check.h"

#include <sstream>

namespace vfsim {

ParameterError::ParameterError(std::string key, std::string what, std::string allowed)
    : std::invalid_argument(key + ": " + what + " (allowed: " + allowed + ")"),
      key_(std::move(key)),
      problem_(std::move(what)),
      allowed_(std::move(allowed)) {}

void InvariantFailed(const char* condition, const char* function, const std::string& detail) {
  throw InvariantError(std::string(function) + ": invariant broken: " + condition + (detail.empty() ? "" : " (" + detail + ")"));
}

void RequireParameter(bool ok, const std::string& key, double value, const std::string& allowed) {
  if (ok) return;
  std::ostringstream os;
  os << value << " is not allowed";
  throw ParameterError(key, os.str(), allowed);
}

}  // namespace vfsim
