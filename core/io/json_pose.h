#pragma once

#include <Eigen/Geometry>
#include <istream>
#include <nlohmann/json.hpp>
#include <string>

namespace placegrasp {

/// The JSON document in `in`. @throws std::invalid_argument "`what` is not valid JSON (...)" on
/// parse errors and number overflow.
nlohmann::json ParseJson(std::istream& in, const std::string& what);

/// The JSON document in the file `path`; `kind` names it in errors ("result").
/// @throws std::invalid_argument "cannot open KIND file 'PATH'" or ParseJson's sentence.
nlohmann::json ReadJsonFile(const std::string& path, const std::string& kind);

/// A pose in a JSON file, in any form of DESIGN §2. @throws std::invalid_argument naming `what`.
Eigen::Isometry3d PoseFromJson(const nlohmann::json& value, const std::string& what);

/// `{"matrix": [[4 rows of 4]]}`, the form output files write.
nlohmann::json PoseToJson(const Eigen::Isometry3d& pose);

/// A vector as a JSON array.
nlohmann::json VectorToJson(const Eigen::VectorXd& v);

}  // namespace placegrasp
