#pragma once
/// One `{enum, name}` table per enumeration, read and written through these two helpers, so a
/// name is spelled in exactly one place (the pattern of kObservationSources).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace gnplab {

template <class E>
struct EnumName {
  E value;
  std::string_view name;  ///< as written in scenarios and outputs
};

/// The value with that name, or nothing.
template <class E, std::size_t N>
constexpr std::optional<E> parseEnum(const std::array<EnumName<E>, N>& table, std::string_view name) {
  for (const auto& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

/// The name of a value ("?" for a value missing from the table).
template <class E, std::size_t N>
constexpr std::string_view enumName(const std::array<EnumName<E>, N>& table, E value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

/// "a, b or c": the names of a table, for messages.
template <class E, std::size_t N>
std::string enumNames(const std::array<EnumName<E>, N>& table) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) out += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(table[i].name);
  return out;
}

}  // namespace gnplab
