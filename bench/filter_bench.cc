// The standard benchmark (issue 6): the default mug-hanging task with 1,000 grasp candidates and
// about 1,000 placements. The SDF filter is timed against FCL's exact distances over the same
// grasp × placement pairs, in the same run, and against the raw trilinear kernel on a grid block
// held in cache (the practical upper bound of a lookup). Prints a table and writes JSON.
#include <tbb/parallel_for.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/filter/filter_run.h"
#include "core/grasps/held_grasp.h"
#include "core/io/atomic_file.h"
#include "core/placement/branch_and_bound.h"
#include "core/placement/discrete_search.h"
#include "core/placement/exact_clearance.h"
#include "core/placement/grasp_motions.h"
#include "core/scene/grasp_proposals.h"
#include "core/sdf/cubic_grid_sdf.h"
#include "core/util/wall_clock.h"
#include "experiments/fixtures/default_tasks.h"
#include "experiments/fixtures/task_scenarios.h"
#include "solvers/filter_request.h"
#include "solvers/placement_methods.h"

namespace placegrasp {
namespace {

using Clock = std::chrono::steady_clock;

// Every grasp × placement pair at g_f (Eq. 1d), decided by one checker, each grasp's placements
// in order with one collision hint, as the discrete search decides them.
struct PairMap {
  std::vector<char> clear;  // grasp-major
  long queries = 0;
  double seconds = 0;
};

PairMap FullMap(const std::vector<Grasp>& grasps, const std::vector<Placement>& placements,
                const Eigen::Isometry3d& X_WO0, const ClearanceChecker& checker) {
  PairMap map;
  map.clear.assign(grasps.size() * placements.size(), 0);
  std::vector<long> queries(grasps.size(), 0);
  const auto start = Clock::now();
  tbb::parallel_for(size_t{0}, grasps.size(), [&](size_t g) {
    const PreparedGripper gripper = checker.Prepare(grasps[g].width);
    const HeldGrasp held(X_WO0, grasps[g].X_WG);
    CollisionHint hint;
    for (size_t p = 0; p < placements.size(); ++p) {
      map.clear[g * placements.size() + p] =
          checker.IsClear(gripper, held.GripperAt(placements[p].X_WOf), &queries[g], &hint);
    }
  });
  map.seconds = SecondsSince(start);
  map.queries = std::accumulate(queries.begin(), queries.end(), 0L);
  return map;
}

// The filter with and without its motion checks (core/placement/grasp_motions.h) on the same
// grasps and placements: the full map (every placement searched) and the first-feasible filter,
// and the share each motion removes (grasps for the approach and the lift, clear pairs for the
// place leg and the retreat).
nlohmann::json MotionFigures(const Scene& scene, const std::vector<Grasp>& grasps,
                             const FilterRun& run) {
  const MotionChecker motions(*run.checker, scene.motion);
  const auto timed = [&](bool all_placements, const MotionChecker* checks, FilterResult* result) {
    const DiscreteSearch search(run.placements, all_placements);
    const auto start = Clock::now();
    *result = FilterGrasps(grasps, scene.object.X_WO0, *run.checker, search, checks);
    return SecondsSince(start);
  };
  FilterResult map, map_motions, first, first_motions;
  const double map_s = timed(true, nullptr, &map);
  const double map_motions_s = timed(true, &motions, &map_motions);
  const double first_s = timed(false, nullptr, &first);
  const double first_motions_s = timed(false, &motions, &first_motions);
  const std::vector<long> counts = map_motions.VerdictCounts();
  const long approach = counts[static_cast<int>(GraspVerdict::kApproachCollision)];
  const long lift = counts[static_cast<int>(GraspVerdict::kLiftCollision)];
  const long feasible = counts[static_cast<int>(GraspVerdict::kOk)];
  long clear_pairs = 0, legs = 0, retreats = 0;
  for (const GraspDecision& d : map_motions.decisions) {
    if (!d.searched) continue;
    legs += d.search.blocked_legs;
    retreats += d.search.blocked_retreats;
    clear_pairs += d.search.feasible_placements + d.search.blocked_legs + d.search.blocked_retreats;
  }
  const long feasible_two_pose = map.VerdictCounts()[static_cast<int>(GraspVerdict::kOk)];
  const double pairs = static_cast<double>(grasps.size() * run.placements.size());
  const double n = static_cast<double>(grasps.size());
  return {{"full_map_s", map_s},
          {"full_map_with_motions_s", map_motions_s},
          {"full_map_ratio", map_motions_s / map_s},
          {"pairs_per_s", pairs / map_s},
          {"pairs_per_s_with_motions", pairs / map_motions_s},
          {"first_feasible_s", first_s},
          {"first_feasible_with_motions_s", first_motions_s},
          {"first_feasible_ratio", first_motions_s / first_s},
          {"feasible_grasps", feasible_two_pose},
          {"feasible_grasps_with_motions", feasible},
          {"grasps_blocked_on_approach", approach / n},
          {"grasps_blocked_on_lift", lift / n},
          {"clear_pairs", clear_pairs},
          {"clear_pairs_blocked_on_place_leg", legs / std::max(1.0, double(clear_pairs))},
          {"clear_pairs_blocked_on_retreat", retreats / std::max(1.0, double(clear_pairs))}};
}

// The object clearance (core/placement/object_clearance.h) on the same grasps and placements:
// its own grid, one verdict per placement (placements per second), and the first-feasible
// filter skipping the blocked placements against the filter without it.
nlohmann::json ObjectFigures(const Scene& scene, const std::vector<Grasp>& grasps,
                             FilterSettings settings, const FilterRun& run) {
  settings.object_clearance = true;
  const FilterRun with = PrepareFilter(scene, grasps, settings);
  auto start = Clock::now();
  const std::vector<ObjectClearance> verdicts = with.object->CheckAll(with.placements);
  const double check_s = SecondsSince(start);
  const auto first_feasible = [&](const FilterRun& r, std::vector<ObjectClearance> object) {
    const DiscreteSearch search(r.placements, false, std::move(object));
    const auto t = Clock::now();
    (void)FilterGrasps(grasps, scene.object.X_WO0, *r.checker, search);
    return SecondsSince(t);
  };
  const double without_s = first_feasible(run, {});
  const double with_s = first_feasible(with, verdicts);
  return {{"samples", with.object->samples_O().size()},
          {"covering_radius", with.object->sample_covering_radius()},
          {"grid_and_verdicts_s", with.object_seconds},
          {"check_all_placements_s", check_s},
          {"placements_per_s", static_cast<double>(with.placements.size()) / check_s},
          {"blocked_placements", ObjectClearanceChecker::CountBlocked(verdicts)},
          {"first_feasible_s", without_s},
          {"first_feasible_with_object_s", with_s},
          {"first_feasible_ratio", with_s / without_s}};
}

// Queries per second of a field at `points`, in parallel.
double QueriesPerSecond(const SignedDistanceField& field,
                        const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> sink(points.size());
  const auto start = Clock::now();
  tbb::parallel_for(size_t{0}, points.size(),
                    [&](size_t i) { sink[i] = field.Distance(points[i]); });
  const double seconds = SecondsSince(start);
  volatile double keep = std::accumulate(sink.begin(), sink.end(), 0.0);
  (void)keep;
  return points.size() / seconds;
}

// The raw trilinear kernel over a 32³ block of the grid's values (128 KB, held in cache), one
// thread per core: what a lookup costs when nothing else does.
double KernelLookupsPerSecond(const GridSdf& grid, long lookups_per_thread) {
  constexpr int kBlock = 32;
  const GridLattice& lattice = grid.lattice();
  std::vector<float> block(kBlock * kBlock * kBlock);
  for (int k = 0; k < kBlock; ++k) {
    for (int j = 0; j < kBlock; ++j) {
      for (int i = 0; i < kBlock; ++i) {
        block[i + kBlock * (j + kBlock * k)] = grid.values()[lattice.Index(
            std::min(i, lattice.dims.x() - 1), std::min(j, lattice.dims.y() - 1),
            std::min(k, lattice.dims.z() - 1))];
      }
    }
  }
  // Independent lookups at 64k random points (768 KB, streamed in order), as a gripper's samples
  // are independent of one another.
  constexpr int kPoints = 1 << 16;
  std::vector<Eigen::Vector3f> points(kPoints);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, kBlock - 1.001f);
  for (Eigen::Vector3f& q : points) q = Eigen::Vector3f(u(rng), u(rng), u(rng));
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const long rounds = std::max(1L, lookups_per_thread / kPoints);
  std::vector<double> sums(threads, 0);
  const auto start = Clock::now();
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      float sum = 0;
      for (long r = 0; r < rounds; ++r) {
        for (const Eigen::Vector3f& q : points) {
          const int i = static_cast<int>(q.x()), j = static_cast<int>(q.y()),
                    k = static_cast<int>(q.z());
          const float fx = q.x() - i, fy = q.y() - j, fz = q.z() - k;
          const float* c = &block[i + kBlock * (j + kBlock * k)];
          constexpr int dy = kBlock, dz = kBlock * kBlock;
          const float c00 = c[0] + fx * (c[1] - c[0]);
          const float c10 = c[dy] + fx * (c[dy + 1] - c[dy]);
          const float c01 = c[dz] + fx * (c[dz + 1] - c[dz]);
          const float c11 = c[dz + dy] + fx * (c[dz + dy + 1] - c[dz + dy]);
          const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
          sum += c0 + fz * (c1 - c0);
        }
      }
      sums[t] = sum;
    });
  }
  for (std::thread& t : pool) t.join();
  const double seconds = SecondsSince(start);
  volatile double keep = std::accumulate(sums.begin(), sums.end(), 0.0);
  (void)keep;
  return static_cast<double>(threads) * rounds * kPoints / seconds;
}

