#include "experiments/runners/solver_experiment.h"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "core/filter/filter_run.h"
#include "core/io/atomic_file.h"
#include "core/io/yaml_reader.h"
#include "core/scene/grasp_proposals.h"
#include "core/scene/scene.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"
#include "experiments/fixtures/default_tasks.h"
#include "experiments/runners/solver_comparison.h"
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

void RunSolverExperiment(const SolverExperimentConfig& config, const std::string& out_dir,
                         const std::string& commit, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  std::string summary = "scene,setting," + SummaryCsvHeader() + "\n";
  std::string per_grasp = "scene,setting," + PerGraspCsvHeader() + "\n";
  nlohmann::json scenes = nlohmann::json::array();
  long settings_per_scene = 0;
  for (const std::string& method : config.methods) {
    settings_per_scene += static_cast<long>(KindOf(method) == MethodKind::kSampling
                                                ? config.discrete_step_scales.size()
                                                : config.tolerances.size());
  }
  ProgressBar bar("solver comparison (runs)",
                  static_cast<long>(config.scenes.size()) * settings_per_scene, progress);
  for (const auto& entry : config.scenes) {
    const std::string name = entry.task.empty() ? entry.file : entry.task;
    if (!entry.file.empty() && !std::filesystem::is_regular_file(entry.file)) {
      throw std::invalid_argument(config.path + ": scene file '" + entry.file +
                                  "' does not exist or is not a file");
    }
    Scene scene;
    try {
      scene = entry.task.empty() ? LoadScene(entry.file) : DefaultTask(entry.task);
    } catch (const std::invalid_argument& e) {
      if (entry.file.empty() || std::string(e.what()).find("does not exist") == std::string::npos) {
        throw;
      }
      bar.Print("skipping %s: %s\n", name.c_str(), e.what());
      bar.Advance(settings_per_scene);
      scenes.push_back({{"scene", name}, {"skipped", e.what()}});
      continue;
    }
    const std::string label = std::filesystem::path(name).stem().string();
    const FilterRun run = PrepareFilter(scene, CandidateGrasps(scene), FilterSettings{});
    const ReferenceSearch reference = RunReferenceSearch(scene, run, config.reference_refinement);
    bar.Print("%s: %zu grasps, reference %ld placements, %ld feasible (%.1f s)\n", label.c_str(),
              run.grasps.size(), reference.placements, reference.feasible_count, reference.seconds);
    scenes.push_back({{"scene", name},
                      {"grasps", run.grasps.size()},
                      {"grasp_detector", scene.grasps.file.empty() ? "antipodal" : "file"},
                      {"grasp_seed", scene.grasps.seed},
                      {"steps", run.steps},
                      {"reference_steps", reference.steps},
                      {"reference_placements", reference.placements},
                      {"reference_feasible", reference.feasible_count},
                      {"reference_s", reference.seconds},
                      {"d_safe", run.d_safe},
                      {"mode", ToString(run.mode)},
                      {"voxel", scene.sdf.voxel}});
    for (const std::string& method : config.methods) {
      struct Setting {
        std::string name;
        SolverOptions options;
      };
      std::vector<Setting> settings;
      SolverOptions base;
      base.max_seconds = config.max_seconds;
      base.max_iterations = config.max_iterations;
      if (KindOf(method) == MethodKind::kSampling) {
        for (double scale : config.discrete_step_scales) {
          char name[32];
          std::snprintf(name, sizeof name, "step_x%g", scale);
          Setting s{name, base};
          for (double step : run.steps) s.options.discrete_steps.push_back(scale * step);
          settings.push_back(s);
        }
      } else {
        for (double tolerance : config.tolerances) {
          char name[32];
          std::snprintf(name, sizeof name, "tol_%g", tolerance);
          Setting s{name, base};
          s.options.tolerance = tolerance;
          settings.push_back(s);
        }
      }
      for (const Setting& setting : settings) {
        CompareRequest request;
        request.methods = {method};
        request.method_settings.solver = setting.options;
        request.reference_refinement = config.reference_refinement;
        const ComparisonResult result = CompareMethods(scene, run, reference, request);
        const MethodSummary& m = result.summaries.front();
        const std::string prefix = label + "," + setting.name + ",";
        summary += prefix + SummaryCsvRow(m, reference) + "\n";
        for (const GraspComparison& row : result.per_grasp) {
          per_grasp += prefix + PerGraspCsvRow(row) + "\n";
        }
        if (m.available) {
          bar.Print(
              "  %-13s %-10s feasible %3ld  missed %3ld  false %ld  median %8.3f ms  %6.1f s\n",
              method.c_str(), setting.name.c_str(), m.feasible, m.missed, m.false_feasible,
              m.median_ms_per_grasp, m.total_s);
        } else {
          bar.Print("  %-13s %s\n", method.c_str(), m.note.c_str());
        }
        bar.Advance();
      }
    }
  }
  const nlohmann::json manifest = {
      {"experiment", "solver_comparison"},
      {"config", config.path},
      {"commit", commit},
      {"date", UtcNow()},
      {"machine", {{"hardware_threads", std::thread::hardware_concurrency()}}},
      {"options",
       {{"methods", config.methods},
        {"discrete_step_scales", config.discrete_step_scales},
        {"tolerances", config.tolerances},
        {"reference_refinement", config.reference_refinement},
        {"max_seconds", config.max_seconds},
        {"max_iterations", config.max_iterations},
        {"objective", "max-margin"},
        {"solver_field", "cubic"}}},
      {"scenes", scenes},
      {"outputs", {"summary.csv", "per_grasp.csv"}},
      {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path dir(out_dir);
  OutputFiles outputs;
  outputs.AddText((dir / "summary.csv").string(), summary);
  outputs.AddText((dir / "per_grasp.csv").string(), per_grasp);
  outputs.AddText((dir / "manifest.json").string(), manifest.dump(1) + "\n");
  outputs.Commit();
}

}  // namespace placegrasp
