// The `placegrasp` command line: parse, call the libraries, print. Errors are one sentence on
// stderr and a non-zero exit; outputs appear whole or not at all.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/filter/result_json.h"
#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_report.h"
#include "core/io/atomic_file.h"
#include "core/io/json_pose.h"
#include "core/scene/grasp_proposals.h"
#include "core/scene/grasps_request.h"
#include "core/scene/scene.h"
#include "core/util/invalid_field.h"
#include "experiments/fixtures/default_tasks.h"
#include "experiments/fixtures/scene_sensing.h"
#include "experiments/fixtures/task_scenarios.h"
#include "experiments/runners/experiment_runner.h"
#include "experiments/runners/paper_experiment.h"
#include "experiments/runners/solver_comparison.h"
#include "experiments/shards/shard_runner.h"
#include "experiments/trials/trial_runner.h"
#include "output/result_mesh.h"
#include "output/result_viewer.h"
#include "output/trial_replay.h"
#include "solvers/filter_request.h"
#include "solvers/placement_methods.h"

namespace placegrasp {
namespace {

constexpr int kInputError = 2;

// An InvalidField's field as this front end names it: its flag.
std::string Flag(const std::string& field) {
  std::string flag = "--" + field;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

// The command-line words of the enums, parsed into the request after CLI11 has read them.
struct EnumArguments {
  std::string mode = ToString(ClearanceMode::kConservative);
  std::string objective = ToString(PlacementProblemOptions{}.objective);
  std::string solver_field = ToString(SolverField::kCubic);
  std::string placement_order = ToString(PlacementOrder::kGrid);
  std::optional<std::string> motion;            // unset: the scene's
  std::optional<std::string> object_clearance;  // unset: the scene's
};

const char kSolverGroup[] = "Continuous solvers";

void AddSolverOptions(CLI::App* command, MethodSettings* m, EnumArguments* e) {
  const auto add = [&](const std::string& flag, auto* value, const std::string& help) {
    command->add_option(flag, *value, help)->capture_default_str()->group(kSolverGroup);
  };
  add("--objective", &e->objective, NameList(kPlacementObjectiveNames));
  add("--margin-cap", &m->problem.margin_cap,
      "max-margin: stop improving once every constraint clears by this [m]");
  add("--buffer", &m->problem.buffer,
      "clearance asked beyond the checker's bound, against interpolation error [m]");
  add("--solver-field", &e->solver_field, NameList(kSolverFieldNames));
  add("--max-iterations", &m->solver.max_iterations, "per local solve");
  add("--max-seconds", &m->solver.max_seconds, "per grasp");
  add("--tolerance", &m->solver.tolerance, "convergence tolerance");
  add("--starts", &m->solver.starts, "hybrid: seeds refined");
  add("--local", &m->solver.local, "hybrid and nlopt-direct: the local refiner");
}

void AddSettingsOptions(CLI::App* command, FilterSettings* s, EnumArguments* e, bool* quiet) {
  command->add_option("--mode", e->mode, "clearance decision: " + NameList(kClearanceModeNames))
      ->capture_default_str();
  command->add_option("--d-safe", s->d_safe, "clearance margin in metres (overrides the scene)");
  command->add_option("--step-linear", s->step_linear, "step of every linear factor [m]");
  command->add_option("--step-angle", s->step_angle, "step of every rotation factor [rad]");
  command->add_option("--motion", e->motion,
                      "certify the approach, lift, place leg and retreat (checked), or only g0 "
                      "and g_f (none); default: the scene's `motion:`");
  command->add_option("--object-clearance", e->object_clearance,
                      "check the placed object against the environment but its support, at x_f "
                      "and along the place leg (on | off); default: the scene's "
                      "`object_clearance:`");
  command->add_option("--object-margin", s->object_margin,
                      "clearance the placed object keeps [m]; turns the check on");
  command->add_flag("--quiet", *quiet, "no progress bars");
}

void ApplyEnums(const EnumArguments& e, bool quiet, FilterSettings* s, MethodSettings* m) {
  s->mode = FieldValue(kClearanceModeNames, e.mode, "mode");
  s->progress = !quiet;
  if (e.motion) s->motion = FieldValue(kMotionModeNames, *e.motion, "motion");
  if (e.object_clearance) {
    s->object_clearance = FieldValue(kSwitchNames, *e.object_clearance, "object_clearance");
  }
  m->problem.objective = FieldValue(kPlacementObjectiveNames, e.objective, "objective");
  m->field = FieldValue(kSolverFieldNames, e.solver_field, "solver_field");
  m->placement_order = FieldValue(kPlacementOrderNames, e.placement_order, "placement_order");
}

struct FilterArguments {
  std::string scene, out, export_ply, gripper;
  FilterRequest request;
  EnumArguments enums;
  bool quiet = false;
};

void PrintSummary(const FilterRun& run) {
  std::printf("%-32s %ld\n", "grasps", static_cast<long>(run.grasps.size()));
  std::printf("%-32s %ld\n", "placements per grasp", static_cast<long>(run.placements.size()));
  const std::vector<long> counts = run.filter.VerdictCounts();
  for (const auto& [verdict, name] : kGraspVerdictNames) {
    const long count = counts[static_cast<int>(verdict)];
    const bool two_pose_reason =
        verdict == GraspVerdict::kPickCollision || verdict == GraspVerdict::kNoFeasiblePlacement;
    if (verdict == GraspVerdict::kOk) {
      std::printf("%-32s %ld\n", "feasible (ok)", count);
    } else if (two_pose_reason || run.motions) {
      std::printf("%-32s %ld\n", ("rejected: " + std::string(name)).c_str(), count);
    }
  }
  std::printf("%-32s %s\n", "motions",
              run.motions ? "approach, lift, place leg, retreat certified" : "none (g0 and g_f)");
  if (run.object) {
    std::printf("%-32s margin %.4f m, blocks %ld of %ld placements\n", "object clearance",
                run.object->settings().margin,
                ObjectClearanceChecker::CountBlocked(run.object_at_placements),
                static_cast<long>(run.placements.size()));
  }
  if (run.filter.selected >= 0) {
    const Grasp& g = run.grasps[run.filter.selected];
    std::printf("%-32s grasp %d (quality %.3f, width %.4f m)\n", "selected", g.id, g.quality,
                g.width);
  } else {
    std::printf("%-32s none (no grasp is task-feasible)\n", "selected");
  }
  std::printf("%-32s %s, d_safe %.4f m\n", "clearance", ToString(run.mode), run.d_safe);
  if (run.grid) {
    const auto& dims = run.grid->lattice().dims;
    std::printf("%-32s %d x %d x %d at %.4f m, %.2f s\n", "sdf grid", dims.x(), dims.y(), dims.z(),
                run.grid->lattice().voxel, run.grid_seconds);
  }
  std::printf("%-32s %.3f s (total %.3f s)\n", "filter", run.filter.seconds, run.total_seconds);
}

void WriteRunOutputs(const Scene& scene, const FilterRun& run, const std::string& result_path,
                     const std::string& ply_path, OutputFiles* outputs) {
  outputs->AddText(result_path, ResultToJson(scene, run).dump(1) + "\n");
  if (!ply_path.empty()) {
    outputs->Add(ply_path, [&](const std::string& temporary) {
      WritePly(ResultVisualisation(scene, run), temporary);
    });
  }
}

int RunFilterCommand(FilterArguments a) {
  CheckOutputPaths({a.scene, a.gripper}, {a.out, a.export_ply});
  ApplyEnums(a.enums, a.quiet, &a.request.settings, &a.request.method_settings);
  a.request.Validate();  // before the scene is loaded
  Scene scene = LoadScene(a.scene, !a.quiet);
  // The scene's candidates, proposed with its own gripper, judged with the --gripper one.
  const std::vector<Grasp> grasps = CandidateGrasps(scene);
  if (!a.gripper.empty()) scene.gripper = ReadGripperFile(a.gripper);
  const FilterRun run = RunFilter(scene, grasps, a.request);
  OutputFiles outputs;
  WriteRunOutputs(scene, run, a.out, a.export_ply, &outputs);
  outputs.Commit();
  PrintSummary(run);
  std::printf("wrote %s%s%s\n", a.out.c_str(), a.export_ply.empty() ? "" : " and ",
              a.export_ply.c_str());
  return 0;
}

int RunDemo(const std::string& task, const std::string& out_dir, bool quiet) {
  CheckOutputFolder(out_dir, "--out");
  Scene scene = DefaultTask(task);
  const std::filesystem::path dir(out_dir);
  scene.path = (dir / "scene.yaml").string();
  FilterRequest request;
  request.settings.progress = !quiet;
  const FilterRun run = RunFilter(scene, CandidateGrasps(scene), request);
  std::filesystem::create_directories(out_dir);  // after the run: an interrupted one leaves none
  OutputFiles outputs;
  outputs.AddText((dir / "scene.yaml").string(), SceneToYaml(scene, "grasps.json"));
  outputs.AddText((dir / "grasps.json").string(), GraspsToJson(run.grasps));
  WriteRunOutputs(scene, run, (dir / "result.json").string(), (dir / "scene.ply").string(),
                  &outputs);
  outputs.AddText((dir / "view.html").string(),
                  ResultViewerPage(scene, ResultToJson(scene, run), "placegrasp demo: " + task));
  outputs.Commit();
  std::printf("task %s\n", task.c_str());
  PrintSummary(run);
  std::printf("wrote %s/{scene.yaml, grasps.json, result.json, scene.ply, view.html}\n",
              out_dir.c_str());
  std::printf("repeat with: placegrasp filter %s/scene.yaml --out %s/result.json\n",
              out_dir.c_str(), out_dir.c_str());
  return 0;
}

struct CompareArguments {
  std::string scene, out, per_grasp, methods;
  CompareRequest request;
  EnumArguments enums;
  bool quiet = false;
};

std::vector<std::string> SplitMethods(const std::string& list) {
  if (list == "all") return PlacementMethodNames();
  std::vector<std::string> methods;
  std::stringstream stream(list);
  for (std::string m; std::getline(stream, m, ',');) {
    if (!m.empty()) methods.push_back(m);
  }
  return methods;
}

int RunCompareCommand(CompareArguments a) {
  CheckOutputPaths({a.scene}, {a.out, a.per_grasp});
  ApplyEnums(a.enums, a.quiet, &a.request.settings, &a.request.method_settings);
  a.request.methods = SplitMethods(a.methods);
  a.request.Validate();  // before the scene is loaded
  const Scene scene = LoadScene(a.scene, !a.quiet);
  const ComparisonResult result = RunComparison(scene, CandidateGrasps(scene), a.request);
  OutputFiles outputs;
  outputs.AddText(a.out, SummaryCsv(result));
  if (!a.per_grasp.empty()) outputs.AddText(a.per_grasp, PerGraspCsv(result));
  outputs.Commit();
  std::printf(
      "%ld grasps; reference: discrete at steps / %g (%ld placements), %ld feasible, %.2f s\n",
      result.grasps, a.request.reference_refinement, result.reference.placements,
      result.reference.feasible_count, result.reference.seconds);
  std::printf("%-14s %8s %6s %8s %6s %6s %9s %11s %8s\n", "method", "feasible", "agree", "false_f",
              "missed", "extra", "median_ms", "sdf/grasp", "total_s");
  for (const MethodSummary& m : result.summaries) {
    if (!m.available) {
      std::printf("%-14s %s\n", m.method.c_str(), m.note.c_str());
      continue;
    }
    std::printf("%-14s %8ld %6ld %8ld %6ld %6ld %9.3f %11.0f %8.2f\n", m.method.c_str(), m.feasible,
                m.agree_with_reference, m.false_feasible, m.missed, m.extra, m.median_ms_per_grasp,
                m.sdf_evals_per_grasp, m.total_s);
  }
  std::printf("wrote %s%s%s\n", a.out.c_str(), a.per_grasp.empty() ? "" : " and ",
              a.per_grasp.c_str());
  return 0;
}

struct GraspsArguments {
  GraspsRequest request;
  std::string out, export_ply;
  bool quiet = false;
};

// `placegrasp grasps`: propose grasps on a scene's object or a bare mesh (frame O = world).
int RunGraspsCommand(GraspsArguments a) {
  CheckOutputPaths({a.request.input}, {a.out, a.export_ply});
  a.request.progress = !a.quiet;
  const GraspsRun run = ProposeGrasps(a.request);
  const GraspSource& source = run.scene.grasps;
  std::printf("%-32s %zu of %d requested (%s)\n", "grasps", run.grasps.size(), source.count,
              source.file.empty() ? source.detector.c_str() : source.file.c_str());
  if (run.report.views.empty()) {
    for (const auto& [name, n] : run.by_source) std::printf("  %-26s %d\n", name.c_str(), n);
  }
  for (const ViewReport& v : run.report.views) {
    std::printf(
        "  %-40s %4d kept; %d planar, %d lifted and examined, dropped: %d under the "
        "support, %d holding a seen point, %d failing the mesh antipodal test\n",
        v.name.c_str(), v.chosen, v.planar, v.examined, v.below_support, v.holds_seen_point,
        v.failed_verification);
  }
  std::printf("%-32s", "parts");
  for (const auto& [name, n] : run.by_part) std::printf(" %s %d", name.c_str(), n);
  const auto ok = run.by_verdict.find("ok");
  std::printf("\n%-32s %d of %zu pass (exact mesh, friction %.2f)", "antipodal check",
              ok == run.by_verdict.end() ? 0 : ok->second, run.grasps.size(), source.friction);
  for (const auto& [name, n] : run.by_verdict) {
    if (name != "ok") std::printf(", %s %d", name.c_str(), n);
  }
  std::printf("\n");

  OutputFiles outputs;
  outputs.AddText(a.out, GraspsToJson(run.grasps));
  if (!a.export_ply.empty()) {
    const GripperModel gripper(run.scene.gripper, run.scene.sdf.sample_spacing);
    outputs.Add(a.export_ply, [&](const std::string& temporary) {
      WritePly(GraspsVisualisation(run.scene.object.mesh_O.Transformed(run.scene.object.X_WO0),
                                   run.grasps, gripper),
               temporary);
    });
  }
  outputs.Commit();
  std::printf("wrote %s%s%s\n", a.out.c_str(), a.export_ply.empty() ? "" : " and ",
              a.export_ply.c_str());
  return 0;
}

int RunView(const std::string& result, const std::string& out) {
  CheckOutputPaths({result}, {out});
  OutputFiles outputs;
  outputs.AddText(out, ResultFileViewerPage(result));
  outputs.Commit();
  std::printf("wrote %s; open it in a browser (it needs no network)\n", out.c_str());
  return 0;
}

struct TrialArguments {
  std::string scene, result, out, html, gripper;
  std::optional<int> grasp;  // unset: the result's selected grasp
  TrialRequest request;
  bool quiet = false;
};

int RunTrialCommand(TrialArguments a) {
  CheckOutputPaths({a.scene, a.result, a.gripper}, {a.out, a.html});
  a.request.grasp = a.grasp;
  a.request.keyframes = !a.html.empty();
  a.request.progress = !a.quiet;
  a.request.Validate();  // before the scene is loaded
  Scene scene = LoadScene(a.scene, !a.quiet);
  const nlohmann::json result = ReadJsonFile(a.result, "result");
  // The gripper that judged the result (its --gripper file), unless --gripper names another.
  const nlohmann::json judged = result.value("gripper", nlohmann::json::object());
  if (a.gripper.empty() && judged.contains("file") && judged["file"].is_string()) {
    a.gripper = judged["file"].get<std::string>();
  }
  if (!a.gripper.empty()) scene.gripper = ReadGripperFile(a.gripper);
  const TrialReport report = RunTrials(scene, result, a.request);
  nlohmann::json document = TrialReportToJson(report);
  OutputFiles outputs;
  if (!a.html.empty()) {
    outputs.AddText(
        a.html,
        TrialReplayPage(scene, document,
                        "placegrasp trial: " + std::filesystem::path(a.scene).filename().string()));
  }
  for (nlohmann::json& trial : document["trials"]) trial.erase("keyframes");
  outputs.AddText(a.out, document.dump(2) + "\n");
  outputs.Commit();
  for (const TrialOutcome& t : report.trials) {
    std::printf("grasp %d: %s (%s: %s)\n", t.grasp, t.success ? "success" : "failure",
                ToString(t.stage), t.reason.c_str());
  }
  std::printf("%d of %zu trials succeeded; wrote %s%s%s\n", document["successes"].get<int>(),
              report.trials.size(), a.out.c_str(), a.html.empty() ? "" : " and ", a.html.c_str());
  return 0;
}

struct ExperimentArguments {
  std::string config, out, commit = "unknown", shard;
  bool sweep = false, list_shards = false, pending = false, merge = false, quiet = false;
  int jobs = 1;
};

void AddExperimentOptions(CLI::App* cmd, ExperimentArguments* a) {
  cmd->add_option("config", a->config, "experiment file (YAML)")->required();
  cmd->add_option("--out,--out-dir", a->out, "output folder (tables; shard files in shards/)")
      ->required();
  cmd->add_option("--commit", a->commit, "code version recorded in every shard and the manifest")
      ->capture_default_str();
  CLI::Option* list = cmd->add_flag("--list-shards", a->list_shards, "print the shard IDs");
  cmd->add_flag("--pending", a->pending, "with --list-shards: only those without a file yet")
      ->needs(list);
  CLI::Option* shard = cmd->add_option("--shard", a->shard, "run one shard, write shards/ID.json");
  CLI::Option* merge = cmd->add_flag("--merge", a->merge, "build the tables from the shard files");
  CLI::Option* jobs =
      cmd->add_option("--jobs", a->jobs, "shards run at once, each in its own process")
          ->check(CLI::Range(1, 256))
          ->capture_default_str();
  list->excludes(shard, merge, jobs);
  shard->excludes(merge, jobs);
  merge->excludes(jobs);
  cmd->add_flag("--quiet", a->quiet, "no progress bars");
}

int RunExperimentCommand(const ExperimentArguments& a) {
  CheckOutputFolder(a.out, "--out");
  const std::unique_ptr<ShardedExperiment> experiment = LoadExperiment(a.config, a.sweep);
  ShardRunOptions options;
  options.out_dir = a.out;
  options.commit = a.commit;
  options.jobs = a.jobs;
  options.progress = !a.quiet;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  options.shard_command = [&a, &self](const std::string& id) {
    return std::vector<std::string>{self,     a.sweep ? "sweep" : "experiment",
                                    a.config, "--out",
                                    a.out,    "--commit",
                                    a.commit, "--shard",
                                    id,       "--quiet"};
  };
  if (a.list_shards) {
    for (const std::string& id : ListShards(*experiment, options, a.pending)) {
      std::printf("%s\n", id.c_str());
    }
    return 0;
  }
  if (!a.shard.empty()) {
    const bool ran = RunOneShard(*experiment, a.shard, options);
    std::printf("%s %s/shards/%s.json\n", ran ? "wrote" : "already done:", a.out.c_str(),
                a.shard.c_str());
    return 0;
  }
  const std::vector<std::string> files =
      a.merge ? MergeShards(*experiment, options) : RunAllShards(*experiment, options);
  std::string names;
  for (const std::string& f : files) names += (names.empty() ? "" : ", ") + f;
  std::printf("wrote %s/{%s}\n", a.out.c_str(), names.c_str());
  return 0;
}

int RunInspect(const std::string& path, double scale) {
  const TriangleMesh mesh = LoadMesh(path).Scaled(scale);
  const MeshReport report = AnalyseMesh(mesh);
  std::printf("mesh %s (scale %g)\n%s", path.c_str(), scale, FormatMeshReport(report).c_str());
  // Whether `filter` takes it as the object: a plausible size in metres, faces outward, and an
  // inside (grasp contacts and the exact clearance check need one).
  try {
    CheckMeshPlausible(report, MeshRole::kObject, "it");
    if (!report.closed) {
      throw std::invalid_argument("it is not closed (" + std::to_string(report.boundary_edges) +
                                  " boundary edges), so its inside is undefined; close its holes");
    }
    std::printf("as an object      accepted (a plausible size in metres, closed, faces outward)\n");
  } catch (const std::invalid_argument& e) {
    std::printf("as an object      refused: %s\n", e.what());
  }
  return 0;
}

struct SenseArguments {
  std::string input, out, method = "tsdf";
  std::optional<std::string> solver;  // cholmod by default; poisson only
  int cameras = 2;
  double noise = 1.0, voxel = 0.004;
  std::int64_t seed = 0;  // signed, so that -1 is refused rather than wrapped
};

// A scene file, a built-in task (mug-hanging) or a paper task's first scenario (paper:mug-placing).
Scene SceneFromInput(const std::string& input) {
  if (input.rfind("paper:", 0) == 0) return MakeTaskScenario(input.substr(6), 0, 1).scene;
  for (const std::string& task : DefaultTaskNames()) {
    if (input == task) return DefaultTask(task);
  }
  return LoadScene(input);
}

int RunSense(const SenseArguments& a) {
  CheckOutputFolder(a.out, "--out");
  if (std::filesystem::is_directory(a.out)) {  // the input may be the scene.yaml sense writes
    CheckOutputPaths({a.input}, {(std::filesystem::path(a.out) / "scene.yaml").string()});
  }
  SenseOptions options;
  options.cameras = a.cameras;
  options.noise.level = a.noise;
  if (a.seed < 0) throw std::invalid_argument("--seed must be ≥ 0, got " + std::to_string(a.seed));
  options.noise.seed = static_cast<std::uint64_t>(a.seed);
  options.sensing.method = SensedFieldMethodFromString(a.method);
  if (a.solver && options.sensing.method != SensedFieldMethod::kPoisson) {
    throw std::invalid_argument("--solver applies to --method poisson only");
  }
  options.sensing.poisson.solver = PoissonSolverFromString(a.solver.value_or("cholmod"));
  if (!(a.voxel > 0)) throw std::invalid_argument("--voxel must be a positive length in metres");
  options.sensing.tsdf.voxel = a.voxel;
  options.Validate();
  const Scene scene = SceneFromInput(a.input);
  const SceneCapture capture = CaptureScene(scene, options);
  const std::vector<std::string> files = WriteSceneCapture(scene, capture, options, a.out);
  std::printf("filmed %s with %zu environment cameras and %zu object views (noise level %g)\n",
              a.input.c_str(), capture.environment.views.size(), capture.object.views.size(),
              a.noise);
  std::printf("wrote %zu files to %s; the sensor-only scene is %s/scene.yaml\n", files.size(),
              a.out.c_str(), a.out.c_str());
  std::printf("next: placegrasp filter %s/scene.yaml --out %s/result.json\n", a.out.c_str(),
              a.out.c_str());
  return 0;
}

int Main(int argc, char** argv) {
  CLI::App app{"placegrasp: task-oriented picking under placing constraints"};
  app.require_subcommand(1);

  FilterArguments filter;
  CLI::App* filter_cmd = app.add_subcommand("filter", "decide which grasps are task-feasible");
  filter_cmd->add_option("scene", filter.scene, "scene file (YAML)")->required();
  filter_cmd->add_option("--out", filter.out, "result file (JSON)")->required();
  filter_cmd
      ->add_option("--method", filter.request.method,
                   "placement search: " + PlacementMethodList(" | "))
      ->capture_default_str();
  AddSettingsOptions(filter_cmd, &filter.request.settings, &filter.enums, &filter.quiet);
  filter_cmd->add_flag("--all-placements", filter.request.method_settings.all_placements,
                       "check every placement instead of stopping at the first feasible one");
  filter_cmd
      ->add_option("--placement-order", filter.enums.placement_order,
                   "the order the discrete search tries placements in, so which clear one is "
                   "the witness: " +
                       NameList(kPlacementOrderNames) + " (the set's nominal first, then outward)")
      ->capture_default_str();
  filter_cmd->add_option("--export-ply", filter.export_ply,
                         "also write a coloured PLY of the result");
  filter_cmd->add_option("--gripper", filter.gripper,
                         "judge the scene's grasps with the gripper of this file (YAML, a "
                         "gripper: mapping)");
  AddSolverOptions(filter_cmd, &filter.request.method_settings, &filter.enums);

  CompareArguments compare;
  CLI::App* compare_cmd =
      app.add_subcommand("compare", "run several placement methods on the same grasps");
  compare_cmd->add_option("scene", compare.scene, "scene file (YAML)")->required();
  compare_cmd
      ->add_option("--methods", compare.methods,
                   "comma-separated methods, or all: " + PlacementMethodList(" | "))
      ->required();
  compare_cmd->add_option("--out", compare.out, "summary, one row per method (CSV)")->required();
  compare_cmd->add_option("--per-grasp", compare.per_grasp, "one row per grasp and method (CSV)");
  compare_cmd
      ->add_option("--reference-refinement", compare.request.reference_refinement,
                   "the reference is the discrete search at every step divided by this")
      ->capture_default_str();
  AddSettingsOptions(compare_cmd, &compare.request.settings, &compare.enums, &compare.quiet);
  AddSolverOptions(compare_cmd, &compare.request.method_settings, &compare.enums);

  bool quiet = false;
  ExperimentArguments experiment, sweep;
  sweep.sweep = true;
  CLI::App* experiment_cmd = app.add_subcommand(
      "experiment", "run a published experiment from its config, as resumable shards");
  AddExperimentOptions(experiment_cmd, &experiment);
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "run a paper_tables config's sweep (d_safe x set steps x methods) as shards");
  AddExperimentOptions(sweep_cmd, &sweep);

  std::string task = "mug-hanging", demo_out = "placegrasp_demo";
  CLI::App* demo_cmd = app.add_subcommand("demo", "run a built-in task end to end");
  demo_cmd->add_option("--task", task, "built-in task")->capture_default_str();
  demo_cmd->add_option("--out", demo_out, "output folder")->capture_default_str();
  demo_cmd->add_flag("--quiet", quiet, "no progress bars");

  GraspsArguments grasps;
  GraspsRequest& proposal = grasps.request;
  CLI::App* grasps_cmd =
      app.add_subcommand("grasps", "propose grasp candidates on a scene's object or a mesh");
  grasps_cmd->add_option("input", proposal.input, "scene file (YAML) or object mesh")->required();
  grasps_cmd->add_option("--out", grasps.out, "grasps file (JSON, world frame)")->required();
  grasps_cmd->add_option("--detector", proposal.detector,
                         "multiview | antipodal (default: the scene's, or multiview for a mesh)");
  grasps_cmd->add_option("--count", proposal.count, "grasps wanted (default: the scene's, or 200)");
  grasps_cmd->add_option("--seed", proposal.seed, "random seed (default: the scene's, or 0)");
  grasps_cmd->add_option("--friction", proposal.friction, "Coulomb friction coefficient (0.5)");
  grasps_cmd->add_option("--views", proposal.views, "multiview: views, one from the top (3)");
  grasps_cmd
      ->add_option("--kind", proposal.kind, "part labels: auto | " + NameList(kObjectKindNames))
      ->capture_default_str();
  grasps_cmd->add_option("--gripper", proposal.gripper, "mesh input: gripper preset (generic)");
  grasps_cmd->add_option("--scale", proposal.scale,
                         "mesh input: scale applied to the vertices (1)");
  grasps_cmd->add_option("--export-ply", grasps.export_ply,
                         "also write a PLY of the grippers coloured by view");
  grasps_cmd->add_flag("--quiet", grasps.quiet, "no progress bars");

  std::string view_result, view_out;
  CLI::App* view_cmd =
      app.add_subcommand("view", "write a self-contained HTML page showing a filter result");
  view_cmd->add_option("result", view_result, "result file of filter or demo (JSON)")->required();
  view_cmd->add_option("--out", view_out, "page to write (HTML)")->required();

  TrialArguments trial;
  CLI::App* trial_cmd = app.add_subcommand(
      "trial", "execute a result's grasp and its witness placement in physics (MuJoCo)");
  trial_cmd->add_option("scene", trial.scene, "scene file (YAML) with a task: block")->required();
  trial_cmd->add_option("--result", trial.result, "result file of filter or demo (JSON)")
      ->required();
  trial_cmd->add_option("--out", trial.out, "trial report to write (JSON)")->required();
  trial_cmd->add_option("--grasp", trial.grasp, "the grasp id to execute (default: the selected)");
  trial_cmd->add_flag("--all", trial.request.all, "execute every feasible grasp");
  trial_cmd->add_option("--html", trial.html, "also write a replay page (HTML)");
  trial_cmd->add_option("--gripper", trial.gripper,
                        "execute with the gripper of this file (YAML, a gripper: mapping; "
                        "default: the one the result was judged with)");
  trial_cmd->add_option("--timestep", trial.request.physics.timestep, "physics time step [s]")
      ->capture_default_str();
  trial_cmd
      ->add_option("--object-voxel", trial.request.physics.object_voxel,
                   "cell of the object's box pieces [m]")
      ->capture_default_str();
  trial_cmd
      ->add_option("--environment-voxel", trial.request.physics.environment_voxel,
                   "cell of the environment meshes' box pieces [m]")
      ->capture_default_str();
  trial_cmd->add_flag("--quiet", trial.quiet, "no progress bars");

  std::string mesh_path;
  double scale = 1.0;
  SenseArguments sense;
  CLI::App* sense_cmd = app.add_subcommand(
      "sense", "film a scene with simulated depth cameras and write a sensor-only scene");
  sense_cmd
      ->add_option("scene", sense.input,
                   "scene file (YAML), a built-in task, or paper:TASK (mug-hanging, mug-placing, "
                   "connector-insertion)")
      ->required();
  sense_cmd->add_option("--out", sense.out, "output folder")->required();
  sense_cmd->add_option("--cameras", sense.cameras, "environment cameras")->capture_default_str();
  sense_cmd->add_option("--noise", sense.noise, "noise level: 0 exact, 1 a structured-light camera")
      ->capture_default_str();
  sense_cmd->add_option("--seed", sense.seed, "noise seed")->capture_default_str();
  sense_cmd->add_option("--method", sense.method, "field from the images: tsdf | poisson")
      ->capture_default_str();
  sense_cmd->add_option("--voxel", sense.voxel, "TSDF voxel [m]")->capture_default_str();
  sense_cmd->add_option("--solver", sense.solver, "Poisson solve: cholmod | iterative (cholmod)");
  CLI::App* inspect_cmd = app.add_subcommand("inspect", "report on a mesh file");
  inspect_cmd->add_option("mesh", mesh_path, "mesh file")->required();
  inspect_cmd->add_option("--scale", scale, "scale applied to the vertices")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "placegrasp: error: %s; run with --help for the options\n", e.what());
    return kInputError;
  }
  try {
    if (*filter_cmd) {
      return RunFilterCommand(filter);
    }
    if (*compare_cmd) {
      return RunCompareCommand(compare);
    }
    if (*experiment_cmd) return RunExperimentCommand(experiment);
    if (*sweep_cmd) return RunExperimentCommand(sweep);
    if (*demo_cmd) return RunDemo(task, demo_out, quiet);
    if (*view_cmd) return RunView(view_result, view_out);
    if (*trial_cmd) return RunTrialCommand(trial);
    if (*sense_cmd) return RunSense(sense);
    if (*grasps_cmd) return RunGraspsCommand(grasps);
    if (*inspect_cmd) {
      if (!(scale > 0)) throw std::invalid_argument("--scale must be positive");
      return RunInspect(mesh_path, scale);
    }
  } catch (const InvalidField& e) {
    std::fprintf(stderr, "placegrasp: error: %s %s\n", Flag(e.field()).c_str(),
                 e.problem().c_str());
    return kInputError;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "placegrasp: error: out of memory: an input asks for more than this machine has "
                 "(a fine sdf voxel or sample spacing, a huge mesh, lengths in millimetres); "
                 "coarsen it or check its units\n");
    return kInputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "placegrasp: error: %s\n", e.what());
    return kInputError;
  }
  return kInputError;
}

}  // namespace
}  // namespace placegrasp

int main(int argc, char** argv) {
  placegrasp::RemoveTemporariesOnSignals();
  return placegrasp::Main(argc, argv);
}
