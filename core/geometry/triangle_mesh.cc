#include "core/geometry/triangle_mesh.h"

#include <cmath>
#include <map>
#include <tuple>

namespace placegrasp {

Eigen::AlignedBox3d TriangleMesh::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double TriangleMesh::FaceArea(int face) const {
  const Eigen::Vector3i& f = faces[face];
  return 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
}

Eigen::Vector3d TriangleMesh::FaceNormal(int face) const {
  const Eigen::Vector3i& f = faces[face];
  const Eigen::Vector3d n =
      (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
  const double norm = n.norm();
  return norm > 0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d::Zero();
}

double TriangleMesh::Area() const {
  double area = 0;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) area += FaceArea(f);
  return area;
}

Eigen::Vector3d TriangleMesh::CentreOfMass() const {
  double volume = 0, area = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(), area_moment = Eigen::Vector3d::Zero();
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    const Eigen::Vector3d &a = vertices[faces[f][0]], &b = vertices[faces[f][1]],
                          &c = vertices[faces[f][2]];
    const double v = a.dot(b.cross(c)) / 6;  // the signed tetrahedron with the origin
    volume += v;
    moment += v * (a + b + c) / 4;
    area += FaceArea(f);
    area_moment += FaceArea(f) * (a + b + c) / 3;
  }
  // Relative to the mesh's size, so a millimetre-scale mesh is not taken as flat.
  const double extent = Bounds().sizes().maxCoeff();
  if (std::abs(volume) > 1e-9 * extent * extent * extent) return moment / volume;
  return area > 0 ? Eigen::Vector3d(area_moment / area) : Eigen::Vector3d::Zero();
}

void TriangleMesh::Append(const TriangleMesh& other) {
  const bool keep_colors = (colors.size() == vertices.size() || vertices.empty()) &&
                           other.colors.size() == other.vertices.size();
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& f : other.faces) faces.push_back(f + Eigen::Vector3i::Constant(offset));
  if (keep_colors) {
    colors.insert(colors.end(), other.colors.begin(), other.colors.end());
  } else {
    colors.clear();
  }
}

TriangleMesh TriangleMesh::Transformed(const Eigen::Isometry3d& pose) const {
  TriangleMesh out = *this;
  for (auto& v : out.vertices) v = pose * v;
  return out;
}

TriangleMesh TriangleMesh::Scaled(double scale) const {
  TriangleMesh out = *this;
  for (auto& v : out.vertices) v *= scale;
  return out;
}

void TriangleMesh::Paint(const Eigen::Vector3f& color) { colors.assign(vertices.size(), color); }

TriangleMesh WeldVertices(const TriangleMesh& mesh) {
  std::map<std::tuple<double, double, double>, int> index_of;
  std::vector<int> remap(mesh.vertices.size());
  TriangleMesh out;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    auto [it, inserted] = index_of.emplace(std::make_tuple(v.x(), v.y(), v.z()),
                                           static_cast<int>(out.vertices.size()));
    if (inserted) out.vertices.push_back(v);
    remap[i] = it->second;
  }
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3i g(remap[f[0]], remap[f[1]], remap[f[2]]);
    if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2]) out.faces.push_back(g);
  }
  return out;
}

}  // namespace placegrasp
