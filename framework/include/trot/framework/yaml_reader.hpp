#pragma once
// Checked reading of the framework's YAML data files (fields, kick-off plans): every refusal is
// an `Error` naming file:line, the key's path and what is allowed. Also read by the simulator's
// venue files.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

namespace trot::detail {

inline std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// The whole file as text; `what` names it in the error ("field file", "kick-off file").
template <class Error>
std::string readTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

template <class Error>
YAML::Node parseYaml(const std::string& yamlText, const std::string& source) {
  try {
    return YAML::Load(yamlText);
  } catch (const YAML::Exception& e) {
    throw Error(source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

template <class Error>
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& why) const {
    const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
    throw Error(source_ + ":" + std::to_string(line > 0 ? line : 1) + ": key '" + key + "': " + why);
  }

  YAML::Node child(const YAML::Node& parent, const std::string& name, const std::string& path) const {
    const YAML::Node node = parent[name];
    if (!node.IsDefined()) fail(parent, path, "missing");
    return node;
  }

  double number(const YAML::Node& parent, const std::string& name, const std::string& path, double min,
                double max) const {
    const YAML::Node node = child(parent, name, path);
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, path, "not a number; allowed: number in [" + formatNumber(min) + ", " + formatNumber(max) + "]");
    }
    if (!std::isfinite(value) || value < min || value > max)
      fail(node, path,
           "value " + formatNumber(value) + " out of range; allowed: [" + formatNumber(min) + ", " + formatNumber(max) + "]");
    return value;
  }

  std::string text(const YAML::Node& parent, const std::string& name, const std::string& path) const {
    const YAML::Node node = child(parent, name, path);
    if (!node.IsScalar()) fail(node, path, "expected a string");
    return node.Scalar();
  }

  void allowKeys(const YAML::Node& map, const std::string& path, std::initializer_list<const char*> keys) const {
    if (!map.IsMap()) fail(map, path.empty() ? "(top)" : path, "expected a map");
    for (const auto& item : map) {
      const std::string key = item.first.as<std::string>();
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) {
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(item.first, path.empty() ? key : path + "." + key, "unknown key; allowed: " + list);
      }
    }
  }

 private:
  std::string source_;
};

}  // namespace trot::detail
