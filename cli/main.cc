// The `placegrasp` command line: parse, call the libraries, print. Errors are one sentence on
// stderr and a non-zero exit; outputs appear whole or not at all.
#include <tbb/parallel_for.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "core/antipodal_check.h"
#include "core/atomic_file.h"
#include "core/grasp_proposals.h"
#include "core/mesh_io.h"
#include "core/mesh_report.h"
#include "core/mesh_sdf.h"
#include "core/result_output.h"
#include "core/result_viewer.h"
#include "core/scene.h"
#include "core/task_filter.h"
#include "experiments/default_tasks.h"
#include "experiments/experiment_runner.h"
#include "experiments/paper_experiment.h"
#include "experiments/scene_sensing.h"
#include "experiments/task_scenarios.h"
#include "solvers/solver_comparison.h"
#include "solvers/solver_filter.h"
#include "solvers/solver_registry.h"

namespace placegrasp {
namespace {

constexpr int kInputError = 2;

struct FilterArguments {
  std::string scene;
  std::string method = "discrete";
  std::string mode = "conservative";
  std::optional<double> d_safe, step_linear, step_angle;
  bool all_placements = false, quiet = false;
  std::string out, export_ply;
  // Continuous solvers: the options bind straight to the structs, whose defaults stand.
  SolverOptions solver;
  PlacementProblemOptions problem;
  std::string objective = ToString(PlacementProblemOptions{}.objective), solver_field = "cubic";
};

std::string MethodList() {
  std::string names;
  for (const std::string& n : PlacementSolverNames()) names += (names.empty() ? "" : " | ") + n;
  return names;
}

void AddSolverOptions(CLI::App* command, FilterArguments* a) {
  const std::string group = "Continuous solvers";
  command->add_option("--objective", a->objective, "feasibility | max-margin | closest")
      ->capture_default_str()
      ->group(group);
  command
      ->add_option("--margin-cap", a->problem.margin_cap,
                   "max-margin: stop improving once every constraint clears by this [m]")
      ->capture_default_str()
      ->group(group);
  command
      ->add_option("--buffer", a->problem.buffer,
                   "clearance asked beyond the checker's bound, against interpolation error [m]")
      ->capture_default_str()
      ->group(group);
  command->add_option("--solver-field", a->solver_field, "cubic | trilinear | exact")
      ->capture_default_str()
      ->group(group);
  command->add_option("--max-iterations", a->solver.max_iterations, "per local solve")
      ->capture_default_str()
      ->group(group);
  command->add_option("--max-seconds", a->solver.max_seconds, "per grasp")
      ->capture_default_str()
      ->group(group);
  command->add_option("--tolerance", a->solver.tolerance, "convergence tolerance")
      ->capture_default_str()
      ->group(group);
  command->add_option("--starts", a->solver.starts, "hybrid: seeds refined")
      ->capture_default_str()
      ->group(group);
  command->add_option("--local", a->solver.local, "hybrid and nlopt-direct: the local refiner")
      ->capture_default_str()
      ->group(group);
}

SolverOptions ToSolverOptions(const FilterArguments& a) {
  a.solver.Validate();
  return a.solver;
}

PlacementProblemOptions ToProblemOptions(const FilterArguments& a) {
  PlacementProblemOptions options = a.problem;
  options.objective = PlacementObjectiveFromString(a.objective);
  return options;
}

void AddFilterOptions(CLI::App* command, FilterArguments* a) {
  command->add_option("--method", a->method, "placement search: " + MethodList())
      ->capture_default_str();
  command->add_option("--mode", a->mode, "clearance decision: conservative | nominal")
      ->capture_default_str();
  command->add_option("--d-safe", a->d_safe, "clearance margin in metres (overrides the scene)");
  command->add_option("--step-linear", a->step_linear, "step of every linear factor [m]");
  command->add_option("--step-angle", a->step_angle, "step of every rotation factor [rad]");
  command->add_flag("--all-placements", a->all_placements,
                    "check every placement instead of stopping at the first feasible one");
  command->add_option("--export-ply", a->export_ply, "also write a coloured PLY of the result");
  command->add_flag("--quiet", a->quiet, "no progress bars");
  AddSolverOptions(command, a);
}

TaskFilterOptions ToOptions(const FilterArguments& a) {
  TaskFilterOptions options;
  options.mode = ClearanceModeFromString(a.mode);
  options.d_safe = a.d_safe;
  options.step_linear = a.step_linear;
  options.step_angle = a.step_angle;
  options.all_placements = a.all_placements;
  options.progress = !a.quiet;
  options.Validate();
  return options;
}

void PrintSummary(const TaskFilterRun& run) {
  long feasible = 0, pick = 0, place = 0;
  for (const auto& d : run.filter.decisions) {
    feasible += d.verdict == GraspVerdict::kOk;
    pick += d.verdict == GraspVerdict::kPickCollision;
    place += d.verdict == GraspVerdict::kNoFeasiblePlacement;
  }
  std::printf("%-28s %ld\n", "grasps", static_cast<long>(run.grasps.size()));
  std::printf("%-28s %ld\n", "placements per grasp", static_cast<long>(run.placements.size()));
  std::printf("%-28s %ld\n", "feasible (ok)", feasible);
  std::printf("%-28s %ld\n", "rejected: pick_collision", pick);
  std::printf("%-28s %ld\n", "rejected: no placement", place);
  if (run.filter.selected >= 0) {
    const Grasp& g = run.grasps[run.filter.selected];
    std::printf("%-28s grasp %d (quality %.3f, width %.4f m)\n", "selected", g.id, g.quality,
                g.width);
  } else {
    std::printf("%-28s none (no grasp is task-feasible)\n", "selected");
  }
  std::printf("%-28s %s, d_safe %.4f m\n", "clearance", ToString(run.mode), run.d_safe);
  if (run.grid) {
    const auto& dims = run.grid->lattice().dims;
    std::printf("%-28s %d x %d x %d at %.4f m, %.2f s\n", "sdf grid", dims.x(), dims.y(), dims.z(),
                run.grid->lattice().voxel, run.grid_seconds);
  }
  std::printf("%-28s %.3f s (total %.3f s)\n", "filter", run.filter.seconds, run.total_seconds);
}

void WriteRunOutputs(const Scene& scene, const TaskFilterRun& run, const std::string& method,
                     const std::string& result_path, const std::string& ply_path,
                     OutputFiles* outputs) {
  outputs->AddText(result_path, ResultToJson(scene, run, method).dump(1) + "\n");
  if (!ply_path.empty()) {
    outputs->Add(ply_path, [&](const std::string& temporary) {
      WritePly(ResultVisualisation(scene, run), temporary);
    });
  }
}

int RunFilter(const FilterArguments& a) {
  FilterMethod method;
  method.name = a.method;
  method.solver = ToSolverOptions(a);
  method.problem = ToProblemOptions(a);
  method.field = SolverFieldFromString(a.solver_field);
  const TaskFilterOptions options = ToOptions(a);
  // The method is checked before the scene is loaded; RunFilterMethod checks the rest.
  const auto solver = MakePlacementSolver(method.name, method.solver);
  if (!solver->available()) throw std::invalid_argument(solver->unavailable_reason());
  const Scene scene = LoadScene(a.scene, !a.quiet);
  const TaskFilterRun run = RunFilterMethod(scene, CandidateGrasps(scene), options, method);
  OutputFiles outputs;
  WriteRunOutputs(scene, run, a.method, a.out, a.export_ply, &outputs);
  outputs.Commit();
  PrintSummary(run);
  std::printf("wrote %s%s%s\n", a.out.c_str(), a.export_ply.empty() ? "" : " and ",
              a.export_ply.c_str());
  return 0;
}

int RunDemo(const std::string& task, const std::string& out_dir, bool quiet) {
  Scene scene = DefaultTask(task);
  const std::filesystem::path dir(out_dir);
  scene.path = (dir / "scene.yaml").string();
  TaskFilterOptions options;
  options.progress = !quiet;
  const TaskFilterRun run = RunTaskFilter(scene, CandidateGrasps(scene), options);
  std::filesystem::create_directories(out_dir);  // after the run: an interrupted one leaves none
  OutputFiles outputs;
  outputs.AddText((dir / "scene.yaml").string(), SceneToYaml(scene, "grasps.json"));
  outputs.AddText((dir / "grasps.json").string(), GraspsToJson(run.grasps));
  WriteRunOutputs(scene, run, "discrete", (dir / "result.json").string(),
                  (dir / "scene.ply").string(), &outputs);
  outputs.AddText(
      (dir / "view.html").string(),
      ResultViewerPage(scene, ResultToJson(scene, run, "discrete"), "placegrasp demo: " + task));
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
  FilterArguments filter;
  std::string methods, per_grasp;
  double refinement = 10;
};

std::vector<std::string> SplitMethods(const std::string& list) {
  std::vector<std::string> methods;
  std::stringstream stream(list);
  for (std::string m; std::getline(stream, m, ',');) {
    if (!m.empty()) methods.push_back(m);
  }
  if (list == "all") return PlacementSolverNames();
  return methods;
}

int RunCompare(const CompareArguments& a) {
  const TaskFilterOptions options = ToOptions(a.filter);
  ComparisonOptions comparison;
  comparison.methods = SplitMethods(a.methods);
  comparison.solver = ToSolverOptions(a.filter);
  comparison.problem = ToProblemOptions(a.filter);
  comparison.field = SolverFieldFromString(a.filter.solver_field);
  comparison.reference_refinement = a.refinement;
  comparison.progress = !a.filter.quiet;
  comparison.Validate();
  const Scene scene = LoadScene(a.filter.scene, !a.filter.quiet);
  const TaskFilterRun run = PrepareTaskFilter(scene, CandidateGrasps(scene), options);
  const ComparisonResult result = CompareMethods(scene, run, comparison);
  OutputFiles outputs;
  outputs.AddText(a.filter.out, SummaryCsv(result));
  if (!a.per_grasp.empty()) outputs.AddText(a.per_grasp, PerGraspCsv(result));
  outputs.Commit();
  std::printf(
      "%zu grasps; reference: discrete at steps / %g (%ld placements), %ld feasible, %.2f s\n",
      run.grasps.size(), a.refinement, result.reference.placements, result.reference.feasible_count,
      result.reference.seconds);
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
  std::printf("wrote %s%s%s\n", a.filter.out.c_str(), a.per_grasp.empty() ? "" : " and ",
              a.per_grasp.c_str());
  return 0;
}

struct GraspsArguments {
  std::string input, out, export_ply;
  std::optional<std::string> detector;
  std::optional<int> count, views;
  std::optional<long> seed;
  std::optional<double> friction;
  std::string gripper = "generic", kind = "auto";
  double scale = 1.0;
  bool quiet = false;
};

bool IsSceneFile(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  return extension == ".yaml" || extension == ".yml";
}

ObjectKind KindOption(const std::string& kind, const TriangleMesh& mesh) {
  if (kind == "auto") return LooksLikeMug(mesh) ? ObjectKind::kMug : ObjectKind::kNone;
  try {
    return ObjectKindFromString(kind);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("--kind '" + kind +
                                "' is unknown; use auto, mug, connector or none");
  }
}

// `placegrasp grasps`: propose grasps on a scene's object or a bare mesh (frame O = world).
int RunGrasps(const GraspsArguments& a) {
  // The command's own options are checked before anything is loaded.
  if (a.count && (*a.count < 1 || *a.count > 1000000)) {
    throw std::invalid_argument("--count must be between 1 and 1000000");
  }
  if (a.seed && *a.seed < 0) throw std::invalid_argument("--seed must be ≥ 0");
  if (a.friction && !(*a.friction > 0 && std::isfinite(*a.friction))) {
    throw std::invalid_argument("--friction must be positive");
  }
  if (a.views && a.detector && *a.detector != "multiview") {
    throw std::invalid_argument("--views applies to --detector multiview only");
  }
  Scene scene;
  if (IsSceneFile(a.input)) {
    scene = LoadScene(a.input, !a.quiet);
  } else {
    if (!(a.scale > 0)) throw std::invalid_argument("--scale must be positive");
    scene.object.mesh_O = LoadMesh(a.input).Scaled(a.scale);
    CheckMeshPlausible(AnalyseMesh(scene.object.mesh_O), MeshRole::kObject,
                       "object mesh '" + a.input + "'");
    scene.object.mesh_path = a.input;
    scene.gripper = GripperGeometry::FromPreset(a.gripper);
    scene.grasps.detector = "multiview";
  }
  if (a.kind != "auto" || !IsSceneFile(a.input)) {
    scene.object.kind = KindOption(a.kind, scene.object.mesh_O);
  }
  GraspSource& source = scene.grasps;
  if (a.detector) source.file.clear(), source.detector = *a.detector;
  if (a.count) source.count = *a.count;
  if (a.seed) source.seed = static_cast<std::uint64_t>(*a.seed);
  if (a.friction) source.friction = *a.friction;
  if (a.views) source.views = *a.views;
  MultiviewReport report;
  const std::vector<Grasp> grasps = ProposeGrasps(scene.object, scene.gripper, source, &report);

  // The independent check on the exact mesh, and what came from where.
  const MeshSdf object(scene.object.mesh_O, "the object mesh");
  const GripperModel gripper(scene.gripper, scene.sdf.sample_spacing);
  AntipodalCheckOptions check;
  check.friction = source.friction;
  std::vector<std::string> verdicts(grasps.size());
  const Eigen::Isometry3d X_O0W = scene.object.X_WO0.inverse();
  tbb::parallel_for(size_t{0}, grasps.size(), [&](size_t i) {
    verdicts[i] =
        CheckAntipodal(object, gripper, X_O0W * grasps[i].X_WG, grasps[i].width, check).reason;
  });
  std::map<std::string, int> by_source, by_part, by_verdict;
  for (const Grasp& g : grasps) ++by_source[g.source], ++by_part[g.part.empty() ? "-" : g.part];
  for (const std::string& v : verdicts) ++by_verdict[v];
  std::printf("%-28s %zu of %d requested (%s)\n", "grasps", grasps.size(), source.count,
              source.file.empty() ? source.detector.c_str() : source.file.c_str());
  if (report.views.empty()) {
    for (const auto& [name, n] : by_source) std::printf("  %-26s %d\n", name.c_str(), n);
  }
  for (const ViewReport& v : report.views) {
    std::printf(
        "  %-40s %4d kept; %d planar, %d lifted and examined, dropped: %d under the "
        "support, %d holding a seen point, %d failing the mesh antipodal test\n",
        v.name.c_str(), v.chosen, v.planar, v.examined, v.below_support, v.holds_seen_point,
        v.failed_verification);
  }
  std::printf("%-28s", "parts");
  for (const auto& [name, n] : by_part) std::printf(" %s %d", name.c_str(), n);
  std::printf("\n%-28s %d of %zu pass (exact mesh, friction %.2f)", "antipodal check",
              by_verdict["ok"], grasps.size(), source.friction);
  for (const auto& [name, n] : by_verdict) {
    if (name != "ok") std::printf(", %s %d", name.c_str(), n);
  }
  std::printf("\n");

  OutputFiles outputs;
  outputs.AddText(a.out, GraspsToJson(grasps));
  if (!a.export_ply.empty()) {
    outputs.Add(a.export_ply, [&](const std::string& temporary) {
      WritePly(
          GraspsVisualisation(scene.object.mesh_O.Transformed(scene.object.X_WO0), grasps, gripper),
          temporary);
    });
  }
  outputs.Commit();
  std::printf("wrote %s%s%s\n", a.out.c_str(), a.export_ply.empty() ? "" : " and ",
              a.export_ply.c_str());
  return 0;
}

int RunView(const std::string& result, const std::string& out) {
  OutputFiles outputs;
  outputs.AddText(out, ResultFileViewerPage(result));
  outputs.Commit();
  std::printf("wrote %s; open it in a browser (it needs no network)\n", out.c_str());
  return 0;
}

int RunInspect(const std::string& path, double scale) {
  const TriangleMesh mesh = LoadMesh(path).Scaled(scale);
  const MeshReport report = AnalyseMesh(mesh);
  std::printf("mesh %s (scale %g)\n%s", path.c_str(), scale, FormatMeshReport(report).c_str());
  try {
    CheckMeshPlausible(report, MeshRole::kObject, "as an object, it");
    std::printf("units             plausible for an object in metres\n");
  } catch (const std::invalid_argument& e) {
    std::printf("units             warning: %s\n", e.what());
  }
  return 0;
}

struct SenseArguments {
  std::string input, out, method = "tsdf", solver = "cholmod";
  int cameras = 2;
  double noise = 1.0, voxel = 0.004;
  std::uint64_t seed = 0;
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
  SenseOptions options;
  options.cameras = a.cameras;
  options.noise.level = a.noise;
  options.noise.seed = a.seed;
  options.sensing.method = SensedFieldMethodFromString(a.method);
  options.sensing.poisson.solver = PoissonSolverFromString(a.solver);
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
  AddFilterOptions(filter_cmd, &filter);

