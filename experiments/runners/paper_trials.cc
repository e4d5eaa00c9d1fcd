#include "experiments/runners/paper_trials.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>

#include "core/filter/filter_run.h"
#include "core/scene/grasp_proposals.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"
#include "experiments/evaluation/bootstrap.h"
#include "experiments/evaluation/paper_metrics.h"
#include "sim/physics_model.h"
#include "sim/trial.h"
#include "solvers/placement_methods.h"

namespace placegrasp {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr int kQualityBins = 5;  // of width 0.2: the quality–success relation

struct TrialShard {
  std::string task, meshes;
  int index = 0, grasp_seed = 0;
  std::string id() const {
    return task + "." + meshes + "." + std::to_string(index) + ".seed" + std::to_string(grasp_seed);
  }
};

// What the methods see in one of a shard's runs.
struct PerceptionVariant {
  std::string name;  // perfect, sensed, or "in-hand S mm"
  Perception perception = Perception::kPerfect;
  PerceptionSettings settings;
  bool in_hand = false;  // a point of the in-hand noise sweep
  double sigma = 0;      // its σ [m]
};

std::vector<PerceptionVariant> VariantsOf(const std::string& task, const TrialProtocol& p) {
  std::vector<PerceptionVariant> variants;
  for (const Perception perception : p.perception) {
    PerceptionVariant v;
    v.name = NameOf(kPerceptionNames, perception);
    v.perception = perception;
    if (perception == Perception::kSensed) v.settings = p.settings;
    variants.push_back(v);
  }
  if (std::find(p.noise_tasks.begin(), p.noise_tasks.end(), task) != p.noise_tasks.end()) {
    for (const double sigma : p.in_hand_noise) {
      PerceptionVariant v;
      char name[48];
      std::snprintf(name, sizeof name, "in-hand %g mm", 1000 * sigma);
      v.name = name;
      v.settings.object.sigma_translation = sigma;
      v.in_hand = true, v.sigma = sigma;
      variants.push_back(v);
    }
  }
  return variants;
}

// The task's position among the paper's three (a seed part).
long TaskIndex(const std::string& task) {
  const std::vector<std::string> tasks = PaperTaskNames();
  return std::find(tasks.begin(), tasks.end(), task) - tasks.begin();
}

// One seed from small parts (seed_seq mixes them; the same parts give the same seed).
std::uint64_t MixedSeed(std::initializer_list<std::uint32_t> parts) {
  std::seed_seq sequence(parts);
  std::uint32_t out[2];
  sequence.generate(out, out + 2);
  return (static_cast<std::uint64_t>(out[0]) << 32) | out[1];
}

// The trials of one shard on the true scene: each (grasp, x_f) runs once, in parallel over a
// batch with one physics state per worker.
class TrialCache {
 public:
  TrialCache(const Scene& truth, const std::vector<Grasp>& grasps, const PhysicsSettings& physics)
      : truth_(truth), grasps_(grasps), model_(truth, physics) {}

  struct Request {
    int grasp;
    Eigen::Isometry3d X_WOf;
    Eigen::Vector3d place_direction;  ///< the robot's last leg, as it perceives the target
  };
  // The outcomes of `requests`, in order, running those not run before.
  std::vector<const TrialOutcome*> Run(const std::vector<Request>& requests) {
    std::vector<Key> keys;
    std::vector<size_t> fresh;
    for (const Request& r : requests) {
      SceneAlong(r.place_direction);  // made here, before the parallel loop reads it
      keys.push_back(KeyOf(r));
      if (!outcomes_.count(keys.back())) {
        outcomes_[keys.back()];
        fresh.push_back(keys.size() - 1);
      }
    }
    std::vector<TrialOutcome> ran(fresh.size());
    tbb::parallel_for(size_t{0}, fresh.size(), [&](size_t k) {
      std::unique_ptr<PhysicsState>& state = states_.local();
      if (!state) state = std::make_unique<PhysicsState>(model_);
      const Request& r = requests[fresh[k]];
      ran[k] = RunTrial(SceneAlong(r.place_direction), *state, grasps_[r.grasp], r.X_WOf);
    });
    for (size_t k = 0; k < fresh.size(); ++k) outcomes_[keys[fresh[k]]] = std::move(ran[k]);
    std::vector<const TrialOutcome*> out;
    for (const Key& key : keys) out.push_back(&outcomes_.at(key));
    return out;
  }
  size_t size() const { return outcomes_.size(); }