// One row of a scaling table: the conservative full map and the first-feasible filter of the
// first `grasp_count` grasps at the given steps, sample spacing and voxel.
nlohmann::json ScalingRow(Scene scene, const std::vector<Grasp>& all_grasps, size_t grasp_count,
                          double step_linear, double step_angle, double spacing, double voxel) {
  scene.sdf.sample_spacing = spacing;
  scene.sdf.voxel = voxel;
  const std::vector<Grasp> grasps(all_grasps.begin(),
                                  all_grasps.begin() + std::min(grasp_count, all_grasps.size()));
  FilterSettings settings;
  settings.step_linear = step_linear;
  settings.step_angle = step_angle;
  const FilterRun run = PrepareFilter(scene, grasps, settings);
  const PairMap map = FullMap(grasps, run.placements, scene.object.X_WO0, *run.checker);
  const DiscreteSearch search(run.placements);
  const auto start = Clock::now();
  (void)FilterGrasps(grasps, scene.object.X_WO0, *run.checker, search);
  const double first = SecondsSince(start);
  return {{"grasps", grasps.size()},
          {"placements", run.placements.size()},
          {"samples", run.checker->gripper().SurfaceSamples(0.04).size()},
          {"sample_spacing", spacing},
          {"voxel", voxel},
          {"sdf_build_s", run.grid_seconds},
          {"full_map_s", map.seconds},
          {"first_feasible_s", first},
          {"lookups_per_pair",
           static_cast<double>(map.queries) / (grasps.size() * run.placements.size())}};
}

