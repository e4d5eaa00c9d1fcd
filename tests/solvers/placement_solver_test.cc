#include "solvers/placement_solver.h"

#include <gtest/gtest.h>

#include "solvers/placement_methods.h"
#include "solvers/unavailable_solver.h"
#include "test_utilities/reference_problems.h"

namespace placegrasp {
namespace {

// A backend that ends at a given θ with a given claim.
class Fixed final : public PlacementSolver {
 public:
  Fixed(Eigen::VectorXd theta, SearchStatus claim) : theta_(std::move(theta)), claim_(claim) {}
  std::string name() const override { return "fixed"; }

 protected:
  SolverResult Search(const PlacementProblem&, const Eigen::VectorXd&) const override {
    SolverResult r;
    r.status = claim_;
    r.theta = theta_;
    return r;
  }

 private:
  Eigen::VectorXd theta_;
  SearchStatus claim_;
};

Fixed Overconfident(double theta) {
  return Fixed(Eigen::VectorXd::Constant(1, theta), SearchStatus::kFeasible);
}

TEST(PlacementSolver, AClaimThatFailsVerificationIsRejected) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, false);
  const PlacementProblem problem = reference->Problem();
  const SolverResult wrong = Overconfident(0.0).Solve(problem);
  EXPECT_EQ(wrong.status, SearchStatus::kRejectedByVerification);
  EXPECT_FALSE(wrong.feasible());
  EXPECT_NE(wrong.message.find("the verifying check refuses it: g_f is not clear"),
            std::string::npos);
  EXPECT_LT(wrong.clearance, 0.0);
  const SolverResult right = Overconfident(0.05).Solve(problem);
  EXPECT_TRUE(right.feasible()) << right.message;
  EXPECT_GE(right.clearance, reference->d_safe);
  // A claim outside the ranges is rejected too.
  EXPECT_FALSE(Overconfident(0.5).Solve(problem).feasible());
}

// The check decides both ways: a point the backend gave up on but the check accepts is feasible.
TEST(PlacementSolver, APointTheCheckAcceptsIsFeasibleWhateverTheBackendClaimed) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, false);
  const PlacementProblem problem = reference->Problem();
  const SolverResult r =
      Fixed(Eigen::VectorXd::Constant(1, 0.05), SearchStatus::kInfeasible).Solve(problem);
  EXPECT_TRUE(r.feasible()) << r.message;
  EXPECT_FALSE(Fixed(Eigen::VectorXd::Constant(1, 0.0), SearchStatus::kInfeasible)
                   .Solve(problem)
                   .feasible());
}

TEST(PlacementSolver, AnUnbuiltBackendSaysWhatToInstall) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, false);
  const PlacementProblem problem = reference->Problem();
  const UnavailableSolver missing("ipopt", "coinor-libipopt-dev");
  EXPECT_FALSE(missing.available());
  const SolverResult r = missing.Solve(problem);
  EXPECT_EQ(r.status, SearchStatus::kFailed);
  EXPECT_EQ(r.message,
            "method 'ipopt' was not built: install coinor-libipopt-dev and rebuild placegrasp");
}

TEST(PlacementSolver, RegistryNamesEveryMethodAndRejectsUnknownOnes) {
  const auto names = PlacementMethodNames();
  EXPECT_EQ(names.size(), 11u);
  for (const std::string& name : names) {
    if (KindOf(name) == MethodKind::kContinuous) {
      EXPECT_EQ(MakePlacementSolver(name)->name(), name);
    }
  }
  try {
    MakePlacementSolver("gradient-descent");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "method 'gradient-descent' is unknown; the methods are: discrete, bnb, ipopt, "
              "nlopt-slsqp, nlopt-mma, nlopt-ccsaq, nlopt-cobyla, nlopt-auglag, nlopt-direct, "
              "ceres, hybrid");
  }
}

TEST(SolverOptions, ValidateNamesTheField) {
  SolverOptions o;
  o.max_iterations = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.tolerance = -1;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.discrete_steps = {0.01, 0.0};
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.local = "hybrid";
  EXPECT_THROW(MakePlacementSolver("hybrid", o), std::invalid_argument);
}

TEST(PlacementSolver, AStartOfTheWrongSizeIsAnError) {
  const auto reference = test::MakeSlotProblem("slot", 0.06, false);
  const PlacementProblem problem = reference->Problem();
  EXPECT_THROW((void)MakePlacementSolver("hybrid")->Solve(problem, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
