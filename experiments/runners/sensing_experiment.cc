#include "experiments/runners/sensing_experiment.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/filter/filter_run.h"
#include "core/io/atomic_file.h"
#include "core/io/yaml_reader.h"
#include "core/scene/grasp_proposals.h"
#include "core/util/enum_names.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"
#include "experiments/fixtures/default_tasks.h"
#include "experiments/fixtures/scene_sensing.h"
#include "experiments/fixtures/task_scenarios.h"
#include "solvers/filter_request.h"

namespace placegrasp {
namespace {

// The ways of building the sensed field that the experiment compares.
enum class SensingVariant { kTsdf, kPoissonCholmod, kPoissonIterative };
constexpr EnumName<SensingVariant> kSensingVariantNames[] = {
    {SensingVariant::kTsdf, "tsdf"},
    {SensingVariant::kPoissonCholmod, "poisson-cholmod"},
    {SensingVariant::kPoissonIterative, "poisson-iterative"}};

bool IsTsdf(const std::string& method) {
  return ValueOf(kSensingVariantNames, method, "method") == SensingVariant::kTsdf;
}

Scene TaskScene(const std::string& task, int grasps) {
  if (task.rfind("paper:", 0) == 0) return MakeTaskScenario(task.substr(6), 0, 1, grasps).scene;
  Scene scene = DefaultTask(task);
  scene.grasps.count = grasps;
  return scene;
}

struct Agreement {
  int feasible_true = 0, feasible_sensed = 0, agree = 0, false_feasible = 0, missed = 0;
  int pick_rejected_true = 0, pick_rejected_sensed = 0;
  bool selected_truly_feasible = false;
  int selected = -1;
};

Agreement Compare(const FilterResult& truth, const FilterResult& sensed) {
  Agreement a;
  for (size_t i = 0; i < truth.decisions.size(); ++i) {
    const bool t = truth.decisions[i].feasible(), s = sensed.decisions[i].feasible();
    a.feasible_true += t, a.feasible_sensed += s, a.agree += t == s;
    a.false_feasible += s && !t, a.missed += t && !s;
    a.pick_rejected_true += truth.decisions[i].verdict == GraspVerdict::kPickCollision;
    a.pick_rejected_sensed += sensed.decisions[i].verdict == GraspVerdict::kPickCollision;
  }
  a.selected = sensed.selected;
  a.selected_truly_feasible = sensed.selected >= 0 && truth.decisions[sensed.selected].feasible();
  return a;
}

}  // namespace

SensingExperimentConfig LoadSensingExperimentConfig(const std::string& path) {
  const YamlReader in(path, "experiment");
  return in.Guarded("Experiments", [](const YamlReader& in) {
    const YAML::Node& root = in.root();
    in.ExpectMap(root, "",
                 {"experiment", "tasks", "noise_levels", "voxels", "poisson_cells", "cameras",
                  "methods", "modes", "grasps", "seed"});
    SensingExperimentConfig c;
    c.path = in.file();
    c.tasks = in.StringList(in.Required(root, "tasks", ""), "tasks");
    const YAML::Node levels = in.Required(root, "noise_levels", "");
    if (!levels.IsSequence() || levels.size() == 0) {
      in.Fail(levels, "noise_levels", "expected a non-empty list");
    }
    for (size_t i = 0; i < levels.size(); ++i) {
      c.noise_levels.push_back(
          in.NonNegative(levels[i], "noise_levels[" + std::to_string(i) + "]"));
    }
    c.voxels = in.PositiveList(in.Required(root, "voxels", ""), "voxels");
    c.poisson_cells =
        root["poisson_cells"] ? in.PositiveList(root["poisson_cells"], "poisson_cells") : c.voxels;
    const YAML::Node cameras = in.Required(root, "cameras", "");
    if (!cameras.IsSequence() || cameras.size() == 0) {
      in.Fail(cameras, "cameras", "expected a non-empty list");
    }
    for (size_t i = 0; i < cameras.size(); ++i) {
      c.cameras.push_back(
          static_cast<int>(in.Integer(cameras[i], "cameras[" + std::to_string(i) + "]", 1, 64)));
    }
    const YAML::Node methods = in.Required(root, "methods", "");
    c.methods = in.StringList(methods, "methods");
    for (const std::string& m : c.methods) {
      try {
        (void)ValueOf(kSensingVariantNames, m, "method");
      } catch (const std::invalid_argument& e) {
        in.Fail(methods, "methods", e.what());
      }
    }
    if (root["modes"]) {
      c.modes = in.StringList(root["modes"], "modes");
      for (const std::string& m : c.modes) {
        try {
          ClearanceModeFromString(m);
        } catch (const std::invalid_argument& e) {
          in.Fail(root["modes"], "modes", e.what());
        }
      }
    }
    if (root["grasps"])
      c.grasps = static_cast<int>(in.Integer(root["grasps"], "grasps", 1, 100000));
    if (root["seed"]) c.seed = static_cast<int>(in.Integer(root["seed"], "seed", 0, 1 << 30));
    return c;
  });
}

void RunSensingExperiment(const SensingExperimentConfig& config, const std::string& out_dir,
                          const std::string& commit, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  std::ostringstream csv;
  csv << "task,cameras,noise,method,voxel,mode,grasps,feasible_true,feasible_sensed,agreement,"
         "false_feasible,missed,pick_rejected_true,pick_rejected_sensed,selected_truly_feasible,"
         "build_s,solve_s,grid_s,occupied_voxels,unobserved_voxels,points,triangles\n";
  nlohmann::json tasks = nlohmann::json::array(), failures = nlohmann::json::array();
  long builds_per_capture = 0;
  for (const std::string& method : config.methods) {
    builds_per_capture +=
        static_cast<long>(IsTsdf(method) ? config.voxels.size() : config.poisson_cells.size());
  }
  ProgressBar bar(
      "sensing (field builds)",
      static_cast<long>(config.tasks.size() * config.cameras.size() * config.noise_levels.size()) *
          builds_per_capture,
      progress);
  for (const std::string& task : config.tasks) {
    const Scene scene = TaskScene(task, config.grasps);
    const std::vector<Grasp> grasps = CandidateGrasps(scene);
    std::vector<FilterRequest> modes;
    std::vector<FilterResult> truth;  // per mode, on the true meshes
    for (const std::string& mode : config.modes) {
      modes.emplace_back().settings.mode = ClearanceModeFromString(mode);
      truth.push_back(RunFilter(scene, grasps, modes.back()).filter);
      bar.Print("%s: %zu grasps, %d feasible on the true meshes (%s)\n", task.c_str(),
                grasps.size(), Compare(truth.back(), truth.back()).feasible_true, mode.c_str());
    }
    tasks.push_back({{"task", task}, {"grasps", grasps.size()}});
    for (const int cameras : config.cameras) {
      for (const double noise : config.noise_levels) {
        SenseOptions sense;
        sense.cameras = cameras;
        sense.noise.level = noise;
        sense.noise.seed = config.seed;
        const SceneCapture capture = CaptureScene(scene, sense);
        for (const std::string& method : config.methods) {
          const SensingVariant variant = ValueOf(kSensingVariantNames, method, "method");
          for (const double voxel : IsTsdf(method) ? config.voxels : config.poisson_cells) {
            SensingOptions sensing;
            sensing.tsdf.voxel = voxel;
            sensing.poisson.cell = voxel;
            sensing.method = variant == SensingVariant::kTsdf ? SensedFieldMethod::kTsdf
                                                              : SensedFieldMethod::kPoisson;
            sensing.poisson.solver = variant == SensingVariant::kPoissonIterative
                                         ? PoissonSolver::kIterative
                                         : PoissonSolver::kCholmod;
            SensingReport report;
            Scene sensed;
            try {
              sensed = WithSensedEnvironment(scene, capture, sensing, &report);
            } catch (const std::invalid_argument& e) {  // a failed build is a result too
              csv << task << ',' << cameras << ',' << noise << ',' << method << ',' << voxel
                  << ",,,,,,,,,,,,,,,,,\n";
              failures.push_back({{"task", task},
                                  {"cameras", cameras},
                                  {"noise", noise},
                                  {"method", method},
                                  {"voxel", voxel},
                                  {"error", e.what()}});
              bar.Print("  noise %.2f %-17s voxel %.3f: failed: %s\n", noise, method.c_str(), voxel,
                        e.what());
              bar.Advance();
              continue;
            }
            for (size_t m = 0; m < modes.size(); ++m) {
              const FilterRun run = RunFilter(sensed, grasps, modes[m]);
              const Agreement a = Compare(truth[m], run.filter);
              const double agreement = grasps.empty() ? 1.0 : double(a.agree) / grasps.size();
              csv << task << ',' << cameras << ',' << noise << ',' << method << ',' << voxel << ','
                  << config.modes[m] << ',' << grasps.size() << ',' << a.feasible_true << ','
                  << a.feasible_sensed << ',' << agreement << ',' << a.false_feasible << ','
                  << a.missed << ',' << a.pick_rejected_true << ',' << a.pick_rejected_sensed << ','
                  << (a.selected < 0              ? "none"
                      : a.selected_truly_feasible ? "yes"
                                                  : "no")
                  << ',' << report.seconds << ',' << report.poisson.solve_seconds << ','
                  << run.grid_seconds << ',' << report.occupied_voxels << ','
                  << report.unobserved_voxels << ',' << report.poisson.used_points << ','
                  << report.triangles << '\n';
              bar.Print(
                  "  noise %.2f %-17s voxel %.3f %-12s: agreement %.2f, false feasible %d, "
                  "missed %d, build %.2f s\n",
                  noise, method.c_str(), voxel, config.modes[m].c_str(), agreement,
                  a.false_feasible, a.missed, report.seconds);
            }
            bar.Advance();
          }
        }
      }
    }
  }
  const nlohmann::json manifest = {
      {"experiment", "sensing"},
      {"config", config.path},
      {"commit", commit},
      {"date", UtcNow()},
      {"machine", {{"hardware_threads", std::thread::hardware_concurrency()}}},
      {"options",
       {{"noise_levels", config.noise_levels},
        {"voxels", config.voxels},
        {"cameras", config.cameras},
        {"methods", config.methods},
        {"seed", config.seed},
        {"modes", config.modes},
        {"filter", "discrete, the scene's d_safe and sdf settings"},
        {"unobserved", "occupied"}}},
      {"tasks", tasks},
      {"failed_builds", failures},
      {"outputs", {"sensing.csv"}},
      {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path dir(out_dir);
  OutputFiles outputs;
  outputs.AddText((dir / "sensing.csv").string(), csv.str());
  outputs.AddText((dir / "manifest.json").string(), manifest.dump(1) + "\n");
  outputs.Commit();
}

}  // namespace placegrasp
