// CGAL translation unit (see core/CMakeLists.txt): Poisson surface reconstruction.
#include "core/sensing/surface_reconstruction.h"

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Poisson_reconstruction_function.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/make_surface_mesh.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"

namespace placegrasp {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using PointWithNormal = std::pair<Point, Vector>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;
using PoissonFunction = CGAL::Poisson_reconstruction_function<Kernel>;

using SymmetricMatrix = CGAL::Eigen_sparse_symmetric_matrix<double>;  // lower half stored

// CGAL's SparseLinearAlgebraTraits_d over one Eigen solver, adding the time of each solve to
// *seconds (Poisson copies its solver, so the time goes through a pointer).
template <typename EigenSolver>
class PoissonLinearSolver {
 public:
  using Matrix = SymmetricMatrix;
  using Vector = CGAL::Eigen_vector<double>;
  using NT = double;
  explicit PoissonLinearSolver(double* seconds) : seconds_(seconds) {}
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D) {
    const auto start = std::chrono::steady_clock::now();
    EigenSolver solver;
    solver.compute(A.eigen_object());
    bool solved = solver.info() == Eigen::Success;
    if (solved) {
      X = solver.solve(B);
      solved = solver.info() == Eigen::Success;
    }
    D = 1;
    *seconds_ += SecondsSince(start);
    return solved;
  }

 private:
  double* seconds_;
};

using CholmodSolver =
    PoissonLinearSolver<Eigen::CholmodSupernodalLLT<SymmetricMatrix::EigenType, Eigen::Lower>>;
using IterativeSolver =
    PoissonLinearSolver<Eigen::ConjugateGradient<SymmetricMatrix::EigenType, Eigen::Lower>>;

using Triangulation = CGAL::Surface_mesh_default_triangulation_3;

// CGAL's mesher grows the surface from points it finds on random rays out of one inner point,
// drawn from a generator seeded by the clock: a body that no ray meets first is left out (the
// sphere of the sensing test, in one CI run). So every scanned body gets seeds, the level set's
// crossings beside the input points on a grid of 10 spacings, and the generator a fixed seed.
void SeedEveryBody(const PoissonFunction& function, std::vector<PointWithNormal> points,
                   double spacing, Triangulation* triangulation) {
  const auto params = CGAL::parameters::point_map(PointMap()).normal_map(NormalMap());
  points.erase(CGAL::grid_simplify_point_set(points, 10 * spacing, params), points.end());
  const auto value = [&](const Eigen::Vector3d& x) { return function(Point(x.x(), x.y(), x.z())); };
  for (const auto& [p, n] : points) {
    const Eigen::Vector3d normal(n.x(), n.y(), n.z());
    if (!(normal.norm() > 0)) continue;
    const Eigen::Vector3d centre(p.x(), p.y(), p.z()), step = 3 * spacing * normal.normalized();
    Eigen::Vector3d inside = centre - step, outside = centre + step;
    if (!(value(inside) < 0 && value(outside) > 0)) continue;
    for (int i = 0; i < 40; ++i) {
      const Eigen::Vector3d middle = 0.5 * (inside + outside);
      (value(middle) < 0 ? inside : outside) = middle;
    }
    const Eigen::Vector3d seed = 0.5 * (inside + outside);
    triangulation->insert(Point(seed.x(), seed.y(), seed.z()));
  }
}

// Far from every input point the Poisson function has no data: a partial scan's function drifts
// through its level there, and the mesher finds sheets that bound nothing that was seen (half of
// the sensing test's facets, all 9 cm or more from the scan, and not the same from run to run).
// A facet is kept when it lies in a cell of kScanReach spacings next to one holding a point.
constexpr double kScanReach = 20;

class ScanNeighbourhood {
 public:
  ScanNeighbourhood(const std::vector<PointWithNormal>& points, double cell) : cell_(cell) {
    for (const auto& [p, n] : points) {
      const Eigen::Vector3i c = CellOf(Eigen::Vector3d(p.x(), p.y(), p.z()));
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) cells_.insert(Key(c + Eigen::Vector3i(dx, dy, dz)));
        }
      }
    }
  }
  bool Contains(const Eigen::Vector3d& x) const { return cells_.count(Key(CellOf(x))) > 0; }

 private:
  Eigen::Vector3i CellOf(const Eigen::Vector3d& x) const {
    return (x / cell_).array().floor().cast<int>();
  }
  static uint64_t Key(const Eigen::Vector3i& c) {
    constexpr int kBits = 21;  // ±2^20 cells an axis: a kilometre at a millimetre
    const auto field = [](int v) {
      return static_cast<uint64_t>(v + (1 << (kBits - 1))) & ((1u << kBits) - 1);
    };
    return field(c.x()) | field(c.y()) << kBits | field(c.z()) << (2 * kBits);
  }
  double cell_;
  std::unordered_set<uint64_t> cells_;
};

