#pragma once
// One declaration per configuration parameter: kind, struct member, key, default, range, unit and
// one line of help. A parameter struct lists its parameters in an X-macro, and TROT_PARAMETERS
// turns that list into the struct's members with their defaults; param::declare adds the keys to
// a ConfigSchema (which checks ranges and writes the error messages) and param::load reads a
// Config into the struct. docs/parameters.md is printed from the schema (parameterTable), so the
// defaults, the schema, the mapping and the documentation all come from the one list:
//
//   #define TROT_HEAD_PARAMETERS(P)
//     P(param::Float, maxSpeedRadPerS, "motion.head.max_speed", 3.0, (0.1, 10.0), "rad/s",
//       "speed limit of each head joint")
//   struct HeadParameters {
//     TROT_PARAMETERS(HeadParameters, TROT_HEAD_PARAMETERS)
//     float lookAtHeightMm = 40.0F;  // members that are not configurable follow as usual
//   };
//
// (each line of the #define but its last ends in a backslash). The default is written in the
// config's unit, and the kind converts it for the member as it converts a configured value. The
// range is parenthesised: (min, max) for numbers, ("a", "b") for a string's choices, () for
// booleans and free strings. Keys that belong to no struct are declared with
// param::declare<Kind>(schema, key, default, range(...), unit, help).
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "trot/framework/config.hpp"
#include "trot/hal/types.hpp"

