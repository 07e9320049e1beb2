#pragma once
/// A small streaming JSON writer for summaries: objects, arrays, strings, numbers that
/// round-trip (shortest form), pretty-printed with two-space indentation.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/number_text.hpp"

namespace gnplab {

class JsonWriter {
 public:
  JsonWriter& beginObject() { return open('{'); }
  JsonWriter& endObject() { return close('}'); }
  JsonWriter& beginArray() { return open('['); }
  JsonWriter& endArray() { return close(']'); }

  /// The key of the next value in an object.
  JsonWriter& key(std::string_view k) {
    separate();
    quote(k);
    m_out += ": ";
    m_afterKey = true;
    return *this;
  }
  JsonWriter& value(std::string_view s) { return scalar([&] { quote(s); }); }
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(bool b) { return scalar([&] { m_out += b ? "true" : "false"; }); }
  JsonWriter& value(long long v) { return scalar([&] { m_out += std::to_string(v); }); }
  JsonWriter& value(long v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(std::uint64_t v) { return scalar([&] { m_out += std::to_string(v); }); }
  /// A number; NaN and infinities, which JSON lacks, become null.
  JsonWriter& value(double v) {
    return scalar([&] {
      if (!std::isfinite(v)) {
        m_out += "null";
        return;
      }
      appendNumber(m_out, v);
    });
  }
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }

  /// The document, newline-terminated.
  std::string str() const { return m_out + "\n"; }

 private:
  template <class F>
  JsonWriter& scalar(F&& write) {
    separate();
    write();
    return *this;
  }
  JsonWriter& open(char c) {
    separate();
    m_out += c;
    m_first.push_back(true);
    return *this;
  }
  JsonWriter& close(char c) {
    const bool empty = m_first.back();
    m_first.pop_back();
    if (!empty) newline();
    m_out += c;
    return *this;
  }
  void separate() {
    if (m_afterKey) {
      m_afterKey = false;
      return;
    }
    if (m_first.empty()) return;
    if (!m_first.back()) m_out += ',';
    m_first.back() = false;
    newline();
  }
  void newline() {
    m_out += '\n';
    m_out.append(2 * m_first.size(), ' ');
  }
  void quote(std::string_view s) {
    m_out += '"';
    for (char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      switch (c) {
        case '"': m_out += "\\\""; break;
        case '\\': m_out += "\\\\"; break;
        case '\n': m_out += "\\n"; break;
        case '\r': m_out += "\\r"; break;
        case '\t': m_out += "\\t"; break;
        default:
          if (c < 0x20) {
            static constexpr char hex[] = "0123456789abcdef";
            m_out += "\\u00";
            m_out += hex[c >> 4];
            m_out += hex[c & 15];
          } else {
            m_out += ch;
          }
      }
    }
    m_out += '"';
  }

  std::string m_out;
  std::vector<bool> m_first;
  bool m_afterKey = false;
};

}  // namespace gnplab
