#include "experiments/runners/paper_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/io/yaml_reader.h"
#include "core/placement/clearance.h"
#include "core/util/invalid_field.h"
#include "solvers/placement_methods.h"

namespace placegrasp {
namespace {

std::vector<std::string> DefaultMethods() {
  std::vector<std::string> methods = NamesOf(kBaselineNames);
  for (const std::string& m : PlacementMethodNames()) methods.push_back(m);
  return methods;
}

// A list of names, each one of `known`.
// `none_allowed`: an empty list reads as none (of the tasks to ablate, say).
std::vector<std::string> ReadNames(const YamlReader& in, const YAML::Node& node,
                                   const std::string& key, const std::vector<std::string>& known,
                                   const std::string& what, bool none_allowed = false) {
  if (none_allowed && node.IsSequence() && node.size() == 0) return {};
  const std::vector<std::string> names = in.StringList(node, key);
  for (const std::string& name : names) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      in.Fail(node, key, "unknown " + what + " '" + name + "'; use " + JoinAlternatives(known));
    }
  }
  return names;
}

// A list of names of `table`'s values, as those values (ReadNames against the table's names).
template <typename Enum, size_t N>
std::vector<Enum> ReadValues(const YamlReader& in, const YAML::Node& node, const std::string& key,
                             const EnumName<Enum> (&table)[N], const std::string& what,
                             bool none_allowed = false) {
  std::vector<Enum> values;
  for (const std::string& name : ReadNames(in, node, key, NamesOf(table), what, none_allowed)) {
    values.push_back(*FindValue(table, name));
  }
  return values;
}

PoseError ReadPoseError(const YamlReader& in, const YAML::Node& node, const std::string& key,
                        PoseError error) {
  in.ExpectMap(node, key, {"sigma_translation", "sigma_rotation"});
  if (node["sigma_translation"]) {
    error.sigma_translation = in.NonNegative(node["sigma_translation"], key + ".sigma_translation");
  }
  if (node["sigma_rotation"]) {
    error.sigma_rotation = in.NonNegative(node["sigma_rotation"], key + ".sigma_rotation");
  }
  return error;
}

void ReadTrials(const YamlReader& in, const YAML::Node& t, TrialProtocol* p) {
  in.ExpectMap(
      t, "trials",
      {"grasp_seeds", "placements", "perception", "object_error", "target_error", "sensing",
       "in_hand_noise", "discrete_step_scales", "discrete_placement_orders", "bootstrap"});
  if (t["discrete_step_scales"]) {
    p->discrete_step_scales =
        in.PositiveList(t["discrete_step_scales"], "trials.discrete_step_scales");
  }
  if (t["grasp_seeds"]) p->grasp_seeds = in.Integer(t["grasp_seeds"], "trials.grasp_seeds", 1, 100);
  if (t["placements"]) p->placements = in.Integer(t["placements"], "trials.placements", 0, 100);
  if (t["discrete_placement_orders"]) {
    p->discrete_placement_orders =
        ReadValues(in, t["discrete_placement_orders"], "trials.discrete_placement_orders",
                   kPlacementOrderNames, "placement order", true);
  }
  if (t["perception"]) {
    p->perception =
        ReadValues(in, t["perception"], "trials.perception", kPerceptionNames, "perception");
  }
  if (t["object_error"]) {
    p->settings.object =
        ReadPoseError(in, t["object_error"], "trials.object_error", p->settings.object);
  }
  if (t["target_error"]) {
    p->settings.target =
        ReadPoseError(in, t["target_error"], "trials.target_error", p->settings.target);
  }
  if (const YAML::Node s = t["sensing"]) {
    in.ExpectMap(s, "trials.sensing", {"cameras", "noise", "voxel"});
    if (s["cameras"])
      p->settings.sense.cameras = in.Integer(s["cameras"], "trials.sensing.cameras", 1, 16);
    if (s["noise"])
      p->settings.sense.noise.level = in.NonNegative(s["noise"], "trials.sensing.noise");
    if (s["voxel"])
      p->settings.sensing.tsdf.voxel = in.Positive(s["voxel"], "trials.sensing.voxel");
  }
  if (const YAML::Node n = t["in_hand_noise"]) {
    in.ExpectMap(n, "trials.in_hand_noise", {"tasks", "sigma_translation"});
    if (n["tasks"]) {
      p->noise_tasks =
          ReadNames(in, n["tasks"], "trials.in_hand_noise.tasks", PaperTaskNames(), "task", true);
    }
    if (const YAML::Node list = n["sigma_translation"]) {
      const std::string key = "trials.in_hand_noise.sigma_translation";
      if (!list.IsSequence() || list.size() == 0) in.Fail(list, key, "expected a non-empty list");
      p->in_hand_noise.clear();
      for (size_t i = 0; i < list.size(); ++i) {
        p->in_hand_noise.push_back(in.NonNegative(list[i], key + "[" + std::to_string(i) + "]"));
      }
    }
  }
  if (const YAML::Node b = t["bootstrap"]) {
    in.ExpectMap(b, "trials.bootstrap", {"resamples", "seed"});
    if (b["resamples"])
      p->resamples = in.Integer(b["resamples"], "trials.bootstrap.resamples", 1, 1000000);
    if (b["seed"]) p->bootstrap_seed = in.Seed(b["seed"], "trials.bootstrap.seed");
  }
}

