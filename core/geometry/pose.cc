#include "core/geometry/pose.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace placegrasp {

Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double RotationError(const Eigen::Matrix3d& rotation) {
  const double orthogonality =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return std::max(orthogonality, std::abs(rotation.determinant() - 1.0));
}

bool IsRigidTransform(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix4d& m = pose.matrix();
  if (!m.allFinite()) return false;
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) return false;
  return RotationError(pose.linear()) <= kRotationTolerance;
}

namespace {

void CheckPosition(const Eigen::Vector3d& position, const std::string& what) {
  const double far = position.cwiseAbs().maxCoeff();
  if (far > kMaxPosition) {
    std::ostringstream message;
    message << what << " lies " << far << " m from the origin, beyond the " << kMaxPosition
            << " m any robot scene spans; give positions in metres";
    throw std::invalid_argument(message.str());
  }
}

}  // namespace

void CheckRigidTransform(const Eigen::Isometry3d& pose, const std::string& what) {
  if (!pose.matrix().allFinite()) {
    throw std::invalid_argument(what + " has a NaN or infinite entry: " + FormatPose(pose));
  }
  CheckPosition(pose.translation(), what);
  if (pose.matrix().row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw std::invalid_argument(what +
                                " has a last row other than [0, 0, 0, 1]: " + FormatPose(pose));
  }
  const double error = RotationError(pose.linear());
  if (error > kRotationTolerance) {
    std::ostringstream message;
    message << what << " has a rotation that is not orthonormal (error " << std::setprecision(3)
            << error << " > " << kRotationTolerance
            << "); give an exact rotation, it is not repaired";
    throw std::invalid_argument(message.str());
  }
}

Eigen::Isometry3d RotationAboutLine(const Eigen::Vector3d& axis, const Eigen::Vector3d& point,
                                    double angle) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  motion.translation() = point - motion.linear() * point;
  return motion;
}

namespace {

Eigen::Vector3d ThreeNumbers(const std::vector<double>& values, const std::string& what) {
  if (values.size() != 3) {
    throw std::invalid_argument(what + " needs 3 numbers, got " + std::to_string(values.size()));
  }
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument(what + " has a NaN or infinite entry");
  }
  return {values[0], values[1], values[2]};
}

}  // namespace

Eigen::Isometry3d PoseFromComponents(const PoseComponents& pose, const std::string& what) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (pose.matrix) {
    if (pose.xyz || pose.rpy || pose.quat_wxyz) {
      throw std::invalid_argument(what +
                                  " gives `matrix` together with xyz/rpy/quat_wxyz; "
                                  "give one form");
    }
    const auto& rows = *pose.matrix;
    if (rows.size() != 4) {
      throw std::invalid_argument(what + ".matrix needs 4 rows of 4 numbers, got " +
                                  std::to_string(rows.size()) + " rows");
    }
    for (int r = 0; r < 4; ++r) {
      if (rows[r].size() != 4) {
        throw std::invalid_argument(what + ".matrix row " + std::to_string(r) +
                                    " needs 4 numbers, got " + std::to_string(rows[r].size()));
      }
      for (int c = 0; c < 4; ++c) X.matrix()(r, c) = rows[r][c];
    }
    CheckRigidTransform(X, what);
    return X;
  }
  if (pose.rpy && pose.quat_wxyz) {
    throw std::invalid_argument(what + " gives both rpy and quat_wxyz; give one rotation");
  }
  if (pose.xyz) {
    X.translation() = ThreeNumbers(*pose.xyz, what + ".xyz");
    CheckPosition(X.translation(), what + ".xyz");
  }
  if (pose.rpy) {
    const Eigen::Vector3d rpy = ThreeNumbers(*pose.rpy, what + ".rpy");
    if (rpy.cwiseAbs().maxCoeff() > kMaxRpyAngle) {
      std::ostringstream message;
      message << what << ".rpy has an angle of " << rpy.cwiseAbs().maxCoeff()
              << " rad, more than a full turn; give rpy in radians (degrees × π/180)";
      throw std::invalid_argument(message.str());
    }
    X.linear() = RotationFromRpy(rpy);
  }
  if (pose.quat_wxyz) {
    const auto& q = *pose.quat_wxyz;
    if (q.size() != 4) {
      throw std::invalid_argument(what + ".quat_wxyz needs 4 numbers [w, x, y, z], got " +
                                  std::to_string(q.size()));
    }
    const Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
    if (!quaternion.coeffs().allFinite()) {
      throw std::invalid_argument(what + ".quat_wxyz has a NaN or infinite entry");
    }
    if (std::abs(quaternion.norm() - 1.0) > kRotationTolerance) {
      std::ostringstream m;
      m << what << ".quat_wxyz has norm " << std::setprecision(9) << quaternion.norm()
        << ", not 1; give a unit quaternion, it is not normalised";
      throw std::invalid_argument(m.str());
    }
    X.linear() = quaternion.toRotationMatrix();
  }
  return X;
}

std::string FormatPose(const Eigen::Isometry3d& pose) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << "[";
  for (int r = 0; r < 4; ++r) {
    out << (r ? ", [" : "[");
    for (int c = 0; c < 4; ++c) out << (c ? ", " : "") << pose.matrix()(r, c);
    out << "]";
  }
  out << "]";
  return out.str();
}

}  // namespace placegrasp
