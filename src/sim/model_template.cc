#include "sim/model_template.h"

#include <cstdlib>
#include <fstream>
#include <locale>
#include <set>
#include <sstream>

#ifndef ONTOGENY_MODELS_DIR
#error "ONTOGENY_MODELS_DIR must be defined by the build"
#endif

namespace ontogeny::sim {

namespace {

// Message text built with a stream: GCC 12 warns falsely (-Wrestrict) on chains of
// std::string operator+ with short literals.
template <class... Parts>
ModelError error(const Parts&... parts) {
  std::ostringstream msg;
  (msg << ... << parts);
  return ModelError(msg.str());
}

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

std::string render_model_template_text(const std::string& text,
                                       const std::map<std::string, std::string>& values,
                                       const std::string& origin) {
  std::string out;
  out.reserve(text.size());
  std::set<std::string> used;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t open = text.find("${", pos);
    if (open == std::string::npos) {
      out.append(text, pos, std::string::npos);
      break;
    }
    out.append(text, pos, open - pos);
    const std::size_t close = text.find('}', open + 2);
    if (close == std::string::npos) {
      throw error("model template ", origin, ": unterminated placeholder starting '",
                  text.substr(open, 20), "'");
    }
    const std::string name = text.substr(open + 2, close - open - 2);
    bool valid = !name.empty();
    for (char c : name) valid = valid && is_name_char(c);
    if (!valid) {
      throw error("model template ", origin, ": malformed placeholder '${", name,
                  "}' (expected letters, digits and underscores)");
    }
    const auto it = values.find(name);
    if (it == values.end()) {
      throw error("model template ", origin, ": placeholder ${", name, "} has no value");
    }
    out += it->second;
    used.insert(name);
    pos = close + 1;
  }
  // A value nobody asked for is almost always a misspelt key; refuse it rather than ignore it.
  for (const auto& [name, value] : values) {
    if (!used.count(name)) {
      throw error("model template ", origin, ": value '", name,
                  "' is given but the template has no ${", name, "}");
    }
  }
  return out;
}

std::string render_model_template(const std::filesystem::path& file,
                                  const std::map<std::string, std::string>& values) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw error("cannot read model template '", file.string(), "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw error("cannot read model template '", file.string(), "'");
  std::string origin = "'";
  origin.append(file.string()).push_back('\'');
  return render_model_template_text(text.str(), values, origin);
}

std::filesystem::path models_dir() {
  const char* env = std::getenv("ONTOGENY_MODELS_DIR");
  if (env != nullptr && *env != '\0') return std::filesystem::path(env);
  return std::filesystem::path(ONTOGENY_MODELS_DIR);
}

std::string template_number(double x) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(17);
  out << x;
  return out.str();
}

std::string check_range(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream msg;
    msg << field << " = " << value << " is out of range; expected " << lo << " .. " << hi;
    return msg.str();
  }
  return "";
}

}  // namespace ontogeny::sim
