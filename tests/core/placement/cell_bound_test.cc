#include "core/placement/cell_bound.h"

#include <gtest/gtest.h>

#include <random>

#include "core/filter/filter_run.h"
#include "core/placement/exact_clearance.h"
#include "core/scene/grasp_proposals.h"
#include "experiments/fixtures/default_tasks.h"

namespace placegrasp {
namespace {

// Every θ of the cell on a grid of `per_axis` values per factor, corners included.
std::vector<Eigen::VectorXd> DenseThetas(const ParameterCell& cell, int per_axis) {
  std::vector<Eigen::VectorXd> thetas;
  const int k = static_cast<int>(cell.centre.size());
  long total = 1;
  for (int i = 0; i < k; ++i) total *= per_axis;
  for (long n = 0; n < total; ++n) {
    Eigen::VectorXd theta = cell.centre;
    long rest = n;
    for (int i = 0; i < k; ++i, rest /= per_axis) {
      const double u = -1.0 + 2.0 * double(rest % per_axis) / (per_axis - 1);
      theta[i] += u * cell.half[i];
    }
    thetas.push_back(theta);
  }
  return thetas;
}

ParameterCell RandomCell(const PlacingSet& set, std::mt19937& rng, double shrink) {
  const ParameterCell whole = ParameterCell::Whole(set);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ParameterCell cell = whole;
  for (int i = 0; i < set.dimension(); ++i) {
    cell.half[i] = shrink * unit(rng) * whole.half[i];
    const double room = whole.half[i] - cell.half[i];
    cell.centre[i] = whole.centre[i] + (2 * unit(rng) - 1) * room;
  }
  return cell;
}

// Calls visit(grasp, its prepared gripper, x0⁻¹·g0, a random cell's reach) for `cells` random
// cells, five per grasp, every `stride`-th grasp of the run.
template <class Visit>
int ForRandomCells(const Scene& scene, const FilterRun& run, unsigned seed, size_t stride,
                   int cells, const Visit& visit) {
  std::mt19937 rng(seed);
  int done = 0;
  for (size_t g = 0; g < run.grasps.size() && done < cells; g += stride) {
    const Grasp& grasp = run.grasps[g];
    const PreparedGripper prepared = run.checker->Prepare(grasp.width);
    const Eigen::Isometry3d X_OG = scene.object.X_WO0.inverse() * grasp.X_WG;
    for (int c = 0; c < 5; ++c, ++done) {
      const ParameterCell cell = RandomCell(scene.placing_set, rng, 0.3);
      visit(grasp, prepared, X_OG, cell, CellReach(scene.placing_set, cell));
    }
  }
  return done;
}

// (K1): no point of the object moves farther than its reach over the cell, nor does any point
// within r of it move farther than R(q, r). Three factors with different axes, so the
// telescoping runs through a rotation that moves the next one's points.
TEST(CellReach, BoundsHowFarPointsMoveOverACell) {
  PlacingFactor slide, turn, tilt;
  slide.kind = PlacingFactor::Kind::kLinear, slide.axis = Eigen::Vector3d(1, 1, 0).normalized();
  slide.lower = -0.05, slide.upper = 0.05, slide.step = 0.01;
  turn.kind = PlacingFactor::Kind::kRotation, turn.axis = Eigen::Vector3d::UnitZ();
  turn.point = {0.1, 0.0, 0.2}, turn.lower = -1.0, turn.upper = 1.0, turn.step = 0.1;
  tilt.kind = PlacingFactor::Kind::kRotation, tilt.axis = Eigen::Vector3d(0, 1, 1).normalized();
  tilt.point = {0.0, 0.2, 0.1}, tilt.lower = -0.5, tilt.upper = 0.5, tilt.step = 0.1;
  Eigen::Isometry3d nominal = Eigen::Isometry3d::Identity();
  nominal.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  nominal.translation() = Eigen::Vector3d(0.3, -0.1, 0.25);
  const PlacingSet set = PlacingSet::Parametrised(nominal, {turn, slide, tilt});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-0.15, 0.15);
  double tightest = 0;
  for (int c = 0; c < 200; ++c) {
    const ParameterCell cell = RandomCell(set, rng, 0.5);
    const CellReach reach(set, cell);
    const Eigen::Vector3d q_O(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d offset =
        0.02 * Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)).normalized();
    const Eigen::Vector3d q_c = reach.centre_pose() * q_O;
    const double R = reach.Reach(q_c, 0), R_near = reach.Reach(q_c, 0.02);
    double moved = 0, moved_near = 0;
    for (const Eigen::VectorXd& theta : DenseThetas(cell, 7)) {
      const Eigen::Isometry3d X = set.Pose(theta);
      moved = std::max(moved, (X * q_O - q_c).norm());
      moved_near =
          std::max(moved_near, (X * (q_O + offset) - reach.centre_pose() * (q_O + offset)).norm());
    }
    EXPECT_LE(moved, R + 1e-12) << "cell " << c;
    EXPECT_LE(moved_near, R_near + 1e-12) << "cell " << c;
    // The point 2 cm away has a reach of at least the minimum reach within 2 cm of q.
    const double R_offset = reach.Reach(reach.centre_pose() * (q_O + offset), 0);
    EXPECT_LE(reach.MinimumReach(q_c, 0.02), R_offset + 1e-12) << "cell " << c;
    EXPECT_LE(reach.MinimumReach(q_c, 0.02), R + 1e-12) << "cell " << c;
    EXPECT_DOUBLE_EQ(reach.MinimumReach(q_c, 1.0), cell.half[1]);  // the slide's, at any radius
    if (R > 0) tightest = std::max(tightest, moved / R);
  }
  EXPECT_GT(tightest, 0.5);  // the reach is of the right size, not merely safe
}

