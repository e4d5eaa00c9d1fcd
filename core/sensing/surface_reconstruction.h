#pragma once

#include <string>

#include "core/geometry/triangle_mesh.h"
#include "core/sensing/point_cloud.h"
#include "core/util/enum_names.h"

namespace placegrasp {

/// The sparse linear solver of the Poisson equation.
enum class PoissonSolver {
  kCholmod,    ///< SuiteSparse CHOLMOD's supernodal Cholesky (Eigen's CholmodSupport)
  kIterative,  ///< CGAL's default: Eigen's conjugate gradient
};
inline constexpr EnumName<PoissonSolver> kPoissonSolverNames[] = {
    {PoissonSolver::kCholmod, "cholmod"}, {PoissonSolver::kIterative, "iterative"}};
inline const char* ToString(PoissonSolver solver) { return NameOf(kPoissonSolverNames, solver); }
/// @throws std::invalid_argument "unknown Poisson solver 'S'; use cholmod or iterative".
inline PoissonSolver PoissonSolverFromString(const std::string& name) {
  return ValueOf(kPoissonSolverNames, name, "Poisson solver");
}

/// Settings of the screened Poisson reconstruction (Kazhdan et al. 2006, CGAL's implementation).
struct PoissonOptions {
  PoissonSolver solver = PoissonSolver::kCholmod;
  double cell = 0.003;         ///< the cloud is thinned to one point per cell of this side [m]
  int normal_neighbours = 18;  ///< points in each jet fit, for clouds without normals
  double angle = 20.0;         ///< smallest facet angle of the output mesh [degrees]
  double radius = 6.0;         ///< largest Delaunay-ball radius of a facet [× point spacing]
  double distance = 0.375;     ///< largest facet-to-surface distance [× point spacing]
  bool progress = false;       ///< a bar over the stages on stderr (set by the caller)
  /// @throws std::invalid_argument naming the first field out of range.
  void Validate() const;
};

/// What a reconstruction did and how long each stage took (wall clock).
struct PoissonReport {
  size_t input_points = 0, used_points = 0;
  double spacing = 0;  ///< mean distance to the 6 nearest neighbours after thinning [m]
  bool estimated_normals = false;
  double normals_seconds = 0, function_seconds = 0, solve_seconds = 0, mesh_seconds = 0;
};

/// Reconstructs a closed surface from an oriented cloud (normals estimated by jet fitting and
/// oriented along a minimum spanning tree when the cloud has none) by solving the Poisson
/// equation on CGAL's refined Delaunay triangulation, then contouring its median level set with
/// CGAL's surface mesher (manifold; a partial scan can leave boundary edges, which MeshSdf's
/// pseudonormal sign tolerates near the surface, see mesh_sdf.h).
/// @throws std::invalid_argument naming `what` for a cloud with fewer than 10 points or lying in
/// one plane, a solve that fails, or a result with no triangles.
TriangleMesh ReconstructSurface(const PointCloud& cloud, const PoissonOptions& options,
                                const std::string& what, PoissonReport* report = nullptr);

}  // namespace placegrasp
