#include "solvers/placement_methods.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "core/placement/branch_and_bound.h"
#include "core/placement/discrete_search.h"
#include "core/sdf/cubic_grid_sdf.h"
#include "core/util/invalid_field.h"
#include "solvers/continuous_search.h"
#include "solvers/hybrid_solver.h"
#include "solvers/nlopt_solver.h"  // NloptAlgorithm; the class is defined only when built
#include "solvers/unavailable_solver.h"
#if PLACEGRASP_WITH_IPOPT
#include "solvers/ipopt_solver.h"
#endif
#if PLACEGRASP_WITH_CERES
#include "solvers/ceres_solver.h"
#endif

namespace placegrasp {
namespace {

using SolverFactory =
    std::function<std::unique_ptr<PlacementSolver>(const std::string&, const SolverOptions&)>;

struct Method {
  const char* name;
  MethodKind kind;
  SolverFactory make;             ///< continuous methods only
  const char* missing = nullptr;  ///< the Debian package to install when it was not built
};

template <typename Backend, typename... Arguments>
SolverFactory Make(Arguments... arguments) {
  return [=](const std::string&, const SolverOptions& options) {
    return std::make_unique<Backend>(arguments..., options);
  };
}

// A backend whose library was not found at build time: it answers with what to install.
[[maybe_unused]] Method Unavailable(const char* name, const char* package) {
  return {name, MethodKind::kContinuous,
          [=](const std::string&, const SolverOptions&) {
            return std::make_unique<UnavailableSolver>(name, package);
          },
          package};
}

Method Nlopt(const char* name, [[maybe_unused]] NloptAlgorithm algorithm) {
#if PLACEGRASP_WITH_NLOPT
  return {name, MethodKind::kContinuous, [=](const std::string&, const SolverOptions& options) {
            return std::make_unique<NloptSolver>(algorithm, name, options);
          }};
#else
  return Unavailable(name, "libnlopt-cxx-dev");
#endif
}

// Every method, in the order comparisons list them.
const std::vector<Method>& Methods() {
  static const std::vector<Method> methods = {
    {kDiscreteMethod, MethodKind::kSampling, nullptr},
    {kBranchAndBoundMethod, MethodKind::kCertified, nullptr},
#if PLACEGRASP_WITH_IPOPT
    {"ipopt", MethodKind::kContinuous, Make<IpoptSolver>()},
#else
    Unavailable("ipopt", "coinor-libipopt-dev"),
#endif
    Nlopt("nlopt-slsqp", NloptAlgorithm::kSlsqp),
    Nlopt("nlopt-mma", NloptAlgorithm::kMma),
    Nlopt("nlopt-ccsaq", NloptAlgorithm::kCcsaq),
    Nlopt("nlopt-cobyla", NloptAlgorithm::kCobyla),
    Nlopt("nlopt-auglag", NloptAlgorithm::kAuglag),
    Nlopt("nlopt-direct", NloptAlgorithm::kDirect),
#if PLACEGRASP_WITH_CERES
    {"ceres", MethodKind::kContinuous, Make<CeresSolver>()},
#else
    Unavailable("ceres", "libceres-dev"),
#endif
    {"hybrid", MethodKind::kContinuous, Make<HybridSolver>()},
  };
  return methods;
}

const Method& Find(const std::string& name) {
  for (const Method& m : Methods()) {
    if (name == m.name) return m;
  }
  throw InvalidField("method",
                     "'" + name + "' is unknown; the methods are: " + PlacementMethodList(", "));
}

// The rule for a local refiner (`local`): a continuous method other than the hybrid, which
// refines with one itself.
void CheckLocalRefiner(const std::string& local) {
  const Method& m = Find(local);
  if (m.kind != MethodKind::kContinuous || &m == &Find("hybrid")) {
    throw InvalidField("local",
                       "must name a continuous method other than hybrid, got '" + local + "'");
  }
}

}  // namespace

namespace {

std::shared_ptr<const SignedDistanceField> FieldOver(
    const std::shared_ptr<const GridSdf>& grid,
    const std::shared_ptr<const SignedDistanceField>& exact, SolverField field) {
  if (!grid || field == SolverField::kExact) return exact;
  if (field == SolverField::kTrilinear) return grid;
  return std::make_shared<CubicGridSdf>(grid);
}

}  // namespace

std::shared_ptr<const SignedDistanceField> SolverFieldFor(const FilterRun& run, SolverField field) {
  return FieldOver(run.grid, run.exact_field, field);
}

std::vector<std::string> PlacementMethodNames() {
  std::vector<std::string> names;
  for (const Method& m : Methods()) names.push_back(m.name);
  return names;
}

std::string PlacementMethodList(const std::string& separator) {
  std::string list;
  for (const Method& m : Methods()) list += (list.empty() ? "" : separator) + m.name;
  return list;
}

MethodKind KindOf(const std::string& method) { return Find(method).kind; }

std::string UnavailableReason(const std::string& method) {
  const Method& m = Find(method);
  if (!m.missing) return {};
  return UnavailableSolver(m.name, m.missing).unavailable_reason();
}

std::unique_ptr<PlacementSolver> MakePlacementSolver(const std::string& method,
                                                     const SolverOptions& options) {
  const Method& m = Find(method);
  if (!m.make) {
    throw std::invalid_argument("method '" + method + "' is not a continuous solver");
  }
  options.Validate();
  return m.make(m.name, options);
}

std::unique_ptr<PlacementSolver> MakeLocalRefiner(const SolverOptions& options,
                                                  const std::string& caller) {
  if (options.local.empty() || options.local == caller) return nullptr;
  CheckLocalRefiner(options.local);
  return MakePlacementSolver(options.local, options);
}

void MethodSettings::Validate(const std::string& method) const {
  const Method& m = Find(method);
  solver.Validate();
  problem.Validate();
  if (!solver.local.empty()) CheckLocalRefiner(solver.local);
  if (all_placements && m.kind != MethodKind::kSampling) {
    throw InvalidField("all_placements", "applies to --method discrete only");
  }
  if (placement_order != PlacementOrder::kGrid && m.kind != MethodKind::kSampling) {
    throw InvalidField("placement_order", "applies to --method discrete only");
  }
}

void MethodSettings::RequireRead(const std::vector<std::string>& methods) const {
  using Reads = std::function<bool(const Method&)>;
  const Reads continuous = [](const Method& m) { return m.kind == MethodKind::kContinuous; };
  const Reads hybrid = [](const Method& m) { return &m == &Find("hybrid"); };
  const Reads local = [&](const Method& m) { return hybrid(m) || &m == &Find("nlopt-direct"); };
  const Reads steps = [&](const Method& m) { return !continuous(m) || hybrid(m); };
  // Ceres's least squares cannot express an objective (ceres_solver.h).
  const Reads objective = [&](const Method& m) { return continuous(m) && &m != &Find("ceres"); };
  const char* const any_continuous = "the continuous methods";
  struct Setting {
    const char* field;
    bool set;  // away from its default
    const Reads& reads;
    const char* readers;
  };
  const MethodSettings d;
  const Setting settings[] = {
      {"objective", problem.objective != d.problem.objective, objective,
       "the continuous methods but ceres"},
      {"margin_cap", problem.margin_cap != d.problem.margin_cap, continuous, any_continuous},
      {"buffer", problem.buffer != d.problem.buffer, continuous, any_continuous},
      {"prune_beyond", problem.prune_beyond != d.problem.prune_beyond, continuous, any_continuous},
      {"motion_spacing", problem.motion_spacing != d.problem.motion_spacing, continuous,
       any_continuous},
      {"preferred", problem.preferred.size() != 0, objective, "the continuous methods but ceres"},
      {"solver_field", field != d.field, continuous, any_continuous},
      {"max_iterations", solver.max_iterations != d.solver.max_iterations, continuous,
       any_continuous},
      {"max_seconds", solver.max_seconds != d.solver.max_seconds, continuous, any_continuous},
      {"tolerance", solver.tolerance != d.solver.tolerance, continuous, any_continuous},
      {"starts", solver.starts != d.solver.starts, hybrid, "the hybrid method"},
      {"local", solver.local != d.solver.local, local, "the hybrid and nlopt-direct methods"},
      {"discrete_steps", !solver.discrete_steps.empty(), steps,
       "the discrete search, bnb and the hybrid method"},
  };
  for (const Setting& s : settings) {
    const bool read = std::any_of(methods.begin(), methods.end(),
                                  [&](const std::string& m) { return s.reads(Find(m)); });
    if (s.set && !read) {
      throw InvalidField(s.field, std::string("applies to ") + s.readers + " only");
    }
  }
}

std::unique_ptr<PlacementSearch> MakePlacementSearch(const std::string& method, const Scene& scene,
                                                     const FilterRun& run,
                                                     const MethodSettings& settings) {
  settings.Validate(method);
  const Method& m = Find(method);
  SolverOptions solver = settings.solver;
  if (m.kind == MethodKind::kSampling) {
    std::vector<Placement> placements = solver.discrete_steps.empty()
                                            ? run.placements
                                            : scene.placing_set.Sample(solver.discrete_steps);
    std::vector<ObjectClearance> object;
    if (run.object) {
      object = solver.discrete_steps.empty() ? run.object_at_placements
                                             : run.object->CheckAll(placements);
    }
    if (settings.placement_order != PlacementOrder::kGrid) {
      const std::vector<size_t> order =
          PlacementPermutation(scene.placing_set, placements, settings.placement_order);
      placements = Permuted(placements, order);
      if (!object.empty()) object = Permuted(object, order);
    }
    return std::make_unique<DiscreteSearch>(std::move(placements), settings.all_placements,
                                            std::move(object));
  }
  if (m.kind == MethodKind::kCertified) {
    std::shared_ptr<const SignedDistanceField> upper = run.exact_field;
    if (run.grid) upper = run.grid;  // the checker's field
    return std::make_unique<BranchAndBoundSearch>(
        scene.placing_set, std::move(upper),
        solver.discrete_steps.empty() ? run.steps : solver.discrete_steps, run.object);
  }
  if (solver.discrete_steps.empty()) {
    for (double s : run.steps) solver.discrete_steps.push_back(2 * s);  // the hybrid's seeds
  }
  PlacementProblemOptions problem = settings.problem;
  problem.object = run.object.get();
  if (run.object)
    problem.object_field = FieldOver(run.object_grid, run.object_exact_field, settings.field);
  return std::make_unique<ContinuousSearch>(m.make(m.name, solver), scene.placing_set,
                                            SolverFieldFor(run, settings.field), problem);
}

}  // namespace placegrasp
