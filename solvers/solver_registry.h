#pragma once

#include <memory>
#include <string>
#include <vector>

#include "solvers/placement_solver.h"

namespace placegrasp {

/// Every method name, in the order comparisons list them: discrete, ipopt, nlopt-slsqp,
/// nlopt-mma, nlopt-ccsaq, nlopt-cobyla, nlopt-auglag, nlopt-direct, ceres, hybrid. Methods
/// whose library was not built are listed too and answer available() == false.
std::vector<std::string> PlacementSolverNames();

/// The backend called `method` with `options`.
/// @throws std::invalid_argument for an unknown name (listing the names) or invalid options.
std::unique_ptr<PlacementSolver> MakePlacementSolver(const std::string& method,
                                                     const SolverOptions& options = {});

}  // namespace placegrasp