  CompareArguments compare;
  CLI::App* compare_cmd =
      app.add_subcommand("compare", "run several placement methods on the same grasps");
  compare_cmd->add_option("scene", compare.filter.scene, "scene file (YAML)")->required();
  compare_cmd
      ->add_option("--methods", compare.methods, "comma-separated methods, or all: " + MethodList())
      ->required();
  compare_cmd->add_option("--out", compare.filter.out, "summary, one row per method (CSV)")
      ->required();
  compare_cmd->add_option("--per-grasp", compare.per_grasp, "one row per grasp and method (CSV)");
  compare_cmd
      ->add_option("--reference-refinement", compare.refinement,
                   "the reference is the discrete search at every step divided by this")
      ->capture_default_str();
  compare_cmd->add_option("--mode", compare.filter.mode, "conservative | nominal")
      ->capture_default_str();
  compare_cmd->add_option("--d-safe", compare.filter.d_safe, "clearance margin [m]");
  compare_cmd->add_option("--step-linear", compare.filter.step_linear, "linear step [m]");
  compare_cmd->add_option("--step-angle", compare.filter.step_angle, "rotation step [rad]");
  compare_cmd->add_flag("--quiet", compare.filter.quiet, "no progress bars");
  AddSolverOptions(compare_cmd, &compare.filter);

