// The `placegrasp` Python module: scenes, distance fields, placing sets, grasps, the filter with
// every placement method, comparisons and experiments, with numpy arrays in and out. Errors keep
// the command line's sentences: invalid input raises ValueError, anything else RuntimeError.
// One file, past the usual length: pybind11 registers a module's classes in one function, and the
// bindings read best as one table of what Python sees.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/filter/filter_run.h"
#include "core/filter/result_json.h"
#include "core/geometry/mesh_io.h"
#include "core/grasps/held_grasp.h"
#include "core/io/atomic_file.h"
#include "core/io/json_pose.h"
#include "core/scene/grasp_proposals.h"
#include "core/scene/scene.h"
#include "core/sdf/environment.h"
#include "core/util/invalid_field.h"
#include "experiments/fixtures/default_tasks.h"
#include "experiments/runners/experiment_runner.h"
#include "experiments/runners/solver_comparison.h"
#include "experiments/trials/trial_runner.h"
#include "output/result_mesh.h"
#include "output/result_viewer.h"
#include "solvers/filter_request.h"
#include "solvers/placement_methods.h"

namespace py = pybind11;

namespace placegrasp {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Shape(const Array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// N×3 finite points from any array-like.
std::vector<Eigen::Vector3d> Points(const Array& a, const std::string& what) {
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw std::invalid_argument(what + " must be an N x 3 array, got shape " + Shape(a));
  }
  std::vector<Eigen::Vector3d> points(a.shape(0));
  const double* data = a.data();
  for (size_t i = 0; i < points.size(); ++i) {
    points[i] = Eigen::Vector3d(data[3 * i], data[3 * i + 1], data[3 * i + 2]);
    if (!points[i].allFinite()) {
      throw std::invalid_argument(what + " row " + std::to_string(i) + " is not finite");
    }
  }
  return points;
}

// A 4×4 pose, validated as a file's pose is (finite, orthonormal rotation, last row 0 0 0 1).
Eigen::Isometry3d Pose(const Array& a, const std::string& what) {
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) {
    throw std::invalid_argument(what + " must be a 4 x 4 matrix, got shape " + Shape(a));
  }
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({a.at(r, 0), a.at(r, 1), a.at(r, 2), a.at(r, 3)});
  return PoseFromJson({{"matrix", rows}}, what);
}

py::array_t<double> PoseArray(const Eigen::Isometry3d& pose) {
  py::array_t<double> out({4, 4});
  auto m = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = pose.matrix()(r, c);
  }
  return out;
}

// N×4×4 from a list of optional poses (NaN where there is none).
template <typename Get>
py::array_t<double> PosesArray(size_t n, Get get) {
  py::array_t<double> out({static_cast<py::ssize_t>(n), py::ssize_t{4}, py::ssize_t{4}});
  auto m = out.mutable_unchecked<3>();
  for (size_t i = 0; i < n; ++i) {
    const std::optional<Eigen::Isometry3d> pose = get(i);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) m(i, r, c) = pose ? pose->matrix()(r, c) : kNaN;
    }
  }
  return out;
}

template <typename T, typename Get>
py::array_t<T> VectorArray(size_t n, Get get) {
  py::array_t<T> out(static_cast<py::ssize_t>(n));
  auto m = out.template mutable_unchecked<1>();
  for (size_t i = 0; i < n; ++i) m(i) = get(i);
  return out;
}

py::tuple MeshArrays(const TriangleMesh& mesh) {
  py::array_t<double> vertices({static_cast<py::ssize_t>(mesh.vertices.size()), py::ssize_t{3}});
  py::array_t<int> faces({static_cast<py::ssize_t>(mesh.faces.size()), py::ssize_t{3}});
  auto v = vertices.mutable_unchecked<2>();
  auto f = faces.mutable_unchecked<2>();
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) v(i, k) = mesh.vertices[i][k];
  }
  for (size_t i = 0; i < mesh.faces.size(); ++i) {
    for (int k = 0; k < 3; ++k) f(i, k) = mesh.faces[i][k];
  }
  return py::make_tuple(vertices, faces);
}

