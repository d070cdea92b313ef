#pragma once
// Layered configuration: schema defaults, then robot, then scenario files (YAML), then
// command-line overrides ("key=value"). Every key must be declared in the schema with its type
// and allowed range; an unknown key, a wrong type or a value out of range stops start-up with a
// ConfigError naming the file, line, key and allowed range. A typo is never ignored.
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace trot {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConfigSchema {
 public:
  enum class Type { Int, Double, Bool, String };
  struct Key {
    std::string name;
    Type type = Type::Int;
    double min = 0.0;
    double max = 0.0;
    std::vector<std::string> choices;  // for strings; empty means any
    std::variant<long long, double, bool, std::string> defaultValue;
    std::string doc;   // what the key means, in one line
    std::string unit;  // of a number ("ms", "rad/s"); empty for counts, shares and non-numbers
  };

  // Adds a key; declaring a name twice, or a default outside its own range, is a programming
  // error (std::logic_error). Parameter structs declare theirs through param::declare.
  void add(Key key);

  void addInt(const std::string& name, long long defaultValue, long long min, long long max, std::string doc);
  void addDouble(const std::string& name, double defaultValue, double min, double max, std::string doc);
  void addBool(const std::string& name, bool defaultValue, std::string doc);
  void addString(const std::string& name, std::string defaultValue, std::vector<std::string> choices, std::string doc);

  const Key* find(const std::string& name) const;
  const std::map<std::string, Key>& keys() const { return keys_; }
  // The closest declared key, for "did you mean" in errors.
  std::string closest(const std::string& name) const;

 private:
  std::map<std::string, Key> keys_;
};

class Config {
 public:
  using Value = std::variant<long long, double, bool, std::string>;

  explicit Config(const ConfigSchema& schema);

  // Applies one YAML file on top of what is there. Nested maps name keys by dots.
  void applyFile(const std::string& path);
  void applyYaml(const std::string& text, const std::string& sourceName);
  // Applies "key=value" from the command line.
  void applyOverride(const std::string& assignment);

  long long getInt(const std::string& name) const;
  double getDouble(const std::string& name) const;
  bool getBool(const std::string& name) const;
  const std::string& getString(const std::string& name) const;
  // Where the effective value came from: "default", "FILE:LINE" or "command line".
  const std::string& source(const std::string& name) const;

  // The effective configuration as YAML, each key with its source in a comment.
  std::string dump() const;
  const ConfigSchema& schema() const { return schema_; }

 private:
  struct Entry {
    Value value;
    std::string source;
  };
  void set(const std::string& name, const std::string& text, const std::string& where);
  const Entry& entry(const std::string& name, ConfigSchema::Type type) const;
  const ConfigSchema& schema_;
  std::map<std::string, Entry> values_;
};

// The texts that the dump, the error messages and docs/parameters.md share, so they agree.
std::string typeName(ConfigSchema::Type type);          // "integer", "number", "boolean", "string"
std::string rangeText(const ConfigSchema::Key& key);    // "[10, 5000]", "one of a, b", "true or false", "any string"
std::string allowedText(const ConfigSchema::Key& key);  // "integer in [10, 5000] ms", as errors name it
std::string valueText(const Config::Value& value);      // 40, 0.3, true, "info": as the dump writes values

}  // namespace trot
