#include "solvers/solver_registry.h"

#include <stdexcept>

#include "solvers/discrete_search_solver.h"
#include "solvers/hybrid_solver.h"
#include "solvers/unavailable_solver.h"
#if PLACEGRASP_WITH_IPOPT
#include "solvers/ipopt_solver.h"
#endif
#if PLACEGRASP_WITH_NLOPT
#include "solvers/nlopt_solver.h"
#endif
#if PLACEGRASP_WITH_CERES
#include "solvers/ceres_solver.h"
#endif

namespace placegrasp {
namespace {

// In NloptAlgorithm order.
const char* const kNloptNames[] = {"slsqp", "mma", "ccsaq", "cobyla", "auglag", "direct"};

}  // namespace

std::vector<std::string> PlacementSolverNames() {
  std::vector<std::string> names = {"discrete", "ipopt"};
  for (const char* n : kNloptNames) names.push_back(std::string("nlopt-") + n);
  names.push_back("ceres");
  names.push_back("hybrid");
  return names;
}

std::unique_ptr<PlacementSolver> MakePlacementSolver(const std::string& method,
                                                     const SolverOptions& options) {
  options.Validate();
  if (method == "discrete") return std::make_unique<DiscreteSearchSolver>(options);
  if (method == "hybrid") return std::make_unique<HybridSolver>(options);
  if (method == "ipopt") {
#if PLACEGRASP_WITH_IPOPT
    return std::make_unique<IpoptSolver>(options);
#else
    return std::make_unique<UnavailableSolver>(method, "coinor-libipopt-dev");
#endif
  }
  if (method == "ceres") {
#if PLACEGRASP_WITH_CERES
    return std::make_unique<CeresSolver>(options);
#else
    return std::make_unique<UnavailableSolver>(method, "libceres-dev");
#endif
  }
  for (int i = 0; i < 6; ++i) {
    if (method != std::string("nlopt-") + kNloptNames[i]) continue;
#if PLACEGRASP_WITH_NLOPT
    return std::make_unique<NloptSolver>(static_cast<NloptAlgorithm>(i), method, options);
#else
    return std::make_unique<UnavailableSolver>(method, "libnlopt-cxx-dev");
#endif
  }
  std::string names;
  for (const std::string& n : PlacementSolverNames()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown --method '" + method + "'; the methods are: " + names);
}

}  // namespace placegrasp
