// What a result records about the program that made it (its provenance).
#pragma once

namespace vfsim {

// The git commit the program was built from ("<40 hex>", "<40 hex>-dirty"
// when tracked files differed, "unknown" outside a checkout).
const char* GitCommit();

}  // namespace vfsim