  std::string experiment_config, experiment_out, commit = "unknown";
  bool quiet = false;
  CLI::App* experiment_cmd =
      app.add_subcommand("experiment", "run a published experiment from its config");
  experiment_cmd->add_option("config", experiment_config, "experiment file (YAML)")->required();
  experiment_cmd->add_option("--out,--out-dir", experiment_out, "output folder")->required();
  experiment_cmd->add_option("--commit", commit, "code version recorded in the manifest")
      ->capture_default_str();
  experiment_cmd->add_flag("--quiet", quiet, "no progress bars");
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "run a paper_tables config's sweep: d_safe x set steps x methods");
  sweep_cmd->add_option("config", experiment_config, "experiment file (YAML)")->required();
  sweep_cmd->add_option("--out", experiment_out, "output folder")->required();
  sweep_cmd->add_option("--commit", commit, "code version recorded in the manifest")
      ->capture_default_str();
  sweep_cmd->add_flag("--quiet", quiet, "no progress bars");

  std::string task = "mug-hanging", demo_out = "placegrasp_demo";
  CLI::App* demo_cmd = app.add_subcommand("demo", "run a built-in task end to end");
  demo_cmd->add_option("--task", task, "built-in task")->capture_default_str();
  demo_cmd->add_option("--out", demo_out, "output folder")->capture_default_str();
  demo_cmd->add_flag("--quiet", quiet, "no progress bars");

