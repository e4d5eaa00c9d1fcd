#include "sim/box_decomposition.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/geometry/mesh_report.h"
#include "core/geometry/procedural_meshes.h"
#include "core/sdf/mesh_sdf.h"
#include "core/sdf/primitive_sdf.h"
#include "core/util/invalid_field.h"
#include "sim/piece_clusters.h"

namespace placegrasp {
namespace {

constexpr int kBlock = 8;  // cells per block side: a block far from the surface is one query

// Points on every face at most `spacing` apart (a barycentric grid, corners included).
std::vector<Eigen::Vector3d> SurfaceSamples(const TriangleMesh& mesh, double spacing) {
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]],
                          &c = mesh.vertices[f[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        points.push_back(a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n));
      }
    }
  }
  return points;
}

// The solid cells of the grid, one byte each, x fastest.
class CellGrid {
 public:
  CellGrid(const Eigen::Vector3d& origin, double h, const Eigen::Vector3i& n)
      : origin_(origin), h_(h), n_(n), solid_(static_cast<size_t>(n.prod()), 0) {}
  size_t Index(const Eigen::Vector3i& c) const {
    return (size_t(c.z()) * n_.y() + c.y()) * n_.x() + c.x();
  }
  Eigen::Vector3d Corner(const Eigen::Vector3i& c) const { return origin_ + h_ * c.cast<double>(); }
  Eigen::Vector3d Centre(const Eigen::Vector3i& c) const {
    return Corner(c) + Eigen::Vector3d::Constant(0.5 * h_);
  }
  std::uint8_t& at(const Eigen::Vector3i& c) { return solid_[Index(c)]; }
  std::uint8_t at(const Eigen::Vector3i& c) const { return solid_[Index(c)]; }
  const Eigen::Vector3i& n() const { return n_; }
  double h() const { return h_; }

 private:
  Eigen::Vector3d origin_;
  double h_;
  Eigen::Vector3i n_;
  std::vector<std::uint8_t> solid_;
};

// The solid cells of `grid` as boxes: the first cell not yet taken (in the order's sweep) grows
// along order[0] as far as cells are solid and free, then that run along order[1], then that
// rectangle along order[2], each by at most `longest` cells.
std::vector<BoxPiece> MergeCells(const CellGrid& grid, const Eigen::Vector3i& order, int longest) {
  const Eigen::Vector3i n = grid.n();
  std::vector<std::uint8_t> taken(static_cast<size_t>(n.prod()), 0);
  const auto free = [&](const Eigen::Vector3i& c) { return grid.at(c) && !taken[grid.Index(c)]; };
  // Every cell of the box [lo, hi) is solid and free.
  const auto all_free = [&](const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) {
    for (int z = lo.z(); z < hi.z(); ++z) {
      for (int y = lo.y(); y < hi.y(); ++y) {
        for (int x = lo.x(); x < hi.x(); ++x) {
          if (!free({x, y, z})) return false;
        }
      }
    }
    return true;
  };
  std::vector<BoxPiece> boxes;
  const int a = order[0], b = order[1], c = order[2];
  Eigen::Vector3i cell;
  for (cell[c] = 0; cell[c] < n[c]; ++cell[c]) {
    for (cell[b] = 0; cell[b] < n[b]; ++cell[b]) {
      for (cell[a] = 0; cell[a] < n[a]; ++cell[a]) {
        if (!free(cell)) continue;
        Eigen::Vector3i hi = cell + Eigen::Vector3i::Ones();
        for (int axis : {a, b, c}) {
          while (hi[axis] < n[axis] && hi[axis] - cell[axis] < longest) {
            Eigen::Vector3i lo = cell;
            lo[axis] = hi[axis];
            Eigen::Vector3i top = hi;
            top[axis] = hi[axis] + 1;
            if (!all_free(lo, top)) break;
            ++hi[axis];
          }
        }
        for (int z = cell.z(); z < hi.z(); ++z) {
          for (int y = cell.y(); y < hi.y(); ++y) {
            for (int x = cell.x(); x < hi.x(); ++x) taken[grid.Index({x, y, z})] = 1;
          }
        }
        const Eigen::Vector3d size = grid.h() * (hi - cell).cast<double>();
        boxes.push_back({grid.Corner(cell) + 0.5 * size, size});
      }
    }
  }
  return boxes;
}

}  // namespace

