#include "core/config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/check.h"

namespace ontogeny::core {
namespace {

const char* type_name(ValueType t) {
  switch (t) {
    case ValueType::kBool:
      return "true or false";
    case ValueType::kInt:
      return "an integer";
    case ValueType::kDouble:
      return "a number";
    case ValueType::kString:
      return "a string";
    case ValueType::kStringList:
      return "a comma-separated list";
  }
  return "?";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// Edit distance, to suggest the key the user probably meant.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string fmt_number(double v) { return fmt::format("{:g}", v); }

// User text quoted in a message, cut so that a hostile megabyte never fills the terminal.
std::string shorten(const std::string& text) {
  constexpr std::size_t kMax = 80;
  return text.size() <= kMax ? text : text.substr(0, kMax) + "...";
}

// A whole-text decimal integer; nullopt if it is not one, `overflow` if it has too many digits.
std::optional<std::int64_t> parse_integer(const std::string& text, bool* overflow) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  *overflow = ec == std::errc::result_out_of_range;
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

// A whole-text decimal number, denormals included; nullopt if it is not one, `overflow` if its
// magnitude is beyond a double's (1e400).
std::optional<double> parse_number(const std::string& text, bool* overflow) {
  *overflow = false;
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  // strtod flags underflow with ERANGE too, but a denormal or zero is a fine number.
  if (errno == ERANGE && std::isinf(v)) {
    *overflow = true;
    return std::nullopt;
  }
  return v;
}

}  // namespace

std::string KeySpec::allowed() const {
  switch (type) {
    case ValueType::kBool:
      return "true or false";
    case ValueType::kInt:
      return fmt::format("{} in [{}, {}]", type_name(type), static_cast<std::int64_t>(*min),
                         static_cast<std::int64_t>(*max));
    case ValueType::kDouble:
      return fmt::format("{} in [{}, {}]", type_name(type), fmt_number(min.value_or(-INFINITY)),
                         fmt_number(max.value_or(INFINITY)));
    case ValueType::kString: {
      if (choices.empty()) return "a string";
      std::string out = "one of: ";
      for (std::size_t i = 0; i < choices.size(); ++i) out += (i ? ", " : "") + choices[i];
      return out;
    }
    case ValueType::kStringList:
      return "a comma-separated list of names";
  }
  return "?";
}

std::string format_value(const ConfigValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return fmt_number(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<std::string>& v) const {
      std::string out;
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + v[i];
      return out;
    }
  };
  return std::visit(Visitor{}, value);
}

ConfigSchema& ConfigSchema::add(KeySpec spec) {
  ONTOGENY_CHECK(!find(spec.key), "ConfigSchema: key '{}' is declared twice", spec.key);
  keys_.push_back(std::move(spec));
  return *this;
}

ConfigSchema& ConfigSchema::add_bool(const std::string& key, bool def, const std::string& help) {
  return add({key, ValueType::kBool, def, {}, {}, {}, help});
}
ConfigSchema& ConfigSchema::add_int(const std::string& key, std::int64_t def, std::int64_t min,
                                    std::int64_t max, const std::string& help) {
  return add(
      {key, ValueType::kInt, def, static_cast<double>(min), static_cast<double>(max), {}, help});
}
ConfigSchema& ConfigSchema::add_double(const std::string& key, double def, double min, double max,
                                       const std::string& help) {
  return add({key, ValueType::kDouble, def, min, max, {}, help});
}
ConfigSchema& ConfigSchema::add_string(const std::string& key, const std::string& def,
                                       const std::vector<std::string>& choices,
                                       const std::string& help) {
  return add({key, ValueType::kString, def, {}, {}, choices, help});
}
ConfigSchema& ConfigSchema::add_string_list(const std::string& key,
                                            const std::vector<std::string>& def,
                                            const std::string& help) {
  return add({key, ValueType::kStringList, def, {}, {}, {}, help});
}
ConfigSchema& ConfigSchema::merge(const ConfigSchema& other) {
  for (const KeySpec& k : other.keys()) add(k);
  return *this;
}

const KeySpec* ConfigSchema::find(const std::string& key) const {
  for (const KeySpec& k : keys_) {
    if (k.key == key) return &k;
  }
  return nullptr;
}

Config::Config(const ConfigSchema& schema) : schema_(schema) {
  for (const KeySpec& k : schema_.keys()) values_[k.key] = k.default_value;
}

namespace {

// A config file is a few kilobytes of settings; these bounds refuse a hostile one (a huge file, a
// document nested thousands of levels deep) before it costs memory or stack.
constexpr std::uintmax_t kMaxConfigFileBytes = 1 << 20;
constexpr int kMaxConfigDepth = 16;

// The file's text, or a ConfigError naming the file: missing, not a regular file, too large.
std::string read_config_text(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw ConfigError(fmt::format("cannot read config file '{}': no such file", file.string()));
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw ConfigError(fmt::format("config file '{}' is not a regular file (a directory?)",
                                  file.string()));
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxConfigFileBytes) {
    throw ConfigError(fmt::format("config file '{}' is larger than {} bytes; a config is a few "
                                  "kilobytes of settings",
                                  file.string(), kMaxConfigFileBytes));
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (!in || (!(text << in.rdbuf()) && size > 0)) {
    throw ConfigError(fmt::format("cannot read config file '{}'", file.string()));
  }
  return text.str();
}

// Parses a config document, refusing nesting deeper than kMaxConfigDepth as it goes.
nlohmann::json parse_config_text(const std::string& text) {
  const auto limit_depth = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxConfigDepth) {
      throw ConfigError(fmt::format("nested more than {} levels deep", kMaxConfigDepth));
    }
    return true;
  };
  return nlohmann::json::parse(text, limit_depth);
}

}  // namespace

