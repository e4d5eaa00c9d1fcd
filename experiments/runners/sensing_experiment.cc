#include "experiments/runners/sensing_experiment.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/filter/filter_run.h"
#include "core/io/yaml_reader.h"
#include "core/scene/grasp_proposals.h"
#include "core/util/enum_names.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"
#include "experiments/fixtures/default_tasks.h"
#include "experiments/fixtures/scene_sensing.h"
#include "experiments/fixtures/task_scenarios.h"
#include "experiments/runners/paper_config.h"
#include "experiments/shards/sharded_experiment.h"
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

Scene TaskScene(const std::string& task, int grasps, const RealMeshSources& real) {
  if (task.rfind("paper:", 0) == 0) return MakeTaskScenario(task.substr(6), 0, 1, grasps).scene;
  if (task.rfind("real:", 0) == 0) {
    return MakeTaskScenario(task.substr(5), 0, 1, grasps, &real).scene;
  }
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
                  "methods", "modes", "grasps", "seed", "data"});
    SensingExperimentConfig c;
    c.path = in.file();
    c.real = ReadRealMeshSources(in);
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

namespace {

// One field build of the experiment: a task filmed by some cameras at one noise level, built by
// one method at one voxel, then filtered in every mode.
struct SensingShard {
  std::string task, method;
  int cameras = 0;
  double noise = 0, voxel = 0;
  std::string id() const {
    std::string name = task;
    std::replace(name.begin(), name.end(), ':', '-');
    char text[160];
    std::snprintf(text, sizeof text, "%s.cameras%d.noise%g.%s.voxel%g", name.c_str(), cameras,
                  noise, method.c_str(), voxel);
    return text;
  }
};

class SensingShards : public ShardedExperiment {
 public:
  explicit SensingShards(SensingExperimentConfig config) : c_(std::move(config)) {
    for (const std::string& task : c_.tasks) {
      for (const int cameras : c_.cameras) {
        for (const double noise : c_.noise_levels) {
          for (const std::string& method : c_.methods) {
            for (const double voxel : IsTsdf(method) ? c_.voxels : c_.poisson_cells) {
              units_.push_back({task, method, cameras, noise, voxel});
            }
          }
        }
      }
    }
  }
  std::string kind() const override { return "sensing"; }
  std::vector<std::string> inputs() const override { return {c_.path}; }
  std::vector<std::string> shards() const override { return UnitIds(units_); }
  nlohmann::json RunShard(const std::string& id, ProgressBar& log) const override;
  MergedTables Merge(const std::vector<nlohmann::json>& results) const override;

