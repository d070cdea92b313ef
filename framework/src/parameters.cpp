#include "trot/framework/parameters.hpp"

#include <stdexcept>

#include "trot/framework/field_model.hpp"

namespace trot::param {
namespace detail {

void declareKey(ConfigSchema& schema, const char* key, Config::Value defaultValue, Range range, const char* unit,
                const char* help) {
  ConfigSchema::Key k;
  k.name = key;
  k.min = range.min;
  k.max = range.max;
  k.doc = help;
  k.unit = unit;
  if (std::holds_alternative<long long>(defaultValue)) {
    k.type = ConfigSchema::Type::Int;
  } else if (std::holds_alternative<double>(defaultValue)) {
    k.type = ConfigSchema::Type::Double;
  } else if (std::holds_alternative<bool>(defaultValue)) {
    k.type = ConfigSchema::Type::Bool;
    k.min = 0.0;
    k.max = 1.0;
  } else {
    k.type = ConfigSchema::Type::String;
    k.choices = std::move(range.choices);
  }
  k.defaultValue = std::move(defaultValue);
  schema.add(std::move(k));
}

void declareEntry(ConfigSchema& schema, const char* key, Config::Value defaultValue, const RangeSpec& range,
                  const char* unit, const char* help) {
  declareKey(schema, key, std::move(defaultValue), toRange(range), unit, help);
}

long long getInt(const Config& config, const char* key) { return config.getInt(key); }
double getDouble(const Config& config, const char* key) { return config.getDouble(key); }
bool getBool(const Config& config, const char* key) { return config.getBool(key); }
const std::string& getString(const Config& config, const char* key) { return config.getString(key); }

void checkChoice(const char* key, const std::string& name, bool accepted) {
  if (!accepted) throw std::logic_error(std::string("config key ") + key + ": '" + name + "' names no choice");
}

}  // namespace detail

Range toRange(const RangeSpec& spec) {
  Range r{spec.min, spec.max, {}};
  r.choices.assign(spec.choices.begin(), spec.choices.begin() + static_cast<std::ptrdiff_t>(spec.choiceCount));
  return r;
}

std::string dataFileOr(const std::string& path, const char* relative) {
  return path.empty() ? dataPath(relative) : path;
}

std::string stageBudgetKey(std::string_view module) { return "stage." + std::string(module) + ".budget_us"; }

void declareStageBudget(ConfigSchema& schema, std::string_view module, long long defaultUs, std::string_view stage) {
  const std::string key = stageBudgetKey(module);
  const std::string help = "time budget of the " + std::string(stage) + " stage (module " + std::string(module) +
                           "); a longer run counts as an overrun";
  declare<Int64>(schema, key.c_str(), defaultUs, range(10, 1000000), "us", help.c_str());
}

hal::TimeNs stageBudget(const Config& config, std::string_view module) {
  const std::string key = stageBudgetKey(module);
  return config.schema().find(key) != nullptr ? config.getInt(key) * hal::kNsPerUs : 0;
}

}  // namespace trot::param
