#pragma once
/// CSV text fields (RFC 4180): a field with a comma, quote, CR or LF is quoted, quotes doubled.
#include <string>
#include <string_view>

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

}  // namespace gnplab