// Keeps the vertices some face uses, in their order.
void DropUnusedVertices(TriangleMesh* mesh) {
  std::vector<int> index(mesh->vertices.size(), -1);
  for (const Eigen::Vector3i& face : mesh->faces) {
    for (int k = 0; k < 3; ++k) index[face[k]] = 0;
  }
  std::vector<Eigen::Vector3d> used;
  for (size_t i = 0; i < index.size(); ++i) {
    if (index[i] < 0) continue;
    index[i] = static_cast<int>(used.size());
    used.push_back(mesh->vertices[i]);
  }
  for (Eigen::Vector3i& face : mesh->faces) {
    for (int k = 0; k < 3; ++k) face[k] = index[face[k]];
  }
  mesh->vertices = std::move(used);
}

// Sets CGAL's default generator to a fixed seed for one scope and restores it after.
class FixedCgalRandom {
 public:
  FixedCgalRandom() : saved_(CGAL::get_default_random()) {
    CGAL::get_default_random() = CGAL::Random(0);
  }
  ~FixedCgalRandom() { CGAL::get_default_random() = saved_; }

 private:
  CGAL::Random saved_;
};

}  // namespace

void PoissonOptions::Validate() const {
  const std::pair<const char*, double> positive[] = {
      {"cell", cell}, {"angle", angle}, {"radius", radius}, {"distance", distance}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("poisson.") + name + " must be positive and finite");
    }
  }
  if (angle > 30) throw std::invalid_argument("poisson.angle must be at most 30 degrees");
  if (normal_neighbours < 6) {
    throw std::invalid_argument("poisson.normal_neighbours must be at least 6");
  }
}

