// The checkout under test: models/, scenarios/ and the paper's files, read by
// the tests where they are (not from an installed copy).
#pragma once

#include <string>

namespace vfsim::testing {

// The source tree's absolute path, without a trailing slash.
const std::string& SourceTree();

}  // namespace vfsim::testing
