// CSV fields as RFC 4180 writes them: a field with a comma, a quote or a line
// break is quoted, its quotes doubled; CsvQuoted always quotes (sweep.csv's
// value columns, whatever they hold).
#pragma once

#include <string>

namespace vfsim {

inline std::string CsvQuoted(const std::string& v) {
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

inline std::string CsvField(const std::string& v) {
  return v.find_first_of(",\"\r\n") == std::string::npos ? v : CsvQuoted(v);
}

}  // namespace vfsim
