// What a result records about the program that made it (its provenance), and
// where the program was built from.
#pragma once

#include <string>

namespace vfsim {

// The git commit the program was built from ("<40 hex>", "<40 hex>-dirty"
// when tracked files differed, "unknown" outside a checkout).
const char* GitCommit();

// The checkout the program was built from (scenarios/paper, results/, and
// models/ while the tree exists; an installed library falls back to the
// installed models, see ModelsDir).
const std::string& SourceDir();

}  // namespace vfsim