// Per-grasp solve times of every built method on the first `count` grasps of the scene, at the
// run's steps and the CLI's solver defaults but a `max_seconds` cap. The solver filter runs in
// parallel over grasps (serially for backends that are not thread-safe); each grasp's time is
// the solver's own clock, so the figures are per grasp, not per wall second.
nlohmann::json SolverTimes(const Scene& scene, const FilterRun& run, size_t count,
                           double max_seconds) {
  const std::vector<Grasp> grasps(run.grasps.begin(),
                                  run.grasps.begin() + std::min(count, run.grasps.size()));
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string& method : PlacementMethodNames()) {
    MethodSettings settings;
    settings.solver.max_seconds = max_seconds;
    const auto search = MakePlacementSearch(method, scene, run, settings);
    if (!search->available()) {
      rows.push_back({{"method", method}, {"skipped", search->unavailable_reason()}});
      continue;
    }
    const auto start = Clock::now();
    const FilterResult result = FilterGrasps(grasps, scene.object.X_WO0, *run.checker, *search);
    const double wall = SecondsSince(start);
    std::vector<double> seconds;
    long feasible = 0;
    for (const GraspDecision& d : result.decisions) {
      if (!d.searched) continue;
      seconds.push_back(d.search.seconds);
      feasible += d.feasible();
    }
    std::sort(seconds.begin(), seconds.end());
    const auto quantile = [&](double q) {
      return seconds.empty() ? 0.0 : seconds[static_cast<size_t>(q * (seconds.size() - 1))];
    };
    rows.push_back({{"method", method},
                    {"grasps_searched", seconds.size()},
                    {"feasible", feasible},
                    {"median_s_per_grasp", quantile(0.5)},
                    {"p90_s_per_grasp", quantile(0.9)},
                    {"wall_s", wall}});
  }
  return rows;
}

