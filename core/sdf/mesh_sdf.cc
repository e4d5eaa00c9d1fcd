// The only CGAL translation unit of the core library (CGAL headers are slow and memory-heavy
// to compile; keep them here).
#include "core/sdf/mesh_sdf.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "core/geometry/mesh_report.h"

namespace placegrasp {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point ToCgal(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d ToEigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Which feature of a triangle holds the closest point: 0–2 vertex, 3–5 edge (k, k+1), 6 face.
enum Feature { kVertex0 = 0, kEdge01 = 3, kFace = 6 };

// Features closer than this to CGAL's closest point own it. Reading the feature off that one
// point keeps the distance and the sign consistent; a point within a nanometre of an edge that
// is called "edge" still gets the right sign, since the edge pseudonormal lies between the faces.
constexpr double kFeatureTolerance = 1e-9;  // metres

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

int FeatureOf(const Eigen::Vector3d& c, const Eigen::Vector3d* v[3]) {
  for (int k = 0; k < 3; ++k) {
    if ((c - *v[k]).norm() <= kFeatureTolerance) return kVertex0 + k;
  }
  for (int k = 0; k < 3; ++k) {
    if (DistanceToSegment(c, *v[k], *v[(k + 1) % 3]) <= kFeatureTolerance) return kEdge01 + k;
  }
  return kFace;
}

}  // namespace

struct MeshSdf::Impl {
  TriangleMesh mesh;
  std::vector<Triangle> triangles;
  Tree tree;
  std::vector<Eigen::Vector3d> face_normals, vertex_normals;
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normals;  // per face, edge (k, k+1)
  bool closed = false;                                       // and consistently oriented

  Eigen::Vector3d Pseudonormal(int face, int feature) const {
    if (feature == kFace) return face_normals[face];
    if (feature < kEdge01) return vertex_normals[mesh.faces[face][feature]];
    return edge_normals[face][feature - kEdge01];
  }

  // Signed distance with the closest point and the pseudonormal used for the sign.
  double Evaluate(const Eigen::Vector3d& p, Eigen::Vector3d* closest,
                  Eigen::Vector3d* normal) const {
    const auto [cgal_point, id] = tree.closest_point_and_primitive(ToCgal(p));
    const int face = static_cast<int>(id - triangles.begin());
    const Eigen::Vector3i& f = mesh.faces[face];
    const Eigen::Vector3d* corners[3] = {&mesh.vertices[f[0]], &mesh.vertices[f[1]],
                                         &mesh.vertices[f[2]]};
    *closest = ToEigen(cgal_point);
    *normal = Pseudonormal(face, FeatureOf(*closest, corners));
    const Eigen::Vector3d offset = p - *closest;
    const double distance = offset.norm();
    return offset.dot(*normal) >= 0 ? distance : -distance;
  }
};

MeshSdf::MeshSdf(const TriangleMesh& mesh_W, const std::string& what) : impl_(new Impl) {
  Impl& m = *impl_;
  m.mesh = WeldVertices(mesh_W);
  // Zero-area faces carry no surface and no normal; they would only poison pseudonormals.
  std::vector<Eigen::Vector3i> faces;
  for (int f = 0; f < static_cast<int>(m.mesh.faces.size()); ++f) {
    if (m.mesh.FaceArea(f) > 0) faces.push_back(m.mesh.faces[f]);
  }
  m.mesh.faces = std::move(faces);
  if (m.mesh.faces.empty()) {
    throw std::invalid_argument(what + " has no triangle of positive area");
  }
  const MeshReport report = AnalyseMesh(m.mesh);
  m.closed = report.closed && report.inconsistent_edges == 0;
  RequireOutwardFaces(report, what);  // for meshes that reach here without a scene file
  const int face_count = static_cast<int>(m.mesh.faces.size());
  m.face_normals.resize(face_count);
  m.vertex_normals.assign(m.mesh.vertices.size(), Eigen::Vector3d::Zero());
  m.edge_normals.resize(face_count);
  std::map<std::pair<int, int>, Eigen::Vector3d> edge_sum;
  for (int fi = 0; fi < face_count; ++fi) {
    const Eigen::Vector3i& f = m.mesh.faces[fi];
    const Eigen::Vector3d n = m.mesh.FaceNormal(fi);
    m.face_normals[fi] = n;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = m.mesh.vertices[f[k]];
      const Eigen::Vector3d e1 = (m.mesh.vertices[f[(k + 1) % 3]] - v).normalized();
      const Eigen::Vector3d e2 = (m.mesh.vertices[f[(k + 2) % 3]] - v).normalized();
      m.vertex_normals[f[k]] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * n;
      // emplace with an explicit zero: Eigen's default constructor leaves vectors uninitialised.
      edge_sum.emplace(std::minmax(f[k], f[(k + 1) % 3]), Eigen::Vector3d::Zero()).first->second +=
          n;
    }
  }
  for (auto& n : m.vertex_normals) n.normalize();
  for (int fi = 0; fi < face_count; ++fi) {
    const Eigen::Vector3i& f = m.mesh.faces[fi];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d sum = edge_sum.at(std::minmax(f[k], f[(k + 1) % 3]));
      // Opposite faces of a zero-thickness sheet cancel; fall back to this face's normal.
      m.edge_normals[fi][k] =
          sum.norm() > 1e-12 ? Eigen::Vector3d(sum.normalized()) : m.face_normals[fi];
    }
  }
  m.triangles.reserve(face_count);
  for (const auto& f : m.mesh.faces) {
    m.triangles.emplace_back(ToCgal(m.mesh.vertices[f[0]]), ToCgal(m.mesh.vertices[f[1]]),
                             ToCgal(m.mesh.vertices[f[2]]));
  }
  m.tree.insert(m.triangles.begin(), m.triangles.end());
  m.tree.accelerate_distance_queries();
}

