// Numbers as text, formatted here and nowhere else: std::to_chars (exact,
// locale-free, no buffer to overflow, no format string to get wrong), giving
// the bytes printf's "%.Nf" and "%.Ng" give. Every file vfsim writes and
// every message it prints formats its numbers through these.
#pragma once

#include <array>
#include <charconv>
#include <string>
#include <system_error>

namespace vfsim {

// Room for any double in fixed notation with up to 30 decimals (1.8e308 has
// 309 integer digits).
inline constexpr std::size_t kNumberChars = 352;

// printf's "%.<digits>g" into [first, last); returns the end.
inline char* SignificantTo(char* first, char* last, double v, int digits) {
  return std::to_chars(first, last, v, std::chars_format::general, digits).ptr;
}
// The shortest text that reads back (strtod, from_chars) as exactly v, into
// [first, last); returns the end. At most 24 characters.
inline char* RoundTripTo(char* first, char* last, double v) { return std::to_chars(first, last, v).ptr; }
// printf's "%.<decimals>f" into [first, last); returns the end.
inline char* FixedTo(char* first, char* last, double v, int decimals) {
  return std::to_chars(first, last, v, std::chars_format::fixed, decimals).ptr;
}

// printf's "%.<decimals>f": Fixed(0.12345, 3) == "0.123".
inline std::string Fixed(double v, int decimals) {
  std::array<char, kNumberChars> b;
  return std::string(b.data(), FixedTo(b.data(), b.data() + b.size(), v, decimals));
}
// printf's "%+.<decimals>f": a sign always.
inline std::string SignedFixed(double v, int decimals) {
  std::string s = Fixed(v, decimals);
  return s[0] == '-' ? s : "+" + s;
}
// printf's "%.<digits>g" ("%g" is 6): Significant(1e9) == "1e+09".
inline std::string Significant(double v, int digits = 6) {
  std::array<char, kNumberChars> b;
  return std::string(b.data(), SignificantTo(b.data(), b.data() + b.size(), v, digits));
}

// s padded with spaces to `width`: printf's "%-<width>s" and "%<width>s".
inline std::string LeftAligned(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}
inline std::string RightAligned(const std::string& s, std::size_t width) {
  return s.size() < width ? std::string(width - s.size(), ' ') + s : s;
}

// The shortest of "%.15g", "%.16g", "%.17g" that reads back as exactly v.
inline std::string ShortestDecimal(double v) {
  std::array<char, kNumberChars> b;
  char* end = b.data();
  for (int digits = 15; digits <= 17; ++digits) {
    end = SignificantTo(b.data(), b.data() + b.size(), v, digits);
    double back = 0;
    const std::from_chars_result r = std::from_chars(b.data(), end, back);
    if (r.ec == std::errc() && back == v) break;
  }
  return std::string(b.data(), end);
}

}  // namespace vfsim
