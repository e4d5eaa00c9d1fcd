#include "core/grasps/antipodal_check.h"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace placegrasp {

SupportPlane SupportUnder(const TriangleMesh& mesh_O, const Eigen::Isometry3d& X_WO0) {
  SupportPlane support;
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : mesh_O.vertices) lowest = std::min(lowest, (X_WO0 * v).z());
  support.point = Eigen::Vector3d(0, 0, lowest);
  return support;
}

bool ReachesBelowSupport(const GripperModel& gripper, const Eigen::Isometry3d& X_WG, double width,
                         const SupportPlane& support, double approach_distance) {
  const Eigen::Vector3d retreat_W = -approach_distance * X_WG.linear().col(2);
  const auto below = [&](const Eigen::Vector3d& p_W) {
    for (const Eigen::Vector3d& q : {p_W, Eigen::Vector3d(p_W + retreat_W)}) {
      if ((q - support.point).dot(support.normal) < 0) return true;
    }
    return false;
  };
  for (const GripperPiece& piece : gripper.Pieces(width)) {
    const Eigen::Isometry3d X_WP = X_WG * piece.X_GP;
    if (!piece.is_box()) {
      // A mesh is lowest at a vertex, as a box is at a corner.
      for (const Eigen::Vector3d& v : piece.mesh->vertices) {
        if (below(X_WP * v)) return true;
      }
      continue;
    }
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p_B(corner & 1 ? 0.5 : -0.5, corner & 2 ? 0.5 : -0.5,
                                corner & 4 ? 0.5 : -0.5);
      if (below(X_WP * p_B.cwiseProduct(piece.box_size))) return true;
    }
  }
  return false;
}

namespace {

// True when some point of the rectangle [u0,u1]×[v0,v1] on one face of a box lies deeper than
// `tolerance` inside the object (Lipschitz culling, then the corners of patches ≤ spacing).
bool PatchPenetrates(const MeshSdf& object, const Eigen::Isometry3d& X_OB, int axis, double side,
                     const Eigen::Vector3d& half, double u0, double u1, double v0, double v1,
                     double spacing, double tolerance) {
  const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
  const auto point = [&](double u, double v) {
    Eigen::Vector3d p_B;
    p_B[axis] = side * half[axis], p_B[u_axis] = u, p_B[v_axis] = v;
    return X_OB * p_B;
  };
  const double d = object.Distance(point(0.5 * (u0 + u1), 0.5 * (v0 + v1)));
  if (d < -tolerance) return true;
  if (d - 0.5 * std::hypot(u1 - u0, v1 - v0) >= -tolerance) return false;
  if (u1 - u0 <= spacing && v1 - v0 <= spacing) {
    for (double u : {u0, u1}) {
      for (double v : {v0, v1}) {
        if (object.Distance(point(u, v)) < -tolerance) return true;
      }
    }
    return false;
  }
  if (u1 - u0 >= v1 - v0) {
    const double um = 0.5 * (u0 + u1);
    return PatchPenetrates(object, X_OB, axis, side, half, u0, um, v0, v1, spacing, tolerance) ||
           PatchPenetrates(object, X_OB, axis, side, half, um, u1, v0, v1, spacing, tolerance);
  }
  const double vm = 0.5 * (v0 + v1);
  return PatchPenetrates(object, X_OB, axis, side, half, u0, u1, v0, vm, spacing, tolerance) ||
         PatchPenetrates(object, X_OB, axis, side, half, u0, u1, vm, v1, spacing, tolerance);
}

}  // namespace

bool GripperPenetrates(const MeshSdf& object_O, const GripperModel& gripper,
                       const Eigen::Isometry3d& X_OG, double width, double spacing,
                       double tolerance) {
  const std::vector<GripperPiece> pieces = gripper.Pieces(width);
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Eigen::Isometry3d X_OB = X_OG * pieces[i].X_GP;
    if (!pieces[i].is_box()) {
      // A mesh part is checked at its surface samples: a point between them may lie up to the
      // covering radius deeper than the nearest one.
      for (const Eigen::Vector3d& p_G : gripper.PieceSurfaceSamples(i, pieces[i])) {
        if (object_O.Distance(X_OG * p_G) < -tolerance) return true;
      }
      continue;
    }
    const Eigen::Vector3d half = 0.5 * pieces[i].box_size;
    for (int axis = 0; axis < 3; ++axis) {
      const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
      for (double side : {1.0, -1.0}) {
        if (PatchPenetrates(object_O, X_OB, axis, side, half, -half[u_axis], half[u_axis],
                            -half[v_axis], half[v_axis], spacing, tolerance)) {
          return true;
        }
      }
    }
  }
  return false;
}

void AntipodalCheckOptions::Validate() const {
  const auto require = [](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument(std::string("antipodal check: ") + message);
  };
  require(friction > 0 && std::isfinite(friction), "friction must be positive");
  require(penetration_tolerance >= 0 && std::isfinite(penetration_tolerance),
          "penetration_tolerance must be ≥ 0");
  require(sample_spacing > 0 && std::isfinite(sample_spacing), "sample_spacing must be positive");
}

AntipodalCheckResult CheckAntipodal(const MeshSdf& object_O, const GripperModel& gripper,
                                    const Eigen::Isometry3d& X_OG, double width,
                                    const AntipodalCheckOptions& options) {
  options.Validate();
  AntipodalCheckResult result;
  if (GripperPenetrates(object_O, gripper, X_OG, width, options.sample_spacing,
                        options.penetration_tolerance)) {
    result.reason = "penetrates";
    return result;
  }
  // Each pad is flat: closing, it first touches the object where the object reaches farthest
  // towards it over the pad. Rays cast inward from a grid on the pad find that point; they start
  // just behind the pad, inside the finger, which the object does not enter (a ray starting on
  // a pad that touches the surface could miss that surface).
  constexpr double kBehindPad = 0.001;
  const Eigen::Vector3d y = X_OG.linear().col(1);
  const double half_length = 0.5 * gripper.geometry().finger_length;
  const double half_width = 0.5 * gripper.geometry().finger_width;
  const auto grid = [&](double half) {
    return std::max(2, static_cast<int>(std::ceil(2 * half / options.sample_spacing)) + 1);
  };
  const int nx = grid(half_width), nz = grid(half_length);
  const double reach = width + 2 * kBehindPad;
  const auto first_touch = [&](double side) {
    std::optional<MeshSdf::RayHit> nearest;
    for (int i = 0; i < nx; ++i) {
      for (int k = 0; k < nz; ++k) {
        const Eigen::Vector3d p_G(-half_width + 2 * half_width * i / (nx - 1),
                                  side * (0.5 * width + kBehindPad),
                                  -half_length + 2 * half_length * k / (nz - 1));
        const auto hit = object_O.FirstHit(X_OG * p_G, -side * y, reach);
        if (hit && (!nearest || hit->distance < nearest->distance)) nearest = hit;
      }
    }
    return nearest;
  };
  const auto plus = first_touch(1), minus = first_touch(-1);
  if (!plus || !minus || plus->distance + minus->distance > reach) {
    result.reason = "no_contacts";
    return result;
  }
  result.alignment = std::min(plus->normal.dot(y), -minus->normal.dot(y));
  result.contact_plus_O = plus->point, result.contact_minus_O = minus->point;
  const double cos_cone = std::cos(std::atan(options.friction));
  result.ok = result.alignment >= cos_cone;
  result.reason = result.ok ? "ok" : "outside_friction_cone";
  return result;
}

}  // namespace placegrasp
