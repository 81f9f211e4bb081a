// Every file format vfsim reads, by the name `vfsim schema --kind` takes: each
// declared once (the schema's archive), so its reader and its reference
// documentation (scenarios/README.md) come from the same declaration.
#pragma once

#include <string>
#include <vector>

#include "tools/scenario/schema.h"

namespace vfsim {

// scenario first, then vfsim's own files by their `kind:`.
const std::vector<std::string>& SchemaKinds();
// The declaration of one of them; InputError for another name.
FieldDoc FormatSchema(const std::string& kind);
// What a file of that kind is, in a sentence (its JSON Schema's description).
std::string FormatWhat(const std::string& kind);

}  // namespace vfsim