 private:
  using Key = std::pair<int, std::array<double, 15>>;
  static Key KeyOf(const Request& r) {
    Key key{r.grasp, {}};
    for (int i = 0; i < 12; ++i) key.second[i] = r.X_WOf.matrix()(i % 3, i / 3);
    for (int i = 0; i < 3; ++i) key.second[12 + i] = r.place_direction[i];
    return key;
  }
  // The truth with the robot's place-leg direction (the physics is the truth's either way).
  const Scene& SceneAlong(const Eigen::Vector3d& direction) {
    const std::array<double, 3> key = {direction.x(), direction.y(), direction.z()};
    auto found = scenes_.find(key);
    if (found == scenes_.end()) {
      Scene scene = truth_;
      scene.motion.place_direction = direction;
      found = scenes_.emplace(key, std::move(scene)).first;
    }
    return found->second;
  }
  const Scene& truth_;
  const std::vector<Grasp>& grasps_;
  const PhysicsModel model_;
  tbb::enumerable_thread_specific<std::unique_ptr<PhysicsState>> states_;
  std::map<Key, TrialOutcome> outcomes_;
  std::map<std::array<double, 3>, Scene> scenes_;
};

// A method's counts in one shard (summed over shards of one scenario index, they are the
// bootstrap's clusters).
struct TrialCounts {
  long executed = 0, successes = 0;
  long vanilla_achievable = 0, recall_vanilla_hits = 0;  // over Vanilla's executed grasps
  long achievable = 0, recall_all_hits = 0;              // over every candidate
  long candidates = 0;
  double decision_seconds = 0;  // the method's own time over the candidates, without trials
  TrialCounts& operator+=(const TrialCounts& o) {
    executed += o.executed, successes += o.successes;
    vanilla_achievable += o.vanilla_achievable, recall_vanilla_hits += o.recall_vanilla_hits;
    achievable += o.achievable, recall_all_hits += o.recall_all_hits;
    candidates += o.candidates, decision_seconds += o.decision_seconds;
    return *this;
  }
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TrialCounts, executed, successes, vanilla_achievable,
                                   recall_vanilla_hits, achievable, recall_all_hits, candidates,
                                   decision_seconds)

// The paper's robot figures (Tables I–III) beside ours: ours is the paper's method, whatever
// the search.
std::string PaperFigure(const std::string& table, const std::string& task,
                        const std::string& method) {
  static const std::map<std::string, std::map<std::string, std::vector<std::string>>> figures = {
      {"success",
       {{"vanilla", {"52/60", "40/60", "16/58"}},
        {"sodg", {"47/60", "43/60", "16/58"}},
        {"ours", {"58/60", "59/60", "57/58"}}}},
      {"recall", {{"sodg", {"22/52", "14/40", "15/16"}}, {"ours", {"52/52", "39/40", "16/16"}}}},
      {"ablation",
       {{"L", {"57/60", "14/60", ""}},
        {"R", {"58/60", "18/60", ""}},
        {"LxR", {"58/60", "59/60", ""}},
        {"ndf", {"53/60", "57/60", ""}}}}};
  const std::vector<std::string> tasks = PaperTaskNames();
  const auto t = std::find(tasks.begin(), tasks.end(), task) - tasks.begin();
  const std::string key =
      table == "ablation" || method == "vanilla" || method == "sodg" ? method : "ours";
  const auto& rows = figures.at(table);
  const auto row = rows.find(key);
  return row == rows.end() || t >= 3 ? "" : row->second[t];
}

// A CSV field in double quotes (RFC 4180): a trial's reason may hold commas.
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Rate(const RateInterval& r) {
  if (r.total == 0) return ",,,";
  char text[96];
  std::snprintf(text, sizeof text, "%ld,%.4f,%.4f,%.4f", r.hits, r.rate, r.low, r.high);
  return text;
}

class PaperTrials : public ShardedExperiment {
 public:
  explicit PaperTrials(PaperExperimentConfig config) : c_(std::move(config)) {
    for (const auto& [task, meshes] : PaperVariants(c_, &skipped_)) {
      for (int index = 0; index < c_.scenarios; ++index) {
        for (int k = 0; k < c_.trials.grasp_seeds; ++k) units_.push_back({task, meshes, index, k});
      }
    }
  }
  std::string kind() const override { return "paper_trials"; }
  std::vector<std::string> inputs() const override {
    std::vector<std::string> files = {c_.path};
    if (!skipped_.contains("real") &&
        std::find(c_.meshes.begin(), c_.meshes.end(), "real") != c_.meshes.end()) {
      files.push_back(c_.real.hanging_scene);
    }
    return files;
  }
  std::vector<std::string> shards() const override { return UnitIds(units_); }
  json RunShard(const std::string& id, ProgressBar& log) const override;
  MergedTables Merge(const std::vector<json>& results) const override;

