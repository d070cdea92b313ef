#pragma once
// A representation as JSON, field by field under the names TROT_FIELDS lists: what `trot log
// show` prints for each logged section. Host tools only: it allocates.
#include <array>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "trot/framework/fields.hpp"
#include "trot/framework/fixed_vector.hpp"

namespace trot::firmware {

// "a, b,  c" -> {"a", "b", "c"}.
std::vector<std::string> splitFieldNames(std::string_view names);

template <class T>
nlohmann::json toJson(const T& value);

namespace detail {
template <class T>
struct JsonArray : std::false_type {};
template <class T, std::size_t N>
struct JsonArray<std::array<T, N>> : std::true_type {};
template <class T, std::size_t N>
struct JsonArray<FixedVector<T, N>> : std::true_type {};
template <class T>
struct CharArray : std::false_type {};
template <std::size_t N>
struct CharArray<std::array<char, N>> : std::true_type {};
}  // namespace detail

template <class T>
nlohmann::json toJson(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value;
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<long long>(value);
  } else if constexpr (std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::int8_t>) {
    return static_cast<int>(value);
  } else if constexpr (std::is_arithmetic_v<T>) {
    return value;
  } else if constexpr (detail::CharArray<T>::value) {
    // A zero-terminated name (motion names and the like).
    std::size_t length = 0;
    while (length < value.size() && value[length] != '\0') ++length;
    return std::string(value.data(), length);
  } else if constexpr (detail::JsonArray<T>::value) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : value) out.push_back(toJson(item));
    return out;
  } else if constexpr (HasFields<T>) {
    const std::vector<std::string> names = splitFieldNames(T::fieldNames());
    nlohmann::json out = nlohmann::json::object();
    std::size_t index = 0;
    std::apply([&](const auto&... field) { ((out[names.at(index++)] = toJson(field)), ...); }, value.fields());
    return out;
  } else {
    static_assert(sizeof(T) == 0, "type has no TROT_FIELDS");
  }
}

}  // namespace trot::firmware
