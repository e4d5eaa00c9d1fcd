#include "core/sdf/occupancy_sdf.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "core/sdf/distance_transform.h"
#include "core/util/disjoint_sets.h"

namespace placegrasp {
namespace {

// Distance from p to the box, and its gradient (0 inside, where the value is ≤ 0 anyway).
double BoxOutsideDistance(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p,
                          Eigen::Vector3d* gradient) {
  const Eigen::Vector3d offset = p - p.cwiseMax(box.min()).cwiseMin(box.max());
  const double d = offset.norm();
  if (gradient) *gradient = d > 0 ? Eigen::Vector3d(offset / d) : Eigen::Vector3d::Zero();
  return d;
}

}  // namespace

OccupancySdf::OccupancySdf(const GridLattice& lattice, const std::vector<std::uint8_t>& occupied)
    : lattice_(lattice),
      occupied_(occupied),
      inverse_voxel_(1.0 / lattice.voxel),
      error_bound_((std::sqrt(3.0) - 0.5) * lattice.voxel) {
  if (occupied.size() != lattice.NodeCount() || lattice.dims.minCoeff() < 2) {
    throw std::logic_error("OccupancySdf: the occupancy does not match a lattice of ≥ 2 nodes");
  }
  const double h = lattice.voxel;
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * h);
  std::vector<std::uint8_t> free(occupied.size());
  for (size_t n = 0; n < occupied.size(); ++n) free[n] = !occupied[n];
  const std::vector<float> to_occupied = SquaredDistanceTransform(lattice.dims, occupied);
  const std::vector<float> to_free = SquaredDistanceTransform(lattice.dims, free);
  // With no free voxel at all, inside values are as deep as the lattice is wide.
  const double deepest = lattice.voxel * lattice.dims.cast<double>().norm();
  values_.resize(occupied.size());
  DisjointSets components(occupied.size());
  for (int k = 0; k < lattice.dims.z(); ++k) {
    for (int j = 0; j < lattice.dims.y(); ++j) {
      for (int i = 0; i < lattice.dims.x(); ++i) {
        const size_t n = lattice.Index(i, j, k);
        if (!occupied[n]) {
          values_[n] = static_cast<float>(h * std::sqrt(to_occupied[n]) - 0.5 * h);
          continue;
        }
        values_[n] = std::isfinite(to_free[n])
                         ? static_cast<float>(-(h * std::sqrt(to_free[n]) - 0.5 * h))
                         : static_cast<float>(-deepest);
        ++occupied_count_;
        const Eigen::Vector3d centre = lattice.Node(i, j, k);
        bounds_.extend(centre - half);
        bounds_.extend(centre + half);
        if (i > 0 && occupied[n - 1]) components.Join(n - 1, n);
        if (j > 0 && occupied[lattice.Index(i, j - 1, k)]) {
          components.Join(lattice.Index(i, j - 1, k), n);
        }
        if (k > 0 && occupied[lattice.Index(i, j, k - 1)]) {
          components.Join(lattice.Index(i, j, k - 1), n);
        }
      }
    }
  }
  if (occupied_count_ == 0) {
    throw std::invalid_argument(
        "the sensed volume has no occupied voxel: no surface was seen inside sensing.region");
  }
  for (int k = 0; k < lattice.dims.z(); ++k) {
    for (int j = 0; j < lattice.dims.y(); ++j) {
      for (int i = 0; i < lattice.dims.x(); ++i) {
        const size_t n = lattice.Index(i, j, k);
        if (occupied[n] && components.Find(n) == n) {
          representatives_.push_back(lattice.Node(i, j, k));
        }
      }
    }
  }
}

double OccupancySdf::DistanceAndGradient(const Eigen::Vector3d& p,
                                         Eigen::Vector3d* gradient) const {
  const Eigen::AlignedBox3d box = lattice_.Box();
  if (box.contains(p)) return Trilinear(lattice_, values_.data(), inverse_voxel_, p, gradient);
  const Eigen::Vector3d q = p.cwiseMax(box.min()).cwiseMin(box.max());
  Eigen::Vector3d g_boundary, g_box;
  const double along = (p - q).norm();
  const double boundary =
      Trilinear(lattice_, values_.data(), inverse_voxel_, q, gradient ? &g_boundary : nullptr) -
      along;
  // Within the occupied voxels' box (at most h/2 beyond the lattice) the box says nothing.
  const double to_box = BoxOutsideDistance(bounds_, p, gradient ? &g_box : nullptr);
  const bool box_wins = to_box > 0 && to_box >= boundary;
  if (gradient) *gradient = box_wins ? g_box : Eigen::Vector3d((p - q) / along);
  return box_wins ? to_box : boundary;
}

double OccupancySdf::Distance(const Eigen::Vector3d& p) const {
  return DistanceAndGradient(p, nullptr);
}

TriangleMesh OccupancySdf::BoundaryMesh() const {
  TriangleMesh mesh;
  std::unordered_map<size_t, int> corner_vertex;  // corner lattice (dims + 1) index → vertex
  const Eigen::Vector3i corners = lattice_.dims + Eigen::Vector3i::Ones();
  const Eigen::Vector3d corner_origin =
      lattice_.origin - Eigen::Vector3d::Constant(0.5 * lattice_.voxel);
  const auto vertex = [&](const Eigen::Vector3i& c) {
    const size_t key = c.x() + static_cast<size_t>(corners.x()) *
                                   (c.y() + static_cast<size_t>(corners.y()) * c.z());
    const auto [it, inserted] = corner_vertex.emplace(key, static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(corner_origin + lattice_.voxel * c.cast<double>());
    return it->second;
  };
  const auto occupied = [&](const Eigen::Vector3i& v) {
    return (v.array() >= 0).all() && (v.array() < lattice_.dims.array()).all() &&
           occupied_[lattice_.Index(v.x(), v.y(), v.z())];
  };
  for (int k = 0; k < lattice_.dims.z(); ++k) {
    for (int j = 0; j < lattice_.dims.y(); ++j) {
      for (int i = 0; i < lattice_.dims.x(); ++i) {
        const Eigen::Vector3i v(i, j, k);
        if (!occupied(v)) continue;
        for (int a = 0; a < 3; ++a) {
          for (int side : {-1, 1}) {
            Eigen::Vector3i neighbour = v;
            neighbour[a] += side;
            if (occupied(neighbour)) continue;
            // The face's corners in (b, c) order (0,0), (1,0), (1,1), (0,1) face +e_a, since
            // e_b × e_c = e_a for the cyclic axes b, c; reversed for −e_a.
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            int quad[4];
            const int steps[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (int q = 0; q < 4; ++q) {
              Eigen::Vector3i corner = v;
              corner[a] += side > 0 ? 1 : 0;
              corner[b] += steps[q][0];
              corner[c] += steps[q][1];
              quad[q] = vertex(corner);
            }
            if (side < 0) std::swap(quad[1], quad[3]);
            mesh.faces.emplace_back(quad[0], quad[1], quad[2]);
            mesh.faces.emplace_back(quad[0], quad[2], quad[3]);
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace placegrasp
