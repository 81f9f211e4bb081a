// The tests' one file that knows where the checkout is: VFSIM_SOURCE_TREE is
// defined for it alone (tests/CMakeLists.txt), so that every other test file
// compiles the same in any clone and a compiler cache shared between clones
// hits on it.
#include "tests/source_tree.h"

const std::string& vfsim::testing::SourceTree() {
  static const std::string dir = VFSIM_SOURCE_TREE;
  return dir;
}
