#pragma once
// Typed, validated configuration addressed by dotted key paths ("robot.forearm_length").
//
// An experiment declares its keys in a ConfigSchema (type, default, allowed range, help). A run's
// Config starts from the defaults, then applies a JSON file (nested by key path, as written to
// config.json) and then `key=value` overrides. Every problem is a ConfigError whose message names
// the key, what is allowed and what was found.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace ontogeny::core {

class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

enum class ValueType { kBool, kInt, kDouble, kString, kStringList };
using ConfigValue = std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>>;

struct KeySpec {
  std::string key;
  ValueType type = ValueType::kDouble;
  ConfigValue default_value;
  std::optional<double> min;         // inclusive, numbers only
  std::optional<double> max;         // inclusive, numbers only
  std::vector<std::string> choices;  // strings only; empty = anything
  std::string help;                  // one line, with units

  std::string allowed() const;  // "a number in [0.05, 1]", "one of: a, b", ...
};

class ConfigSchema {
 public:
  ConfigSchema& add_bool(const std::string& key, bool def, const std::string& help);
  ConfigSchema& add_int(const std::string& key, std::int64_t def, std::int64_t min,
                        std::int64_t max, const std::string& help);
  ConfigSchema& add_double(const std::string& key, double def, double min, double max,
                           const std::string& help);
  ConfigSchema& add_string(const std::string& key, const std::string& def,
                           const std::vector<std::string>& choices, const std::string& help);
  ConfigSchema& add_string_list(const std::string& key, const std::vector<std::string>& def,
                                const std::string& help);
  // Adds every key of `other` (throws on a duplicate key: a programming error).
  ConfigSchema& merge(const ConfigSchema& other);

  const std::vector<KeySpec>& keys() const { return keys_; }
  const KeySpec* find(const std::string& key) const;

 private:
  ConfigSchema& add(KeySpec spec);
  std::vector<KeySpec> keys_;
};

std::string format_value(const ConfigValue& value);

class Config {
 public:
  explicit Config(const ConfigSchema& schema);  // all defaults

  // Defaults, then the JSON file (if given), then each "key=value" in order.
  static Config resolve(const ConfigSchema& schema,
                        const std::optional<std::filesystem::path>& file,
                        const std::vector<std::string>& overrides);

  void set_from_text(const std::string& key, const std::string& text);
  void set_from_json(const std::string& key, const nlohmann::json& value);
  void apply_json(const nlohmann::json& nested, const std::string& prefix = "");
  // Reads, parses (bounded in size and depth) and applies a config file; every problem's message
  // names the file.
  void apply_file(const std::filesystem::path& file);
  // The same for a config document already in memory; `source` names it in messages.
  void apply_text(const std::string& text, const std::string& source);

  bool get_bool(const std::string& key) const;
  std::int64_t get_int(const std::string& key) const;
  double get_double(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;
  const std::vector<std::string>& get_string_list(const std::string& key) const;

  // Nested by key path: {"robot": {"forearm_length": 0.25}}.
  nlohmann::json to_json() const;
  const ConfigSchema& schema() const { return schema_; }

  // The declared keys no get_*() has read yet, in schema order: a key that a run never reads is
  // a key that changes nothing, and the experiment conformance kit fails on it.
  std::vector<std::string> unread_keys() const;

 private:
  const KeySpec& spec(const std::string& key) const;
  const ConfigValue& value(const std::string& key, ValueType type) const;
  void store(const KeySpec& spec, ConfigValue value);

  ConfigSchema schema_;
  std::map<std::string, ConfigValue> values_;
  mutable std::set<std::string> read_;  // bookkeeping of reads, not part of the value
};

}  // namespace ontogeny::core