 private:
  const TrialShard& Unit(const std::string& id) const { return UnitOfShard(units_, id, c_.path); }

  // A row of the methods' tables: its name there, the method it runs, at what multiple of the
  // set's steps and in which placement order.
  struct MethodRow {
    std::string name, method;
    double step_scale = 1;
    PlacementOrder order = PlacementOrder::kGrid;
  };
  // Each listed method at the set's steps, then the discrete search at each of
  // trials.discrete_step_scales ("discrete step_x2") and in each of
  // trials.discrete_placement_orders ("discrete nominal-outward").
  std::vector<MethodRow> MethodRows() const {
    std::vector<MethodRow> rows;
    for (const std::string& method : c_.methods) rows.push_back({method, method});
    for (const double scale : c_.trials.discrete_step_scales) {
      char name[48];
      std::snprintf(name, sizeof name, "%s step_x%g", kDiscreteMethod, scale);
      rows.push_back({name, kDiscreteMethod, scale});
    }
    for (const PlacementOrder order : c_.trials.discrete_placement_orders) {
      rows.push_back(
          {std::string(kDiscreteMethod) + " " + ToString(order), kDiscreteMethod, 1, order});
    }
    return rows;
  }

  PaperExperimentConfig c_;
  json skipped_ = json::object();
  std::vector<TrialShard> units_;
};

json PaperTrials::RunShard(const std::string& id, ProgressBar& log) const {
  const TrialShard& u = Unit(id);
  const TrialProtocol& p = c_.trials;
  json timings = json::array();
  const auto time = [&timings](const std::string& stage, Clock::time_point start) {
    timings.push_back({stage, SecondsSince(start)});
  };
  // A method's own decision time, apart from its trials (for comparing methods at equal time).
  const auto decided = [&timings](const std::string& stage, double seconds) {
    timings.push_back({stage + " decisions", seconds});
  };
  auto start = Clock::now();
  TaskScenario scenario =
      MakeTaskScenario(u.task, u.index, c_.seed, c_.GraspsFor(u.task, u.meshes),
                       u.meshes == "real" ? &c_.real : nullptr, c_.prior_breaking);
  scenario.scene.grasps.seed += static_cast<std::uint64_t>(u.grasp_seed);
  const std::vector<Grasp> grasps = CandidateGrasps(scenario.scene);
  const size_t n = grasps.size();
  const ClearanceOracle oracle(scenario, c_.oracle);
  std::vector<PickTruth> pick(n);
  std::vector<std::vector<int>> placements(n);
  tbb::parallel_for(size_t{0}, n, [&](size_t i) {
    pick[i] = oracle.Pick(grasps[i]);
    if (pick[i].ok && p.placements > 0) {
      placements[i] = oracle.AchievingPlacements(grasps[i], p.placements);
    }
  });
  time("exact search", start);

  // Truth: each candidate at its placements in turn, until one succeeds.
  start = Clock::now();
  TrialCache trials(scenario.scene, grasps, p.physics);
  std::vector<char> achievable(n, 0);
  std::vector<int> truth_trials(n, 0);
  for (int round = 0; round < p.placements; ++round) {
    std::vector<TrialCache::Request> requests;
    std::vector<int> of;
    for (size_t i = 0; i < n; ++i) {
      if (achievable[i] || round >= static_cast<int>(placements[i].size())) continue;
      requests.push_back({static_cast<int>(i), oracle.placements()[placements[i][round]].X_WOf,
                          scenario.scene.motion.place_direction});
      of.push_back(static_cast<int>(i));
    }
    const auto outcomes = trials.Run(requests);
    for (size_t k = 0; k < of.size(); ++k) {
      ++truth_trials[of[k]];
      achievable[of[k]] = outcomes[k]->success;
    }
  }
  time("truth trials", start);

  std::string executed_rows;
  const auto execute = [&](const std::string& perception, const std::string& method,
                           const std::vector<int>& executed, const MethodRun& run,
                           const PerceivedTask& seen) {
    // The baselines search no placement: they place at the perceived set's nominal pose.
    const PlacingSet& set = seen.scene.placing_set;
    const Eigen::Isometry3d nominal = set.parametrised() ? set.nominal() : set.poses().front();
    std::vector<TrialCache::Request> requests;
    for (int i : executed) {
      requests.push_back(
          {i, seen.Executed(run.witness[i].value_or(nominal)), seen.scene.motion.place_direction});
    }
    const auto outcomes = trials.Run(requests);
    long successes = 0;
    for (size_t k = 0; k < executed.size(); ++k) {
      const TrialOutcome& t = *outcomes[k];
      successes += t.success;
      char row[512];
      std::snprintf(row, sizeof row, "%s,%s,%d,%d,%s,%s,%d,%.4f,%d,%d,%s,%s,%.4f\n", u.task.c_str(),
                    u.meshes.c_str(), u.index, u.grasp_seed, perception.c_str(), method.c_str(),
                    grasps[executed[k]].id, grasps[executed[k]].quality, achievable[executed[k]],
                    t.success, ToString(t.stage), Quoted(t.reason).c_str(), t.position_error);
      executed_rows += row;
    }
    return successes;
  };
  const auto count = [&](const MethodRun& run, const std::vector<int>& executed, long successes,
                         const std::vector<int>& vanilla) {
    TrialCounts counts;
    counts.candidates = static_cast<long>(n);
    counts.decision_seconds = run.seconds;
    counts.executed = static_cast<long>(executed.size());
    counts.successes = successes;
    for (int i : vanilla) {
      counts.vanilla_achievable += achievable[i];
      counts.recall_vanilla_hits += achievable[i] && run.feasible[i];
    }
    for (size_t i = 0; i < n; ++i) {
      counts.achievable += achievable[i];
      counts.recall_all_hits += achievable[i] && run.feasible[i];
    }
    return counts;
  };

  // [perception, method or placing set, counts or {skipped}], in the order they ran.
  json methods = json::array(), ablation = json::array();
  const std::vector<PerceptionVariant> variants = VariantsOf(u.task, p);
  const bool ablate = std::find(c_.ablation_tasks.begin(), c_.ablation_tasks.end(), u.task) !=
                      c_.ablation_tasks.end();
  for (size_t v = 0; v < variants.size(); ++v) {
    const PerceptionVariant& variant = variants[v];
    start = Clock::now();
    const std::uint64_t seed =
        MixedSeed({static_cast<std::uint32_t>(c_.seed), static_cast<std::uint32_t>(c_.seed >> 32),
                   static_cast<std::uint32_t>(TaskIndex(u.task)), u.meshes == "real" ? 1u : 0u,
                   static_cast<std::uint32_t>(u.index), static_cast<std::uint32_t>(u.grasp_seed),
                   static_cast<std::uint32_t>(v)});
    PerceivedTask seen =
        Perceive(scenario, PlacingSetKind::kProduct, variant.perception, variant.settings, seed);
    time(variant.name + " perception", start);
    const FilterRun prepared = PrepareFilter(seen.scene, grasps, {});
    // Vanilla's executed grasps, for the paper's recall of every method (listed or not).
    const MethodRun vanilla_run = RunMethod("vanilla", u.task, seen.scene, prepared, 0);
    const std::vector<int> vanilla = ExecutedGrasps(grasps, vanilla_run.feasible, c_.top_k);
    for (const auto& [method, runs, step_scale, order] : MethodRows()) {
      start = Clock::now();
      const MethodRun run = runs == "vanilla" ? vanilla_run
                                              : RunMethod(runs, u.task, seen.scene, prepared,
                                                          c_.max_seconds, step_scale, order);
      if (!run.skipped.empty()) {
        methods.push_back({variant.name, method, {{"skipped", run.skipped}}});
        continue;
      }
      decided(variant.name + " " + method, run.seconds);
      const std::vector<int> executed = ExecutedGrasps(grasps, run.feasible, c_.top_k);
      const long successes = execute(variant.name, method, executed, run, seen);
      methods.push_back({variant.name, method, count(run, executed, successes, vanilla)});
      time(variant.name + " " + method, start);
    }
    if (!ablate || variant.in_hand) continue;
    for (const PlacingSetKind set : c_.ablation_sets) {
      start = Clock::now();
      seen.scene.placing_set = EstimatedPlacingSet(scenario, set, seen.X_WT);
      const FilterRun prepared_set = PrepareFilter(seen.scene, grasps, {});
      const MethodRun run =
          RunMethod(kDiscreteMethod, u.task, seen.scene, prepared_set, c_.max_seconds);
      if (!run.skipped.empty()) {
        ablation.push_back({variant.name, ToString(set), {{"skipped", run.skipped}}});
        continue;
      }
      const std::vector<int> executed = ExecutedGrasps(grasps, run.feasible, c_.top_k);
      const long successes =
          execute(variant.name, std::string("ablation ") + ToString(set), executed, run, seen);
      ablation.push_back({variant.name, ToString(set), count(run, executed, successes, vanilla)});
      time(variant.name + " ablation " + ToString(set), start);
    }
  }

  std::string per_grasp;
  long pickable = 0, achieved = 0, clear = 0;
  std::vector<std::array<long, 3>> bins(kQualityBins, {0, 0, 0});
  for (size_t i = 0; i < n; ++i) {
    pickable += pick[i].ok, achieved += achievable[i], clear += !placements[i].empty();
    auto& bin =
        bins[std::clamp(static_cast<int>(grasps[i].quality * kQualityBins), 0, kQualityBins - 1)];
    ++bin[0], bin[1] += pick[i].ok, bin[2] += achievable[i];
    char row[256];
    std::snprintf(row, sizeof row, "%s,%s,%d,%d,%d,%.4f,%s,%d,%s,%zu,%d,%d\n", u.task.c_str(),
                  u.meshes.c_str(), u.index, u.grasp_seed, grasps[i].id, grasps[i].quality,
                  grasps[i].part.c_str(), pick[i].ok, pick[i].reason.c_str(), placements[i].size(),
                  truth_trials[i], achievable[i]);
    per_grasp += row;
  }
  log.Print("%s: %zu grasps, %ld pickable, %ld clear somewhere, %ld achievable; %zu trials\n",
            id.c_str(), n, pickable, clear, achieved, trials.size());
  return {{"scenario",
           {{"shard", id},
            {"description", scenario.description},
            {"breaks_prior", scenario.breaks_prior},
            {"grasp_seed", scenario.scene.grasps.seed},
            {"grasps", n},
            {"pick_ok", pickable},
            {"clear_placements", clear},
            {"achievable", achieved},
            {"trials", trials.size()}}},
          {"methods", methods},
          {"ablation", ablation},
          {"per_grasp", per_grasp},
          {"quality", bins},
          {"trials", executed_rows},
          {"timings", timings}};
}

MergedTables PaperTrials::Merge(const std::vector<json>& results) const {
  // (task, meshes, perception, method or set) → scenario index → counts.
  using Key = std::array<std::string, 4>;
  std::map<Key, std::map<int, TrialCounts>> methods, ablation;
  std::vector<Key> method_order, ablation_order;
  // (task, meshes) → per quality bin: candidates, pickable, achievable.
  std::map<std::array<std::string, 2>, std::vector<std::array<long, 3>>> quality;
  std::vector<std::array<std::string, 2>> quality_order;
  std::string per_grasp =
      "task,meshes,scenario,grasp_seed,grasp,quality,part,pick_ok,pick_reason,clear_placements,"
      "truth_trials,achievable\n";
  std::string trials =
      "task,meshes,scenario,grasp_seed,perception,method,grasp,quality,achievable,success,stage,"
      "reason,position_error\n";
  std::string timings = "shard,stage,seconds\n";
  json scenarios = json::array(), skipped = json::object();
  const auto gather = [](const json& entries, const TrialShard& u, std::vector<Key>* order,
                         std::map<Key, std::map<int, TrialCounts>>* into, json* skipped) {
    for (const json& run : entries) {
      const std::string perception = run.at(0), name = run.at(1);
      const json& entry = run.at(2);
      if (entry.contains("skipped")) {
        (*skipped)[name] = entry.at("skipped");
        continue;
      }
      const Key key = {u.task, u.meshes, perception, name};
      if (!into->count(key)) order->push_back(key);
      (*into)[key][u.index] += entry.get<TrialCounts>();
    }
  };
  for (size_t r = 0; r < results.size(); ++r) {
    const TrialShard& u = units_[r];
    const json& result = results[r];
    gather(result.at("methods"), u, &method_order, &methods, &skipped);
    gather(result.at("ablation"), u, &ablation_order, &ablation, &skipped);
    const std::array<std::string, 2> variant = {u.task, u.meshes};
    if (!quality.count(variant)) {
      quality_order.push_back(variant);
      quality[variant].assign(kQualityBins, {0, 0, 0});
    }
    const json& bins = result.at("quality");
    for (int b = 0; b < kQualityBins; ++b) {
      for (int k = 0; k < 3; ++k) quality[variant][b][k] += bins.at(b).at(k).get<long>();
    }
    per_grasp += result.at("per_grasp").get<std::string>();
    trials += result.at("trials").get<std::string>();
    scenarios.push_back(result.at("scenario"));
    for (const json& t : result.at("timings")) {
      char row[256];
      std::snprintf(row, sizeof row, "%s,%s,%.3f\n", u.id().c_str(),
                    t.at(0).get<std::string>().c_str(), t.at(1).get<double>());
      timings += row;
    }
  }
  const auto interval = [&](const std::map<int, TrialCounts>& by_scenario, auto hits, auto total) {
    std::vector<std::pair<long, long>> clusters;
    for (const auto& [index, counts] : by_scenario) {
      clusters.emplace_back(counts.*hits, counts.*total);
    }
    return ClusteredBootstrap(clusters, c_.trials.resamples, c_.trials.bootstrap_seed);
  };
  std::string success =
      "task,meshes,perception,method,executed,successes,success_rate,ci_low,ci_high,"
      "seconds_per_grasp,paper\n";
  std::string recall =
      "task,meshes,perception,method,vanilla_achievable,recall_vanilla_hits,recall_vanilla,"
      "recall_vanilla_low,recall_vanilla_high,achievable,recall_all_hits,recall_all,"
      "recall_all_low,recall_all_high,paper\n";
  std::string noise =
      "task,meshes,sigma_translation,method,executed,successes,success_rate,ci_low,ci_high\n";
  for (const Key& key : method_order) {
    const auto& by = methods.at(key);
    const RateInterval s = interval(by, &TrialCounts::successes, &TrialCounts::executed);
    const std::string head = key[0] + "," + key[1] + ",";
    if (key[2].rfind("in-hand ", 0) == 0) {
      const double sigma = std::stod(key[2].substr(8)) / 1000;
      char sigma_text[32];
      std::snprintf(sigma_text, sizeof sigma_text, "%g", sigma);
      noise +=
          head + sigma_text + "," + key[3] + "," + std::to_string(s.total) + "," + Rate(s) + "\n";
      continue;
    }
    TrialCounts all;
    for (const auto& [index, counts] : by) all += counts;
    char per_grasp_time[32];
    std::snprintf(per_grasp_time, sizeof per_grasp_time, "%.6f",
                  all.candidates ? all.decision_seconds / all.candidates : 0.0);
    success += head + key[2] + "," + key[3] + "," + std::to_string(s.total) + "," + Rate(s) + "," +
               per_grasp_time + "," + PaperFigure("success", key[0], key[3]) + "\n";
    const RateInterval rv =
        interval(by, &TrialCounts::recall_vanilla_hits, &TrialCounts::vanilla_achievable);
    const RateInterval ra = interval(by, &TrialCounts::recall_all_hits, &TrialCounts::achievable);
    recall += head + key[2] + "," + key[3] + "," + std::to_string(rv.total) + "," + Rate(rv) + "," +
              std::to_string(ra.total) + "," + Rate(ra) + "," +
              PaperFigure("recall", key[0], key[3]) + "\n";
  }
  std::string ablation_csv =
      "task,meshes,perception,placing_set,executed,successes,success_rate,ci_low,ci_high,"
      "achievable,recall_all_hits,recall_all,recall_all_low,recall_all_high,paper\n";
  for (const Key& key : ablation_order) {
    const auto& by = ablation.at(key);
    const RateInterval s = interval(by, &TrialCounts::successes, &TrialCounts::executed);
    const RateInterval ra = interval(by, &TrialCounts::recall_all_hits, &TrialCounts::achievable);
    ablation_csv += key[0] + "," + key[1] + "," + key[2] + "," + key[3] + "," +
                    std::to_string(s.total) + "," + Rate(s) + "," + std::to_string(ra.total) + "," +
                    Rate(ra) + "," + PaperFigure("ablation", key[0], key[3]) + "\n";
  }
  std::string quality_csv =
      "task,meshes,quality_low,quality_high,candidates,pick_ok,achievable,achievable_rate\n";
  for (const auto& variant : quality_order) {
    for (int b = 0; b < kQualityBins; ++b) {
      const auto& [candidates, pickable, achievable] = quality.at(variant)[b];
      char row[256];
      std::snprintf(row, sizeof row, "%s,%s,%.1f,%.1f,%ld,%ld,%ld,%s\n", variant[0].c_str(),
                    variant[1].c_str(), double(b) / kQualityBins, double(b + 1) / kQualityBins,
                    candidates, pickable, achievable,
                    candidates ? std::to_string(double(achievable) / candidates).c_str() : "");
      quality_csv += row;
    }
  }
  MergedTables merged;
  merged.files = {{"success.csv", success},       {"recall.csv", recall},
                  {"ablation.csv", ablation_csv}, {"in_hand_noise.csv", noise},
                  {"quality.csv", quality_csv},   {"per_grasp.csv", per_grasp},
                  {"trials.csv", trials},         {"timings.csv", timings}};
  const TrialProtocol& p = c_.trials;
  json perception = json::array();
  for (const Perception q : p.perception) perception.push_back(NameOf(kPerceptionNames, q));
  json orders = json::array();
  for (const PlacementOrder order : p.discrete_placement_orders) orders.push_back(ToString(order));
  merged.manifest = {
      {"seed", c_.seed},
      {"scenarios_per_task", c_.scenarios},
      {"grasp_seeds", p.grasp_seeds},
      {"grasps_per_scenario", GraspCounts(c_)},
      {"top_k", c_.top_k},
      {"methods", c_.methods},
      {"methods_not_run", skipped},
      {"variants_not_run", skipped_},
      {"achievable",
       {{"placements_per_candidate", p.placements},
        {"search", p.placements == 0
                       ? "none: no truth trials (trials.placements: 0), so recall is not measured"
                       : "the exact check (FCL) of the true LxR at the oracle's refinement; "
                         "best gripper clearance first; a trial each until one succeeds"}}},
      {"perception", perception},
      {"object_error",
       {{"sigma_translation", p.settings.object.sigma_translation},
        {"sigma_rotation", p.settings.object.sigma_rotation}}},
      {"target_error",
       {{"sigma_translation", p.settings.target.sigma_translation},
        {"sigma_rotation", p.settings.target.sigma_rotation}}},
      {"sensing",
       {{"method", "tsdf"},
        {"cameras", p.settings.sense.cameras},
        {"noise", p.settings.sense.noise.level},
        {"voxel", p.settings.sensing.tsdf.voxel}}},
      {"in_hand_noise", {{"tasks", p.noise_tasks}, {"sigma_translation", p.in_hand_noise}}},
      {"discrete_step_scales", p.discrete_step_scales},
      {"discrete_placement_orders", orders},
      {"bootstrap",
       {{"resamples", p.resamples},
        {"seed", p.bootstrap_seed},
        {"level", 0.95},
        {"clusters", "scenarios (a scenario's grasp seeds together)"}}},
      {"physics", p.physics.ToJson()},
      {"ablation", {{"tasks", c_.ablation_tasks}, {"method", kDiscreteMethod}}},
      {"notes",
       {"sodg is a rule-based stand-in for SODG (the paper's semantic rules)",
        "ndf is a stand-in for R-NDF: poses demonstrated in other scenarios, transferred "
        "through the estimated target frame",
        "the baselines place at the perceived set's nominal pose"}},
      {"scenarios", scenarios}};
  return merged;
}

}  // namespace

std::unique_ptr<ShardedExperiment> PaperTrialsExperiment(const PaperExperimentConfig& config) {
  return std::make_unique<PaperTrials>(config);
}

}  // namespace placegrasp