// A distance field shared with the C++ side.
struct Field {
  std::shared_ptr<const SignedDistanceField> field;
  std::string what;
};

struct Grasps {
  std::vector<Grasp> grasps;
};

Grasps GraspsFromArrays(const Array& poses, const Array& widths, const Array& qualities,
                        const Scene& scene) {
  if (poses.ndim() != 3 || poses.shape(1) != 4 || poses.shape(2) != 4) {
    throw std::invalid_argument("grasp poses must be an N x 4 x 4 array, got shape " +
                                Shape(poses));
  }
  const py::ssize_t n = poses.shape(0);
  if (widths.ndim() != 1 || widths.shape(0) != n || qualities.ndim() != 1 ||
      qualities.shape(0) != n) {
    throw std::invalid_argument("grasp widths and qualities must be arrays of length " +
                                std::to_string(n) + " (one per pose), got shapes " + Shape(widths) +
                                " and " + Shape(qualities));
  }
  Grasps out;
  for (py::ssize_t i = 0; i < n; ++i) {
    const std::string what = "grasp " + std::to_string(i);
    Array pose({py::ssize_t{4}, py::ssize_t{4}});
    std::copy(poses.data() + 16 * i, poses.data() + 16 * (i + 1), pose.mutable_data());
    Grasp g;
    g.id = static_cast<int>(i);
    g.X_WG = Pose(pose, what + " pose");
    g.width = widths.at(i);
    g.quality = qualities.at(i);
    try {
      CheckGraspWidth(g.width, scene.gripper.max_opening);
      CheckGraspQuality(g.quality);
    } catch (const InvalidField& e) {
      throw std::invalid_argument(what + ": " + e.what());
    }
    out.grasps.push_back(g);
  }
  return out;
}

// One filter run with the scene it ran on, for the result file and the viewer.
struct SceneRun {  // exposed as FilterRun
  Scene scene;
  FilterRun run;

  nlohmann::json Json() const { return ResultToJson(scene, run); }
  const GraspDecision& decision(size_t i) const { return run.filter.decisions[i]; }
  size_t size() const { return run.grasps.size(); }
};

// One pose of every grasp's witness, N x 4 x 4 (NaN rows for grasps without one).
py::array_t<double> WitnessPoses(const SceneRun& r, Eigen::Isometry3d Witness::*pose) {
  return PosesArray(r.size(), [&](size_t i) -> std::optional<Eigen::Isometry3d> {
    if (!r.decision(i).witness()) return std::nullopt;
    return (*r.decision(i).witness()).*pose;
  });
}

// The keywords of filter() and compare() that the command line's flags map to (the parity
// test, python/tests/test_parity.py, holds the two together): the run's overrides and the
// method's settings, each keyword a request field of the same name.
FilterSettings MakeSettings(const std::string& mode, std::optional<double> d_safe,
                            std::optional<double> step_linear, std::optional<double> step_angle,
                            const std::optional<std::string>& motion,
                            const std::optional<std::string>& object_clearance,
                            std::optional<double> object_margin, bool progress) {
  FilterSettings settings;
  settings.mode = FieldValue(kClearanceModeNames, mode, "mode");
  settings.d_safe = d_safe;
  settings.step_linear = step_linear;
  settings.step_angle = step_angle;
  if (motion) settings.motion = FieldValue(kMotionModeNames, *motion, "motion");
  if (object_clearance) {
    settings.object_clearance = FieldValue(kSwitchNames, *object_clearance, "object_clearance");
  }
  settings.object_margin = object_margin;
  settings.progress = progress;
  return settings;
}

MethodSettings MakeMethodSettings(bool all_placements, const std::string& placement_order,
                                  const std::string& objective, double margin_cap, double buffer,
                                  const std::string& solver_field, int max_iterations,
                                  double max_seconds, double tolerance, int starts,
                                  const std::string& local) {
  MethodSettings m;
  m.all_placements = all_placements;
  m.placement_order = FieldValue(kPlacementOrderNames, placement_order, "placement_order");
  m.problem.objective = FieldValue(kPlacementObjectiveNames, objective, "objective");
  m.problem.margin_cap = margin_cap;
  m.problem.buffer = buffer;
  m.field = FieldValue(kSolverFieldNames, solver_field, "solver_field");
  m.solver.max_iterations = max_iterations;
  m.solver.max_seconds = max_seconds;
  m.solver.tolerance = tolerance;
  m.solver.starts = starts;
  m.solver.local = local;
  return m;
}