// Branch and bound (issue 22) against the discrete search on one scene, with the paper's
// two-pose check: both first-feasible filters in the same run, the grasps it certifies
// infeasible for the continuous set or leaves undecided at the run's steps, and agreement with
// the discrete search at steps ten times finer (every grasp feasible there should be found;
// none certified infeasible may be feasible there).
nlohmann::json BranchAndBoundFigures(const Scene& scene, const std::vector<Grasp>& grasps,
                                     const FilterSettings& settings) {
  const FilterRun run = PrepareFilter(scene, grasps, settings);
  std::vector<double> finer_steps;
  for (const double step : run.steps) finer_steps.push_back(step / 10);
  const DiscreteSearch discrete(run.placements), finer(scene.placing_set.Sample(finer_steps));
  std::shared_ptr<const SignedDistanceField> upper = run.exact_field;
  if (run.grid) upper = run.grid;
  const BranchAndBoundSearch bnb(scene.placing_set, upper, run.steps);
  const auto timed = [&](const PlacementSearch& search, double* seconds) {
    const auto start = Clock::now();
    FilterResult result = FilterGrasps(grasps, scene.object.X_WO0, *run.checker, search);
    *seconds = SecondsSince(start);
    return result;
  };
  double discrete_s = 0, bnb_s = 0, finer_s = 0;
  const FilterResult by_discrete = timed(discrete, &discrete_s);
  const FilterResult by_bnb = timed(bnb, &bnb_s);
  const FilterResult by_finer = timed(finer, &finer_s);
  long searched = 0, discrete_feasible = 0, feasible = 0, certified = 0, undecided = 0,
       finer_feasible = 0, finer_found = 0, certified_feasible_finer = 0, discrete_missed = 0;
  for (size_t i = 0; i < grasps.size(); ++i) {
    const GraspDecision& d = by_bnb.decisions[i];
    if (!d.searched) continue;
    ++searched;
    const bool in_finer = by_finer.decisions[i].feasible();
    const bool is_certified = d.search.certificate == "infeasible_certified";
    discrete_feasible += by_discrete.decisions[i].feasible();
    discrete_missed += by_discrete.decisions[i].feasible() && !d.feasible();
    feasible += d.feasible();
    certified += is_certified;
    undecided += d.search.certificate == "undecided_below_resolution";
    finer_feasible += in_finer;
    finer_found += in_finer && d.feasible();
    certified_feasible_finer += in_finer && is_certified;
  }
  return {{"grasps", grasps.size()},
          {"placements", run.placements.size()},
          {"finer_placements", scene.placing_set.SampleCount(finer_steps)},
          {"grasps_searched", searched},
          {"discrete_feasible", discrete_feasible},
          {"bnb_feasible", feasible},
          {"bnb_certified_infeasible", certified},
          {"bnb_undecided", undecided},
          {"certified_fraction", searched ? static_cast<double>(certified) / searched : 0.0},
          {"undecided_fraction", searched ? static_cast<double>(undecided) / searched : 0.0},
          {"discrete_feasible_missed_by_bnb", discrete_missed},
          {"finer_feasible", finer_feasible},
          {"finer_feasible_found_by_bnb", finer_found},
          {"certified_but_feasible_in_finer", certified_feasible_finer},
          {"discrete_first_feasible_s", discrete_s},
          {"bnb_s", bnb_s},
          {"finer_discrete_s", finer_s},
          {"bnb_over_discrete", bnb_s / discrete_s}};
}

void PrintBranchAndBound(const std::string& scene, const nlohmann::json& r) {
  std::printf("%-22s %5d %6d %6d %6d %6d %7d %6d %4d %8.3f %8.3f %8.3f\n", scene.c_str(),
              r["grasps_searched"].get<int>(), r["discrete_feasible"].get<int>(),
              r["bnb_feasible"].get<int>(), r["bnb_certified_infeasible"].get<int>(),
              r["bnb_undecided"].get<int>(), r["finer_feasible"].get<int>(),
              r["finer_feasible_found_by_bnb"].get<int>(),
              r["certified_but_feasible_in_finer"].get<int>(),
              r["discrete_first_feasible_s"].get<double>(), r["bnb_s"].get<double>(),
              r["finer_discrete_s"].get<double>());
}

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