  GraspsArguments grasps;
  CLI::App* grasps_cmd =
      app.add_subcommand("grasps", "propose grasp candidates on a scene's object or a mesh");
  grasps_cmd->add_option("input", grasps.input, "scene file (YAML) or object mesh")->required();
  grasps_cmd->add_option("--out", grasps.out, "grasps file (JSON, world frame)")->required();
  grasps_cmd->add_option("--detector", grasps.detector,
                         "multiview | antipodal (default: the scene's, or multiview for a mesh)");
  grasps_cmd->add_option("--count", grasps.count, "grasps wanted (default: the scene's, or 200)");
  grasps_cmd->add_option("--seed", grasps.seed, "random seed (default: the scene's, or 0)");
  grasps_cmd->add_option("--friction", grasps.friction, "Coulomb friction coefficient (0.5)");
  grasps_cmd->add_option("--views", grasps.views, "multiview: views, one from the top (3)");
  grasps_cmd->add_option("--kind", grasps.kind, "part labels: auto | mug | connector | none")
      ->capture_default_str();
  grasps_cmd->add_option("--gripper", grasps.gripper, "mesh input: gripper preset")
      ->capture_default_str();
  grasps_cmd->add_option("--scale", grasps.scale, "mesh input: scale applied to the vertices")
      ->capture_default_str();
  grasps_cmd->add_option("--export-ply", grasps.export_ply,
                         "also write a PLY of the grippers coloured by view");
  grasps_cmd->add_flag("--quiet", grasps.quiet, "no progress bars");

