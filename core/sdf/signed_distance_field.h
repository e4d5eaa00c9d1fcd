#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "core/sdf/grid_lattice.h"
#include "core/util/progress_bar.h"

namespace placegrasp {

/// A signed distance field in world coordinates: positive outside, negative inside (DESIGN §2),
/// 1-Lipschitz. Where a field is exact only outside (unions), it says so; the conservative bound
/// of clearance.h needs only that the value is exact wherever it is ≥ 0.
class SignedDistanceField {
 public:
  virtual ~SignedDistanceField() = default;

  virtual double Distance(const Eigen::Vector3d& p) const = 0;

  /// Distance and its gradient, a unit outward normal where the field is differentiable. At
  /// non-differentiable points each implementation documents which one-sided gradient it returns.
  virtual double DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const = 0;

  /// A box containing the body (the set where the distance is ≤ 0).
  virtual Eigen::AlignedBox3d Bounds() const = 0;

  /// How much Distance(p) may exceed the true distance at p (0 for exact fields). The
  /// conservative clearance of clearance.h subtracts it.
  virtual double ErrorBound(const Eigen::Vector3d& /*p*/) const { return 0.0; }

  /// An upper bound of ErrorBound(p) over all p (0 for exact fields). Grids sampled from this
  /// field add it to their own interpolation bound.
  virtual double MaxErrorBound() const { return 0.0; }

  /// Distance(p) − ErrorBound(p), a lower bound of the true distance, in one call (the
  /// conservative checker's hot loop asks for nothing else).
  virtual double LowerBound(const Eigen::Vector3d& p) const { return Distance(p) - ErrorBound(p); }

  /// Whether Distance(p) never falls below the true signed distance: exact fields, and unions
  /// of them (exact outside, above the truth inside overlaps). Fields built from sensor data
  /// are not; nor is a mesh that is not closed, whose sign may be wrong.
  virtual bool DistanceIsUpperBound() const { return false; }
  /// An upper bound of the true signed distance at p, or +∞ where the field knows none. Only a
  /// certified rejection needs it (cell_bound.h, K4).
  virtual double UpperBound(const Eigen::Vector3d& p) const {
    return DistanceIsUpperBound() ? Distance(p) : std::numeric_limits<double>::infinity();
  }

  /// Values at every lattice node that never exceed the field (floats rounded toward −∞): exact
  /// at nodes within `band` of the surface (|f| ≤ band), Lipschitz lower bounds f(c) − |n − c|
  /// from a block centre c elsewhere. Exact values far from the surface buy nothing for
  /// clearance decisions, while the lower bounds keep grid_sdf.h's bound G valid and cut the
  /// build to the cost of the surface's neighbourhood. Runs in parallel over 8³-node blocks;
  /// `progress` (optional) hears the nodes done.
  virtual void SampleLattice(const GridLattice& lattice, double band, std::vector<float>* values,
                             const ProgressCallback& progress = {}) const;
};

/// Largest float not above `value`: grids store lower bounds of the field, never upper bounds.
float FloatBelow(double value);

}  // namespace placegrasp