// (K2), (K3) on the built-in hanging task: wherever the cell bound certifies, the exact (FCL)
// clearance of the gripper at every densely sampled θ of the cell is at least the bound, and
// the bound never exceeds the checker's clearance at the centre.
TEST(CellClearanceLowerBound, HoldsAgainstExactClearanceOverDenseCells) {
  const Scene scene = MugHangingTask();
  const FilterRun run = PrepareFilter(scene, CandidateGrasps(scene), {});
  const ExactClearance exact(scene.environment);
  const GripperModel& gripper = run.checker->gripper();
  int certified = 0;
  const int cells = ForRandomCells(
      scene, run, 11, 7, 150,
      [&](const Grasp& grasp, const PreparedGripper& prepared, const Eigen::Isometry3d& X_OG,
          const ParameterCell& cell, const CellReach& reach) {
        const double bound = CellClearanceLowerBound(*run.checker, prepared, reach, X_OG);
        if (!std::isfinite(bound)) return;
        ++certified;
        EXPECT_LE(bound, run.checker->Clearance(prepared, reach.centre_pose() * X_OG) + 1e-12);
        for (const Eigen::VectorXd& theta : DenseThetas(cell, 5)) {
          const Eigen::Isometry3d X_WG = scene.placing_set.Pose(theta) * X_OG;
          EXPECT_GE(exact.Distance(gripper, grasp.width, X_WG), bound - 1e-9)
              << "grasp " << grasp.id << " at θ = " << theta.transpose();
        }
      });
  EXPECT_GT(certified, 20) << "of " << cells << " cells";
}

// (K4) on the built-in task, over the grid and over the exact field: no densely sampled θ of a
// rejected cell has FCL's exact clearance d_safe, and rejections happen.
TEST(CellCannotClear, RejectedCellsHoldNoClearPose) {
  const Scene scene = MugHangingTask();
  const FilterRun run = PrepareFilter(scene, CandidateGrasps(scene), {});
  const ExactClearance exact(scene.environment);
  const GripperModel& gripper = run.checker->gripper();
  ASSERT_TRUE(run.grid && run.exact_field);
  for (const SignedDistanceField* field :
       {static_cast<const SignedDistanceField*>(run.grid.get()), run.exact_field.get()}) {
    int rejected = 0;
    const int cells = ForRandomCells(
        scene, run, 13, 3, 300,
        [&](const Grasp& grasp, const PreparedGripper& prepared, const Eigen::Isometry3d& X_OG,
            const ParameterCell& cell, const CellReach& reach) {
          if (!CellCannotClear(*field, prepared, reach, X_OG, scene.d_safe)) return;
          ++rejected;
          for (const Eigen::VectorXd& theta : DenseThetas(cell, 5)) {
            const Eigen::Isometry3d X_WG = scene.placing_set.Pose(theta) * X_OG;
            EXPECT_LT(exact.Distance(gripper, grasp.width, X_WG), scene.d_safe)
                << "grasp " << grasp.id << " at θ = " << theta.transpose();
          }
        });
    EXPECT_GT(rejected, 20) << "of " << cells << " cells";
  }
}

// A cell of zero size bounds no more than the checker at its one pose; a larger cell, less.
TEST(CellClearanceLowerBound, ShrinksWithTheCell) {
  const Scene scene = MugHangingTask();
  const FilterRun run = PrepareFilter(scene, CandidateGrasps(scene), {});
  int compared = 0;
  for (const Grasp& grasp : run.grasps) {
    const PreparedGripper prepared = run.checker->Prepare(grasp.width);
    const Eigen::Isometry3d X_OG = scene.object.X_WO0.inverse() * grasp.X_WG;
    ParameterCell cell = ParameterCell::Whole(scene.placing_set);
    cell.half.setZero();
    const CellReach point(scene.placing_set, cell);
    const double at_point = CellClearanceLowerBound(*run.checker, prepared, point, X_OG);
    if (!std::isfinite(at_point)) continue;
    EXPECT_LE(at_point, run.checker->Clearance(prepared, point.centre_pose() * X_OG) + 1e-12);
    cell.half = 0.1 * ParameterCell::Whole(scene.placing_set).half;
    const double wider =
        CellClearanceLowerBound(*run.checker, prepared, CellReach(scene.placing_set, cell), X_OG);
    EXPECT_LT(wider, at_point);
    if (++compared == 20) break;
  }
  EXPECT_EQ(compared, 20);
}

}  // namespace
}  // namespace placegrasp