  std::string view_result, view_out;
  CLI::App* view_cmd =
      app.add_subcommand("view", "write a self-contained HTML page showing a filter result");
  view_cmd->add_option("result", view_result, "result file of filter or demo (JSON)")->required();
  view_cmd->add_option("--out", view_out, "page to write (HTML)")->required();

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
  sense_cmd->add_option("--solver", sense.solver, "Poisson solve: cholmod | iterative")
      ->capture_default_str();
  CLI::App* inspect_cmd = app.add_subcommand("inspect", "report on a mesh file");
  inspect_cmd->add_option("mesh", mesh_path, "mesh file")->required();
  inspect_cmd->add_option("--scale", scale, "scale applied to the vertices")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*filter_cmd) return RunFilter(filter);
    if (*compare_cmd) return RunCompare(compare);
    if (*experiment_cmd) {
      std::string files;
      for (const std::string& f :
           RunExperiment(experiment_config, experiment_out, commit, !quiet)) {
        files += (files.empty() ? "" : ", ") + f;
      }
      std::printf("wrote %s/{%s}\n", experiment_out.c_str(), files.c_str());
      return 0;
    }
    if (*sweep_cmd) {
      RunSweep(LoadPaperExperimentConfig(experiment_config), experiment_out, commit, !quiet);
      std::printf("wrote %s/{sweep.csv, manifest.json}\n", experiment_out.c_str());
      return 0;
    }
    if (*demo_cmd) return RunDemo(task, demo_out, quiet);
    if (*view_cmd) return RunView(view_result, view_out);
    if (*sense_cmd) return RunSense(sense);
    if (*grasps_cmd) return RunGrasps(grasps);
    if (*inspect_cmd) {
      if (!(scale > 0)) throw std::invalid_argument("--scale must be positive");
      return RunInspect(mesh_path, scale);
    }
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
