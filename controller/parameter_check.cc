// The one message format for a refused parameter.
#include "controller/parameter_check.h"

#include <sstream>
#include <stdexcept>

namespace vfsim {

void RequireParameter(bool ok, const std::string& key, double value, const std::string& allowed) {
  if (ok) return;
  std::ostringstream os;
  os << key << " = " << value << " (allowed: " << allowed << ")";
  throw std::invalid_argument(os.str());
}

}  // namespace vfsim
