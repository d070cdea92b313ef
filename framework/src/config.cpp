#include "trot/framework/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "trot/util/read_file.hpp"

namespace trot {
namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0U : 1U)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Whether `value` has the key's type and lies in its range (numbers) or among its choices (strings).
bool admits(const ConfigSchema::Key& key, const Config::Value& value) {
  switch (key.type) {
    case ConfigSchema::Type::Int: {
      const auto* v = std::get_if<long long>(&value);
      return v != nullptr && static_cast<double>(*v) >= key.min && static_cast<double>(*v) <= key.max;
    }
    case ConfigSchema::Type::Double: {
      const auto* v = std::get_if<double>(&value);
      return v != nullptr && *v >= key.min && *v <= key.max;
    }
    case ConfigSchema::Type::Bool:
      return std::holds_alternative<bool>(value);
    case ConfigSchema::Type::String: {
      const auto* v = std::get_if<std::string>(&value);
      return v != nullptr &&
             (key.choices.empty() || std::find(key.choices.begin(), key.choices.end(), *v) != key.choices.end());
    }
  }
  return false;
}

// YAML would silently keep one of two values given to one key: a config file that says a thing
// twice is an error that names both lines.
ConfigError duplicateKey(const std::string& source, int line, const std::string& name, int firstLine) {
  return ConfigError(source + ":" + std::to_string(line) + ": key '" + name + "' is given twice (first at line " +
                     std::to_string(firstLine) + ")");
}

void flatten(const YAML::Node& node, const std::string& prefix, const std::string& source,
             std::vector<std::tuple<std::string, std::string, std::string>>& out) {
  if (node.IsMap()) {
    std::vector<std::pair<std::string, int>> seen;  // this map's keys and their lines
    for (const auto& item : node) {
      const int line = item.first.Mark().line + 1;
      // A list or map as a key (`[1, 2]: x`, found by the fuzzer) has no name to look up.
      if (!item.first.IsScalar())
        throw ConfigError(source + ":" + std::to_string(line) + ": a key must be a name" +
                          (prefix.empty() ? std::string() : " (under '" + prefix + "')") + ", found a list or map");
      const std::string key = item.first.Scalar();
      const std::string name = prefix.empty() ? key : prefix + "." + key;
      for (const auto& [other, otherLine] : seen)
        if (other == key) throw duplicateKey(source, line, name, otherLine);
      seen.emplace_back(key, line);
      flatten(item.second, name, source, out);
    }
    return;
  }
  const std::string where = source + ":" + std::to_string(node.Mark().line + 1);
  if (!node.IsScalar())
    throw ConfigError(where + ": key '" + prefix + "': expected a single value, found a list or null");
  out.emplace_back(prefix, node.Scalar(), where);
}

}  // namespace

std::string typeName(ConfigSchema::Type type) {
  switch (type) {
    case ConfigSchema::Type::Int:
      return "integer";
    case ConfigSchema::Type::Double:
      return "number";
    case ConfigSchema::Type::Bool:
      return "boolean";
    case ConfigSchema::Type::String:
      return "string";
  }
  return "?";
}

std::string rangeText(const ConfigSchema::Key& key) {
  switch (key.type) {
    // Appended piece by piece: GCC 12 warns wrongly (-Wrestrict) on "literal" + std::string&&.
    case ConfigSchema::Type::Int: {
      std::string out = "[";
      out.append(std::to_string(static_cast<long long>(key.min))).append(", ");
      return out.append(std::to_string(static_cast<long long>(key.max))).append("]");
    }
    case ConfigSchema::Type::Double: {
      std::string out = "[";
      out.append(formatNumber(key.min)).append(", ");
      return out.append(formatNumber(key.max)).append("]");
    }
    case ConfigSchema::Type::Bool:
      return "true or false";
    case ConfigSchema::Type::String: {
      if (key.choices.empty()) return "any string";
      std::string out = "one of ";
      for (std::size_t i = 0; i < key.choices.size(); ++i) out += (i ? ", " : "") + key.choices[i];
      return out;
    }
  }
  return "?";
}

std::string allowedText(const ConfigSchema::Key& key) {
  if (key.type != ConfigSchema::Type::Int && key.type != ConfigSchema::Type::Double) return rangeText(key);
  return typeName(key.type) + " in " + rangeText(key) + (key.unit.empty() ? "" : " " + key.unit);
}

std::string valueText(const Config::Value& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::string>)
          return "\"" + v + "\"";
        else if constexpr (std::is_same_v<V, bool>)
          return v ? "true" : "false";
        else if constexpr (std::is_same_v<V, double>)
          return formatNumber(v);
        else
          return std::to_string(v);
      },
      value);
}

