#include "core/filter/filter_grasps.h"

#include <gtest/gtest.h>

#include "core/placement/discrete_search.h"
#include "core/sdf/environment.h"
#include "core/sdf/grid_sdf.h"
#include "test_utilities/scene_builders.h"

namespace placegrasp {
namespace {

using test::BoxPart;
using test::Translation;

// A hand-made task with answers worked out by hand. The object sits at the origin; placements
// translate it by θ ∈ [−0.2, 0.2] along x onto the line y = 0.3, z = 0.5 (nominal N). The
// generic gripper at width 0.04: fingers 0.02 wide (x), 0.01 thick (y), inner faces at
// y = ±0.02; palm 0.03 wide (x) behind z = −0.025.
//  A: g0 at the origin; at every placement its left finger (y ∈ [0.32, 0.33] after placing)
//     encloses the bar along x at y = 0.325  → no_feasible_placement.
//  B: g0 at y = −0.2; placed at y = 0.1, far from everything        → feasible everywhere.
//  C: g0 at x = 0.5, where a block fills the palm at pick time       → pick_collision.
//  D: g0 at y = −0.1; placed at y = 0.2, where a blocker spans x ≤ 0.0525 across the fingers.
//     The finger's x-extent is θ ± 0.01, so the exact clearance is θ − 0.0625 (until the palm's
//     corner, 0.063 below and 0.023 beside the bar, is nearer) and it is feasible exactly for
//     θ ≥ 0.0675 (d_safe 0.005)            → feasible, witness θ ≥ 0.0675 (exists semantics:
//     not every placement works).
class HandMadeTask : public ::testing::Test {
 protected:
  void SetUp() override {
    parts_ = {BoxPart("bar", {2.0, 0.004, 0.004}, Translation(0, 0.325, 0.5)),
              BoxPart("pick_block", {0.05, 0.05, 0.02}, Translation(0.5, 0, -0.045)),
              BoxPart("blocker", {0.2525, 0.06, 0.02}, Translation(-0.07375, 0.2, 0.5))};
    PlacingFactor slide;
    slide.kind = PlacingFactor::Kind::kLinear;
    slide.axis = Eigen::Vector3d::UnitX();
    slide.lower = -0.2, slide.upper = 0.2, slide.step = 0.005;
    placements_ = PlacingSet::Parametrised(Translation(0, 0.3, 0.5), {slide}).Sample();
    const double qualities[] = {0.9, 0.5, 0.95, 0.7};
    const Eigen::Isometry3d poses[] = {Translation(0, 0, 0), Translation(0, -0.2, 0),
                                       Translation(0.5, 0, 0), Translation(0, -0.1, 0)};
    for (int i = 0; i < 4; ++i) {
      Grasp g;
      g.id = i, g.X_WG = poses[i], g.width = 0.04, g.quality = qualities[i];
      grasps_.push_back(g);
    }
  }

  FilterResult Run(ClearanceMode mode, bool use_grid, bool all_placements) {
    const Environment environment(parts_);
    std::shared_ptr<const SignedDistanceField> field = environment.field();
    if (use_grid) {
      field = GridSdf::Build(
          field,
          Eigen::AlignedBox3d(Eigen::Vector3d(-0.4, -0.35, -0.2), Eigen::Vector3d(0.7, 0.45, 0.65)),
          0.002);
    }
    checker_ =
        std::make_unique<ClearanceChecker>(field, environment.representative_points(),
                                           GripperModel(GripperGeometry{}, 0.004), mode, 0.005);
    return FilterGrasps(grasps_, Eigen::Isometry3d::Identity(), *checker_,
                        DiscreteSearch(placements_, all_placements));
  }