void Config::apply_file(const std::filesystem::path& file) {
  apply_text(read_config_text(file), file.string());
}

void Config::apply_text(const std::string& text, const std::string& source) {
  const auto in_file = [&](const std::string& what) {
    return ConfigError(fmt::format("config file '{}': {}", source, what));
  };
  nlohmann::json doc;
  try {
    doc = parse_config_text(text);
  } catch (const nlohmann::json::exception& e) {
    throw in_file(fmt::format("not valid JSON: {}", e.what()));
  } catch (const ConfigError& e) {
    throw in_file(e.what());
  }
  if (!doc.is_object()) throw in_file("must hold a JSON object");
  try {
    apply_json(doc);
  } catch (const ConfigError& e) {
    throw in_file(e.what());
  }
}

Config Config::resolve(const ConfigSchema& schema, const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& overrides) {
  Config config(schema);
  if (file) config.apply_file(*file);
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError(fmt::format("--set expects key=value, got '{}'", shorten(item)));
    }
    config.set_from_text(trim(item.substr(0, eq)), trim(item.substr(eq + 1)));
  }
  return config;
}

const KeySpec& Config::spec(const std::string& key) const {
  if (const KeySpec* s = schema_.find(key)) return *s;
  std::string best;
  std::size_t best_d = 4;  // suggest only close matches
  for (const KeySpec& k : schema_.keys()) {
    if (key.size() > 100) break;  // no key is that long; the edit distance would cost
    const std::size_t d = distance(key, k.key);
    if (d < best_d) {
      best_d = d;
      best = k.key;
    }
  }
  std::string msg = fmt::format("unknown config key '{}'", shorten(key));
  if (!best.empty()) msg += fmt::format(" (did you mean '{}'?)", best);
  msg += "; run `ontogeny list` for the keys";
  throw ConfigError(msg);
}

void Config::store(const KeySpec& s, ConfigValue v) {
  if (s.type == ValueType::kInt || s.type == ValueType::kDouble) {
    const double x = s.type == ValueType::kInt ? static_cast<double>(std::get<std::int64_t>(v))
                                               : std::get<double>(v);
    if (!std::isfinite(x) || (s.min && x < *s.min) || (s.max && x > *s.max)) {
      throw ConfigError(fmt::format("config key '{}': {} is out of range; allowed: {}", s.key,
                                    shorten(format_value(v)), s.allowed()));
    }
  }
  if (s.type == ValueType::kString && !s.choices.empty()) {
    const auto& str = std::get<std::string>(v);
    if (std::find(s.choices.begin(), s.choices.end(), str) == s.choices.end()) {
      throw ConfigError(fmt::format("config key '{}': '{}' is not allowed; allowed: {}", s.key,
                                    shorten(str), s.allowed()));
    }
  }
  values_[s.key] = std::move(v);
}