namespace trot::param {

// Kinds: the config value type (long long, double, bool or std::string), the member type, and
// how a value becomes a member.
template <class FieldType, class ValueType>
struct Plain {
  using Field = FieldType;
  using Value = ValueType;
  static Field field(const Value& value) { return static_cast<Field>(value); }
};
using Int = Plain<int, long long>;
using Int64 = Plain<std::int64_t, long long>;
using UInt32 = Plain<std::uint32_t, long long>;
using UInt64 = Plain<std::uint64_t, long long>;
using Float = Plain<float, double>;
using Double = Plain<double, double>;
using Bool = Plain<bool, bool>;
using Text = Plain<std::string, std::string>;

// Seconds in the config, nanoseconds in the member.
struct SecondsAsNs {
  using Field = hal::TimeNs;
  using Value = double;
  static Field field(double seconds) { return static_cast<hal::TimeNs>(seconds * 1e9); }
};

// Milliseconds in the config, nanoseconds in the member.
struct MsAsNs {
  using Field = hal::TimeNs;
  using Value = long long;
  static Field field(long long ms) { return ms * hal::kNsPerMs; }
};

// KiB in the config, bytes in the member.
struct KibAsBytes {
  using Field = std::size_t;
  using Value = long long;
  static Field field(long long kib) { return static_cast<std::size_t>(kib) * 1024U; }
};

// A name in the config, an enum in the member. The declaration checks that the default and every
// allowed name parse, so a configured value (one of the allowed names) always does.
template <class Enum, std::optional<Enum> (*Parse)(std::string_view)>
struct Choice {
  using Field = Enum;
  using Value = std::string;
  static bool accepts(const std::string& name) { return Parse(name).has_value(); }
  static Field field(const std::string& name) { return Parse(name).value(); }
};

// `path`, or when it is empty the data file `relative` as dataPath finds it ($TROT_DATA_DIR, the
// installed share folder, then the source tree).
std::string dataFileOr(const std::string& path, const char* relative);

// A file name in the config; empty stands for the shipped data file `Relative`.
template <const char* Relative>
struct DataFile {
  using Field = std::string;
  using Value = std::string;
  static Field field(const std::string& path) { return dataFileOr(path, Relative); }
};

struct Range {
  double min = 0.0;
  double max = 0.0;
  std::vector<std::string> choices;  // a string's allowed values; empty: any
};
inline Range range() { return {}; }
inline Range range(double min, double max) { return {min, max, {}}; }
template <class T>
concept ChoiceName = std::is_convertible_v<const T&, std::string_view>;
template <ChoiceName First, ChoiceName... Rest>
Range range(const First& first, const Rest&... rest) {
  return {0.0, 0.0, {std::string(first), std::string(rest)...}};
}

// The range as a TROT_PARAMETERS list writes it: plain data, so the walk over a struct's
// parameters builds no vectors or strings inline for each one; it becomes a Range out of line.
struct RangeSpec {
  static constexpr std::size_t kMaxChoices = 8;
  double min = 0.0;
  double max = 0.0;
  std::array<const char*, kMaxChoices> choices{};
  std::size_t choiceCount = 0;
};
constexpr RangeSpec rangeSpec() { return {}; }
constexpr RangeSpec rangeSpec(double min, double max) { return {min, max, {}, 0}; }
template <std::convertible_to<const char*>... Names>
constexpr RangeSpec rangeSpec(const char* first, Names... rest) {
  static_assert(sizeof...(rest) < RangeSpec::kMaxChoices, "a parameter has at most RangeSpec::kMaxChoices choices");
  return {0.0, 0.0, {first, rest...}, 1 + sizeof...(rest)};
}
Range toRange(const RangeSpec& spec);

namespace detail {
void declareKey(ConfigSchema& schema, const char* key, Config::Value defaultValue, Range range, const char* unit,
                const char* help);
// The same for an entry of a TROT_PARAMETERS list, out of line so that each entry is one call.
void declareEntry(ConfigSchema& schema, const char* key, Config::Value defaultValue, const RangeSpec& range,
                  const char* unit, const char* help);
void checkChoice(const char* key, const std::string& name, bool accepted);

// Out of line, so that loading a struct is one call per parameter.
long long getInt(const Config& config, const char* key);
double getDouble(const Config& config, const char* key);
bool getBool(const Config& config, const char* key);
const std::string& getString(const Config& config, const char* key);

template <class Value>
decltype(auto) get(const Config& config, const char* key) {
  if constexpr (std::is_same_v<Value, long long>)
    return getInt(config, key);
  else if constexpr (std::is_same_v<Value, double>)
    return getDouble(config, key);
  else if constexpr (std::is_same_v<Value, bool>)
    return getBool(config, key);
  else
    return getString(config, key);
}
}  // namespace detail

namespace detail {
// A Choice kind's default and each allowed name must parse; other kinds have nothing to check.
template <class K, class Names>
void checkChoices(const char* key, const typename K::Value& defaultValue, const Names& names) {
  if constexpr (requires { K::accepts(defaultValue); }) {
    checkChoice(key, defaultValue, K::accepts(defaultValue));
    for (const auto& name : names) checkChoice(key, name, K::accepts(name));
  }
}
}  // namespace detail

// Declares one key of kind K.
template <class K>
void declare(ConfigSchema& schema, const char* key, typename K::Value defaultValue, Range range, const char* unit,
             const char* help) {
  detail::checkChoices<K>(key, defaultValue, range.choices);
  detail::declareKey(schema, key, Config::Value(std::move(defaultValue)), std::move(range), unit, help);
}

// One entry of a TROT_PARAMETERS list, as the visitors below see it.
template <class Struct, class K>
struct Declaration {
  typename K::Field Struct::*member;
  const char* key;
  typename K::Value defaultValue;
  RangeSpec range;
  const char* unit;
  const char* help;
  using Kind = K;
};

// The part of an entry that loading needs.
template <class Struct, class K>
struct KeyOf {
  typename K::Field Struct::*member;
  const char* key;
  using Kind = K;
};

// Declares every key of a TROT_PARAMETERS struct.
template <class Struct>
void declare(ConfigSchema& schema) {
  Struct::forEachParameter([&](auto&& d) {
    using K = typename std::decay_t<decltype(d)>::Kind;
    detail::checkChoices<K>(d.key, d.defaultValue, std::span(d.range.choices.data(), d.range.choiceCount));
    detail::declareEntry(schema, d.key, Config::Value(std::move(d.defaultValue)), d.range, d.unit, d.help);
  });
}

// Reads the struct's keys from `config` into `out`; members that are not parameters keep their value.
template <class Struct>
void load(const Config& config, Struct& out) {
  Struct::forEachKey([&](const auto& k) {
    using K = typename std::decay_t<decltype(k)>::Kind;
    out.*k.member = K::field(detail::get<typename K::Value>(config, k.key));
  });
}

template <class Struct>
Struct load(const Config& config) {
  Struct out;
  load(config, out);
  return out;
}

// Every module's time budget is the key stage.<Module>.budget_us (microseconds); a module without
// one has no budget.
std::string stageBudgetKey(std::string_view module);
void declareStageBudget(ConfigSchema& schema, std::string_view module, long long defaultUs, std::string_view stage);
hal::TimeNs stageBudget(const Config& config, std::string_view module);

// The documentation of every key (docs/parameters.md): one section per key prefix, one row per key.
std::string parameterTable(const ConfigSchema& schema);

}  // namespace trot::param

#define TROT_PARAMETER_MEMBER_(Kind, member, key, def, allowed, unit, help) Kind::Field member = Kind::field(def);
#define TROT_PARAMETER_VISIT_(Kind, member, key, def, allowed, unit, help)                            \
  visit(::trot::param::Declaration<TrotParameterStruct, Kind>{&TrotParameterStruct::member, key, def, \
                                                              ::trot::param::rangeSpec allowed, unit, help});
#define TROT_PARAMETER_KEY_(Kind, member, key, def, allowed, unit, help) \
  visit(::trot::param::KeyOf<TrotParameterStruct, Kind>{&TrotParameterStruct::member, key});

// The members of a parameter struct from its X-macro list, and the walks over them that
// param::declare (every field of each entry) and param::load (member and key) use.
#define TROT_PARAMETERS(Struct, LIST)           \
  LIST(TROT_PARAMETER_MEMBER_)                  \
  using TrotParameterStruct = Struct;           \
  template <class Visit>                        \
  static void forEachParameter(Visit&& visit) { \
    LIST(TROT_PARAMETER_VISIT_)                 \
  }                                             \
  template <class Visit>                        \
  static void forEachKey(Visit&& visit) {       \
    LIST(TROT_PARAMETER_KEY_)                   \
  }