PaperExperimentConfig ReadConfig(const YamlReader& in) {
  const YAML::Node& root = in.root();
  in.ExpectMap(root, "",
               {"experiment", "tasks", "meshes", "data", "real_hanging_scene", "scenarios", "seed",
                "prior_breaking", "grasps", "top_k", "methods", "max_seconds", "ablation_tasks",
                "ablation_sets", "oracle", "noise", "sweep", "trials"});
  PaperExperimentConfig c;
  c.kind = in.String(in.Required(root, "experiment", ""), "experiment");
  if (c.kind != "paper_tables" && c.kind != "paper_trials") {
    in.Fail(root["experiment"], "experiment", "must be paper_tables or paper_trials");
  }
  if (root["trials"] && c.kind != "paper_trials") {
    in.Fail(root["trials"], "trials", "belongs to `experiment: paper_trials`");
  }
  if (const YAML::Node t = root["trials"]) ReadTrials(in, t, &c.trials);
  c.path = in.file();
  c.methods = DefaultMethods();
  const std::vector<std::string> tasks = PaperTaskNames(), meshes = {"procedural", "real"};
  if (root["tasks"]) c.tasks = ReadNames(in, root["tasks"], "tasks", tasks, "task");
  const std::filesystem::path folder = std::filesystem::path(in.file()).parent_path();
  c.real = ReadRealMeshSources(in);
  if (root["real_hanging_scene"]) {
    c.real.hanging_scene =
        (folder / in.String(root["real_hanging_scene"], "real_hanging_scene")).string();
  }
  if (root["meshes"]) c.meshes = ReadNames(in, root["meshes"], "meshes", meshes, "meshes");
  if (root["ablation_tasks"]) {
    c.ablation_tasks = ReadNames(in, root["ablation_tasks"], "ablation_tasks", tasks, "task", true);
  }
  if (root["scenarios"]) c.scenarios = in.Integer(root["scenarios"], "scenarios", 1, 1000);
  if (root["seed"]) c.seed = in.Seed(root["seed"], "seed");
  if (const YAML::Node share = root["prior_breaking"]) {
    c.prior_breaking = in.NonNegative(share, "prior_breaking");
    if (c.prior_breaking > 1) in.Fail(share, "prior_breaking", "is a share: use 0 to 1");
  }
  if (const YAML::Node g = root["grasps"]) {
    if (g.IsMap()) {
      const std::vector<std::string> tasks = PaperTaskNames();
      in.ExpectMap(g, "grasps", {tasks.begin(), tasks.end()});
      for (const std::string& task : tasks) {
        const YAML::Node count = g[task];
        const std::string key = "grasps." + task;
        if (count && count.IsMap()) {
          in.ExpectMap(count, key, {"procedural", "real"});
          for (const std::string meshes : {"procedural", "real"}) {
            if (!count[meshes]) continue;
            c.task_grasps[task + "/" + meshes] =
                in.Integer(count[meshes], key + "." + meshes, 1, 100000);
          }
        } else if (count) {
          c.task_grasps[task] = in.Integer(count, key, 1, 100000);
        }
      }
    } else {
      c.grasps = in.Integer(g, "grasps", 1, 100000);
    }
  }
  if (root["top_k"]) c.top_k = in.Integer(root["top_k"], "top_k", 1, 100000);
  if (root["max_seconds"]) c.max_seconds = in.Positive(root["max_seconds"], "max_seconds");
  if (root["methods"]) {
    c.methods = ReadNames(in, root["methods"], "methods", DefaultMethods(), "method");
  }
  if (root["ablation_sets"]) {
    c.ablation_sets =
        ReadValues(in, root["ablation_sets"], "ablation_sets", kPlacingSetKindNames, "placing set");
  }
  if (const YAML::Node o = root["oracle"]) {
    in.ExpectMap(o, "oracle", {"refinement", "motion_step", "pregrasp_distance", "friction"});
    const LengthFields<OracleOptions> fields = {
        {"refinement", &OracleOptions::refinement},
        {"motion_step", &OracleOptions::motion_step},
        {"pregrasp_distance", &OracleOptions::pregrasp_distance},
        {"friction", &OracleOptions::friction}};
    in.ReadLengths(o, "oracle", fields, &c.oracle);
    try {
      c.oracle.Validate();
    } catch (const std::invalid_argument& e) {
      in.Fail(o, "oracle", e.what());
    }
  }
  if (const YAML::Node n = root["noise"]) {
    in.ExpectMap(n, "noise", {"sigma_translation", "sigma_rotation", "draws"});
    if (n["sigma_translation"]) {
      c.noise_translation = in.Positive(n["sigma_translation"], "noise.sigma_translation");
    }
    if (n["sigma_rotation"]) {
      c.noise_rotation = in.Positive(n["sigma_rotation"], "noise.sigma_rotation");
    }
    if (n["draws"]) c.noise_draws = in.Integer(n["draws"], "noise.draws", 0, 100000);
  }
  if (const YAML::Node s = root["sweep"]) {
    in.ExpectMap(s, "sweep", {"d_safe", "step_scales", "methods", "meshes"});
    if (s["meshes"]) c.sweep_meshes = ReadNames(in, s["meshes"], "sweep.meshes", meshes, "meshes");
    if (s["d_safe"]) {
      const YAML::Node list = s["d_safe"];
      if (!list.IsSequence() || list.size() == 0)
        in.Fail(list, "sweep.d_safe", "expected a non-empty list");
      c.sweep_d_safe.clear();
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string key = "sweep.d_safe[" + std::to_string(i) + "]";
        c.sweep_d_safe.push_back(in.Number(list[i], key));
        try {
          CheckDSafe(c.sweep_d_safe.back());
        } catch (const InvalidField& e) {
          in.Fail(list[i], key, e.problem());
        }
      }
    }
    if (s["step_scales"])
      c.sweep_step_scales = in.PositiveList(s["step_scales"], "sweep.step_scales");
    if (s["methods"]) {
      c.sweep_methods = ReadNames(in, s["methods"], "sweep.methods", DefaultMethods(), "method");
    }
  }
  return c;
}

}  // namespace

