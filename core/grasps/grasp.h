#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace placegrasp {

/// A grasp candidate g0: the gripper pose X_WG in world at the object's initial pose x0
/// (gripper frame of DESIGN §2), its opening width, and the detector's quality Q in [0, 1].
struct Grasp {
  int id = 0;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  double width = 0;
  double quality = 0;
  std::string part;    ///< optional label (handle, rim, body, ...)
  std::string source;  ///< optional: which detector or view produced it
};

/// The rule for a grasp's opening width, wherever a grasp comes from (files, importers, arrays).
/// @throws InvalidField("width", "is W m, outside the gripper's opening [0, M]").
void CheckGraspWidth(double width, double max_opening);
/// The rule for a grasp's quality Q (Eq. 1a compares them across detectors): in [0, 1].
/// @throws InvalidField("quality", "is Q, outside [0, 1]; rescale the scores before importing").
void CheckGraspQuality(double quality);

/// Reads a grasps file: JSON `{frame: world|object, grasps: [{pose, width, quality, part?,
/// source?}]}`. Grasps given in `frame: object` are mapped to world by X_WO0. Ids are the
/// positions in the file.
/// @throws std::invalid_argument naming the file and the grasp for a missing file, bad JSON,
/// unknown keys, a bad pose, a width outside [0, max_opening] or a quality outside [0, 1].
std::vector<Grasp> LoadGrasps(const std::string& path, const Eigen::Isometry3d& X_WO0,
                              double max_opening);

/// The grasps file text: world frame, `matrix` poses.
std::string GraspsToJson(const std::vector<Grasp>& grasps);

}  // namespace placegrasp
