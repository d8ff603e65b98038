#pragma once
// MJCF templates: model files with ${name} placeholders, so that morphology is config, not code.

#include <filesystem>
#include <map>
#include <string>

#include "sim/errors.h"

namespace ontogeny::sim {

// Reads `file` and replaces every ${name} (name: letters, digits, underscores) with
// values.at(name). Throws ModelError naming the path if the file cannot be read, naming the
// placeholder if one has no value (or is malformed), and naming the value if one is never used.
std::string render_model_template(const std::filesystem::path& file,
                                  const std::map<std::string, std::string>& values);

// Same, on template text already in memory; `origin` names it in messages.
std::string render_model_template_text(const std::string& text,
                                       const std::map<std::string, std::string>& values,
                                       const std::string& origin);

// Where the MJCF models live: $ONTOGENY_MODELS_DIR when set and non-empty, else the repository's
// models/ folder as configured at build time.
std::filesystem::path models_dir();

// Locale-independent, round-trippable number text for a template value.
std::string template_number(double x);

// "" if lo <= value <= hi, else "FIELD = VALUE is out of range; expected LO .. HI" (for the
// validate() of a platform's parameters).
std::string check_range(const char* field, double value, double lo, double hi);

}  // namespace ontogeny::sim
