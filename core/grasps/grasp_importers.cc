#include "core/grasps/grasp_importers.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/geometry/pose.h"
#include "core/io/json_pose.h"
#include "core/io/npy_array.h"
#include "core/util/invalid_field.h"

namespace placegrasp {
namespace {

// The checks every imported grasp passes; `row` names it in the error.
Grasp Checked(const std::string& path, const std::string& row, int id,
              const Eigen::Isometry3d& X_WG, double width, double quality,
              const GripperGeometry& gripper) {
  try {
    CheckRigidTransform(X_WG, "its pose");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + row + ": " + e.what());
  }
  try {
    CheckGraspWidth(width, gripper.max_opening);
    CheckGraspQuality(quality);
  } catch (const InvalidField& e) {
    throw std::invalid_argument(path + ": " + row + ": " + e.what());
  }
  Grasp grasp;
  grasp.id = id;
  grasp.X_WG = X_WG;
  grasp.width = width;
  grasp.quality = quality;
  return grasp;
}

// Our frame from a foreign one whose approach axis is `approach` (a column of R_F), closing
// axis `closing`, with the fingertips `tip_depth` ahead of its origin along the approach.
Eigen::Isometry3d ToGripperFrame(const Eigen::Matrix3d& R_WF, const Eigen::Vector3d& p_WF,
                                 int approach, int closing, double tip_depth,
                                 const GripperGeometry& gripper) {
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = R_WF.col(approach), y = R_WF.col(closing);
  X_WG.linear().col(0) = y.cross(z);
  X_WG.linear().col(1) = y;
  X_WG.linear().col(2) = z;
  X_WG.translation() = p_WF + (tip_depth - 0.5 * gripper.finger_length) * z;
  return X_WG;
}

// The pose a 4 × 4 matrix in a file stands for; its rotation is checked by the callers.
Eigen::Isometry3d MatrixPose(const std::string& path, const std::string& row,
                             const Eigen::Matrix4d& M) {
  if (!M.allFinite() || (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
    throw std::invalid_argument(path + ": " + row +
                                ": not a rigid transform (NaN, or last row not 0 0 0 1)");
  }
  return Eigen::Isometry3d(M);
}

// One Contact-GraspNet grasp: its 4 × 4 Franka-hand pose M, width and score.
Grasp ContactGraspNetGrasp(const std::string& path, const std::string& row, int id,
                           const Eigen::Matrix4d& M, double width, double score,
                           const GripperGeometry& gripper, double fingertip_depth) {
  const Eigen::Isometry3d X_WF = MatrixPose(path, row, M);
  try {
    CheckRigidTransform(X_WF, "its rotation");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + row + ": " + e.what());
  }
  const Eigen::Isometry3d X_WG =
      ToGripperFrame(X_WF.linear(), X_WF.translation(), 2, 0, fingertip_depth, gripper);
  return Checked(path, row, id, X_WG, width, score, gripper);
}

std::string ShapeOf(const NpyArray& array) {
  std::string shape;
  for (size_t d : array.shape) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
  return "(" + shape + ")";
}

std::vector<Grasp> GraspNetRows(const std::string& path, const NpyArray& array,
                                const GripperGeometry& gripper) {
  if (array.shape.size() != 2 || array.shape[1] != 17) {
    throw std::invalid_argument(path + ": a graspnetAPI GraspGroup array is N x 17, this one is " +
                                ShapeOf(array));
  }
  std::vector<Grasp> grasps;
  for (size_t i = 0; i < array.shape[0]; ++i) {
    const double* r = array.values.data() + 17 * i;
    const std::string row = "row " + std::to_string(i);
    for (int k = 0; k < 17; ++k) {
      if (!std::isfinite(r[k])) throw std::invalid_argument(path + ": " + row + ": not finite");
    }
    Eigen::Matrix3d R;
    R << r[4], r[5], r[6], r[7], r[8], r[9], r[10], r[11], r[12];
    Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
    X_WF.linear() = R;
    X_WF.translation() = Eigen::Vector3d(r[13], r[14], r[15]);
    try {
      CheckRigidTransform(X_WF, "its rotation");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": " + row + ": " + e.what());
    }
    const Eigen::Isometry3d X_WG = ToGripperFrame(R, X_WF.translation(), 0, 1, r[3], gripper);
    Grasp grasp = Checked(path, row, static_cast<int>(i), X_WG, r[1], r[0], gripper);
    grasp.source = "graspnet object " + std::to_string(static_cast<long>(r[16]));
    grasps.push_back(grasp);
  }
  return grasps;
}

std::vector<Grasp> ContactGraspNetRows(const std::string& path, const NpyArray& array,
                                       const GripperGeometry& gripper, double fingertip_depth) {
  if (array.shape.size() != 2 || array.shape[1] != 18) {
    throw std::invalid_argument(path + ": a Contact-GraspNet array is N x 18, this one is " +
                                ShapeOf(array));
  }
  std::vector<Grasp> grasps;
  for (size_t i = 0; i < array.shape[0]; ++i) {
    const double* r = array.values.data() + 18 * i;
    Eigen::Matrix4d M;
    for (int k = 0; k < 16; ++k) M(k / 4, k % 4) = r[k];
    grasps.push_back(ContactGraspNetGrasp(path, "row " + std::to_string(i), static_cast<int>(i), M,
                                          r[16], r[17], gripper, fingertip_depth));
  }
  return grasps;
}

}  // namespace