struct Arguments {
  int grasps = 1000;
  double step_linear = 0.002, step_angle = 0.025;  // 31 × 33 = 1,023 placements
  long fcl_pairs = 0;                              // 0: every pair
  std::string real_config = "experiments/configs/ycb_mug_ndf_rack.yaml";
  long real_fcl_pairs = 20000;  // FCL on the rack mesh is slower
  int solver_grasps = 40;
  double solver_max_seconds = 0.5;
  std::string out = "notebooks_data/bench/latest.json", commit = "unknown";
};

// The map figures of one scene: both full maps, the first-feasible filter, and FCL over the
// same pairs (all, or `fcl_pairs` evenly spread). `run` receives the conservative preparation.
nlohmann::json MapFigures(const Scene& scene, const std::vector<Grasp>& grasps,
                          FilterSettings settings, long fcl_pairs, FilterRun* run) {
  *run = PrepareFilter(scene, grasps, settings);
  const FilterSettings settings_conservative = settings;
  settings.mode = ClearanceMode::kNominal;
  const FilterRun nominal_run = PrepareFilter(scene, grasps, settings);
  const std::vector<Placement>& placements = run->placements;
  const size_t pairs = grasps.size() * placements.size();
  std::fprintf(stderr, "%zu grasps x %zu placements = %zu pairs; grid %.2f s\n", grasps.size(),
               placements.size(), pairs, run->grid_seconds);

  const PairMap conservative = FullMap(grasps, placements, scene.object.X_WO0, *run->checker);
  const PairMap nominal = FullMap(grasps, placements, scene.object.X_WO0, *nominal_run.checker);
  const nlohmann::json motion = MotionFigures(scene, grasps, *run);
  const nlohmann::json object = ObjectFigures(scene, grasps, settings_conservative, *run);
  const DiscreteSearch search(placements);
  auto start = Clock::now();
  (void)FilterGrasps(grasps, scene.object.X_WO0, *run->checker, search);
  const double first_feasible_seconds = SecondsSince(start);

  const size_t fcl_count = fcl_pairs > 0 ? std::min<size_t>(fcl_pairs, pairs) : pairs;
  const ExactClearance fcl(scene.environment);
  const GripperModel& gripper = run->checker->gripper();
  std::vector<double> exact(fcl_count);
  start = Clock::now();
  tbb::parallel_for(size_t{0}, fcl_count, [&](size_t n) {
    const size_t pair = n * pairs / fcl_count;
    const Grasp& g = grasps[pair / placements.size()];
    const Placement& p = placements[pair % placements.size()];
    exact[n] =
        fcl.Distance(gripper, g.width, GripperAtPlacement(p.X_WOf, scene.object.X_WO0, g.X_WG));
  });
  const double fcl_seconds = SecondsSince(start);
  long agree = 0, false_feasible = 0, fcl_clear = 0, nominal_false_feasible = 0;
  double tightest = std::numeric_limits<double>::infinity(), widest_disagreement = 0;
  for (size_t n = 0; n < fcl_count; ++n) {
    const size_t pair = n * pairs / fcl_count;
    const bool truth = exact[n] >= run->d_safe;
    fcl_clear += truth;
    if (static_cast<bool>(nominal.clear[pair]) == truth) {
      ++agree;
    } else {
      nominal_false_feasible += !truth;
      widest_disagreement = std::max(widest_disagreement, std::abs(exact[n] - run->d_safe));
    }
    if (conservative.clear[pair]) {
      false_feasible += !truth;
      tightest = std::min(tightest, exact[n] - run->d_safe);
    }
  }
  const double fcl_full_map_seconds = fcl_seconds * pairs / fcl_count;
  return {{"grasps", grasps.size()},
          {"placements", placements.size()},
          {"pairs", pairs},
          {"d_safe", run->d_safe},
          {"voxel", run->grid->lattice().voxel},
          {"sdf_build_s", run->grid_seconds},
          {"full_map_s", conservative.seconds},
          {"full_map_nominal_s", nominal.seconds},
          {"first_feasible_s", first_feasible_seconds},
          {"fcl_pairs_measured", fcl_count},
          {"fcl_full_map_s", fcl_full_map_seconds},
          {"speedup_vs_fcl", fcl_full_map_seconds / conservative.seconds},
          {"speedup_vs_fcl_nominal", fcl_full_map_seconds / nominal.seconds},
          {"agreement_nominal", static_cast<double>(agree) / fcl_count},
          {"nominal_false_feasible", nominal_false_feasible},
          {"nominal_false_infeasible", fcl_count - agree - nominal_false_feasible},
          {"widest_nominal_disagreement_m", widest_disagreement},
          {"false_feasible_conservative", false_feasible},
          {"tightest_conservative_margin_m", std::isfinite(tightest) ? tightest : -1.0},
          {"fcl_clear_fraction", static_cast<double>(fcl_clear) / fcl_count},
          {"conservative_clear_pairs",
           std::count(conservative.clear.begin(), conservative.clear.end(), 1)},
          {"nominal_clear_pairs", std::count(nominal.clear.begin(), nominal.clear.end(), 1)},
          {"pair_checks_per_s", pairs / conservative.seconds},
          {"sdf_lookups_per_pair", static_cast<double>(conservative.queries) / pairs},
          {"motion_checks", motion},
          {"object_clearance", object}};
}

