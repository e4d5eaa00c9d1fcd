#include "experiments/runners/solver_experiment.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/filter/filter_run.h"
#include "core/io/yaml_reader.h"
#include "core/scene/grasp_proposals.h"
#include "core/scene/scene.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"
#include "experiments/fixtures/default_tasks.h"
#include "experiments/runners/solver_comparison.h"
#include "experiments/shards/sharded_experiment.h"
#include "solvers/placement_methods.h"

namespace placegrasp {

SolverExperimentConfig LoadSolverExperimentConfig(const std::string& path) {
  const YamlReader in(path, "experiment");
  return in.Guarded("Experiments", [](const YamlReader& in) {
    const YAML::Node& root = in.root();
    in.ExpectMap(root, "",
                 {"experiment", "scenes", "methods", "discrete_step_scales", "tolerances",
                  "reference_refinement", "max_seconds", "max_iterations"});
    if (in.String(in.Required(root, "experiment", ""), "experiment") != "solver_comparison") {
      in.Fail(root["experiment"], "experiment", "must be solver_comparison");
    }
    SolverExperimentConfig config;
    config.path = in.file();
    const YAML::Node scenes = in.Required(root, "scenes", "");
    if (!scenes.IsSequence() || scenes.size() == 0)
      in.Fail(scenes, "scenes", "expected a non-empty list");
    const std::vector<std::string> tasks = DefaultTaskNames();
    for (size_t i = 0; i < scenes.size(); ++i) {
      const std::string key = "scenes[" + std::to_string(i) + "]";
      const YAML::Node s = scenes[i];
      in.ExpectMap(s, key, {"task", "file"});
      if (s.size() != 1) in.Fail(s, key, "needs exactly one of task, file");
      SolverExperimentConfig::SceneEntry entry;
      if (s["task"]) {
        entry.task = in.String(s["task"], key + ".task");
        if (std::find(tasks.begin(), tasks.end(), entry.task) == tasks.end()) {
          in.Fail(s["task"], key + ".task", "unknown built-in task '" + entry.task + "'");
        }
      } else {
        entry.file =
            (std::filesystem::path(in.file()).parent_path() / in.String(s["file"], key + ".file"))
                .string();
      }
      config.scenes.push_back(entry);
    }
    const YAML::Node methods = in.Required(root, "methods", "");
    config.methods = in.StringList(methods, "methods");
    for (const std::string& m : config.methods) {
      try {
        (void)KindOf(m);
      } catch (const std::invalid_argument& e) {
        in.Fail(methods, "methods", e.what());
      }
    }
    if (root["discrete_step_scales"]) {
      config.discrete_step_scales =
          in.PositiveList(root["discrete_step_scales"], "discrete_step_scales");
    }
    if (root["tolerances"]) config.tolerances = in.PositiveList(root["tolerances"], "tolerances");
    if (root["reference_refinement"]) {
      config.reference_refinement =
          in.Positive(root["reference_refinement"], "reference_refinement");
    }
    if (root["max_seconds"]) config.max_seconds = in.Positive(root["max_seconds"], "max_seconds");
    if (root["max_iterations"]) {
      config.max_iterations =
          static_cast<int>(in.Integer(root["max_iterations"], "max_iterations", 1, 1000000));
    }
    return config;
  });
}

namespace {

// One shard per scene × method: each loads its scene and runs its own reference search (a few
// seconds), so that the methods' shards run anywhere.
class SolverShards : public ShardedExperiment {
 public:
  explicit SolverShards(SolverExperimentConfig config) : c_(std::move(config)) {}
  std::string kind() const override { return "solver_comparison"; }
  std::vector<std::string> inputs() const override {
    std::vector<std::string> files = {c_.path};
    for (const auto& entry : c_.scenes) {
      if (!entry.file.empty()) files.push_back(entry.file);
    }
    return files;
  }
  std::vector<std::string> shards() const override {
    std::vector<std::string> ids;
    for (const auto& entry : c_.scenes) {
      for (const std::string& method : c_.methods) ids.push_back(Label(entry) + "." + method);
    }
    return ids;
  }
  nlohmann::json RunShard(const std::string& id, ProgressBar& log) const override;
  MergedTables Merge(const std::vector<nlohmann::json>& results) const override;

 private:
  static std::string Name(const SolverExperimentConfig::SceneEntry& e) {
    return e.task.empty() ? e.file : e.task;
  }
  static std::string Label(const SolverExperimentConfig::SceneEntry& e) {
    return std::filesystem::path(Name(e)).stem().string();
  }
  // The method's settings: the discrete steps at every scale, or every tolerance.
  std::vector<std::pair<std::string, SolverOptions>> Settings(const std::string& method,
                                                              const FilterRun& run) const;

