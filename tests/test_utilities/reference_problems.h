#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/placement/clearance.h"
#include "core/placement/placement_problem.h"
#include "core/sdf/cubic_grid_sdf.h"
#include "core/sdf/environment.h"
#include "core/sdf/grid_sdf.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp::test {

/// Reference placement problems with answers worked out by hand (DESIGN §8), shared by every
/// solver's tests.
///
/// The scene: two tall walls (x ≤ gap_left and x ≥ gap_right, spanning the gripper's y and z
/// extent) and the generic gripper pointing down at the origin (approach −z_W, closing axis
/// y_W), holding an object whose frame is the world's. The palm (0.03 × 0.12 in x × y) is the
/// gripper's widest part in x, so after a rotation φ about the vertical axis its half-extent in
/// x is a(φ) = 0.015·|cos φ| + 0.06·|sin φ|, and with the gripper's centre at x = θ the exact
/// clearance to the walls is
///     min(θ − a(φ) − gap_left, gap_right − θ − a(φ))
/// (parallel faces; the walls reach 0.075 m beyond the gripper in y and z, farther than any
/// gap distance). A placement is feasible when that is ≥ d_safe.
struct ReferenceProblem {
  std::string name;
  PlacingSet set;
  double gap_left = 0, gap_right = 0, d_safe = 0.005;
  bool has_rotation = false;  ///< factor 1 rotates about the vertical axis, factor 2 slides
  bool feasible = false;      ///< some θ clears in conservative mode (by the formula's margin)
  Eigen::Isometry3d X_WO0 = Eigen::Isometry3d::Identity(), X_WG0;
  double width = 0.04;
  std::unique_ptr<ClearanceChecker> checker;
  std::unique_ptr<PreparedGripper> gripper;
  std::shared_ptr<const GridSdf> grid;
  std::shared_ptr<const CubicGridSdf> cubic;

  /// The hand formula at θ (slide only: θ = [x]; with rotation: θ = [φ, x]).
  double ExactClearance(const Eigen::VectorXd& theta) const {
    const double phi = has_rotation ? theta[0] : 0.0, x = has_rotation ? theta[1] : theta[0];
    const double a = 0.015 * std::abs(std::cos(phi)) + 0.06 * std::abs(std::sin(phi));
    return std::min(x - a - gap_left, gap_right - x - a);
  }

  PlacementProblem Problem(PlacementProblemOptions options = {}) const {
    return PlacementProblem(set, X_WO0, X_WG0, *checker, *gripper, cubic, std::move(options));
  }
};

/// The gap centred at 0.05 m with the given width; the slide x ∈ [−0.1, 0.1] (step 0.02, so
/// the samples 0.04 and 0.06 straddle a narrow feasible interval), optionally after a rotation
/// φ ∈ [−0.3, 0.3] about the vertical axis through the origin.
inline std::unique_ptr<ReferenceProblem> MakeSlotProblem(
    const std::string& name, double gap_width, bool with_rotation,
    ClearanceMode mode = ClearanceMode::kConservative) {
  auto p = std::make_unique<ReferenceProblem>();
  p->name = name;
  p->gap_left = 0.05 - gap_width / 2;
  p->gap_right = 0.05 + gap_width / 2;
  p->has_rotation = with_rotation;
  p->X_WG0 = Eigen::Isometry3d::Identity();
  p->X_WG0.linear() << -1, 0, 0, 0, 1, 0, 0, 0, -1;  // x_G = −x_W, y_G = y_W, z_G = −z_W
  const double wall = 0.5;
  std::vector<EnvironmentPart> parts = {BoxPart("left_wall", Eigen::Vector3d(wall, 0.4, 0.3),
                                                Translation(p->gap_left - wall / 2, 0, 0.05)),
                                        BoxPart("right_wall", Eigen::Vector3d(wall, 0.4, 0.3),
                                                Translation(p->gap_right + wall / 2, 0, 0.05))};
  const Environment environment(parts);
  const GripperModel model(GripperGeometry{}, 0.004);
  p->grid = GridSdf::Build(
      environment.field(),
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.2, -0.1, -0.06), Eigen::Vector3d(0.25, 0.1, 0.1)),
      0.002);
  p->cubic = std::make_shared<CubicGridSdf>(p->grid);
  p->checker = std::make_unique<ClearanceChecker>(p->grid, environment.representative_points(),
                                                  model, mode, p->d_safe);
  p->gripper = std::make_unique<PreparedGripper>(p->checker->Prepare(p->width));
  PlacingFactor slide;
  slide.kind = PlacingFactor::Kind::kLinear;
  slide.axis = Eigen::Vector3d::UnitX();
  slide.lower = -0.1, slide.upper = 0.1, slide.step = 0.02;
  std::vector<PlacingFactor> factors = {slide};
  if (with_rotation) {
    PlacingFactor turn;
    turn.kind = PlacingFactor::Kind::kRotation;
    turn.axis = Eigen::Vector3d::UnitZ();
    turn.lower = -0.3, turn.upper = 0.3, turn.step = 0.1;
    factors.insert(factors.begin(), turn);
  }
  p->set = PlacingSet::Parametrised(Eigen::Isometry3d::Identity(), factors);
  // Conservative mode shrinks the exact interval by r_c + (√3/2)h on each side.
  const double shrink = mode == ClearanceMode::kConservative
                            ? p->checker->covering_radius() + p->grid->InterpolationErrorBound()
                            : 0.0;
  p->feasible = gap_width / 2 - 0.015 - p->d_safe - shrink > 0.001;
  return p;
}

}  // namespace placegrasp::test
