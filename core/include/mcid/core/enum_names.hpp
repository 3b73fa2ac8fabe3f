#pragma once
// One way to name enumerators, for every mcid enum: the enum's header declares its table next to
// it with MCID_ENUM_NAMES, and toString / enumFromString / enumNameList work for it.
//
//   enum class QpStatus { kSolved, kInfeasible };
//   MCID_ENUM_NAMES(QpStatus, {QpStatus::kSolved, "solved"}, {QpStatus::kInfeasible,
//   "infeasible"});
//
//   toString(QpStatus::kSolved)            → "solved"
//   enumFromString<QpStatus>("infeasible") → QpStatus::kInfeasible (std::nullopt if unknown)
//   enumNameList<QpStatus>()               → "solved, infeasible" (for error messages)
//
// The names are the words users see in YAML, JSON, logs and CLI output (snake_case).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace mcid {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// Enums that declared their names with MCID_ENUM_NAMES (found by argument-dependent lookup).
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  mcidEnumNames(e);
};

/// The enumerator's name; "?" for a value outside the table (a cast from a bad integer).
template <NamedEnum E>
constexpr std::string_view toString(E value) {
  for (const auto& entry : mcidEnumNames(E{})) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

/// The enumerator called `name`, or std::nullopt.
template <NamedEnum E>
constexpr std::optional<E> enumFromString(std::string_view name) {
  for (const auto& entry : mcidEnumNames(E{})) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

/// "a, b, c": every name of E in declaration order, for "expected one of ..." messages.
template <NamedEnum E>
std::string enumNameList() {
  std::string list;
  for (const auto& entry : mcidEnumNames(E{})) {
    if (!list.empty()) list += ", ";
    list += entry.name;
  }
  return list;
}

}  // namespace mcid

/// Declares the names of enum `Enum` (in the enum's namespace, right after it).
#define MCID_ENUM_NAMES(Enum, ...)                               \
  [[maybe_unused]] constexpr auto mcidEnumNames(Enum) {          \
    return std::to_array<::mcid::EnumName<Enum>>({__VA_ARGS__}); \
  }                                                              \
  static_assert(true, "MCID_ENUM_NAMES ends with a semicolon")