  std::vector<EnvironmentPart> parts_;
  std::vector<Placement> placements_;
  std::vector<Grasp> grasps_;
  std::unique_ptr<ClearanceChecker> checker_;
};

TEST_F(HandMadeTask, KnownVerdictsInEveryModeAndField) {
  for (ClearanceMode mode : {ClearanceMode::kConservative, ClearanceMode::kNominal}) {
    for (bool grid : {false, true}) {
      const FilterResult r = Run(mode, grid, false);
      SCOPED_TRACE(std::string(ToString(mode)) + (grid ? " grid" : " exact"));
      EXPECT_EQ(r.decisions[0].verdict, GraspVerdict::kNoFeasiblePlacement);
      EXPECT_EQ(r.decisions[0].search.placements_checked, static_cast<long>(placements_.size()));
      EXPECT_EQ(r.decisions[1].verdict, GraspVerdict::kOk);
      EXPECT_EQ(r.decisions[1].search.placements_checked, 1);  // exists: the first placement works
      EXPECT_EQ(r.decisions[2].verdict, GraspVerdict::kPickCollision);
      EXPECT_LT(r.decisions[2].pick_clearance, 0.005);
      ASSERT_EQ(r.decisions[3].verdict, GraspVerdict::kOk);
      const Witness& w = *r.decisions[3].witness();
      EXPECT_GE(w.theta[0], 0.0675 - 1e-9);
      // Conservative slack is at most r_c + (√3/2)h ≈ 0.0046; one step more for sampling.
      EXPECT_LE(w.theta[0], 0.0675 + 0.0046 + 0.005 + 1e-9);
      EXPECT_TRUE(w.X_WGf.isApprox(w.X_WOf * grasps_[3].X_WG, 1e-12));  // Eq. 1b
      EXPECT_GE(w.place_clearance, 0.005);
      EXPECT_EQ(r.selected, 3);  // the best feasible: D (0.7) over B (0.5); C (0.95) failed
    }
  }
}

// Vanilla's check (Eq. 1c alone): A, whose placements all fail, still picks; C does not.
TEST_F(HandMadeTask, ThePickCheckAloneIgnoresThePlacements) {
  const FilterResult r = Run(ClearanceMode::kConservative, false, false);
  for (size_t i = 0; i < grasps_.size(); ++i) {
    const GraspDecision pick = DecidePick(grasps_[i], *checker_);
    EXPECT_EQ(pick.feasible(), i != 2) << i;
    EXPECT_FALSE(pick.searched);
    EXPECT_EQ(pick.pick_clearance, r.decisions[i].pick_clearance);
  }
  EXPECT_EQ(DecidePick(grasps_[2], *checker_).verdict, GraspVerdict::kPickCollision);
}

TEST_F(HandMadeTask, AllPlacementsCountsTheFeasibleInterval) {
  const FilterResult r = Run(ClearanceMode::kNominal, false, true);
  // Samples θ = −0.2 + 0.005 k; feasible for θ ≥ 0.0675 → k ≥ 54, of 81 samples: 27.
  EXPECT_EQ(r.decisions[3].search.feasible_placements, 27);
  EXPECT_EQ(r.decisions[1].search.feasible_placements, 81);
  EXPECT_EQ(r.decisions[0].search.feasible_placements, 0);
  // The witness is the placement with the most clearance: once the blocker is farther than the
  // bar, the palm's corner sets it, hypot(0.063, 0.023), the first placement to reach it.
  const double corner = std::hypot(0.063, 0.023);
  EXPECT_NEAR(r.decisions[3].witness()->place_clearance, corner, 1e-9);
  EXPECT_GE(r.decisions[3].witness()->theta[0], 0.0625 + corner - 1e-9);
}

TEST(FilterGrasps, NoGraspsAndNoFeasibleGraspSelectNothing) {
  const Environment environment({BoxPart("wall", {1, 1, 1}, Eigen::Isometry3d::Identity())});
  const ClearanceChecker checker(environment.field(), environment.representative_points(),
                                 GripperModel(GripperGeometry{}, 0.004),
                                 ClearanceMode::kConservative, 0.005);
  const std::vector<Placement> placements = {{Eigen::VectorXd(), Eigen::Isometry3d::Identity(), 0}};
  const DiscreteSearch search(placements);
  EXPECT_EQ(FilterGrasps({}, Eigen::Isometry3d::Identity(), checker, search).selected, -1);
  Grasp inside;
  inside.width = 0.04, inside.quality = 1.0;  // at the centre of the 1 m cube
  const auto r = FilterGrasps({inside}, Eigen::Isometry3d::Identity(), checker, search);
  EXPECT_EQ(r.selected, -1);
  EXPECT_EQ(r.decisions[0].verdict, GraspVerdict::kPickCollision);
  EXPECT_FALSE(r.decisions[0].searched);
}

// A search that cannot run concurrently is run grasp after grasp, and one that is not built
// stops the filter with what to install.
class CountingSearch final : public PlacementSearch {
 public:
  std::string name() const override { return "counting"; }
  bool thread_safe() const override { return false; }
  bool available() const override { return available_; }
  std::string unavailable_reason() const override { return "install counting"; }
  SearchOutcome Search(const PickedGrasp&) const override {
    ++running_;
    max_running_ = std::max(max_running_, running_);
    SearchOutcome out;
    out.status = SearchStatus::kInfeasible;
    --running_;
    ++calls_;
    return out;
  }
  bool available_ = true;
  mutable int running_ = 0, max_running_ = 0, calls_ = 0;
};

TEST(FilterGrasps, RunsASerialSearchOneGraspAtATimeAndRefusesAnUnbuiltOne) {
  const Environment environment({BoxPart("far", {0.1, 0.1, 0.1}, Translation(5, 5, 5))});
  const ClearanceChecker checker(environment.field(), environment.representative_points(),
                                 GripperModel(GripperGeometry{}, 0.004),
                                 ClearanceMode::kConservative, 0.005);
  std::vector<Grasp> grasps(20);
  for (Grasp& g : grasps) g.width = 0.04, g.quality = 0.5;
  CountingSearch search;
  const FilterResult r = FilterGrasps(grasps, Eigen::Isometry3d::Identity(), checker, search);
  EXPECT_EQ(search.calls_, 20);
  EXPECT_EQ(search.max_running_, 1);
  EXPECT_EQ(r.selected, -1);
  EXPECT_EQ(r.decisions[0].verdict, GraspVerdict::kNoFeasiblePlacement);
  search.available_ = false;
  EXPECT_THROW(FilterGrasps(grasps, Eigen::Isometry3d::Identity(), checker, search),
               std::invalid_argument);
}

TEST(SelectMaxQuality, TiesGoToTheLowerIndex) {
  std::vector<Grasp> grasps(3);
  grasps[0].quality = 0.4, grasps[1].quality = 0.8, grasps[2].quality = 0.8;
  std::vector<GraspDecision> decisions(3);
  for (auto& d : decisions) d.verdict = GraspVerdict::kOk;
  EXPECT_EQ(SelectMaxQuality(grasps, decisions), 1);
  decisions[1].verdict = GraspVerdict::kNoFeasiblePlacement;
  EXPECT_EQ(SelectMaxQuality(grasps, decisions), 2);
}

}  // namespace
}  // namespace placegrasp