void DecompositionOptions::Validate() const {
  RequirePositive(voxel, "voxel");
  if (max_cells < 1) throw InvalidField("max_cells", "must be 1 or more");
  RequirePositive(max_box_side, "max_box_side");
}

std::vector<BoxPiece> DecomposeIntoBoxes(const TriangleMesh& mesh, const std::string& what,
                                         const DecompositionOptions& options) {
  options.Validate();
  if (mesh.empty()) throw std::invalid_argument(what + ": the mesh has no faces to decompose");
  const MeshSdf sdf(mesh, what);
  const Eigen::AlignedBox3d bounds = mesh.Bounds();
  const double h = options.voxel;
  const Eigen::Vector3d extent = bounds.sizes();
  const Eigen::Vector3i n((extent / h).array().ceil().max(1).cast<int>());
  const double cells = double(n.x()) * n.y() * n.z();
  if (cells > double(options.max_cells)) {
    const double fits = h * std::cbrt(cells / double(options.max_cells));
    char sentence[320];
    std::snprintf(sentence, sizeof sentence,
                  "%s: its convex pieces at a %.2f mm voxel need %.0f cells, more than the cap "
                  "of %ld; use a voxel of %.2f mm or more",
                  what.c_str(), 1e3 * h, cells, options.max_cells, 1e3 * fits * 1.01);
    throw std::invalid_argument(sentence);
  }
  // The grid is centred on the mesh's bounds.
  const Eigen::Vector3d origin = bounds.center() - 0.5 * h * n.cast<double>();
  CellGrid grid(origin, h, n);
  const Eigen::Vector3i blocks = (n.array() + kBlock - 1) / kBlock;
  const double block_radius = 0.5 * std::sqrt(3.0) * kBlock * h;
  tbb::parallel_for(0, blocks.prod(), [&](int b) {
    const int bx = b % blocks.x(), by = (b / blocks.x()) % blocks.y(),
              bz = b / blocks.head<2>().prod();
    const Eigen::Vector3i lo(bx * kBlock, by * kBlock, bz * kBlock);
    const Eigen::Vector3i hi = (lo.array() + kBlock).min(n.array());
    const Eigen::Vector3d centre =
        origin + h * kBlock * (Eigen::Vector3d(bx, by, bz).array() + 0.5).matrix();
    const double d = sdf.Distance(centre);
    for (int z = lo.z(); z < hi.z(); ++z) {
      for (int y = lo.y(); y < hi.y(); ++y) {
        for (int x = lo.x(); x < hi.x(); ++x) {
          const Eigen::Vector3i cell(x, y, z);
          grid.at(cell) = std::abs(d) > block_radius ? d < 0 : sdf.Distance(grid.Centre(cell)) < 0;
        }
      }
    }
  });
  // Greedy merge, in each of the six axis orders; the fewest boxes win (a mug's wall merges
  // into columns along its axis, a shelf board into slabs).
  const double cells_per_box = std::floor(options.max_box_side / h + 1e-9);  // may be huge
  const int longest =
      cells_per_box >= (1 << 30) ? (1 << 30) : std::max(1, static_cast<int>(cells_per_box));
  std::vector<BoxPiece> boxes;
  for (const Eigen::Vector3i& order :
       {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 1), Eigen::Vector3i(1, 0, 2),
        Eigen::Vector3i(1, 2, 0), Eigen::Vector3i(2, 0, 1), Eigen::Vector3i(2, 1, 0)}) {
    std::vector<BoxPiece> merged = MergeCells(grid, order, longest);
    if (boxes.empty() || merged.size() < boxes.size()) boxes = std::move(merged);
  }
  if (boxes.empty()) {
    throw std::invalid_argument(what + ": no cell centre of a " + std::to_string(1e3 * h) +
                                " mm grid lies inside the mesh; use a smaller voxel, or check "
                                "that the mesh is a solid with outward faces");
  }
  return boxes;
}

