#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace placegrasp {

// Closed, outward-oriented triangle meshes made by our own code, so that tests and the default
// task need no external files. Primitives follow DESIGN §2 (centred; axes along local z).

TriangleMesh BoxMesh(const Eigen::Vector3d& size);
TriangleMesh CylinderMesh(double radius, double length, int segments = 48);
TriangleMesh SphereMesh(double radius, int segments = 32);
TriangleMesh CapsuleMesh(double radius, double length, int segments = 32);

/// Surface of revolution about z of a closed profile polygon (r ≥ 0, z), listed counter-clockwise
/// in the (r, z) half-plane; points with r = 0 become poles.
TriangleMesh RevolveProfile(const std::vector<Eigen::Vector2d>& profile, int segments);

/// A mug in its own frame: origin at the centre of its bottom, +z up through the opening, the
/// handle on +x in the xz-plane (its hole runs along y).
struct MugParameters {
  double radius = 0.04;  ///< outer radius of the body
  double height = 0.095;
  double wall = 0.004;              ///< side wall thickness
  double bottom = 0.006;            ///< bottom thickness
  double handle_radius = 0.028;     ///< radius of the handle's centre-line arc
  double handle_thickness = 0.012;  ///< diameter of the handle's tube
  double handle_height = 0.05;      ///< height of the arc's centre above the bottom

  /// @throws std::invalid_argument naming the first inconsistent field.
  void Validate() const;
};

TriangleMesh MugMesh(const MugParameters& mug, int segments = 48);

/// A plug in its own frame: a square prong (side `prong_width`, `prong_length` long) from the
/// origin up +z into a square body (side `body_width`, `body_height`); faces normal to ±x, ±y.
/// The insertion axis is −z.
struct ConnectorParameters {
  double prong_width = 0.008;
  double prong_length = 0.012;
  double body_width = 0.024;
  double body_height = 0.045;
  /// @throws std::invalid_argument naming the first inconsistent field.
  void Validate() const;
};
TriangleMesh ConnectorMesh(const ConnectorParameters& connector);

}  // namespace placegrasp