TriangleMesh ReconstructSurface(const PointCloud& cloud, const PoissonOptions& options,
                                const std::string& what, PoissonReport* report) {
  options.Validate();
  PoissonReport local;
  PoissonReport& r = report ? *report : local;
  r = PoissonReport();
  r.input_points = cloud.points.size();
  constexpr size_t kMinPoints = 10;
  // Thinner than this fraction of a cell, the points are one plane up to rounding.
  constexpr double kMinThickness = 0.05;
  if (cloud.points.size() < kMinPoints) {
    throw std::invalid_argument(what + " has " + std::to_string(cloud.points.size()) +
                                " points; Poisson reconstruction needs at least 10");
  }
  std::vector<PointWithNormal> points;
  points.reserve(cloud.points.size());
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3d& p = cloud.points[i];
    const Eigen::Vector3d n = cloud.has_normals() ? cloud.normals[i] : Eigen::Vector3d::Zero();
    points.emplace_back(Point(p.x(), p.y(), p.z()), Vector(n.x(), n.y(), n.z()));
  }
  const auto params = CGAL::parameters::point_map(PointMap()).normal_map(NormalMap());
  points.erase(CGAL::grid_simplify_point_set(points, options.cell, params), points.end());
  r.used_points = points.size();
  if (points.size() < kMinPoints) {
    throw std::invalid_argument(what + " thins to " + std::to_string(points.size()) +
                                " points at poisson.cell " + std::to_string(options.cell) +
                                " m; give a smaller cell or a denser cloud");
  }
  // CGAL's refinement needs a 3-D Delaunay triangulation: points in one plane have none.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& [p, n] : points) mean += Eigen::Vector3d(p.x(), p.y(), p.z());
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& [p, n] : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - mean;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(points.size());
  const double thinnest = std::sqrt(std::max(
      0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues().minCoeff()));
  if (thinnest < kMinThickness * options.cell) {
    throw std::invalid_argument(what + " lies in one plane (" + std::to_string(thinnest) +
                                " m thick); Poisson reconstruction needs points around a volume, "
                                "so use sensing.method: tsdf for a flat scene");
  }
  // Normals, the Poisson solve, the mesher: seconds to a minute each on a scan.
  ProgressBar bar("poisson reconstruction (stages)", 3, options.progress);
  auto start = std::chrono::steady_clock::now();
  if (!cloud.has_normals()) {
    r.estimated_normals = true;
    CGAL::jet_estimate_normals<CGAL::Sequential_tag>(points, options.normal_neighbours, params);
    points.erase(CGAL::mst_orient_normals(points, options.normal_neighbours, params), points.end());
    if (points.size() < kMinPoints) {
      throw std::invalid_argument(what + ": too few points have orientable normals; give normals");
    }
  }
  r.normals_seconds = SecondsSince(start);
  bar.Advance();
  r.spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(points, 6, params);

  start = std::chrono::steady_clock::now();
  PoissonFunction function(points.begin(), points.end(), PointMap(), NormalMap());
  const bool solved = options.solver == PoissonSolver::kCholmod
                          ? function.compute_implicit_function(CholmodSolver(&r.solve_seconds))
                          : function.compute_implicit_function(IterativeSolver(&r.solve_seconds));
  r.function_seconds = SecondsSince(start);
  bar.Advance();
  if (!solved) {
    throw std::invalid_argument(what + ": the Poisson system could not be solved with " +
                                ToString(options.solver));
  }

  start = std::chrono::steady_clock::now();
  using Complex = CGAL::Surface_mesh_complex_2_in_triangulation_3<Triangulation>;
  using Surface = CGAL::Implicit_surface_3<Kernel, PoissonFunction>;
  const Point inner = function.get_inner_point();
  const double radius = std::sqrt(function.bounding_sphere().squared_radius());
  const double sphere_radius = 5.0 * radius;  // CGAL's choice: the contour stays well inside
  const double dichotomy = options.distance * r.spacing / 1000.0;
  Surface surface(function, Kernel::Sphere_3(inner, sphere_radius * sphere_radius),
                  dichotomy / sphere_radius);
  CGAL::Surface_mesh_default_criteria_3<Triangulation> criteria(
      options.angle, options.radius * r.spacing, options.distance * r.spacing);
  Triangulation triangulation;
  SeedEveryBody(function, points, r.spacing, &triangulation);
  Complex complex(triangulation);
  const FixedCgalRandom fixed_random;
  // CGAL's own choice in poisson_surface_reconstruction_delaunay: Manifold_tag can refine
  // without end where partial scans leave the level set non-manifold (measured on a scan of a
  // floor plate), while this tag leaves boundary edges there.
  try {
    CGAL::make_surface_mesh(complex, surface, criteria, CGAL::Manifold_with_boundary_tag());
  } catch (const CGAL::Failure_exception& e) {  // measured on noisy partial scans
    std::string message = e.message();
    while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) {
      message.pop_back();
    }
    throw std::invalid_argument(what + ": CGAL's surface mesher failed on the Poisson function (" +
                                message + "); try another sensing.poisson.cell");
  }
  CGAL::Surface_mesh<Point> output;
  CGAL::facets_in_complex_2_to_triangle_mesh(complex, output);
  r.mesh_seconds = SecondsSince(start);
  bar.Advance();

  const ScanNeighbourhood near_scan(points, kScanReach * r.spacing);
  TriangleMesh mesh;
  std::vector<int> index(output.number_of_vertices() + output.number_of_removed_vertices(), -1);
  for (const auto v : output.vertices()) {
    const Point& p = output.point(v);
    index[v.idx()] = static_cast<int>(mesh.vertices.size());
    mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (const auto f : output.faces()) {
    int corner[3], k = 0;
    for (const auto v : CGAL::vertices_around_face(output.halfedge(f), output)) {
      if (k < 3) corner[k] = index[v.idx()];
      ++k;
    }
    if (k != 3) continue;
    // The mesher orients facets per surface patch, so an open patch can come out inside out.
    // The Poisson function is negative inside and grows outward: the normal must climb it.
    Eigen::Vector3i face(corner[0], corner[1], corner[2]);
    const Eigen::Vector3d a = mesh.vertices[face[0]], b = mesh.vertices[face[1]],
                          c = mesh.vertices[face[2]];
    if (!near_scan.Contains((a + b + c) / 3.0)) continue;
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() > 0) {
      const Eigen::Vector3d centre = (a + b + c) / 3.0,
                            step = 0.1 * r.spacing * normal.normalized();
      const Eigen::Vector3d out = centre + step, in = centre - step;
      if (function(Point(out.x(), out.y(), out.z())) < function(Point(in.x(), in.y(), in.z()))) {
        std::swap(face[1], face[2]);
      }
    }
    mesh.faces.push_back(face);
  }
  if (mesh.faces.empty()) {
    throw std::invalid_argument(what + ": Poisson reconstruction produced no surface");
  }
  DropUnusedVertices(&mesh);
  // The complex lists its facets in memory order: a canonical order makes the mesh repeatable.
  for (Eigen::Vector3i& face : mesh.faces) {
    int first;
    face.minCoeff(&first);
    face = Eigen::Vector3i(face[first], face[(first + 1) % 3], face[(first + 2) % 3]);
  }
  std::sort(mesh.faces.begin(), mesh.faces.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return mesh;
}

}  // namespace placegrasp