void PrintMapFigures(const nlohmann::json& m) {
  std::printf("%-34s %d x %d = %d pairs\n", "grasps x placements", m["grasps"].get<int>(),
              m["placements"].get<int>(), m["pairs"].get<int>());
  std::printf("%-34s %.3f s\n", "sdf grid build", m["sdf_build_s"].get<double>());
  std::printf("%-34s %.3f s (nominal %.3f s)\n", "full map, conservative",
              m["full_map_s"].get<double>(), m["full_map_nominal_s"].get<double>());
  std::printf("%-34s %.3f s\n", "first-feasible filter", m["first_feasible_s"].get<double>());
  std::printf("%-34s %.1f s (%d pairs measured)\n", "FCL full map",
              m["fcl_full_map_s"].get<double>(), m["fcl_pairs_measured"].get<int>());
  std::printf("%-34s %.0fx (nominal %.0fx)\n", "speedup vs FCL", m["speedup_vs_fcl"].get<double>(),
              m["speedup_vs_fcl_nominal"].get<double>());
  std::printf("%-34s %.5f (%d false feasible, %d false infeasible, all within %.2f mm of d_safe)\n",
              "agreement nominal vs FCL", m["agreement_nominal"].get<double>(),
              m["nominal_false_feasible"].get<int>(), m["nominal_false_infeasible"].get<int>(),
              1e3 * m["widest_nominal_disagreement_m"].get<double>());
  std::printf("%-34s %d\n", "false feasible (conservative)",
              m["false_feasible_conservative"].get<int>());
  std::printf("%-34s %.3g /s (%.1f lookups a pair)\n", "pair checks",
              m["pair_checks_per_s"].get<double>(), m["sdf_lookups_per_pair"].get<double>());
  const nlohmann::json& motion = m["motion_checks"];
  std::printf("%-34s %.3f s against %.3f s (%.2fx)\n", "full map with motion checks",
              motion["full_map_with_motions_s"].get<double>(), motion["full_map_s"].get<double>(),
              motion["full_map_ratio"].get<double>());
  std::printf("%-34s %.3f s against %.3f s (%.2fx)\n", "first-feasible with motion checks",
              motion["first_feasible_with_motions_s"].get<double>(),
              motion["first_feasible_s"].get<double>(),
              motion["first_feasible_ratio"].get<double>());
  std::printf("%-34s %d of %d two-pose feasible grasps\n", "  feasible with motions",
              motion["feasible_grasps_with_motions"].get<int>(),
              motion["feasible_grasps"].get<int>());
  std::printf(
      "%-34s approach %.1f%%, lift %.1f%% of grasps; place leg %.1f%%, retreat %.1f%% "
      "of clear pairs\n",
      "  blocked", 100 * motion["grasps_blocked_on_approach"].get<double>(),
      100 * motion["grasps_blocked_on_lift"].get<double>(),
      100 * motion["clear_pairs_blocked_on_place_leg"].get<double>(),
      100 * motion["clear_pairs_blocked_on_retreat"].get<double>());
  const nlohmann::json& object = m["object_clearance"];
  std::printf("%-34s grid and verdicts %.3f s, %.0f placements/s (%d samples), %d blocked\n",
              "object clearance", object["grid_and_verdicts_s"].get<double>(),
              object["placements_per_s"].get<double>(), object["samples"].get<int>(),
              object["blocked_placements"].get<int>());
  std::printf("%-34s %.3f s against %.3f s (%.2fx)\n", "first-feasible with object",
              object["first_feasible_with_object_s"].get<double>(),
              object["first_feasible_s"].get<double>(),
              object["first_feasible_ratio"].get<double>());
}

