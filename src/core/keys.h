#pragma once
// One declaration per key. An options struct binds each settable field to a config key once, in
// a `bind(core::Keys&)` member; that one call both declares the key (its type, its default: the
// field's value in a default-constructed struct, its range and its help line with units) and, on
// a run, reads the key into the field. So a key cannot be declared with one default and read
// with another, and every declared key is read. (The pattern of Drake's Serialize() and OMPL's
// declareParam().)
//
//   struct ArmSettings {
//     double forearm_length = 0.25;
//     int movements = 200;
//     void bind(core::Keys& k) {
//       k.number("robot.forearm_length", forearm_length, 0.1, 0.6, "forearm, metres");
//       k.integer("handeye.movements", movements, 1, 5000, "random hand movements per arm");
//     }
//   };
//   core::ConfigSchema schema = core::declare_keys<ArmSettings>();
//   ArmSettings settings = core::read_keys<ArmSettings>(config);

#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"

namespace ontogeny::core {

class Keys {
 public:
  // Declaring: every binding adds its key to `schema`, with the field's current value as default.
  explicit Keys(ConfigSchema& schema) : schema_(&schema) {}
  // Reading: every binding sets its field from `config`.
  explicit Keys(const Config& config) : config_(&config) {}

  Keys& number(const std::string& key, double& field, double min, double max,
               const std::string& help);
  Keys& integer(const std::string& key, int& field, std::int64_t min, std::int64_t max,
                const std::string& help);
  Keys& integer(const std::string& key, std::int64_t& field, std::int64_t min, std::int64_t max,
                const std::string& help);
  Keys& flag(const std::string& key, bool& field, const std::string& help);
  // A string from a fixed set; an empty `choices` allows any string.
  Keys& choice(const std::string& key, std::string& field, const std::vector<std::string>& choices,
               const std::string& help);
  Keys& names(const std::string& key, std::vector<std::string>& field, const std::string& help);

  bool declaring() const { return schema_ != nullptr; }

 private:
  ConfigSchema* schema_ = nullptr;
  const Config* config_ = nullptr;
};

// The keys `Settings::bind` declares, appended to `schema`.
template <class Settings>
ConfigSchema declare_keys(ConfigSchema schema = {}) {
  Settings settings;
  Keys keys(schema);
  settings.bind(keys);
  return schema;
}

// A `Settings` whose bound fields hold `config`'s values.
template <class Settings>
Settings read_keys(const Config& config) {
  Settings settings;
  Keys keys(config);
  settings.bind(keys);
  return settings;
}

// The validation policy of every options struct in Ontogeny: `std::string validate() const`
// returns "" when the options can be used and otherwise one sentence that names the offending
// field, what is allowed and what was found. Code that takes user input turns a problem into a
// ConfigError (require_valid, with the key prefix of the options); code that is handed options
// by a caller treats a problem as a bug (ONTOGENY_CHECK).
template <class Options>
void require_valid(const Options& options, const std::string& key_prefix = "") {
  if (const std::string problem = options.validate(); !problem.empty()) {
    throw ConfigError(key_prefix + problem);
  }
}

}  // namespace ontogeny::core
