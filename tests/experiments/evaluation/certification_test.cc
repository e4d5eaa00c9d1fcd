// Certification of conservative mode (README "Guarantees"): over random grasp poses g0 and
// placement poses g_f = x_f · x0⁻¹ · g0 on every default scene (the built-in task and the three
// paper tasks) and on the real-mesh config, the filter's own checker (grid, bounds and all)
// never calls a pose clear that FCL's exact distance puts closer than d_safe. At least 100,000
// poses without the shared data; the tightest margin seen is printed and recorded.
#include <gtest/gtest.h>

#include <random>

#include "core/filter/filter_run.h"
#include "core/geometry/pose.h"
#include "core/placement/exact_clearance.h"
#include "core/scene/grasp_proposals.h"
#include "experiments/fixtures/default_tasks.h"
#include "experiments/fixtures/task_scenarios.h"
#include "test_utilities/scene_builders.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

constexpr int kPosesPerScene = 25000;

struct Certificate {
  long poses = 0, clear = 0, violations = 0;
  double tightest_margin = 1e9;  ///< min over clear poses of exact distance − d_safe
};

// A small random rigid motion about the gripper's own frame: the candidates' neighbourhood,
// where clearance decisions are close.
Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& X, std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  const Eigen::Vector3d w(n(rng), n(rng), n(rng)), t(n(rng), n(rng), n(rng));
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(0.15 * w.norm(), w.normalized()).toRotationMatrix();
  motion.translation() = 0.015 * t;
  return X * motion;
}

Certificate Certify(const Scene& scene, unsigned seed) {
  const std::vector<Grasp> grasps = CandidateGrasps(scene);
  EXPECT_FALSE(grasps.empty());
  const FilterRun run = PrepareFilter(scene, grasps, FilterSettings{});
  const ClearanceChecker& checker = *run.checker;
  EXPECT_EQ(checker.mode(), ClearanceMode::kConservative);
  const ExactClearance exact(scene.environment);
  const Eigen::Isometry3d X_O0W = scene.object.X_WO0.inverse();
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> grasp(0, grasps.size() - 1);
  std::uniform_int_distribution<size_t> placement(0, run.placements.size() - 1);
  std::uniform_real_distribution<double> u(0, 1);
  Certificate c;
  for (int i = 0; i < kPosesPerScene; ++i) {
    const Grasp& g = grasps[grasp(rng)];
    // Half at pick time, half at a placement: a sampled one, or one anywhere in the set.
    Eigen::Isometry3d X_WG = g.X_WG;
    if (i % 2 == 1) {
      Eigen::Isometry3d X_WOf = run.placements[placement(rng)].X_WOf;
      if (scene.placing_set.parametrised() && i % 4 == 3) {
        const Eigen::VectorXd lo = scene.placing_set.LowerBounds();
        const Eigen::VectorXd hi = scene.placing_set.UpperBounds();
        Eigen::VectorXd theta(lo.size());
        for (int k = 0; k < theta.size(); ++k) theta[k] = lo[k] + u(rng) * (hi[k] - lo[k]);
        X_WOf = scene.placing_set.Pose(theta);
      }
      X_WG = X_WOf * X_O0W * g.X_WG;
    }
    if (i % 3 != 0) X_WG = Perturbed(X_WG, rng);
    const PreparedGripper prepared = checker.Prepare(g.width);
    ++c.poses;
    if (!checker.IsClear(prepared, X_WG)) continue;
    ++c.clear;
    const double truth = exact.Distance(checker.gripper(), g.width, X_WG);
    c.tightest_margin = std::min(c.tightest_margin, truth - checker.d_safe());
    if (truth < checker.d_safe()) {
      ++c.violations;
      ADD_FAILURE() << "conservative clear but FCL distance " << truth << " < d_safe "
                    << checker.d_safe() << " at width " << g.width
                    << ", X_WG = " << FormatPose(X_WG);
    }
  }
  return c;
}

void Report(const std::string& name, const Certificate& c) {
  std::printf("%-34s %6ld poses, %6ld clear, %ld violations, tightest margin %.6f m\n",
              name.c_str(), c.poses, c.clear, c.violations, c.tightest_margin);
  ::testing::Test::RecordProperty(name + "_tightest_margin_m", std::to_string(c.tightest_margin));
  EXPECT_EQ(c.violations, 0) << name;
  // A certificate over poses that are all blocked, or all free, would say nothing.
  EXPECT_GT(c.clear, c.poses / 10) << name;
  EXPECT_LT(c.clear, c.poses) << name;
}

TEST(Certification, ConservativeModeOnTheDefaultScenes) {
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const std::string& task : DefaultTaskNames()) scenes.emplace_back(task, DefaultTask(task));
  for (const std::string& task : PaperTaskNames()) {
    scenes.emplace_back("paper " + task, MakeTaskScenario(task, 0, 1).scene);
  }
  Certificate all;
  unsigned seed = 100;
  for (const auto& [name, scene] : scenes) {
    const Certificate c = Certify(scene, seed++);
    Report(name, c);
    all.poses += c.poses, all.clear += c.clear, all.violations += c.violations;
    all.tightest_margin = std::min(all.tightest_margin, c.tightest_margin);
  }
  Report("all default scenes", all);
  EXPECT_GE(all.poses, 100000);
}

TEST(Certification, ConservativeModeOnTheRealMeshConfig) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  const test::TemporaryDirectory dir;
  Scene scene = test::LoadRealMeshConfig(data, dir);
  scene.grasps.count = 60;
  Report("real-mesh config (YCB mug, NDF rack)", Certify(scene, 7));
}

}  // namespace
}  // namespace placegrasp