 private:
  SensingExperimentConfig c_;
  std::vector<SensingShard> units_;
};

nlohmann::json SensingShards::RunShard(const std::string& id, ProgressBar& log) const {
  const SensingShard& u = UnitOfShard(units_, id, c_.path);
  const Scene scene = TaskScene(u.task, c_.grasps, c_.real);
  const std::vector<Grasp> grasps = CandidateGrasps(scene);
  SenseOptions sense;
  sense.cameras = u.cameras;
  sense.noise.level = u.noise;
  sense.noise.seed = c_.seed;
  const SensingVariant variant = ValueOf(kSensingVariantNames, u.method, "method");
  SensingOptions sensing;
  sensing.tsdf.voxel = u.voxel;
  sensing.poisson.cell = u.voxel;
  sensing.method =
      variant == SensingVariant::kTsdf ? SensedFieldMethod::kTsdf : SensedFieldMethod::kPoisson;
  sensing.poisson.solver = variant == SensingVariant::kPoissonIterative ? PoissonSolver::kIterative
                                                                        : PoissonSolver::kCholmod;
  std::ostringstream settings;
  settings << u.task << ',' << u.cameras << ',' << u.noise << ',' << u.method << ',' << u.voxel;
  nlohmann::json result = {{"task", {{"task", u.task}, {"grasps", grasps.size()}}}};
  SensingReport report;
  Scene sensed;
  try {
    sensed = WithSensedEnvironment(scene, CaptureScene(scene, sense), sensing, &report);
  } catch (const std::invalid_argument& e) {  // a failed build is a result too
    log.Print("%s: failed: %s\n", id.c_str(), e.what());
    result["rows"] = settings.str() + ",,,,,,,,,,,,,,\n";
    result["timings"] = "";
    result["failure"] = {{"task", u.task},     {"cameras", u.cameras}, {"noise", u.noise},
                         {"method", u.method}, {"voxel", u.voxel},     {"error", e.what()}};
    return result;
  }
  std::ostringstream rows, timings;
  for (const std::string& mode_name : c_.modes) {
    FilterRequest mode;
    mode.settings.mode = ClearanceModeFromString(mode_name);
    const FilterResult truth = RunFilter(scene, grasps, mode).filter;
    try {
      RequireCertifiable(sensed.environment, mode.settings.mode);
    } catch (const std::invalid_argument& e) {  // the refusal is the result
      rows << settings.str() << ',' << mode_name << ',' << grasps.size() << ",,,,,,,,refused,"
           << report.occupied_voxels << ',' << report.unobserved_voxels << ','
           << report.poisson.used_points << ',' << report.triangles << '\n';
      log.Print("%s %-12s: refused: %s\n", id.c_str(), mode_name.c_str(), e.what());
      continue;
    }
    const FilterRun run = RunFilter(sensed, grasps, mode);
    const Agreement a = Compare(truth, run.filter);
    const double agreement = grasps.empty() ? 1.0 : double(a.agree) / grasps.size();
    rows << settings.str() << ',' << mode_name << ',' << grasps.size() << ',' << a.feasible_true
         << ',' << a.feasible_sensed << ',' << agreement << ',' << a.false_feasible << ','
         << a.missed << ',' << a.pick_rejected_true << ',' << a.pick_rejected_sensed << ','
         << (a.selected < 0              ? "none"
             : a.selected_truly_feasible ? "yes"
                                         : "no")
         << ',' << report.occupied_voxels << ',' << report.unobserved_voxels << ','
         << report.poisson.used_points << ',' << report.triangles << '\n';
    timings << settings.str() << ',' << mode_name << ',' << report.seconds << ','
            << report.poisson.solve_seconds << ',' << run.grid_seconds << '\n';
    log.Print("%s %-12s: agreement %.2f, false feasible %d, missed %d, build %.2f s\n", id.c_str(),
              mode_name.c_str(), agreement, a.false_feasible, a.missed, report.seconds);
  }
  result["rows"] = rows.str();
  result["timings"] = timings.str();
  return result;
}

MergedTables SensingShards::Merge(const std::vector<nlohmann::json>& results) const {
  std::string csv =
      "task,cameras,noise,method,voxel,mode,grasps,feasible_true,feasible_sensed,agreement,"
      "false_feasible,missed,pick_rejected_true,pick_rejected_sensed,selected_truly_feasible,"
      "occupied_voxels,unobserved_voxels,points,triangles\n";
  std::string timings = "task,cameras,noise,method,voxel,mode,build_s,solve_s,grid_s\n";
  nlohmann::json tasks = nlohmann::json::array(), failures = nlohmann::json::array();
  for (size_t i = 0; i < results.size(); ++i) {
    const nlohmann::json& r = results[i];
    if (i == 0 || units_[i].task != units_[i - 1].task) tasks.push_back(r.at("task"));
    csv += r.at("rows").get<std::string>();
    timings += r.at("timings").get<std::string>();
    if (r.contains("failure")) failures.push_back(r.at("failure"));
  }
  MergedTables merged;
  merged.files = {{"sensing.csv", csv}, {"timings.csv", timings}};
  merged.manifest = {{"options",
                      {{"noise_levels", c_.noise_levels},
                       {"voxels", c_.voxels},
                       {"poisson_cells", c_.poisson_cells},
                       {"cameras", c_.cameras},
                       {"methods", c_.methods},
                       {"seed", c_.seed},
                       {"modes", c_.modes},
                       {"filter", "discrete, the scene's d_safe and sdf settings"},
                       {"unobserved", "occupied"}}},
                     {"tasks", tasks},
                     {"failed_builds", failures}};
  return merged;
}

}  // namespace

std::unique_ptr<ShardedExperiment> SensingExperiment(const SensingExperimentConfig& config) {
  return std::make_unique<SensingShards>(config);
}

}  // namespace placegrasp
