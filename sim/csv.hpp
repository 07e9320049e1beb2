#pragma once
/// CSV text fields (RFC 4180): a field with a comma, quote, CR or LF is quoted, quotes doubled.
#include <cmath>
#include <string>
#include <string_view>

#include "sim/number_text.hpp"

namespace gnplab {

inline std::string csvField(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

/// Append ",v": the shortest round-trip number, or an empty field for NaN (no value).
inline void appendCsvNumber(std::string& out, double v) {
  out += ',';
  if (!std::isnan(v)) appendNumber(out, v);
}

}  // namespace gnplab
