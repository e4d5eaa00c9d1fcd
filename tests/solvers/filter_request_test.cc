#include "solvers/filter_request.h"

#include <gtest/gtest.h>

#include "core/scene/grasp_proposals.h"
#include "core/util/invalid_field.h"
#include "experiments/fixtures/default_tasks.h"
#include "solvers/placement_methods.h"

namespace placegrasp {
namespace {

// The field an invalid request names, or "" when it is valid.
std::string FieldOf(const FilterRequest& request) {
  try {
    request.Validate();
  } catch (const InvalidField& e) {
    return e.field();
  }
  return "";
}

TEST(FilterRequest, NamesTheFieldThatIsWrong) {
  FilterRequest request;
  EXPECT_EQ(FieldOf(request), "");
  request.settings.d_safe = -0.01;
  EXPECT_EQ(FieldOf(request), "d_safe");
  request = {};
  request.method = "simplex";
  EXPECT_EQ(FieldOf(request), "method");
  request = {};
  request.method = "hybrid";
  request.method_settings.all_placements = true;
  EXPECT_EQ(FieldOf(request), "all_placements");
  request = {};
  request.method = "ipopt";
  request.method_settings.placement_order = PlacementOrder::kNominalOutward;
  EXPECT_EQ(FieldOf(request), "placement_order");
  request = {};
  request.method_settings.solver.local = "discrete";
  EXPECT_EQ(FieldOf(request), "local");
  request = {};
  request.method_settings.solver.max_seconds = 0;
  EXPECT_EQ(FieldOf(request), "max_seconds");
  request = {};
  request.method_settings.problem.buffer = -1;
  EXPECT_EQ(FieldOf(request), "buffer");
}

// A setting that the chosen method does not read is refused, not ignored, and one at its
// default is not a setting.
TEST(FilterRequest, RefusesASettingItsMethodDoesNotRead) {
  const auto problem = [](FilterRequest request) {
    try {
      request.Validate();
    } catch (const InvalidField& e) {
      return e.field() + " " + e.problem();
    }
    return std::string();
  };
  FilterRequest request;  // the discrete search
  request.method_settings.solver.max_seconds = 1;
  EXPECT_EQ(problem(request), "max_seconds applies to the continuous methods only");
  request.method = "ipopt";
  EXPECT_EQ(problem(request), "");
  request.method_settings.solver.starts = 5;
  EXPECT_EQ(problem(request), "starts applies to the hybrid method only");
  request.method = "hybrid";
  EXPECT_EQ(problem(request), "");
  request = {};
  request.method_settings.solver.local = "ceres";
  EXPECT_EQ(problem(request), "local applies to the hybrid and nlopt-direct methods only");
  request.method = "nlopt-direct";
  EXPECT_EQ(problem(request), "");
  request = {};
  request.method = "ipopt";
  request.method_settings.solver.discrete_steps = {0.01, 0.1};
  EXPECT_EQ(problem(request),
            "discrete_steps applies to the discrete search, bnb and the hybrid method only");
  request.method = "bnb";
  EXPECT_EQ(problem(request), "");
  request = {};
  request.method = "ceres";
  request.method_settings.problem.objective = PlacementObjective::kClosestToPreferred;
  EXPECT_EQ(problem(request), "objective applies to the continuous methods but ceres only");
  request.method = "ipopt";
  EXPECT_EQ(problem(request), "");
  request = {};
  request.method = "bnb";
  request.method_settings.field = SolverField::kExact;
  EXPECT_EQ(problem(request), "solver_field applies to the continuous methods only");
  request = {};
  request.method_settings.solver.starts = MethodSettings{}.solver.starts;
  request.method_settings.problem.buffer = MethodSettings{}.problem.buffer;
  EXPECT_EQ(problem(request), "");
}

// The hybrid checks its seeds as the discrete search checks placements, so it finds every grasp
// that the discrete search at the seeds' steps finds. Only for the two-pose check: with motion
// checks a continuous answer whose place leg is blocked is rejected, where the discrete search
// goes on to its next placement.
// The hybrid verifies its seeds as the discrete search decides placements (g_f, the motions and
// the object), so it is never worse at the seeds' steps: two-pose, and with every check on.
TEST(RunFilter, HybridIsNeverWorseThanTheDiscreteSearchAtItsSeedSteps) {
  const Scene scene = DefaultTask("mug-hanging");
  const std::vector<Grasp> grasps = CandidateGrasps(scene);
  for (const bool every_check : {false, true}) {
    FilterSettings settings;
    settings.motion = every_check ? MotionMode::kChecked : MotionMode::kNone;
    settings.object_clearance = every_check;
    FilterRequest hybrid;
    hybrid.method = "hybrid";
    hybrid.settings = settings;
    const FilterRun b = RunFilter(scene, grasps, hybrid);
    FilterRequest coarse;
    coarse.settings = settings;
    for (double s : b.steps) coarse.method_settings.solver.discrete_steps.push_back(2 * s);
    const FilterRun a = RunFilter(scene, grasps, coarse);
    EXPECT_EQ(a.method, "discrete");
    EXPECT_EQ(b.method, "hybrid");
    for (size_t i = 0; i < grasps.size(); ++i) {
      if (a.filter.decisions[i].feasible()) {
        EXPECT_TRUE(b.filter.decisions[i].feasible())
            << "grasp " << i << ", checks " << every_check;
      }
    }
  }
}

// MMA and CCSAQ, on one soft-minimum constraint instead of one per gripper sample, end within
// their iteration cap on the built-in task (the paper's two-pose check) and find nearly every
// grasp the discrete search finds; the time cap is 500 times what they need.
TEST(RunFilter, MmaAndCcsaqConvergeOnTheBuiltInTask) {
  const Scene scene = DefaultTask("mug-hanging");
  const std::vector<Grasp> all = CandidateGrasps(scene);
  const std::vector<Grasp> grasps(all.begin(), all.begin() + 30);
  FilterRequest discrete;
  discrete.settings.motion = MotionMode::kNone;
  const FilterRun reference = RunFilter(scene, grasps, discrete);
  for (const char* method : {"nlopt-mma", "nlopt-ccsaq"}) {
    FilterRequest request = discrete;
    request.method = method;
    request.method_settings.solver.max_seconds = 5;  // converged runs take ~10 ms
    const FilterRun run = RunFilter(scene, grasps, request);
    int found = 0, wanted = 0;
    for (size_t i = 0; i < grasps.size(); ++i) {
      const GraspDecision& d = run.filter.decisions[i];
      if (d.searched) {
        EXPECT_NE(d.search.status, SearchStatus::kLimitReached) << method << " " << i;
      }
      wanted += reference.filter.decisions[i].feasible();
      found += reference.filter.decisions[i].feasible() && d.feasible();
    }
    EXPECT_GE(found, 0.9 * wanted) << method;
  }
}

// The placement order changes which clear placement is the witness, never whether there is
// one: nominal-outward keeps every decision of the grid order, and its witness is never farther
// from the nominal (in units of each factor's range) than the grid order's, which is also clear.
// On the built-in task (every check on) the grid's witnesses start at the set's lower corner,
// so some move.
TEST(RunFilter, NominalOutwardKeepsTheDecisionsAndMovesTheWitnessTowardsTheNominal) {
  const Scene scene = DefaultTask("mug-hanging");
  const std::vector<Grasp> grasps = CandidateGrasps(scene);
  FilterRequest grid;
  grid.settings.motion = MotionMode::kChecked;
  grid.settings.object_clearance = true;
  FilterRequest outward = grid;
  outward.method_settings.placement_order = PlacementOrder::kNominalOutward;
  const FilterRun a = RunFilter(scene, grasps, grid), b = RunFilter(scene, grasps, outward);
  const Eigen::VectorXd width = scene.placing_set.UpperBounds() - scene.placing_set.LowerBounds();
  const auto from_nominal = [&](const Eigen::VectorXd& theta) {
    return theta.cwiseQuotient(width).norm();  // the built-in set's ranges contain θ = 0
  };
  int feasible = 0, closer = 0;
  for (size_t i = 0; i < grasps.size(); ++i) {
    const GraspDecision &da = a.filter.decisions[i], &db = b.filter.decisions[i];
    ASSERT_EQ(da.feasible(), db.feasible()) << "grasp " << i;
    if (!da.feasible()) continue;
    ++feasible;
    const double ra = from_nominal(da.witness()->theta), rb = from_nominal(db.witness()->theta);
    EXPECT_LE(rb, ra + 1e-9) << "grasp " << i;
    closer += rb < ra - 1e-9;
  }
  EXPECT_GT(feasible, 0);
  EXPECT_GT(closer, 0);
}

// A list of poses (a learned model's predictions) is searched by sampling only.
TEST(RunFilter, APoseListIsSearchedByTheDiscreteMethodOnly) {
  Scene scene = DefaultTask("mug-hanging");
  std::vector<Grasp> grasps = CandidateGrasps(scene);
  grasps.resize(5);
  scene.placing_set = PlacingSet::Discrete({scene.placing_set.Pose(Eigen::Vector2d::Zero())});
  const FilterRun run = RunFilter(scene, grasps, FilterRequest{});
  EXPECT_EQ(run.placements.size(), 1u);
  for (const GraspDecision& d : run.filter.decisions) {
    if (d.witness()) {
      EXPECT_EQ(d.witness()->placement_index, 0);
    }
  }
  FilterRequest ceres;
  ceres.method = "ceres";
  EXPECT_THROW(RunFilter(scene, grasps, ceres), std::invalid_argument);
}

TEST(PlacementMethods, EveryNameHasAKindAndUnknownOnesAreNamed) {
  for (const std::string& name : PlacementMethodNames()) {
    EXPECT_EQ(KindOf(name) == MethodKind::kSampling, name == kDiscreteMethod) << name;
  }
  EXPECT_EQ(PlacementMethodList(", ").rfind("discrete, bnb, ipopt", 0), 0u);
  try {
    KindOf("simplex");
    ADD_FAILURE() << "no error";
  } catch (const InvalidField& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("method 'simplex' is unknown; the methods are: discrete", 0),
        0u);
  }
  EXPECT_THROW(MakePlacementSolver(kDiscreteMethod), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