int Run(const Arguments& a) {
  Scene scene = MugHangingTask();
  scene.grasps.count = a.grasps;
  const std::vector<Grasp> grasps = CandidateGrasps(scene);
  FilterSettings options;
  options.step_linear = a.step_linear;
  options.step_angle = a.step_angle;
  FilterRun run;
  nlohmann::json j = MapFigures(scene, grasps, options, a.fcl_pairs, &run);
  const std::vector<Placement>& placements = run.placements;
  PrintMapFigures(j);

  // Field throughput at points where the gripper goes: the samples of the first grasps at g_f.
  std::vector<Eigen::Vector3d> points;
  {
    const PreparedGripper prepared = run.checker->Prepare(grasps[0].width);
    for (size_t n = 0; points.size() < 400000; ++n) {
      const Grasp& g = grasps[n % grasps.size()];
      const Placement& p = placements[(n * 7919) % placements.size()];
      const Eigen::Isometry3d X_WG = GripperAtPlacement(p.X_WOf, scene.object.X_WO0, g.X_WG);
      for (const Eigen::Vector3d& q : prepared.tree.samples()) points.push_back(X_WG * q);
    }
  }
  const CubicGridSdf cubic(run.grid);
  const double grid_qps = QueriesPerSecond(*run.grid, points);
  const double cubic_qps = QueriesPerSecond(cubic, points);
  const std::vector<Eigen::Vector3d> few(points.begin(), points.begin() + 20000);
  const double exact_qps = QueriesPerSecond(*run.exact_field, few);
  const double kernel = KernelLookupsPerSecond(*run.grid, 200000000);

  const double pair_lookups =
      j["pair_checks_per_s"].get<double>() * j["sdf_lookups_per_pair"].get<double>();
  j["commit"] = a.commit;
  j["scene"] = "mug-hanging (built in), antipodal grasps seed 7";
  j["grid_queries_per_s"] = grid_qps;
  j["cubic_queries_per_s"] = cubic_qps;
  j["exact_field_queries_per_s"] = exact_qps;
  j["kernel_lookups_per_s"] = kernel;
  j["pair_lookups_fraction_of_kernel"] = pair_lookups / kernel;
  j["machine"] = {{"cores", std::thread::hardware_concurrency()}, {"cpu", CpuModel()}};
  std::printf("%-34s %.3g /s (pairs use %.1f%% of it)\n", "raw trilinear kernel (in cache)", kernel,
              100 * pair_lookups / kernel);
  std::printf("%-34s grid %.3g, cubic %.3g, exact %.3g /s\n", "field queries", grid_qps, cubic_qps,
              exact_qps);

  std::printf(
      "\nsolver time per grasp (the first %d grasps, searched when they clear at g0; cap %.2g s)\n",
      a.solver_grasps, a.solver_max_seconds);
  std::printf("%-14s %8s %9s %12s %12s\n", "method", "searched", "feasible", "median [ms]",
              "p90 [ms]");
  j["solvers"] = SolverTimes(scene, run, a.solver_grasps, a.solver_max_seconds);
  for (const auto& r : j["solvers"]) {
    if (r.contains("skipped")) {
      std::printf("%-14s not built\n", r["method"].get<std::string>().c_str());
      continue;
    }
    std::printf("%-14s %8d %9d %12.3f %12.3f\n", r["method"].get<std::string>().c_str(),
                r["grasps_searched"].get<int>(), r["feasible"].get<int>(),
                1e3 * r["median_s_per_grasp"].get<double>(),
                1e3 * r["p90_s_per_grasp"].get<double>());
  }

  std::printf(
      "\nbranch and bound against the discrete search (two-pose check; finer: steps / 10)\n");
  std::printf("%-22s %5s %6s %6s %6s %6s %7s %6s %4s %8s %8s %8s\n", "scene", "srch", "disc", "bnb",
              "cert", "undec", "finer", "found", "bad", "disc [s]", "bnb [s]", "finer [s]");
  j["branch_and_bound"]["bench"] = BranchAndBoundFigures(scene, grasps, options);
  PrintBranchAndBound("bench scene", j["branch_and_bound"]["bench"]);
  for (const std::string& task : PaperTaskNames()) {
    const Scene paper = MakeTaskScenario(task, 0, 1).scene;  // its own steps
    nlohmann::json& r = j["branch_and_bound"][task];
    r = BranchAndBoundFigures(paper, CandidateGrasps(paper), FilterSettings());
    r["scene"] = "procedural scenario 0, seed 1, " + std::to_string(paper.grasps.count) + " grasps";
    PrintBranchAndBound(task, r);
  }

  // The real-mesh config (YCB mug on the NDF rack), when the shared meshes are there.
  try {
    const Scene real = LoadScene(a.real_config);
    const std::vector<Grasp> real_grasps = CandidateGrasps(real);
    FilterRun real_run;
    std::printf("\nreal-mesh config %s\n", a.real_config.c_str());
    j["real_mesh"] = MapFigures(real, real_grasps, options, a.real_fcl_pairs, &real_run);
    j["real_mesh"]["config"] = a.real_config;
    PrintMapFigures(j["real_mesh"]);
  } catch (const std::invalid_argument& e) {
    std::printf("\nreal-mesh config skipped: %s\n", e.what());
    j["real_mesh"] = {{"skipped", e.what()}};
  }

  // Scaling: one quantity varied at a time from the standard scene.
  const SdfOptions sdf;
  nlohmann::json scaling = nlohmann::json::object();
  for (size_t n : {250, 500, 1000}) {
    scaling["grasps"].push_back(
        ScalingRow(scene, grasps, n, a.step_linear, a.step_angle, sdf.sample_spacing, sdf.voxel));
  }
  for (double f : {4.0, 2.0, 1.0}) {
    scaling["placements"].push_back(ScalingRow(scene, grasps, grasps.size(), f * a.step_linear,
                                               f * a.step_angle, sdf.sample_spacing, sdf.voxel));
  }
  for (double spacing : {0.008, 0.004, 0.002}) {
    scaling["sample_spacing"].push_back(
        ScalingRow(scene, grasps, grasps.size(), a.step_linear, a.step_angle, spacing, sdf.voxel));
  }
  for (double voxel : {0.004, 0.002, 0.001}) {
    scaling["voxel"].push_back(ScalingRow(scene, grasps, grasps.size(), a.step_linear, a.step_angle,
                                          sdf.sample_spacing, voxel));
  }
  j["scaling"] = scaling;
  std::printf("\nscaling (conservative full map / first-feasible / grid build, seconds)\n");
  std::printf("%-16s %6s %10s %7s %8s %9s %9s %9s %8s\n", "varied", "grasps", "placements",
              "samples", "voxel", "map", "first", "grid", "lookups");
  for (const auto& [name, rows] : scaling.items()) {
    for (const auto& r : rows) {
      std::printf("%-16s %6d %10d %7d %8.4f %9.3f %9.3f %9.3f %8.1f\n", name.c_str(),
                  r["grasps"].get<int>(), r["placements"].get<int>(), r["samples"].get<int>(),
                  r["voxel"].get<double>(), r["full_map_s"].get<double>(),
                  r["first_feasible_s"].get<double>(), r["sdf_build_s"].get<double>(),
                  r["lookups_per_pair"].get<double>());
    }
  }
  OutputFiles outputs;
  outputs.AddText(a.out, j.dump(1) + "\n");
  outputs.Commit();
  std::printf("wrote %s\n", a.out.c_str());
  return 0;
}

}  // namespace
}  // namespace placegrasp

