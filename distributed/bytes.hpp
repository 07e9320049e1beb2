#pragma once
/// The byte codec of the messages between the ranks of an MPI job. Every rank runs the same
/// gnplab build, so a trivially copyable value travels as its bytes; vectors and strings as a
/// length and their elements. A reader that runs past the end throws instead of reading garbage.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gnplab::distributed {

using Bytes = std::vector<std::byte>;

class ByteWriter {
 public:
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void put(const T& value) {
    append(&value, sizeof(T));
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void putVector(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    append(values.data(), values.size() * sizeof(T));
  }
  void putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    append(s.data(), s.size());
  }

  const Bytes& bytes() const { return m_bytes; }
  Bytes take() { return std::move(m_bytes); }
  /// Empty it, keeping its capacity.
  void clear() { m_bytes.clear(); }

 private:
  void append(const void* p, std::size_t n) {
    if (n == 0) return;
    const std::size_t at = m_bytes.size();
    m_bytes.resize(at + n);
    std::memcpy(m_bytes.data() + at, p, n);
  }

  Bytes m_bytes;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::byte> bytes) : m_bytes(bytes) {}

  template <class T>
    requires std::is_trivially_copyable_v<T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void getVector(std::vector<T>& out) {
    const auto n = count(sizeof(T));
    out.resize(n);
    if (n > 0) std::memcpy(out.data(), take(n * sizeof(T)), n * sizeof(T));
  }
  template <class T>
  std::vector<T> getVector() {
    std::vector<T> out;
    getVector(out);
    return out;
  }
  std::string getString() {
    const auto n = count(1);
    const std::byte* p = take(n);
    return {reinterpret_cast<const char*>(p), n};
  }
  bool atEnd() const { return m_at == m_bytes.size(); }

 private:
  std::size_t count(std::size_t elementSize) {
    const auto n = get<std::uint64_t>();
    if (n > (m_bytes.size() - m_at) / elementSize) throw std::runtime_error("a message between ranks is truncated");
    return static_cast<std::size_t>(n);
  }
  const std::byte* take(std::size_t n) {
    if (n > m_bytes.size() - m_at) throw std::runtime_error("a message between ranks is truncated");
    const std::byte* p = m_bytes.data() + m_at;
    m_at += n;
    return p;
  }

  std::span<const std::byte> m_bytes;
  std::size_t m_at = 0;
};

}  // namespace gnplab::distributed