std::vector<Grasp> ImportGraspNetNpy(const std::string& path, const GripperGeometry& gripper) {
  return GraspNetRows(path, ReadNpy(path), gripper);
}

std::vector<Grasp> ImportContactGraspNetNpy(const std::string& path, const GripperGeometry& gripper,
                                            double fingertip_depth) {
  return ContactGraspNetRows(path, ReadNpy(path), gripper, fingertip_depth);
}

std::vector<Grasp> ImportContactGraspNetJson(const std::string& path,
                                             const GripperGeometry& gripper,
                                             double fingertip_depth) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("grasps file '" + path + "' cannot be opened");
  nlohmann::json root = ParseJson(in, "grasps file '" + path + "'");
  for (const char* key : {"poses", "widths", "scores"}) {
    if (!root.contains(key) || !root[key].is_array()) {
      throw std::invalid_argument(path + ": " + key + ": expected a list");
    }
  }
  const size_t n = root["poses"].size();
  if (root["widths"].size() != n || root["scores"].size() != n) {
    throw std::invalid_argument(path + ": poses, widths and scores must have the same length (" +
                                std::to_string(n) + ", " + std::to_string(root["widths"].size()) +
                                ", " + std::to_string(root["scores"].size()) + ")");
  }
  std::vector<Grasp> grasps;
  for (size_t i = 0; i < n; ++i) {
    const std::string row = "poses[" + std::to_string(i) + "]";
    const nlohmann::json& m = root["poses"][i];
    Eigen::Matrix4d M;
    bool ok = m.is_array() && m.size() == 4;
    for (int r = 0; ok && r < 4; ++r) {
      ok = m[r].is_array() && m[r].size() == 4;
      for (int c = 0; ok && c < 4; ++c) {
        ok = m[r][c].is_number();
        if (ok) M(r, c) = m[r][c].get<double>();
      }
    }
    if (!ok) throw std::invalid_argument(path + ": " + row + ": expected 4 rows of 4 numbers");
    if (!root["widths"][i].is_number() || !root["scores"][i].is_number()) {
      throw std::invalid_argument(path + ": widths/scores[" + std::to_string(i) +
                                  "]: expected a number");
    }
    grasps.push_back(
        ContactGraspNetGrasp(path, row, static_cast<int>(i), M, root["widths"][i].get<double>(),
                             root["scores"][i].get<double>(), gripper, fingertip_depth));
  }
  return grasps;
}

std::vector<Grasp> ImportGraspCsv(const std::string& path, const GripperGeometry& gripper) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("grasps file '" + path + "' cannot be opened");
  std::vector<Grasp> grasps;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string row = "line " + std::to_string(number);
    std::vector<double> cells;
    std::stringstream stream(line);
    bool numeric = true, starts_with_number = false;
    int column = 0;
    for (std::string cell; std::getline(stream, cell, ','); ++column) {
      try {
        size_t used = 0;
        cells.push_back(std::stod(cell, &used));
        numeric &= cell.find_first_not_of(" \t\r", used) == std::string::npos;
        starts_with_number |= column == 0;
      } catch (const std::exception&) {
        numeric = false;
      }
    }
    // A header is a first line whose first cell is no number; a bad first row is an error.
    if (!starts_with_number && number == 1) continue;
    if (!numeric || cells.size() != 18) {
      throw std::invalid_argument(path + ": " + row +
                                  ": expected 18 numbers (4 x 4 pose row-major, width, quality)");
    }
    Eigen::Matrix4d M;
    for (int k = 0; k < 16; ++k) M(k / 4, k % 4) = cells[k];
    grasps.push_back(Checked(path, row, static_cast<int>(grasps.size()), MatrixPose(path, row, M),
                             cells[16], cells[17], gripper));
  }
  return grasps;
}

std::vector<Grasp> ImportGrasps(const std::string& path, const Eigen::Isometry3d& X_WO0,
                                const GripperGeometry& gripper) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".npy") {
    const NpyArray array = ReadNpy(path);
    if (array.shape.size() == 2 && array.shape[1] == 18) {
      return ContactGraspNetRows(path, array, gripper, kFrankaFingertipDepth);
    }
    if (array.shape.size() != 2 || array.shape[1] != 17) {
      throw std::invalid_argument(path + ": a grasps .npy is N x 17 (graspnetAPI) or N x 18 " +
                                  "(Contact-GraspNet), this one is " + ShapeOf(array));
    }
    return GraspNetRows(path, array, gripper);
  }
  if (extension == ".csv") return ImportGraspCsv(path, gripper);
  if (extension != ".json") {
    throw std::invalid_argument("grasps file '" + path +
                                "' has an unknown extension; use .json, .npy or .csv");
  }
  std::ifstream in(path);
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {            // parse errors, number overflow
    return LoadGrasps(path, X_WO0, gripper.max_opening);  // reports the error in full
  }
  if (root.is_object() && root.contains("poses")) return ImportContactGraspNetJson(path, gripper);
  return LoadGrasps(path, X_WO0, gripper.max_opening);
}

}  // namespace placegrasp
