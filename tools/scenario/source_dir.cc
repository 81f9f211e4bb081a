// The one file that knows where the checkout is: VFSIM_SOURCE_DIR is defined
// for it alone (tools/scenario/CMakeLists.txt), so that every other file's
// compile line is the same in any clone and a compiler cache shared between
// clones hits on it.
#include "tools/scenario/build_info.h"

const std::string& vfsim::SourceDir() {
  static const std::string dir = VFSIM_SOURCE_DIR;
  return dir;
}
