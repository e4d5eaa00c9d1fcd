#include "core/geometry/mesh_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/util/disjoint_sets.h"

namespace placegrasp {

MeshReport AnalyseMesh(const TriangleMesh& mesh) {
  MeshReport report;
  report.vertices = mesh.vertices.size();
  report.faces = mesh.faces.size();
  report.bounds = mesh.Bounds();
  for (const auto& v : mesh.vertices) report.nonfinite_vertices += !v.allFinite();
  report.area = mesh.Area();
  const TriangleMesh welded = WeldVertices(mesh);
  std::vector<bool> used(welded.vertices.size(), false);
  for (const auto& f : welded.faces) used[f[0]] = used[f[1]] = used[f[2]] = true;
  report.welded_vertices = std::count(used.begin(), used.end(), true);
  report.degenerate_faces = mesh.faces.size() - welded.faces.size();

  // Directed edge counts: a closed, consistently oriented mesh uses each edge once per direction.
  std::map<std::pair<int, int>, int> directed;
  DisjointSets connected_faces(welded.faces.size());
  std::map<std::pair<int, int>, int> first_face_of_edge;
  for (int fi = 0; fi < static_cast<int>(welded.faces.size()); ++fi) {
    const auto& f = welded.faces[fi];
    if (welded.FaceArea(fi) == 0) ++report.degenerate_faces;
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      ++directed[{a, b}];
      auto [it, inserted] = first_face_of_edge.emplace(std::minmax(a, b), fi);
      if (!inserted) connected_faces.Join(fi, it->second);
    }
    const Eigen::Vector3d &p0 = welded.vertices[f[0]], &p1 = welded.vertices[f[1]],
                          &p2 = welded.vertices[f[2]];
    report.volume += p0.dot(p1.cross(p2)) / 6.0;
  }
  for (const auto& [edge, count] : directed) {
    const auto [a, b] = edge;
    if (a > b && directed.count({b, a})) continue;  // counted from the other direction
    const auto reverse = directed.find({b, a});
    const int reverse_count = reverse == directed.end() ? 0 : reverse->second;
    const int uses = count + reverse_count;
    if (uses == 1) ++report.boundary_edges;
    if (uses > 2) ++report.nonmanifold_edges;
    if (uses == 2 && reverse_count != 1) ++report.inconsistent_edges;
  }
  for (size_t fi = 0; fi < welded.faces.size(); ++fi) {
    if (connected_faces.Find(fi) == fi) ++report.components;
  }
  report.closed = report.boundary_edges == 0 && !welded.faces.empty();
  return report;
}

std::string FormatMeshReport(const MeshReport& r) {
  std::ostringstream out;
  const Eigen::Vector3d e = r.Extent();
  out << "vertices          " << r.vertices << " (" << r.welded_vertices << " after welding)\n"
      << "faces             " << r.faces << " (" << r.degenerate_faces << " degenerate)\n"
      << "extent [m]        " << e.x() << " x " << e.y() << " x " << e.z() << "\n"
      << "bounds min [m]    " << r.bounds.min().transpose() << "\n"
      << "bounds max [m]    " << r.bounds.max().transpose() << "\n"
      << "components        " << r.components << "\n"
      << "closed            " << (r.closed ? "yes" : "no") << " (" << r.boundary_edges
      << " boundary edges, " << r.nonmanifold_edges << " non-manifold edges)\n"
      << "orientation       "
      << (r.inconsistent_edges == 0 ? "consistent"
                                    : std::to_string(r.inconsistent_edges) + " inconsistent edges")
      << "\n"
      << "area [m^2]        " << r.area << "\n"
      << "volume [m^3]      " << r.volume << (r.closed ? "" : " (not closed: indicative only)")
      << "\n";
  return out.str();
}

void CheckMeshPlausible(const MeshReport& report, MeshRole role, const std::string& what) {
  if (report.faces == 0) {
    throw std::invalid_argument(what + " has no triangles; give a mesh with faces");
  }
  if (report.nonfinite_vertices > 0 || !report.bounds.min().allFinite() ||
      !report.bounds.max().allFinite()) {
    throw std::invalid_argument(what + " has NaN or infinite vertex coordinates; fix the file");
  }
  if (report.degenerate_faces == report.faces || report.area <= 0) {
    throw std::invalid_argument(what + " has only degenerate (zero-area) triangles");
  }
  // Plausible largest extents in metres, per role; outside them the units are almost surely off.
  double lo = 0, hi = 0;
  const char* role_name = "";
  switch (role) {
    case MeshRole::kObject:
      lo = 0.005, hi = 1.0, role_name = "a graspable object";
      break;
    case MeshRole::kGripper:
      lo = 0.02, hi = 0.5, role_name = "a gripper";
      break;
    case MeshRole::kEnvironment:
      lo = 0.0005, hi = 20.0, role_name = "an environment part";
      break;
  }
  const double extent = report.Extent().maxCoeff();
  if (extent > hi) {
    // Suggest the power of ten that brings the mesh to a typical size for its role.
    const double typical = role == MeshRole::kEnvironment ? 0.5 : 0.15;
    const double scale = std::pow(10.0, std::round(std::log10(typical / extent)));
    std::ostringstream m;
    m << what << " spans " << extent << " m, too large for " << role_name
      << "; it is probably not in metres: set `scale: " << scale << "` (e.g. 0.001 for "
      << "millimetres, 0.01 for centimetres)";
    throw std::invalid_argument(m.str());
  }
  if (extent < lo) {
    std::ostringstream m;
    m << what << " spans only " << extent << " m, too small for " << role_name
      << "; check its units and the `scale:` you set";
    throw std::invalid_argument(m.str());
  }
  // A gripper's meshes are only sampled, so their orientation does not matter.
  if (role == MeshRole::kGripper) return;
  if (report.inconsistent_edges > 0) {
    throw std::invalid_argument(
        what + " has " + std::to_string(report.inconsistent_edges) +
        " edges whose two faces are oriented against each other (flipped faces), so signed "
        "distances near them have the wrong sign; orient its faces consistently in the file");
  }
  RequireOutwardFaces(report, what);
}

void RequireOutwardFaces(const MeshReport& report, const std::string& what) {
  if (report.closed && report.inconsistent_edges == 0 && report.volume < 0) {
    std::ostringstream m;
    m << what << " is closed but its faces point inward (volume " << report.volume
      << " m^3); flip its face orientation in the file";
    throw std::invalid_argument(m.str());
  }
}

}  // namespace placegrasp