  SolverExperimentConfig c_;
};

std::vector<std::pair<std::string, SolverOptions>> SolverShards::Settings(
    const std::string& method, const FilterRun& run) const {
  std::vector<std::pair<std::string, SolverOptions>> settings;
  char name[32];
  if (KindOf(method) != MethodKind::kContinuous) {  // steps, or branch and bound's resolution
    for (double scale : c_.discrete_step_scales) {
      std::snprintf(name, sizeof name, "step_x%g", scale);
      SolverOptions options;
      for (double step : run.steps) options.discrete_steps.push_back(scale * step);
      settings.emplace_back(name, options);
    }
  } else {
    for (double tolerance : c_.tolerances) {
      std::snprintf(name, sizeof name, "tol_%g", tolerance);
      SolverOptions options;
      options.max_seconds = c_.max_seconds;
      options.max_iterations = c_.max_iterations;
      options.tolerance = tolerance;
      settings.emplace_back(name, options);
    }
  }
  return settings;
}

nlohmann::json SolverShards::RunShard(const std::string& id, ProgressBar& log) const {
  const auto is_shard = [&id](const auto& entry, const std::string& method) {
    return Label(entry) + "." + method == id;
  };
  for (const auto& entry : c_.scenes) {
    for (const std::string& method : c_.methods) {
      if (!is_shard(entry, method)) continue;
      const std::string name = Name(entry), label = Label(entry);
      Scene scene;
      try {
        scene = entry.task.empty() ? LoadScene(entry.file) : DefaultTask(entry.task);
      } catch (const std::invalid_argument& e) {
        if (entry.file.empty() ||
            std::string(e.what()).find("does not exist") == std::string::npos) {
          throw;
        }
        log.Print("skipping %s: %s\n", name.c_str(), e.what());
        return {{"scene", {{"scene", name}, {"skipped", e.what()}}}};
      }
      const FilterRun run = PrepareFilter(scene, CandidateGrasps(scene), FilterSettings{});
      const ReferenceSearch reference = RunReferenceSearch(scene, run, c_.reference_refinement);
      log.Print("%s: %zu grasps, reference %ld placements, %ld feasible (%.1f s)\n", label.c_str(),
                run.grasps.size(), reference.placements, reference.feasible_count,
                reference.seconds);
      const nlohmann::json manifest = {
          {"scene", name},
          {"grasps", run.grasps.size()},
          {"grasp_detector", scene.grasps.file.empty() ? "antipodal" : "file"},
          {"grasp_seed", scene.grasps.seed},
          {"steps", run.steps},
          {"reference_steps", reference.steps},
          {"reference_placements", reference.placements},
          {"reference_feasible", reference.feasible_count},
          {"d_safe", run.d_safe},
          {"mode", ToString(run.mode)},
          {"voxel", scene.sdf.voxel}};
      std::string summary, per_grasp;
      for (const auto& [setting, options] : Settings(method, run)) {
        CompareRequest request;
        request.methods = {method};
        request.method_settings.solver = options;
        request.reference_refinement = c_.reference_refinement;
        const ComparisonResult result = CompareMethods(scene, run, reference, request);
        const MethodSummary& m = result.summaries.front();
        const std::string prefix = label + "," + setting + ",";
        summary += prefix + SummaryCsvRow(m, reference) + "\n";
        for (const GraspComparison& row : result.per_grasp) {
          per_grasp += prefix + PerGraspCsvRow(row) + "\n";
        }
        if (m.available) {
          log.Print(
              "  %-13s %-10s feasible %3ld  missed %3ld  false %ld  median %8.3f ms  %6.1f s\n",
              method.c_str(), setting.c_str(), m.feasible, m.missed, m.false_feasible,
              m.median_ms_per_grasp, m.total_s);
        } else {
          log.Print("  %-13s %s\n", method.c_str(), m.note.c_str());
        }
      }
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.3f", reference.seconds);
      const std::string timings = id + ",reference," + seconds + "\n";
      return {{"scene", manifest},
              {"summary", summary},
              {"per_grasp", per_grasp},
              {"timings", timings}};
    }
  }
  throw std::invalid_argument("'" + id + "' is not a shard of " + c_.path);
}

MergedTables SolverShards::Merge(const std::vector<nlohmann::json>& results) const {
  std::string summary = "scene,setting," + SummaryCsvHeader() + "\n";
  std::string per_grasp = "scene,setting," + PerGraspCsvHeader() + "\n";
  std::string timings = "shard,stage,seconds\n";
  nlohmann::json scenes = nlohmann::json::array();
  for (size_t i = 0; i < results.size(); ++i) {
    const nlohmann::json& r = results[i];
    if (i % c_.methods.size() == 0) scenes.push_back(r.at("scene"));  // a scene's first method
    if (r.at("scene").contains("skipped")) continue;
    summary += r.at("summary").get<std::string>();
    per_grasp += r.at("per_grasp").get<std::string>();
    timings += r.at("timings").get<std::string>();
  }
  MergedTables merged;
  merged.files = {{"summary.csv", summary}, {"per_grasp.csv", per_grasp}, {"timings.csv", timings}};
  merged.manifest = {
      {"options",
       {{"methods", c_.methods},
        {"discrete_step_scales", c_.discrete_step_scales},
        {"tolerances", c_.tolerances},
        {"reference_refinement", c_.reference_refinement},
        {"max_seconds", c_.max_seconds},
        {"max_iterations", c_.max_iterations},
        {"objective", "max-margin"},
        {"solver_field", "cubic"}}},
      {"scenes", scenes},
      {"notes",
       {"summary.csv and per_grasp.csv hold measured times, and a solver stopped by "
        "max_seconds decides by how far it got: these two tables repeat run to run up to "
        "timing, not byte for byte"}}};
  return merged;
}

}  // namespace

std::unique_ptr<ShardedExperiment> SolverExperiment(const SolverExperimentConfig& config) {
  return std::make_unique<SolverShards>(config);
}

}  // namespace placegrasp
