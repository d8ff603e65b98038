#include "core/keys.h"

namespace ontogeny::core {

Keys& Keys::number(const std::string& key, double& field, double min, double max,
                   const std::string& help) {
  if (declaring()) {
    schema_->add_double(key, field, min, max, help);
  } else {
    field = config_->get_double(key);
  }
  return *this;
}

Keys& Keys::integer(const std::string& key, int& field, std::int64_t min, std::int64_t max,
                    const std::string& help) {
  std::int64_t wide = field;
  integer(key, wide, min, max, help);
  field = static_cast<int>(wide);
  return *this;
}

Keys& Keys::integer(const std::string& key, std::int64_t& field, std::int64_t min,
                    std::int64_t max, const std::string& help) {
  if (declaring()) {
    schema_->add_int(key, field, min, max, help);
  } else {
    field = config_->get_int(key);
  }
  return *this;
}

Keys& Keys::flag(const std::string& key, bool& field, const std::string& help) {
  if (declaring()) {
    schema_->add_bool(key, field, help);
  } else {
    field = config_->get_bool(key);
  }
  return *this;
}

Keys& Keys::choice(const std::string& key, std::string& field,
                   const std::vector<std::string>& choices, const std::string& help) {
  if (declaring()) {
    schema_->add_string(key, field, choices, help);
  } else {
    field = config_->get_string(key);
  }
  return *this;
}

Keys& Keys::names(const std::string& key, std::vector<std::string>& field,
                  const std::string& help) {
  if (declaring()) {
    schema_->add_string_list(key, field, help);
  } else {
    field = config_->get_string_list(key);
  }
  return *this;
}

}  // namespace ontogeny::core