DecompositionError MeasureDecomposition(const TriangleMesh& mesh,
                                        const std::vector<BoxPiece>& pieces, double voxel,
                                        double spacing) {
  RequirePositive(spacing, "spacing");
  DecompositionError error;
  error.pieces = static_cast<int>(pieces.size());
  error.voxel = voxel;
  error.bound = 0.5 * std::sqrt(3.0) * voxel;
  error.spacing = spacing;
  const MeshReport report = AnalyseMesh(mesh);
  error.mesh_volume = report.volume;
  for (const BoxPiece& box : pieces) error.pieces_volume += box.size.prod();
  error.volume_ratio = report.closed && report.volume > 0
                           ? error.pieces_volume / report.volume
                           : std::numeric_limits<double>::quiet_NaN();
  std::vector<BoxSdf> fields;
  for (const BoxPiece& box : pieces) fields.emplace_back(box.size);
  // The pieces in clusters with their bounding boxes: a cluster no nearer than the nearest
  // piece found so far is skipped.
  const std::vector<std::vector<int>> clusters =
      ClusterPieces(pieces, BalancedClusterSize(pieces.size()));
  std::vector<Eigen::AlignedBox3d> bounds(clusters.size());
  for (size_t c = 0; c < clusters.size(); ++c) {
    for (int k : clusters[c]) {
      bounds[c].extend(pieces[k].centre - 0.5 * pieces[k].size);
      bounds[c].extend(pieces[k].centre + 0.5 * pieces[k].size);
    }
  }
  const std::vector<Eigen::Vector3d> samples = SurfaceSamples(mesh, spacing);
  std::vector<double> nearest(samples.size());
  tbb::parallel_for(size_t{0}, samples.size(), [&](size_t i) {
    double d = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < clusters.size() && d > 0; ++c) {
      if (bounds[c].exteriorDistance(samples[i]) >= d) continue;
      for (int k : clusters[c]) d = std::min(d, fields[k].Distance(samples[i] - pieces[k].centre));
    }
    nearest[i] = std::max(d, 0.0);
  });
  for (double d : nearest) error.mesh_to_pieces = std::max(error.mesh_to_pieces, d);
  const MeshSdf solid(mesh, "the decomposed mesh");
  std::vector<double> beyond(pieces.size(), 0.0);
  tbb::parallel_for(size_t{0}, pieces.size(), [&](size_t k) {
    const TriangleMesh faces =
        BoxMesh(pieces[k].size)
            .Transformed(Eigen::Isometry3d(Eigen::Translation3d(pieces[k].centre)));
    for (const Eigen::Vector3d& p : SurfaceSamples(faces, spacing)) {
      beyond[k] = std::max(beyond[k], solid.Distance(p));
    }
  });
  for (double d : beyond) error.pieces_to_mesh = std::max(error.pieces_to_mesh, d);
  return error;
}

std::string FormatDecompositionError(const DecompositionError& error) {
  char line[220];
  std::snprintf(line, sizeof line,
                "%d boxes (%.1f mm voxel), mesh to boxes %.2f mm, boxes to mesh %.2f mm (bound "
                "%.2f), volume x%.3f",
                error.pieces, 1e3 * error.voxel, 1e3 * error.mesh_to_pieces,
                1e3 * error.pieces_to_mesh, 1e3 * error.bound, error.volume_ratio);
  return line;
}

}  // namespace placegrasp
