#include "core/grasps/urdf_gripper.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "core/geometry/mesh_io.h"
#include "core/geometry/procedural_meshes.h"

namespace placegrasp {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const UrdfGripperSpec& spec, const std::string& what,
                       const std::string& field = "") {
  throw UrdfGripperError(field, "gripper URDF " + spec.urdf + ": " + what);
}

// urdfdom reports parse errors through console_bridge; the first one becomes our sentence's
// reason instead of going to stderr.
class FirstError : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && text_.empty()) text_ = text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

urdf::ModelInterfaceSharedPtr Parse(const UrdfGripperSpec& spec) {
  std::ifstream file(spec.urdf);
  if (!file) Fail(spec, "cannot be read; check the path");
  std::stringstream xml;
  xml << file.rdbuf();
  static std::mutex console_mutex;  // console_bridge's handler is global
  std::lock_guard<std::mutex> lock(console_mutex);
  FirstError errors;
  console_bridge::useOutputHandler(&errors);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml.str());
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    Fail(spec, "is not a valid URDF (" +
                   (errors.text().empty() ? "urdfdom gave no reason" : errors.text()) + ")");
  }
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const urdf::Rotation& r = pose.rotation;
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

std::string ResolveMeshPath(const UrdfGripperSpec& spec, const std::string& uri,
                            const std::string& where) {
  const std::string package = "package://", file = "file://";
  fs::path path;
  if (StartsWith(uri, package)) {
    const std::string rest = uri.substr(package.size());
    const std::string name = rest.substr(0, rest.find('/'));
    const auto folder = spec.packages.find(name);
    if (folder == spec.packages.end()) {
      Fail(spec, where + " names mesh '" + uri + "' in package '" + name +
                     "', which the gripper's packages: do not give; add packages: {" + name +
                     ": FOLDER}");
    }
    path = fs::path(folder->second) / rest.substr(std::min(rest.size(), name.size() + 1));
  } else if (StartsWith(uri, file)) {
    path = uri.substr(file.size());
  } else {
    path = uri;
    if (path.is_relative()) path = fs::path(spec.urdf).parent_path() / path;
  }
  if (!fs::is_regular_file(path)) {
    Fail(spec, where + ": mesh '" + uri + "' is not a file (looked for " + path.string() + ")");
  }
  return path.string();
}

TriangleMesh GeometryMesh(const UrdfGripperSpec& spec, const urdf::Geometry& geometry,
                          const std::string& where) {
  auto positive = [&](double value, const char* what) {
    if (!(value > 0) || !std::isfinite(value)) {
      Fail(spec, where + ": " + what + " must be positive, got " + std::to_string(value));
    }
  };
  switch (geometry.type) {
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(geometry);
      positive(m.scale.x, "mesh scale x");
      positive(m.scale.y, "mesh scale y");
      positive(m.scale.z, "mesh scale z");
      const std::string path = ResolveMeshPath(spec, m.filename, where);
      TriangleMesh mesh;
      try {
        mesh = LoadMesh(path);
      } catch (const std::invalid_argument& e) {
        Fail(spec, where + ": " + e.what());
      }
      for (Eigen::Vector3d& v : mesh.vertices)
        v = v.cwiseProduct(Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z));
      return mesh;
    }
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(geometry);
      positive(b.dim.x, "box size x");
      positive(b.dim.y, "box size y");
      positive(b.dim.z, "box size z");
      return BoxMesh({b.dim.x, b.dim.y, b.dim.z});
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      positive(c.radius, "cylinder radius");
      positive(c.length, "cylinder length");
      return CylinderMesh(c.radius, c.length);
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(geometry);
      positive(s.radius, "sphere radius");
      return SphereMesh(s.radius);
    }
  }
  Fail(spec, where + " has a geometry type urdfdom does not name");
}

bool Movable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::PRISMATIC || joint.type == urdf::Joint::REVOLUTE ||
         joint.type == urdf::Joint::CONTINUOUS;
}

}  // namespace