void ConfigSchema::add(Key key) {
  if (keys_.contains(key.name)) throw std::logic_error("config key declared twice: " + key.name);
  if (!admits(key, key.defaultValue))
    throw std::logic_error("config key " + key.name + ": default " + valueText(key.defaultValue) + " is not " +
                           allowedText(key));
  keys_.emplace(key.name, std::move(key));
}
void ConfigSchema::addInt(const std::string& name, long long defaultValue, long long min, long long max,
                          std::string doc) {
  add({name, Type::Int, static_cast<double>(min), static_cast<double>(max), {}, defaultValue, std::move(doc), {}});
}
void ConfigSchema::addDouble(const std::string& name, double defaultValue, double min, double max, std::string doc) {
  add({name, Type::Double, min, max, {}, defaultValue, std::move(doc), {}});
}
void ConfigSchema::addBool(const std::string& name, bool defaultValue, std::string doc) {
  add({name, Type::Bool, 0, 1, {}, defaultValue, std::move(doc), {}});
}
void ConfigSchema::addString(const std::string& name, std::string defaultValue, std::vector<std::string> choices,
                             std::string doc) {
  add({name, Type::String, 0, 0, std::move(choices), std::move(defaultValue), std::move(doc), {}});
}
const ConfigSchema::Key* ConfigSchema::find(const std::string& name) const {
  const auto it = keys_.find(name);
  return it == keys_.end() ? nullptr : &it->second;
}
std::string ConfigSchema::closest(const std::string& name) const {
  std::string best;
  std::size_t bestDistance = 4;  // suggest only near misses
  for (const auto& [key, unused] : keys_) {
    const std::size_t d = editDistance(name, key);
    if (d < bestDistance) {
      bestDistance = d;
      best = key;
    }
  }
  return best;
}

Config::Config(const ConfigSchema& schema) : schema_(schema) {
  for (const auto& [name, key] : schema.keys()) values_[name] = {key.defaultValue, "default"};
}

void Config::set(const std::string& name, const std::string& text, const std::string& where) {
  const ConfigSchema::Key* key = schema_.find(name);
  if (key == nullptr) {
    std::string message = where + ": unknown key '" + name + "'";
    const std::string suggestion = schema_.closest(name);
    if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
    throw ConfigError(message);
  }
  const std::string prefix = where + ": key '" + name + "': ";
  auto bad = [&](const std::string& why) {
    return ConfigError(prefix + why + " '" + text + "'; allowed: " + allowedText(*key));
  };
  Value value;
  switch (key->type) {
    case ConfigSchema::Type::Int: {
      long long v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size()) throw bad("not an integer:");
      value = v;
      break;
    }
    case ConfigSchema::Type::Double: {
      double v = 0.0;
      std::size_t used = 0;
      try {
        v = std::stod(text, &used);
      } catch (const std::exception&) {
        throw bad("not a number:");
      }
      if (used != text.size() || !std::isfinite(v)) throw bad("not a number:");
      value = v;
      break;
    }
    case ConfigSchema::Type::Bool:
      if (text == "true")
        value = true;
      else if (text == "false")
        value = false;
      else
        throw bad("not a boolean:");
      break;
    case ConfigSchema::Type::String:
      value = text;
      break;
  }
  if (!admits(*key, value)) throw bad(key->type == ConfigSchema::Type::String ? "not allowed:" : "out of range:");
  values_[name] = {std::move(value), where};
}

void Config::applyYaml(const std::string& text, const std::string& sourceName) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(sourceName + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) throw ConfigError(sourceName + ":1: the top level must be a map of keys");
  std::vector<std::tuple<std::string, std::string, std::string>> items;
  flatten(root, "", sourceName, items);
  // The same key as a nested and as a dotted name (`motion: {period_ms: 5}` and `motion.period_ms: 6`).
  std::map<std::string, std::string> firstAt;
  for (const auto& [name, value, where] : items) {
    const auto [it, fresh] = firstAt.emplace(name, where);
    if (!fresh) throw ConfigError(where + ": key '" + name + "' is given twice (first at " + it->second + ")");
  }
  // Validate everything before changing anything, so a bad file leaves the config as it was.
  Config trial(*this);
  for (const auto& [name, value, where] : items) trial.set(name, value, where);
  values_ = std::move(trial.values_);
}

void Config::applyFile(const std::string& path) {
  std::string text;
  std::string error;
  if (!readFileCapped(path, kMaxConfigFileBytes, text, error)) throw ConfigError(error + " (config file)");
  applyYaml(text, path);
}

void Config::applyOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("command line: '" + assignment + "': expected key=value");
  set(assignment.substr(0, eq), assignment.substr(eq + 1), "command line");
}

const Config::Entry& Config::entry(const std::string& name, ConfigSchema::Type type) const {
  const ConfigSchema::Key* key = schema_.find(name);
  if (key == nullptr) throw std::logic_error("config key not declared: " + name);
  if (key->type != type) throw std::logic_error("config key " + name + " is a " + typeName(key->type));
  return values_.at(name);
}

long long Config::getInt(const std::string& name) const {
  return std::get<long long>(entry(name, ConfigSchema::Type::Int).value);
}
double Config::getDouble(const std::string& name) const {
  return std::get<double>(entry(name, ConfigSchema::Type::Double).value);
}
bool Config::getBool(const std::string& name) const {
  return std::get<bool>(entry(name, ConfigSchema::Type::Bool).value);
}
const std::string& Config::getString(const std::string& name) const {
  return std::get<std::string>(entry(name, ConfigSchema::Type::String).value);
}
const std::string& Config::source(const std::string& name) const { return values_.at(name).source; }

std::string Config::dump() const {
  std::string out;
  for (const auto& [name, e] : values_) out += name + ": " + valueText(e.value) + "  # " + e.source + "\n";
  return out;
}

}  // namespace trot