MeshSdf::~MeshSdf() = default;

bool MeshSdf::DistanceIsUpperBound() const { return impl_->closed; }

double MeshSdf::Distance(const Eigen::Vector3d& p) const {
  Eigen::Vector3d closest, normal;
  return impl_->Evaluate(p, &closest, &normal);
}

double MeshSdf::DistanceAndGradient(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  Eigen::Vector3d closest, normal;
  const double d = impl_->Evaluate(p, &closest, &normal);
  const Eigen::Vector3d offset = p - closest;
  const double n = offset.norm();
  *gradient = n > 0 ? Eigen::Vector3d((d >= 0 ? 1.0 : -1.0) * offset / n) : normal;
  return d;
}

Eigen::AlignedBox3d MeshSdf::Bounds() const { return impl_->mesh.Bounds(); }

double MeshSdf::UnsignedDistance(const Eigen::Vector3d& p, Eigen::Vector3d* closest) const {
  const Eigen::Vector3d c = ToEigen(impl_->tree.closest_point(ToCgal(p)));
  if (closest) *closest = c;
  return (p - c).norm();
}

std::optional<MeshSdf::RayHit> MeshSdf::FirstHit(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& direction,
                                                 double max_distance, int skip_face) const {
  const Impl& m = *impl_;
  const Kernel::Ray_3 ray(ToCgal(origin),
                          Kernel::Vector_3(direction.x(), direction.y(), direction.z()));
  const auto skip = [&](TriangleIterator id) {
    return static_cast<int>(id - m.triangles.begin()) == skip_face;
  };
  const auto hit = m.tree.first_intersection(ray, skip);
  if (!hit) return std::nullopt;
  const Point* point = boost::get<Point>(&hit->first);
  Eigen::Vector3d p;
  if (point) {
    p = ToEigen(*point);
  } else {  // the ray runs inside a face's plane: take the segment's near end
    const auto* segment = boost::get<Kernel::Segment_3>(&hit->first);
    const Eigen::Vector3d a = ToEigen(segment->source()), b = ToEigen(segment->target());
    p = (a - origin).norm() < (b - origin).norm() ? a : b;
  }
  const double t = (p - origin).dot(direction);
  if (t > max_distance) return std::nullopt;
  const int face = static_cast<int>(hit->second - m.triangles.begin());
  return RayHit{t, p, face, m.face_normals[face]};
}

bool MeshSdf::IsInsideByRayParity(const Eigen::Vector3d& p) const {
  static const Eigen::Vector3d kDirections[3] = {Eigen::Vector3d(0.5773, 0.5319, 0.6196),
                                                 Eigen::Vector3d(-0.4113, 0.7917, -0.4518),
                                                 Eigen::Vector3d(0.2113, -0.3317, 0.9194)};
  int inside_votes = 0;
  for (const auto& d : kDirections) {
    const Kernel::Ray_3 ray(ToCgal(p), Kernel::Vector_3(d.x(), d.y(), d.z()));
    inside_votes += impl_->tree.number_of_intersected_primitives(ray) % 2;
  }
  return inside_votes >= 2;
}

const TriangleMesh& MeshSdf::mesh() const { return impl_->mesh; }

}  // namespace placegrasp