py::dict PerGraspDict(const GraspComparison& row) {
  py::dict d;
  d["grasp_id"] = row.grasp_id;
  d["method"] = row.method;
  d["status"] = row.status;
  d["feasible"] = row.feasible;
  d["reference_feasible"] = row.reference_feasible;
  d["clearance"] = row.clearance;
  d["theta"] = std::vector<double>(row.theta.data(), row.theta.data() + row.theta.size());
  d["iterations"] = row.iterations;
  d["sdf_evaluations"] = row.sdf_evaluations;
  d["ms"] = row.ms;
  return d;
}

py::dict SummaryDict(const MethodSummary& m) {
  py::dict d;
  d["method"] = m.method;
  d["available"] = m.available;
  d["note"] = m.note;
  d["grasps"] = m.grasps;
  d["searched"] = m.searched;
  d["feasible"] = m.feasible;
  d["agree_with_reference"] = m.agree_with_reference;
  d["false_feasible"] = m.false_feasible;
  d["missed"] = m.missed;
  d["extra"] = m.extra;
  d["rejected_by_verification"] = m.rejected_by_verification;
  d["median_ms_per_grasp"] = m.median_ms_per_grasp;
  d["mean_ms_per_grasp"] = m.mean_ms_per_grasp;
  d["sdf_evals_per_grasp"] = m.sdf_evals_per_grasp;
  d["total_s"] = m.total_s;
  return d;
}

}  // namespace
}  // namespace placegrasp

using namespace placegrasp;  // NOLINT: the module's own namespace

