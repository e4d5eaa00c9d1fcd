#include "core/geometry/procedural_meshes.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/geometry/mesh_report.h"

namespace placegrasp {
namespace {

void FlipFaces(TriangleMesh* mesh) {
  for (auto& f : mesh->faces) std::swap(f[1], f[2]);
}

// Our generators know their shapes are closed; orient them outward by the volume's sign.
TriangleMesh OrientedOutward(TriangleMesh mesh) {
  if (AnalyseMesh(mesh).volume < 0) FlipFaces(&mesh);
  return mesh;
}

}  // namespace

TriangleMesh BoxMesh(const Eigen::Vector3d& size) {
  TriangleMesh mesh;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(),
                               i & 4 ? h.z() : -h.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return OrientedOutward(mesh);
}

TriangleMesh RevolveProfile(const std::vector<Eigen::Vector2d>& profile, int segments) {
  TriangleMesh mesh;
  std::vector<std::vector<int>> rings;  // vertex indices per profile point (one for a pole)
  for (const auto& p : profile) {
    std::vector<int> ring;
    const int count = p.x() == 0 ? 1 : segments;
    for (int j = 0; j < count; ++j) {
      const double a = 2 * M_PI * j / segments;
      ring.push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.emplace_back(p.x() * std::cos(a), p.x() * std::sin(a), p.y());
    }
    rings.push_back(ring);
  }
  const auto at = [&](int k, int j) {
    const auto& ring = rings[k];
    return ring.size() == 1 ? ring[0] : ring[j % segments];
  };
  const int n = static_cast<int>(profile.size());
  for (int k = 0; k < n; ++k) {
    const int l = (k + 1) % n;
    if (rings[k].size() == 1 && rings[l].size() == 1) continue;  // along the axis: no surface
    for (int j = 0; j < segments; ++j) {
      const int a = at(k, j), b = at(l, j), c = at(l, j + 1), d = at(k, j + 1);
      if (a != c && b != c) mesh.faces.emplace_back(a, c, b);
      if (a != d && d != c) mesh.faces.emplace_back(a, d, c);
    }
  }
  return OrientedOutward(mesh);
}

TriangleMesh CylinderMesh(double radius, double length, int segments) {
  const double h = 0.5 * length;
  return RevolveProfile({{0, -h}, {radius, -h}, {radius, h}, {0, h}}, segments);
}

TriangleMesh SphereMesh(double radius, int segments) {
  std::vector<Eigen::Vector2d> profile;
  const int rows = segments / 2;
  for (int i = 0; i <= rows; ++i) {
    const double a = -M_PI / 2 + M_PI * i / rows;
    profile.emplace_back(i == 0 || i == rows ? 0.0 : radius * std::cos(a), radius * std::sin(a));
  }
  return RevolveProfile(profile, segments);
}

TriangleMesh CapsuleMesh(double radius, double length, int segments) {
  std::vector<Eigen::Vector2d> profile;
  const int rows = segments / 4;
  const double h = 0.5 * length;
  for (int i = 0; i <= rows; ++i) {  // bottom cap, then top cap
    const double a = -M_PI / 2 + 0.5 * M_PI * i / rows;
    profile.emplace_back(i == 0 ? 0.0 : radius * std::cos(a), -h + radius * std::sin(a));
  }
  for (int i = 0; i <= rows; ++i) {
    const double a = 0.5 * M_PI * i / rows;
    profile.emplace_back(i == rows ? 0.0 : radius * std::cos(a), h + radius * std::sin(a));
  }
  return RevolveProfile(profile, segments);
}

void MugParameters::Validate() const {
  const auto require = [](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument(std::string("procedural mug: ") + message);
  };
  for (double v : {radius, height, wall, bottom, handle_radius, handle_thickness, handle_height}) {
    require(v > 0 && std::isfinite(v), "every dimension must be a positive length in metres");
  }
  require(wall < radius, "wall must be thinner than the radius");
  require(bottom < height, "bottom must be thinner than the height");
  require(handle_thickness < handle_radius, "handle_thickness must be below handle_radius");
  require(handle_height - handle_radius - 0.5 * handle_thickness >= 0 &&
              handle_height + handle_radius + 0.5 * handle_thickness <= height,
          "the handle must fit between the bottom and the rim (check handle_height)");
}

TriangleMesh MugMesh(const MugParameters& m, int segments) {
  m.Validate();
  const double inner = m.radius - m.wall;
  TriangleMesh mug = RevolveProfile({{0, 0},
                                     {m.radius, 0},
                                     {m.radius, m.height},
                                     {inner, m.height},
                                     {inner, m.bottom},
                                     {0, m.bottom}},
                                    segments);
  // Handle: a tube along the half circle of radius handle_radius in the xz-plane, centred on
  // the wall's mid-surface so both ends are buried in the wall (the union is what is meant).
  TriangleMesh handle;
  const double cx = m.radius - 0.5 * m.wall, tube = 0.5 * m.handle_thickness;
  const int arc = segments / 2, around = 16;
  for (int i = 0; i <= arc; ++i) {
    const double phi = -M_PI / 2 + M_PI * i / arc;
    const Eigen::Vector3d centre(cx + m.handle_radius * std::cos(phi), 0,
                                 m.handle_height + m.handle_radius * std::sin(phi));
    const Eigen::Vector3d radial(std::cos(phi), 0, std::sin(phi));
    for (int j = 0; j < around; ++j) {
      const double a = 2 * M_PI * j / around;
      handle.vertices.push_back(
          centre + tube * (std::cos(a) * radial + std::sin(a) * Eigen::Vector3d::UnitY()));
    }
  }
  for (int i = 0; i < arc; ++i) {
    for (int j = 0; j < around; ++j) {
      const int a = i * around + j, b = i * around + (j + 1) % around;
      handle.faces.emplace_back(a, b + around, b);
      handle.faces.emplace_back(a, a + around, b + around);
    }
  }
  for (int end : {0, arc}) {  // caps
    const int centre = static_cast<int>(handle.vertices.size());
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int j = 0; j < around; ++j) c += handle.vertices[end * around + j];
    handle.vertices.push_back(c / around);
    for (int j = 0; j < around; ++j) {
      const int a = end * around + j, b = end * around + (j + 1) % around;
      if (end == 0) {  // wound to match the tube's faces
        handle.faces.emplace_back(centre, a, b);
      } else {
        handle.faces.emplace_back(centre, b, a);
      }
    }
  }
  mug.Append(OrientedOutward(handle));
  return mug;
}

void ConnectorParameters::Validate() const {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("connector ") + name + " must be positive");
    }
  };
  positive(prong_width, "prong_width");
  positive(prong_length, "prong_length");
  positive(body_width, "body_width");
  positive(body_height, "body_height");
  if (prong_width >= body_width) {
    throw std::invalid_argument("connector prong_width must be less than body_width");
  }
}

TriangleMesh ConnectorMesh(const ConnectorParameters& c) {
  c.Validate();
  // A revolution with four segments is a square prism with corners on the axes, at radius
  // half-side · √2; turning it by 45° puts its faces normal to ±x and ±y.
  const double prong = c.prong_width / std::sqrt(2.0), body = c.body_width / std::sqrt(2.0);
  const double top = c.prong_length + c.body_height;
  TriangleMesh mesh = RevolveProfile(
      {{0, 0}, {prong, 0}, {prong, c.prong_length}, {body, c.prong_length}, {body, top}, {0, top}},
      4);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).matrix();
  for (Eigen::Vector3d& v : mesh.vertices) v = turn * v;
  return mesh;
}

}  // namespace placegrasp
