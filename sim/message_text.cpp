#include "sim/message_text.hpp"

namespace gnplab {

namespace {

/// The length of the valid UTF-8 sequence at the start of `s`, or 0.
std::size_t utf8SequenceLength(std::string_view s) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char b = byte(0);
  const std::size_t n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xe ? 3 : (b >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || n > s.size()) return 0;
  for (std::size_t i = 1; i < n; ++i) {
    if ((byte(i) >> 6) != 0x2) return 0;
  }
  return n;
}

}  // namespace

std::string messageText(std::string_view text, std::size_t maxChars) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  const std::string_view shown = text.substr(0, maxChars);
  for (std::size_t i = 0; i < shown.size();) {
    const auto byte = static_cast<unsigned char>(shown[i]);
    const std::size_t n = utf8SequenceLength(shown.substr(i));
    if (n == 0 || byte < 0x20 || byte == 0x7f) {  // a control byte or no valid UTF-8: \xNN
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 15];
      ++i;
    } else {
      out.append(shown.substr(i, n));
      i += n;
    }
  }
  if (text.size() > maxChars) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

bool isPrintableText(std::string_view text) { return messageText(text, text.size()) == text; }

}  // namespace gnplab
