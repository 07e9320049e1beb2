#pragma once
/// Numbers as text: the shortest form that reads back to the same double.
#include <charconv>
#include <string>

namespace gnplab {

/// Append the shortest round-trip text of `v` to `out`.
inline void appendNumber(std::string& out, double v) {
  char buf[32];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

/// The shortest round-trip text of `v` ("0.05", not "0.050000000000000003").
inline std::string numberText(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

}  // namespace gnplab
