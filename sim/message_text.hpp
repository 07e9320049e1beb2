#pragma once
/// Text that came from a file, made safe to echo in a message or a table: a terminal must never
/// receive a control sequence (ESC ...) or invalid UTF-8 from a hostile input.
#include <cstddef>
#include <string>
#include <string_view>

namespace gnplab {

/// Control bytes and bytes that are not valid UTF-8 as \xNN, and at most `maxChars` characters,
/// then "... (N bytes)".
std::string messageText(std::string_view text, std::size_t maxChars = 80);

/// True if `text` is printable UTF-8 (messageText would leave it as it is).
bool isPrintableText(std::string_view text);

}  // namespace gnplab
