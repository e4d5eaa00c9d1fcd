#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/grasps/grasp.h"
#include "core/grasps/gripper.h"

namespace placegrasp {

/// Importers of foreign grasp files into our gripper frame G (DESIGN §2: origin midway between
/// the finger pads, +z approach, +y closing). Every pose is read in world frame. Each grasp is
/// checked like our own files: a rigid pose, 0 ≤ width ≤ max_opening, 0 ≤ quality ≤ 1. Nothing
/// is rescaled or repaired: a bad row is an error naming the file and the row.

/// graspnetAPI GraspGroup arrays (.npy, N × 17 rows: score, width, height, depth, rotation (9,
/// row-major), translation (3), object id). graspnetAPI's gripper approaches along its +x,
/// closes along +y, and its fingertips lie `depth` ahead of the translation along x. We keep
/// the fingertips where they are: z_G = x_g, y_G = y_g, x_G = −z_g, and
///   TCP = translation + (depth − finger_length / 2) · x_g.
/// `score` becomes the quality; the object id becomes the source ("graspnet object K").
std::vector<Grasp> ImportGraspNetNpy(const std::string& path, const GripperGeometry& gripper);

/// Contact-GraspNet style JSON: {"poses": [4×4, ...], "widths": [...], "scores": [...]}. Its
/// poses are the Franka hand frame: +z approach, +x closing, fingertips `fingertip_depth`
/// (0.1053 m for the Franka hand) ahead of the origin. So z_G = z_c, y_G = x_c, x_G = −y_c and
///   TCP = origin + (fingertip_depth − finger_length / 2) · z_c.
constexpr double kFrankaFingertipDepth = 0.1053;  ///< hand origin to fingertips [m]

std::vector<Grasp> ImportContactGraspNetJson(const std::string& path,
                                             const GripperGeometry& gripper,
                                             double fingertip_depth = kFrankaFingertipDepth);

/// Contact-GraspNet as an array (.npy, N × 18 rows: the 4 × 4 pose row-major (16), width,
/// score), with the frames of ImportContactGraspNetJson.
std::vector<Grasp> ImportContactGraspNetNpy(const std::string& path, const GripperGeometry& gripper,
                                            double fingertip_depth = kFrankaFingertipDepth);

/// CSV, one grasp per line: the 4 × 4 pose of G in world, row-major (16 numbers), then width and
/// quality. A first line that does not start with a number is a header.
std::vector<Grasp> ImportGraspCsv(const std::string& path, const GripperGeometry& gripper);

/// Any grasps file by its contents: .npy is graspnetAPI (N × 17) or Contact-GraspNet (N × 18),
/// .csv is CSV, JSON with "grasps" is
/// ours (LoadGrasps, `frame: object` mapped by X_WO0) and JSON with "poses" is Contact-GraspNet.
/// @throws std::invalid_argument naming the file for an unknown extension or bad contents.
std::vector<Grasp> ImportGrasps(const std::string& path, const Eigen::Isometry3d& X_WO0,
                                const GripperGeometry& gripper);

}  // namespace placegrasp
