#pragma once
// Exact JSON for learner checkpoints: a resumed run must match an uninterrupted one bit for bit.
// nlohmann writes a finite double in its shortest round-trip form (exact), but writes NaN and
// infinities as null; these helpers write those as the strings "nan", "inf" and "-inf" instead
// and read every form back. A value of another kind is a failed check (core::InternalError).

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace ontogeny::core {

nlohmann::json exact_number(double x);
double exact_double(const nlohmann::json& j);

// A vector as an array of exact numbers, and back; `size` >= 0 also checks the length.
nlohmann::json exact_vector(const Eigen::VectorXd& v);
Eigen::VectorXd exact_vector_from_json(const nlohmann::json& j, int size = -1);

// `j[key]` of an object, checked to be there; `what` names the document in the message.
const nlohmann::json& json_member(const nlohmann::json& j, const char* key, const char* what);
// `j` as an int, checked to be an integer.
int json_int(const nlohmann::json& j, const char* what);

}  // namespace ontogeny::core