void Config::set_from_text(const std::string& key, const std::string& text) {
  const KeySpec& s = spec(key);
  auto bad = [&]() {
    return ConfigError(
        fmt::format("config key '{}': expected {}, got '{}'", key, s.allowed(), shorten(text)));
  };
  auto too_large = [&]() {
    return ConfigError(fmt::format("config key '{}': '{}' is too large to be a number; allowed: {}",
                                   key, shorten(text), s.allowed()));
  };
  switch (s.type) {
    case ValueType::kBool:
      if (text == "true" || text == "1") return store(s, true);
      if (text == "false" || text == "0") return store(s, false);
      throw bad();
    case ValueType::kInt: {
      bool overflow = false;
      const auto v = parse_integer(text, &overflow);
      if (overflow) throw too_large();
      if (!v) throw bad();
      return store(s, *v);
    }
    case ValueType::kDouble: {
      bool overflow = false;
      const auto v = parse_number(text, &overflow);
      if (overflow) throw too_large();
      if (!v) throw bad();
      return store(s, *v);
    }
    case ValueType::kString:
      return store(s, text);
    case ValueType::kStringList: {
      std::vector<std::string> items;
      std::stringstream ss(text);
      std::string item;
      while (std::getline(ss, item, ',')) {
        if (!trim(item).empty()) items.push_back(trim(item));
      }
      return store(s, items);
    }
  }
}

void Config::set_from_json(const std::string& key, const nlohmann::json& j) {
  const KeySpec& s = spec(key);
  auto bad = [&]() {
    return ConfigError(
        fmt::format("config key '{}': expected {}, got {}", key, s.allowed(), shorten(j.dump())));
  };
  switch (s.type) {
    case ValueType::kBool:
      if (!j.is_boolean()) throw bad();
      return store(s, j.get<bool>());
    case ValueType::kInt:
      if (!j.is_number_integer()) throw bad();
      return store(s, j.get<std::int64_t>());
    case ValueType::kDouble:
      if (!j.is_number()) throw bad();
      return store(s, j.get<double>());
    case ValueType::kString:
      if (!j.is_string()) throw bad();
      return store(s, j.get<std::string>());
    case ValueType::kStringList: {
      if (!j.is_array()) throw bad();
      std::vector<std::string> items;
      for (const auto& e : j) {
        if (!e.is_string()) throw bad();
        items.push_back(e.get<std::string>());
      }
      return store(s, items);
    }
  }
}

void Config::apply_json(const nlohmann::json& nested, const std::string& prefix) {
  for (auto it = nested.begin(); it != nested.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      apply_json(*it, key);
    } else {
      set_from_json(key, *it);
    }
  }
}

const ConfigValue& Config::value(const std::string& key, ValueType type) const {
  const KeySpec& s = spec(key);
  ONTOGENY_CHECK(s.type == type, "config key '{}' read as the wrong type", key);
  read_.insert(key);
  return values_.at(key);
}

std::vector<std::string> Config::unread_keys() const {
  std::vector<std::string> out;
  for (const KeySpec& s : schema_.keys()) {
    if (!read_.count(s.key)) out.push_back(s.key);
  }
  return out;
}

bool Config::get_bool(const std::string& key) const {
  return std::get<bool>(value(key, ValueType::kBool));
}
std::int64_t Config::get_int(const std::string& key) const {
  return std::get<std::int64_t>(value(key, ValueType::kInt));
}
double Config::get_double(const std::string& key) const {
  return std::get<double>(value(key, ValueType::kDouble));
}
const std::string& Config::get_string(const std::string& key) const {
  return std::get<std::string>(value(key, ValueType::kString));
}
const std::vector<std::string>& Config::get_string_list(const std::string& key) const {
  return std::get<std::vector<std::string>>(value(key, ValueType::kStringList));
}

nlohmann::json Config::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (const KeySpec& s : schema_.keys()) {
    nlohmann::json* node = &out;
    std::stringstream ss(s.key);
    std::string part;
    std::vector<std::string> parts;
    while (std::getline(ss, part, '.')) parts.push_back(part);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) node = &(*node)[parts[i]];
    std::visit([&](const auto& v) { (*node)[parts.back()] = v; }, values_.at(s.key));
  }
  return out;
}

}  // namespace ontogeny::core
