#pragma once

#include "solvers/placement_solver.h"

namespace placegrasp {

/// Stands in for a backend whose library was not found when placegrasp was built (Drake's
/// no_nlopt pattern): available() is false and every Solve() fails with what to install.
class UnavailableSolver final : public PlacementSolver {
 public:
  UnavailableSolver(std::string name, std::string what_to_install)
      : name_(std::move(name)), install_(std::move(what_to_install)) {}
  std::string name() const override { return name_; }
  bool available() const override { return false; }
  std::string unavailable_reason() const override {
    return "method '" + name_ + "' was not built: install " + install_ + " and rebuild placegrasp";
  }

 protected:
  SolverResult Search(const PlacementProblem&, const Eigen::VectorXd&) const override {
    return {};  // never called: Solve() answers for unavailable backends
  }

 private:
  std::string name_, install_;
};

}  // namespace placegrasp