MeshGripper ReadUrdfGripper(const UrdfGripperSpec& spec) {
  const urdf::ModelInterfaceSharedPtr model = Parse(spec);

  // Links from the root, parents first; joint k is the parent joint of link k + 1.
  std::vector<urdf::LinkConstSharedPtr> urdf_links = {model->getRoot()};
  std::vector<urdf::JointConstSharedPtr> urdf_joints;
  std::vector<GripperKinematics::Link> links = {{urdf_links[0]->name, -1}};
  std::map<std::string, int> link_index = {{urdf_links[0]->name, 0}};
  for (size_t i = 0; i < urdf_links.size(); ++i) {
    for (const urdf::JointSharedPtr& joint : urdf_links[i]->child_joints) {
      const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
      link_index[child->name] = static_cast<int>(links.size());
      links.push_back({child->name, static_cast<int>(urdf_joints.size())});
      urdf_joints.push_back(joint);
      urdf_links.push_back(child);
    }
  }

  // The actuated joint, and every movable joint's value as multiplier · q + offset through its
  // mimic chain.
  const urdf::Joint* actuated = nullptr;
  for (const urdf::JointConstSharedPtr& joint : urdf_joints) {
    if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR ||
        joint->type == urdf::Joint::UNKNOWN) {
      Fail(spec, "joint '" + joint->name +
                     "' is floating, planar or of no type; a gripper's joints are fixed, "
                     "prismatic, revolute or continuous");
    }
    if (!Movable(*joint) || joint->mimic) continue;
    if (actuated) {
      Fail(spec, "joints '" + actuated->name + "' and '" + joint->name +
                     "' both move without mimicking another; one joint drives a parallel "
                     "gripper, so make the others mimic it");
    }
    actuated = joint.get();
  }
  if (!actuated) {
    Fail(spec, "no joint drives the fingers: every movable joint mimics another or none moves");
  }
  std::function<std::pair<double, double>(const urdf::Joint&, std::vector<std::string>*)> follow =
      [&](const urdf::Joint& joint, std::vector<std::string>* chain) -> std::pair<double, double> {
    if (!joint.mimic) return {1.0, 0.0};
    chain->push_back(joint.name);
    const urdf::JointConstSharedPtr target = model->getJoint(joint.mimic->joint_name);
    if (!target) {
      Fail(spec, "joint '" + joint.name + "' mimics '" + joint.mimic->joint_name +
                     "', which is not a joint of this URDF");
    }
    if (std::find(chain->begin(), chain->end(), target->name) != chain->end()) {
      std::string loop;
      for (const std::string& name : *chain) loop += "'" + name + "' → ";
      Fail(spec, "joints " + loop + "'" + target->name + "' mimic each other in a loop");
    }
    if (!Movable(*target)) {
      Fail(spec, "joint '" + joint.name + "' mimics the fixed joint '" + target->name + "'");
    }
    const auto [m, o] = follow(*target, chain);
    return {joint.mimic->multiplier * m, joint.mimic->multiplier * o + joint.mimic->offset};
  };
  std::vector<GripperJoint> joints;
  for (const urdf::JointConstSharedPtr& joint : urdf_joints) {
    GripperJoint j;
    j.name = joint->name;
    j.parent_link = link_index.at(joint->parent_link_name);
    j.child_link = link_index.at(joint->child_link_name);
    j.X_PJ = ToIsometry(joint->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (Movable(*joint)) {
      std::vector<std::string> chain;
      std::tie(j.multiplier, j.offset) = follow(*joint, &chain);
      j.type = joint->type == urdf::Joint::PRISMATIC ? GripperJoint::Type::kPrismatic
                                                     : GripperJoint::Type::kRevolute;
    }
    joints.push_back(j);
  }
  if (actuated->type == urdf::Joint::CONTINUOUS || !actuated->limits) {
    Fail(spec, "the actuated joint '" + actuated->name +
                   "' has no limits; give it <limit lower=... upper=...>");
  }
  const double q_lower = actuated->limits->lower, q_upper = actuated->limits->upper;

  auto link_named = [&](const std::string& name, const char* role, const char* field) {
    const auto it = link_index.find(name);
    if (name.empty()) Fail(spec, std::string("no ") + role + " link is given", field);
    if (it == link_index.end()) {
      Fail(spec, std::string(role) + " link '" + name + "' is not a link of this URDF", field);
    }
    return it->second;
  };
  const int tcp = link_named(spec.tcp_link, "tcp", "tcp.link");
  const FingerPad left{link_named(spec.left_finger, "left finger", "fingers[0].link"),
                       spec.left_pad};
  const FingerPad right{link_named(spec.right_finger, "right finger", "fingers[1].link"),
                        spec.right_pad};
  std::optional<GripperKinematics> kinematics;
  try {
    kinematics.emplace(links, joints, q_lower, q_upper, left, right, tcp, spec.X_LT);
  } catch (const std::invalid_argument& e) {
    Fail(spec, std::string("actuated joint '") + actuated->name + "': " + e.what());
  }
  if (spec.max_opening > kinematics->max_opening() + 1e-9) {
    std::ostringstream m;
    m << "the limits [" << q_lower << ", " << q_upper << "] of joint '" << actuated->name
      << "' open the pads at most " << kinematics->max_opening()
      << " m apart, less than max_opening " << spec.max_opening << " m";
    Fail(spec, m.str(), "max_opening");
  }

  if (spec.max_opening != 0 && !(spec.max_opening > kinematics->min_opening())) {
    std::ostringstream m;
    m << "max_opening " << spec.max_opening << " m is not wider than the closed pads, "
      << kinematics->min_opening() << " m apart";
    Fail(spec, m.str(), "max_opening");
  }

  // Parts: collision geometry, or visual geometry on a link without any. A part whose link moves
  // with the actuated joint is on the jaw whose side of G holds its centre at the widest opening.
  const std::vector<Eigen::Isometry3d> closed = kinematics->LinkPoses(q_lower),
                                       open = kinematics->LinkPoses(q_upper);
  const std::vector<Eigen::Isometry3d> X_GL = kinematics->LinkPosesInGripperFrame(
      spec.max_opening > 0 ? spec.max_opening : kinematics->max_opening());
  std::vector<GripperPart> parts;
  for (size_t i = 0; i < urdf_links.size(); ++i) {
    const urdf::Link& link = *urdf_links[i];
    std::vector<std::pair<urdf::Pose, urdf::GeometrySharedPtr>> elements;
    for (const urdf::CollisionSharedPtr& c : link.collision_array) {
      elements.emplace_back(c->origin, c->geometry);
    }
    const bool visual = elements.empty();
    if (visual) {
      for (const urdf::VisualSharedPtr& v : link.visual_array) {
        elements.emplace_back(v->origin, v->geometry);
      }
    }
    const bool moves = (closed[i].matrix() - open[i].matrix()).norm() > 1e-12;
    for (size_t k = 0; k < elements.size(); ++k) {
      if (!elements[k].second) continue;
      const std::string where =
          "link '" + link.name + "' " + (visual ? "visual " : "collision ") + std::to_string(k);
      const urdf::Geometry& geometry = *elements[k].second;
      const Eigen::Isometry3d X_LE = ToIsometry(elements[k].first);
      GripperPart part{where, static_cast<int>(i), GripperSide::kPalm,
                       GeometryMesh(spec, geometry, where).Transformed(X_LE)};
      if (geometry.type == urdf::Geometry::BOX) {
        const urdf::Vector3& size = static_cast<const urdf::Box&>(geometry).dim;
        part.box_size = Eigen::Vector3d(size.x, size.y, size.z), part.X_LB = X_LE;
      }
      if (moves) {
        const double y = (X_GL[i] * part.mesh_L.Bounds().center()).y();
        part.side = y >= 0 ? GripperSide::kLeft : GripperSide::kRight;
      }
      parts.push_back(std::move(part));
    }
  }
  try {
    return MeshGripper(std::move(*kinematics), std::move(parts), spec.max_opening);
  } catch (const std::invalid_argument& e) {
    Fail(spec, e.what());
  }
}

}  // namespace placegrasp
