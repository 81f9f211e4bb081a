// SHA-256 (FIPS 180-4) of a text or a file, as 64 lowercase hex digits: the
// provenance of a run (its model's and scenario's checksums).
#pragma once

#include <string>

namespace vfsim {

std::string Sha256Hex(const std::string& bytes);
// The file's checksum; throws std::runtime_error if it cannot be read.
std::string Sha256File(const std::string& path);

}  // namespace vfsim