nlohmann::json GraspCounts(const PaperExperimentConfig& c) {
  nlohmann::json counts = nlohmann::json::object();
  for (const std::string& task : c.tasks) {
    const int procedural = c.GraspsFor(task, "procedural"), real = c.GraspsFor(task, "real");
    counts[task] = procedural == real ? nlohmann::json(procedural)
                                      : nlohmann::json{{"procedural", procedural}, {"real", real}};
  }
  return counts;
}

TrialProtocol::TrialProtocol() {
  constexpr double kDegree = M_PI / 180;
  settings.object = {0.002, kDegree};
  settings.target = {0.002, kDegree};
}

std::vector<std::pair<std::string, std::string>> PaperVariants(const PaperExperimentConfig& c,
                                                               nlohmann::json* skipped) {
  std::vector<std::pair<std::string, std::string>> variants;
  for (const std::string& meshes : c.meshes) {
    if (meshes == "real") {
      for (const std::string& file : {c.real.hanging_scene, c.real.data_dir + "/meshes"}) {
        if (!std::filesystem::exists(file)) {
          (*skipped)["real"] = "'" + file + "' does not exist";
          std::fprintf(stderr, "skipping the real-mesh variants: '%s' does not exist\n",
                       file.c_str());
        }
      }
      if (skipped->contains("real")) continue;
    }
    for (const std::string& task : c.tasks) variants.emplace_back(task, meshes);
  }
  return variants;
}

PaperExperimentConfig LoadPaperExperimentConfig(const std::string& path) {
  const YamlReader in(path, "experiment");
  return in.Guarded("Experiments", [](const YamlReader& reader) { return ReadConfig(reader); });
}

RealMeshSources ReadRealMeshSources(const YamlReader& in) {
  const std::filesystem::path folder = std::filesystem::path(in.file()).parent_path();
  RealMeshSources real{(folder / "../../../shared/data").lexically_normal().string(),
                       (folder / "ycb_mug_ndf_rack.yaml").lexically_normal().string()};
  if (const YAML::Node data = in.root()["data"]) {
    real.data_dir = (folder / in.String(data, "data")).string();
  }
  return real;
}

}  // namespace placegrasp