int main(int argc, char** argv) {
  placegrasp::Arguments a;
  CLI::App app{"placegrasp_bench: the SDF filter against FCL on the standard scene"};
  app.add_option("--grasps", a.grasps, "grasp candidates")->capture_default_str();
  app.add_option("--step-linear", a.step_linear, "linear step [m]")->capture_default_str();
  app.add_option("--step-angle", a.step_angle, "rotation step [rad]")->capture_default_str();
  app.add_option("--fcl-pairs", a.fcl_pairs, "pairs FCL decides (0: all)")->capture_default_str();
  app.add_option("--real-config", a.real_config, "the real-mesh scene")->capture_default_str();
  app.add_option("--real-fcl-pairs", a.real_fcl_pairs, "pairs FCL decides there (0: all)")
      ->capture_default_str();
  app.add_option("--solver-grasps", a.solver_grasps, "grasps each solver is timed on")
      ->capture_default_str();
  app.add_option("--solver-max-seconds", a.solver_max_seconds, "solver cap per grasp [s]")
      ->capture_default_str();
  app.add_option("--out", a.out, "JSON output")->capture_default_str();
  app.add_option("--commit", a.commit, "code version recorded")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return placegrasp::Run(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "placegrasp_bench: error: %s\n", e.what());
    return 2;
  }
}