PYBIND11_MODULE(_placegrasp, m) {
  m.doc() =
      "placegrasp: task-oriented picking under placing constraints. Scenes, signed distance "
      "fields, placing sets, grasp proposals, the filter with every placement method, solver "
      "comparisons and experiments; arrays are numpy, poses 4 x 4 (N x 4 x 4 for many), metres "
      "and radians. Bad input raises ValueError with the command line's sentence.";
  m.attr("__version__") = "0.1.0";

  py::class_<Scene>(m, "Scene", "A task: object at x0, environment, placing set S_f, gripper.")
      .def_static(
          "load", [](const std::string& path, bool progress) { return LoadScene(path, progress); },
          py::arg("path"), py::arg("progress") = false, py::call_guard<py::gil_scoped_release>(),
          "Loads and validates a scene file (YAML, DESIGN section 6). Raises ValueError "
          "'FILE:LINE: KEY: what is wrong' for any bad entry.")
      .def_static(
          "default_task", [](const std::string& name) { return DefaultTask(name); },
          py::arg("name") = "mug-hanging",
          "A built-in task by name (see default_task_names()), as `placegrasp demo` runs it.")
      .def_readonly("path", &Scene::path, "The scene file, or '' for a built-in task.")
      .def_property(
          "d_safe", [](const Scene& s) { return s.d_safe; },
          [](Scene& s, double d) {
            CheckDSafe(d);
            s.d_safe = d;
          },
          "The clearance margin [m] the filter requires at g0 and g_f.")
      .def_property_readonly(
          "x0", [](const Scene& s) { return PoseArray(s.object.X_WO0); },
          "The object's initial pose X_WO0 (4 x 4).")
      .def_property_readonly(
          "object_mesh", [](const Scene& s) { return MeshArrays(s.object.mesh_O); },
          "(vertices N x 3, faces M x 3) of the object in its own frame O.")
      .def(
          "environment_mesh",
          [](const Scene& s) {
            TriangleMesh mesh;
            for (const EnvironmentPart& p : s.environment) mesh.Append(p.WorldMesh());
            return MeshArrays(mesh);
          },
          "(vertices, faces) of every environment part in world (primitives tessellated).")
      .def_property_readonly(
          "environment_names",
          [](const Scene& s) {
            std::vector<std::string> names;
            for (const EnvironmentPart& p : s.environment) names.push_back(p.name);
            return names;
          },
          "The environment parts' names.")
      .def_property_readonly(
          "placing_set_dimension", [](const Scene& s) { return s.placing_set.dimension(); },
          "Number of factors of a parametrised S_f (0 for a list of poses).")
      .def(
          "gripper_mesh",
          [](const Scene& s, double width, const Array& pose) {
            const GripperModel gripper(s.gripper, s.sdf.sample_spacing);
            CheckGraspWidth(width, s.gripper.max_opening);
            return MeshArrays(gripper.Mesh(width).Transformed(Pose(pose, "gripper pose")));
          },
          py::arg("width"), py::arg("pose"),
          "(vertices, faces) of the scene's gripper at opening `width`, placed at `pose` (X_WG).");

  py::class_<Field>(m, "Field", "A signed distance field in world: negative inside.")
      .def(
          "distance",
          [](const Field& f, const Array& points) {
            const auto p = Points(points, "points");
            py::array_t<double> out(static_cast<py::ssize_t>(p.size()));
            double* d = out.mutable_data();
            {
              py::gil_scoped_release release;
              for (size_t i = 0; i < p.size(); ++i) d[i] = f.field->Distance(p[i]);
            }
            return out;
          },
          py::arg("points"), "Signed distances [m] at N x 3 points, as an array of N.")
      .def(
          "distance_and_gradient",
          [](const Field& f, const Array& points) {
            const auto p = Points(points, "points");
            py::array_t<double> d(static_cast<py::ssize_t>(p.size()));
            py::array_t<double> g({static_cast<py::ssize_t>(p.size()), py::ssize_t{3}});
            double* dd = d.mutable_data();
            double* gg = g.mutable_data();
            {
              py::gil_scoped_release release;
              for (size_t i = 0; i < p.size(); ++i) {
                Eigen::Vector3d gradient;
                dd[i] = f.field->DistanceAndGradient(p[i], &gradient);
                for (int k = 0; k < 3; ++k) gg[3 * i + k] = gradient[k];
              }
            }
            return py::make_tuple(d, g);
          },
          py::arg("points"), "(distances N, gradients N x 3) at N x 3 points.")
      .def(
          "bounds",
          [](const Field& f) {
            const Eigen::AlignedBox3d b = f.field->Bounds();
            py::array_t<double> out({2, 3});
            auto m = out.mutable_unchecked<2>();
            for (int k = 0; k < 3; ++k) m(0, k) = b.min()[k], m(1, k) = b.max()[k];
            return out;
          },
          "The box (2 x 3: min, max) of the field's surface.")
      .def_property_readonly(
          "max_error_bound", [](const Field& f) { return f.field->MaxErrorBound(); },
          "The largest amount [m] by which the field may exceed the true distance.")
      .def("__repr__", [](const Field& f) { return "<placegrasp.Field " + f.what + ">"; });

  m.def(
      "environment_field",
      [](const Scene& s) {
        return Field{Environment(s.environment).field(), "environment"};
      },
      py::arg("scene"), "The environment's exact signed distance field (union of its parts).");

  m.def(
      "placements",
      [](const Scene& s, const std::vector<double>& steps) {
        const std::vector<Placement> p = s.placing_set.Sample(steps);
        py::array_t<double> theta({static_cast<py::ssize_t>(p.size()),
                                   static_cast<py::ssize_t>(s.placing_set.dimension())});
        auto t = theta.mutable_unchecked<2>();
        for (size_t i = 0; i < p.size(); ++i) {
          for (int k = 0; k < s.placing_set.dimension(); ++k) t(i, k) = p[i].theta[k];
        }
        py::dict out;
        out["poses"] = PosesArray(p.size(), [&](size_t i) { return p[i].X_WOf; });
        out["theta"] = theta;
        return out;
      },
      py::arg("scene"), py::arg("steps") = std::vector<double>{},
      "Samples S_f: {'poses': P x 4 x 4 X_WOf, 'theta': P x k parameters}. `steps` has one step "
      "per factor (empty: the scene's); the first factor varies fastest.");

  py::class_<Grasps>(m, "Grasps", "Grasp candidates g0 in world, with widths and qualities.")
      .def_static("from_arrays", &GraspsFromArrays, py::arg("poses"), py::arg("widths"),
                  py::arg("qualities"), py::arg("scene"),
                  "Grasps from N x 4 x 4 poses X_WG, N widths [m] and N qualities in [0, 1], "
                  "checked against the scene's gripper.")
      .def("__len__", [](const Grasps& g) { return g.grasps.size(); })
      .def_property_readonly(
          "poses",
          [](const Grasps& g) {
            return PosesArray(g.grasps.size(), [&](size_t i) { return g.grasps[i].X_WG; });
          },
          "N x 4 x 4 gripper poses X_WG at x0.")
      .def_property_readonly(
          "widths",
          [](const Grasps& g) {
            return VectorArray<double>(g.grasps.size(),
                                       [&](size_t i) { return g.grasps[i].width; });
          },
          "Opening widths [m].")
      .def_property_readonly(
          "qualities",
          [](const Grasps& g) {
            return VectorArray<double>(g.grasps.size(),
                                       [&](size_t i) { return g.grasps[i].quality; });
          },
          "Detector qualities in [0, 1].")
      .def_property_readonly(
          "parts",
          [](const Grasps& g) {
            std::vector<std::string> parts;
            for (const Grasp& x : g.grasps) parts.push_back(x.part);
            return parts;
          },
          "Part labels (handle, rim, body, ...; '' when unlabelled).");

  m.def(
      "scene_grasps", [](const Scene& s) { return Grasps{CandidateGrasps(s)}; }, py::arg("scene"),
      py::call_guard<py::gil_scoped_release>(),
      "The scene's own grasp candidates: its grasps file, or its detector run.");
  m.def(
      "propose_grasps",
      [](const Scene& s, const std::string& detector, int count, std::uint64_t seed,
         double friction) {
        GraspSource source = s.grasps;
        source.file.clear();
        source.detector = detector;
        source.count = count;
        source.seed = seed;
        source.friction = friction;
        return Grasps{ProposeGrasps(s.object, s.gripper, source)};
      },
      py::arg("scene"), py::arg("detector") = "antipodal", py::arg("count") = 200,
      py::arg("seed") = 0, py::arg("friction") = 0.5, py::call_guard<py::gil_scoped_release>(),
      "Proposes grasps on the scene's object at x0 with the antipodal sampler or the multi-view "
      "detector, as `placegrasp grasps` does.");

  py::class_<SceneRun>(m, "FilterRun", "What one filter run decided, grasp by grasp.")
      .def("__len__", &SceneRun::size)
      .def_property_readonly(
          "method", [](const SceneRun& r) { return r.run.method; },
          "The placement search that decided.")
      .def_property_readonly(
          "feasible",
          [](const SceneRun& r) {
            return VectorArray<bool>(r.size(), [&](size_t i) { return r.decision(i).feasible(); });
          },
          "Task-feasible mask (N booleans).")
      .def_property_readonly(
          "reasons",
          [](const SceneRun& r) {
            std::vector<std::string> out;
            for (const GraspDecision& d : r.run.filter.decisions)
              out.push_back(ToString(d.verdict));
            return out;
          },
          "Per grasp: ok, pick_collision, approach_collision, lift_collision, "
          "no_feasible_placement, place_leg_collision or retreat_collision.")
      .def_property_readonly(
          "pick_clearance",
          [](const SceneRun& r) {
            return VectorArray<double>(r.size(),
                                       [&](size_t i) { return r.decision(i).pick_clearance; });
          },
          "Clearance estimate [m] at g0, per grasp.")
      .def_property_readonly(
          "place_clearance",
          [](const SceneRun& r) {
            return VectorArray<double>(r.size(), [&](size_t i) {
              return r.decision(i).witness() ? r.decision(i).witness()->place_clearance : kNaN;
            });
          },
          "Clearance [m] at the witness g_f, per grasp (NaN without one).")
      .def_property_readonly(
          "g0",
          [](const SceneRun& r) {
            return PosesArray(r.size(), [&](size_t i) { return r.run.grasps[i].X_WG; });
          },
          "N x 4 x 4 grasp poses at x0.")
      .def_property_readonly(
          "g_f", [](const SceneRun& r) { return WitnessPoses(r, &Witness::X_WGf); },
          "N x 4 x 4 witness gripper poses g_f (NaN without one).")
      .def_property_readonly(
          "x_f", [](const SceneRun& r) { return WitnessPoses(r, &Witness::X_WOf); },
          "N x 4 x 4 witness object poses x_f (NaN without one).")
      .def_property_readonly(
          "selected",
          [](const SceneRun& r) -> std::optional<int> {
            if (r.run.filter.selected < 0) return std::nullopt;
            return r.run.filter.selected;
          },
          "Index of the executed grasp (max quality among the feasible), or None.")
      .def_property_readonly(
          "grasps", [](const SceneRun& r) { return Grasps{r.run.grasps}; }, "The grasps decided.")
      .def_property_readonly(
          "placements",
          [](const SceneRun& r) {
            return PosesArray(r.run.placements.size(),
                              [&](size_t i) { return r.run.placements[i].X_WOf; });
          },
          "P x 4 x 4 sampled placing set X_WOf of the run.")
      .def_property_readonly(
          "d_safe", [](const SceneRun& r) { return r.run.d_safe; }, "The margin used [m].")
      .def_property_readonly(
          "mode", [](const SceneRun& r) { return std::string(ToString(r.run.mode)); },
          "conservative or nominal.")
      .def_property_readonly(
          "timings",
          [](const SceneRun& r) {
            py::dict d;
            d["grid_build_s"] = r.run.grid_seconds;
            d["filter_s"] = r.run.filter.seconds;
            d["total_s"] = r.run.total_seconds;
            return d;
          },
          "Seconds spent building the grid, filtering, and in all.")
      .def(
          "field",
          [](const SceneRun& r) {
            return Field{r.run.grid ? std::shared_ptr<const SignedDistanceField>(r.run.grid)
                                    : r.run.exact_field,
                         r.run.grid ? "grid" : "exact environment"};
          },
          "The field the clearance checks read: the run's grid, or the exact field without one.")
      .def(
          "placement_clearances",
          [](const SceneRun& r, int grasp) {
            if (grasp < 0 || grasp >= static_cast<int>(r.size())) {
              throw std::invalid_argument("grasp index " + std::to_string(grasp) +
                                          " is outside [0, " + std::to_string(r.size()) + ")");
            }
            const Grasp& g = r.run.grasps[grasp];
            const PreparedGripper prepared = r.run.checker->Prepare(g.width);
            const HeldGrasp held(r.scene.object.X_WO0, g.X_WG);
            py::array_t<double> out(static_cast<py::ssize_t>(r.run.placements.size()));
            double* d = out.mutable_data();
            py::gil_scoped_release release;
            for (size_t i = 0; i < r.run.placements.size(); ++i) {
              d[i] = r.run.checker->Clearance(prepared, held.GripperAt(r.run.placements[i].X_WOf));
            }
            return out;
          },
          py::arg("grasp"),
          "Clearance estimate [m] of one grasp at g_f = x_f x0^-1 g0 for every sampled x_f "
          "(the run's mode; compare with d_safe).")
      .def(
          "to_json", [](const SceneRun& r) { return r.Json().dump(1); },
          "The result file's text (README 'Result format').")
      .def(
          "write",
          [](const SceneRun& r, const std::string& path) {
            OutputFiles out;
            out.AddText(path, r.Json().dump(1) + "\n");
            out.Commit();
          },
          py::arg("path"), "Writes the result file (whole or not at all).")
      .def(
          "write_ply",
          [](const SceneRun& r, const std::string& path) {
            OutputFiles out;
            out.Add(path, [&](const std::string& temporary) {
              WritePly(ResultVisualisation(r.scene, r.run), temporary);
            });
            out.Commit();
          },
          py::arg("path"), "Writes the coloured PLY of the run (`placegrasp filter --export-ply`).")
      .def(
          "write_view",
          [](const SceneRun& r, const std::string& path) {
            OutputFiles out;
            out.AddText(path, ResultViewerPage(r.scene, r.Json(), "placegrasp: " + path));
            out.Commit();
          },
          py::arg("path"), "Writes the self-contained viewer page (HTML) of this run.");

  const FilterSettings settings;
  const MethodSettings method;
  m.def(
      "filter",
      [](const Scene& scene, const std::optional<Grasps>& grasps, const std::string& method,
         const std::string& mode, std::optional<double> d_safe, std::optional<double> step_linear,
         std::optional<double> step_angle, const std::optional<std::string>& motion,
         const std::optional<std::string>& object_clearance, std::optional<double> object_margin,
         bool all_placements, const std::string& placement_order, const std::string& objective,
         double margin_cap, double buffer, const std::string& solver_field, int max_iterations,
         double max_seconds, double tolerance, int starts, const std::string& local,
         const std::optional<std::string>& gripper, bool progress) {
        FilterRequest request;
        request.method = method;
        request.settings = MakeSettings(mode, d_safe, step_linear, step_angle, motion,
                                        object_clearance, object_margin, progress);
        request.method_settings =
            MakeMethodSettings(all_placements, placement_order, objective, margin_cap, buffer,
                               solver_field, max_iterations, max_seconds, tolerance, starts, local);
        request.Validate();
        SceneRun out{scene, {}};
        // The scene's candidates, proposed with its own gripper, judged with `gripper`'s.
        const std::vector<Grasp> candidates = grasps ? grasps->grasps : CandidateGrasps(scene);
        if (gripper) out.scene.gripper = ReadGripperFile(*gripper);
        out.run = RunFilter(out.scene, candidates, request);
        return out;
      },
      py::arg("scene"), py::arg("grasps") = py::none(), py::arg("method") = kDiscreteMethod,
      py::arg("mode") = ToString(settings.mode), py::arg("d_safe") = py::none(),
      py::arg("step_linear") = py::none(), py::arg("step_angle") = py::none(),
      py::arg("motion") = py::none(), py::arg("object_clearance") = py::none(),
      py::arg("object_margin") = py::none(), py::arg("all_placements") = method.all_placements,
      py::arg("placement_order") = ToString(method.placement_order),
      py::arg("objective") = ToString(method.problem.objective),
      py::arg("margin_cap") = method.problem.margin_cap, py::arg("buffer") = method.problem.buffer,
      py::arg("solver_field") = ToString(method.field),
      py::arg("max_iterations") = method.solver.max_iterations,
      py::arg("max_seconds") = method.solver.max_seconds,
      py::arg("tolerance") = method.solver.tolerance, py::arg("starts") = method.solver.starts,
      py::arg("local") = method.solver.local, py::arg("gripper") = py::none(),
      py::arg("progress") = false, py::call_guard<py::gil_scoped_release>(),
      "Decides which grasps are task-feasible (`placegrasp filter`; every flag is a keyword of "
      "the same name): the scene's candidates, or `grasps`; `method` is discrete or a "
      "continuous solver (solver_names()); `gripper` a gripper file (YAML) to judge them with.");

  m.def("solver_names", &PlacementMethodNames, "Every placement method's name.");
  m.def("default_task_names", &DefaultTaskNames, "The built-in tasks' names.");

  m.def(
      "compare",
      [](const Scene& scene, const std::vector<std::string>& methods, double reference_refinement,
         const std::string& mode, std::optional<double> d_safe, std::optional<double> step_linear,
         std::optional<double> step_angle, const std::optional<std::string>& motion,
         const std::optional<std::string>& object_clearance, std::optional<double> object_margin,
         const std::string& objective, double margin_cap, double buffer,
         const std::string& solver_field, int max_iterations, double max_seconds, double tolerance,
         int starts, const std::string& local, bool progress) {
        CompareRequest request;
        request.methods = methods;
        request.reference_refinement = reference_refinement;
        request.settings = MakeSettings(mode, d_safe, step_linear, step_angle, motion,
                                        object_clearance, object_margin, progress);
        request.method_settings = MakeMethodSettings(
            false, ToString(PlacementOrder::kGrid), objective, margin_cap, buffer, solver_field,
            max_iterations, max_seconds, tolerance, starts, local);
        ComparisonResult result;
        {
          py::gil_scoped_release release;
          result = RunComparison(scene, CandidateGrasps(scene), request);
        }
        py::list summaries;
        for (const MethodSummary& m : result.summaries) summaries.append(SummaryDict(m));
        py::list per_grasp;
        for (const GraspComparison& row : result.per_grasp) per_grasp.append(PerGraspDict(row));
        py::dict out;
        out["reference"] = py::dict(py::arg("placements") = result.reference.placements,
                                    py::arg("feasible") = result.reference.feasible_count,
                                    py::arg("seconds") = result.reference.seconds);
        out["methods"] = summaries;
        out["per_grasp"] = per_grasp;
        return out;
      },
      py::arg("scene"), py::arg("methods"), py::arg("reference_refinement") = 10.0,
      py::arg("mode") = ToString(settings.mode), py::arg("d_safe") = py::none(),
      py::arg("step_linear") = py::none(), py::arg("step_angle") = py::none(),
      py::arg("motion") = py::none(), py::arg("object_clearance") = py::none(),
      py::arg("object_margin") = py::none(),
      py::arg("objective") = ToString(method.problem.objective),
      py::arg("margin_cap") = method.problem.margin_cap, py::arg("buffer") = method.problem.buffer,
      py::arg("solver_field") = ToString(method.field),
      py::arg("max_iterations") = method.solver.max_iterations,
      py::arg("max_seconds") = method.solver.max_seconds,
      py::arg("tolerance") = method.solver.tolerance, py::arg("starts") = method.solver.starts,
      py::arg("local") = method.solver.local, py::arg("progress") = false,
      "Runs several methods on the scene's grasps against the discrete search at steps / "
      "reference_refinement (`placegrasp compare`; every flag is a keyword of the same name): "
      "{'reference': {...}, 'methods': [one dict per method, the summary.csv columns], "
      "'per_grasp': [one dict per grasp and method, the per_grasp.csv columns]}.");

  m.def("run_experiment", &RunExperiment, py::arg("config"), py::arg("out_dir"),
        py::arg("commit") = "python", py::arg("progress") = false,
        py::call_guard<py::gil_scoped_release>(),
        "Runs a published experiment from its config (`placegrasp experiment`) and returns the "
        "names of the files written to out_dir.");
  const PhysicsSettings physics;
  m.def(
      "trial",
      [](const Scene& s, const std::string& result, std::optional<int> grasp, bool all,
         double timestep, double object_voxel, double environment_voxel, bool keyframes) {
        TrialRequest request;
        request.grasp = grasp;
        request.all = all;
        request.physics.timestep = timestep;
        request.physics.object_voxel = object_voxel;
        request.physics.environment_voxel = environment_voxel;
        request.keyframes = keyframes;
        std::string text;
        {
          py::gil_scoped_release release;
          text = TrialReportToJson(RunTrials(s, ReadJsonFile(result, "result"), request)).dump();
        }
        return py::module_::import("json").attr("loads")(text);
      },
      py::arg("scene"), py::arg("result"), py::arg("grasp") = py::none(), py::arg("all") = false,
      py::arg("timestep") = physics.timestep, py::arg("object_voxel") = physics.object_voxel,
      py::arg("environment_voxel") = physics.environment_voxel, py::arg("keyframes") = false,
      "Executes a result file's selected grasp (or `grasp`, or `all` feasible ones) with its "
      "witness x_f in physics (`placegrasp trial`): the trial.json document as a dict.");
  m.def(
      "write_view",
      [](const std::string& result, const std::string& out) {
        OutputFiles files;
        files.AddText(out, ResultFileViewerPage(result));
        files.Commit();
      },
      py::arg("result"), py::arg("out"), py::call_guard<py::gil_scoped_release>(),
      "Writes the viewer page of a result file (`placegrasp view`).");
}
