#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/procedural_meshes.h"
#include "core/scene.h"

namespace placegrasp {

// Small builders for the procedural task scenes (default_tasks.cc, task_scenarios.cc).

EnvironmentPart Box(const std::string& name, const Eigen::Vector3d& size,
                    const Eigen::Isometry3d& pose);
EnvironmentPart Cylinder(const std::string& name, double radius, double length,
                         const Eigen::Isometry3d& pose);
Eigen::Isometry3d Translation(double x, double y, double z);
Eigen::Isometry3d Translation(const Eigen::Vector3d& t);
/// A frame whose z axis is the unit `z`, positioned at `origin`.
Eigen::Isometry3d FrameWithZ(const Eigen::Vector3d& z, const Eigen::Vector3d& origin);
/// A frame turned by `yaw` about the world z axis, positioned at `origin`.
Eigen::Isometry3d YawAt(double yaw, const Eigen::Vector3d& origin);

/// The pose of a mug hanging by its handle on a peg (root, unit axis, radius) with the hole
/// `along` out from the root: the handle's upper inner edge 1 mm above the peg, the mug's y axis
/// along the peg and its x axis up (handle on top), so the body hangs below the peg.
Eigen::Isometry3d HangingPose(const MugParameters& mug, const Eigen::Vector3d& root,
                              const Eigen::Vector3d& axis, double peg_radius, double along);

}  // namespace placegrasp
