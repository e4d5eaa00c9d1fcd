#include "sim/physics_model.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "core/grasps/gripper.h"
#include "core/util/invalid_field.h"
#include "sim/mujoco_callbacks.h"
#include "sim/piece_clusters.h"

namespace placegrasp {
namespace {

constexpr const char* kModelFile = "placegrasp.xml";
constexpr int kMaxContacts = 3000;  // see <size> below
// Friction far harder than the normal direction (MuJoCo's impratio): with 10, soft friction let
// 133 of 161 pinched scanned mugs turn 0.2 rad in the fingers while carried, with 100 two.
constexpr double kImpRatio = 100;
constexpr double kSqueezeTravel =
    0.01;  // the fingers' actuator reaches its force limit over it [m]

std::string Numbers(const double* values, int count) {
  std::ostringstream out;
  out.precision(17);
  for (int i = 0; i < count; ++i) out << (i ? " " : "") << values[i];
  return out.str();
}
std::string Vec(const Eigen::Vector3d& v) { return Numbers(v.data(), 3); }
// MuJoCo's quaternions are w x y z.
std::string Quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  return Numbers(wxyz, 4);
}
std::string PoseAttributes(const Eigen::Isometry3d& X) {
  return "pos=\"" + Vec(X.translation()) + "\" quat=\"" + Quat(X.linear()) + "\"";
}

std::string BoxGeom(const std::string& name, const Eigen::Isometry3d& X,
                    const Eigen::Vector3d& size, const std::string& extra) {
  return "<geom name=\"" + name + "\" type=\"box\" size=\"" + Vec(0.5 * size) + "\" " +
         PoseAttributes(X) + " " + extra + "/>\n";
}

// MuJoCo filters bodies welded together per geom pair, after enumerating the pairs; an exclude
// drops the whole body pair first.
std::string ExcludePairs(const std::vector<std::string>& bodies) {
  std::string out;
  for (size_t a = 0; a < bodies.size(); ++a) {
    for (size_t b = a + 1; b < bodies.size(); ++b) {
      out += "<exclude body1=\"" + bodies[a] + "\" body2=\"" + bodies[b] + "\"/>\n";
    }
  }
  return out;
}

// One piece of the simulated hand, with the jaws closed (width 0): a box, or a mesh part by
// the name of its asset.
struct HandPiece {
  std::string name;
  GripperSide side;
  Eigen::Isometry3d X_GP;
  Eigen::Vector3d box_size;
  std::string mesh_asset;
};

// The hand's jaws are slide joints, so a mesh gripper must close to 0 and open by sliding its
// jaws ±w/2 along y, as a box gripper does; a linkage is refused.
std::vector<HandPiece> HandPieces(const GripperModel& gripper) {
  if (gripper.min_opening() > 1e-9) {
    throw std::invalid_argument(
        "physics trials simulate jaws that close to 0, but the gripper's pads are " +
        std::to_string(gripper.min_opening()) + " m apart when closed");
  }
  const std::vector<GripperPiece> closed = gripper.Pieces(0.0);
  const std::vector<GripperPiece> open = gripper.Pieces(gripper.geometry().max_opening);
  std::vector<HandPiece> hand;
  for (size_t i = 0; i < closed.size(); ++i) {
    const GripperPiece& piece = closed[i];
    const std::string name = piece.side == GripperSide::kPalm   ? "palm"
                             : piece.side == GripperSide::kLeft ? "finger_left"
                                                                : "finger_right";
    if (!gripper.is_mesh()) {
      hand.push_back({name, piece.side, piece.X_GP, piece.box_size, ""});
      continue;
    }
    Eigen::Isometry3d expected = piece.X_GP;
    expected.translation().y() += JawSlide(piece.side) * gripper.geometry().max_opening;
    if ((open[i].X_GP.matrix() - expected.matrix()).norm() > 1e-9) {
      throw std::invalid_argument(
          "physics trials simulate jaws that slide along the gripper's y axis; " + piece.name +
          " moves otherwise as the gripper opens (a linkage), which the simulated hand does not "
          "model yet");
    }
    const GripperPart& part = gripper.geometry().mesh->parts()[i];
    if (part.box_size.isZero()) {
      hand.push_back({name + "_" + std::to_string(i), piece.side, piece.X_GP,
                      Eigen::Vector3d::Zero(), "gripper_part" + std::to_string(i)});
    } else {
      hand.push_back(
          {name + "_" + std::to_string(i), piece.side, piece.X_GP * part.X_LB, part.box_size, ""});
    }
  }
  return hand;
}

// A mesh gripper's parts that are not boxes as MuJoCo mesh assets, in their own frames.
std::string HandAssets(const GripperModel& gripper) {
  if (!gripper.is_mesh()) return "";
  std::ostringstream assets;
  assets.precision(17);
  const std::vector<GripperPart>& parts = gripper.geometry().mesh->parts();
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].box_size.isZero()) continue;
    assets << "<mesh name=\"gripper_part" << i << "\" vertex=\"";
    for (const Eigen::Vector3d& v : parts[i].mesh_L.vertices) assets << Vec(v) << " ";
    assets << "\" face=\"";
    for (const Eigen::Vector3i& f : parts[i].mesh_L.faces) {
      assets << f[0] << " " << f[1] << " " << f[2] << " ";
    }
    assets << "\"/>\n";
  }
  return assets.str().empty() ? "" : "<asset>\n" + assets.str() + "</asset>\n";
}

}  // namespace

void PhysicsSettings::Validate() const {
  RequirePositive(timestep, "timestep");
  if (iterations < 1) throw InvalidField("iterations", "must be 1 or more");
  if (noslip_iterations < 0) throw InvalidField("noslip_iterations", "must be 0 or more");
  RequirePositive(contact_time, "contact_time");
  RequirePositive(object_voxel, "object_voxel");
  RequirePositive(environment_voxel, "environment_voxel");
  RequirePositive(object_density, "object_density");
  RequirePositive(object_friction, "object_friction");
  RequirePositive(finger_friction, "finger_friction");
  RequirePositive(environment_friction, "environment_friction");
  RequirePositive(rolling_friction, "rolling_friction");
  RequirePositive(grasp_force, "grasp_force");
  RequirePositive(hand_speed, "hand_speed");
  RequirePositive(transfer_speed, "transfer_speed");
  RequirePositive(finger_speed, "finger_speed");
  RequirePositive(turn_speed, "turn_speed");
  RequirePositive(settle_time, "settle_time");
  RequirePositive(compliance_time, "compliance_time");
  RequirePositive(push_limit, "push_limit");
  RequirePositive(insertion_speed, "insertion_speed");
  if (compliance_time < 2 * timestep) {
    throw InvalidField("timestep", "must be at most half the compliance time, " +
                                       FormatNumber(compliance_time) + " s");
  }
}

nlohmann::json PhysicsSettings::ToJson() const {
  return {{"engine", std::string("MuJoCo ") + mj_versionString()},
          {"timestep", timestep},
          {"iterations", iterations},
          {"noslip_iterations", noslip_iterations},
          {"integrator", "Euler"},
          {"cone", "elliptic"},
          {"impratio", kImpRatio},
          {"contact_time", contact_time},
          {"object_voxel", object_voxel},
          {"environment_voxel", environment_voxel},
          {"object_density", object_density},
          {"friction",
           {{"object", object_friction},
            {"finger", finger_friction},
            {"environment", environment_friction},
            {"rolling", rolling_friction}}},
          {"grasp_force", grasp_force},
          {"hand_speed", hand_speed},
          {"transfer_speed", transfer_speed},
          {"finger_speed", finger_speed},
          {"turn_speed", turn_speed},
          {"settle_time", settle_time},
          {"compliance_time", compliance_time},
          {"insertion_speed", insertion_speed},
          {"push_limit", push_limit}};
}

PhysicsModel::PhysicsModel(const Scene& scene, const PhysicsSettings& settings)
    : settings_(settings) {
  settings.Validate();
  DecompositionOptions pieces;
  pieces.voxel = settings.environment_voxel;
  // Rolling resistance (condim 6: six constraint rows a contact) where an object hangs, so
  // it stops swinging; plain friction (three rows) elsewhere.
  const auto env_friction_of = [&](const EnvironmentPart& part) {
    const bool support =
        scene.task && scene.task->type == TaskSpec::Type::kHanging &&
        std::count(scene.task->support.begin(), scene.task->support.end(), part.name) > 0;
    return "friction=\"" + std::to_string(settings.environment_friction) + " 0.005 " +
           std::to_string(settings.rolling_friction) + "\" condim=\"" + (support ? "6" : "3") +
           "\"";
  };
  const GripperModel gripper(scene.gripper, scene.sdf.sample_spacing);
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco model=\"placegrasp\">\n<compiler angle=\"radian\" autolimits=\"true\"/>\n"
      << "<option timestep=\"" << settings.timestep << "\" iterations=\"" << settings.iterations
      << "\" cone=\"elliptic\" impratio=\"" << kImpRatio << "\" noslip_iterations=\""
      << settings.noslip_iterations
      << "\" gravity=\"0 0 -9.81\"/>\n"
      // Stiff contacts (PhysicsSettings::contact_time): MuJoCo's default lets a light finger
      // squeezed at 70 N sink centimetres into a mug's wall.
      << "<default><geom solref=\"" << settings.contact_time
      << " 1\" solimp=\"0.95 0.99 0.001\"/></default>\n"
      // Room for kMaxContacts contacts of 4 rows on average (MuJoCo 2.2 also holds an njmax²
      // matrix, 1.15 GB here, and refuses to make the data at 3,500); its default stack would
      // be 1.4 GB, while a trial of the default task peaks at 16 k numbers. The scanned mug's
      // thousands of box pieces settling on the rack's peg went over 1,000 contacts in 41 of
      // 216 real hanging trials at 87da7aa, and over 2,000 in 3 of 72 sensed ones at 07e6f9a.
      << "<size nconmax=\"" << kMaxContacts << "\" njmax=\"" << 4 * kMaxContacts
      << "\" nstack=\"500000\"/>\n"
      << HandAssets(gripper) << "<worldbody>\n";

  // Environment: static bodies (not the world body's geoms, which MuJoCo tests against every
  // geom of every body), a mesh's pieces in clusters (piece_clusters.h).
  std::vector<std::string> static_bodies, object_bodies;
  const auto static_body = [&](const std::string& name, const std::string& geoms) {
    static_bodies.push_back(name);
    return "<body name=\"" + name + "\">\n" + geoms + "</body>\n";
  };
  for (size_t i = 0; i < scene.environment.size(); ++i) {
    const EnvironmentPart& part = scene.environment[i];
    const std::string prefix = "env" + std::to_string(i) + "_";
    const std::string pose = PoseAttributes(part.X_WP);
    const std::string env_friction = env_friction_of(part);
    switch (part.shape) {
      case EnvironmentPart::Shape::kBox:
        xml << static_body(prefix + "body",
                           BoxGeom(prefix + "0", part.X_WP, part.size, env_friction));
        break;
      case EnvironmentPart::Shape::kSphere:
        xml << static_body(prefix + "body", "<geom name=\"" + prefix +
                                                "0\" type=\"sphere\" size=\"" +
                                                Numbers(&part.radius, 1) + "\" " + pose + " " +
                                                env_friction + "/>\n");
        break;
      case EnvironmentPart::Shape::kCylinder:
      case EnvironmentPart::Shape::kCapsule: {
        const double size[2] = {part.radius, 0.5 * part.length};
        const char* type = part.shape == EnvironmentPart::Shape::kCylinder ? "cylinder" : "capsule";
        xml << static_body(prefix + "body", "<geom name=\"" + prefix + "0\" type=\"" + type +
                                                "\" size=\"" + Numbers(size, 2) + "\" " + pose +
                                                " " + env_friction + "/>\n");
        break;
      }
      case EnvironmentPart::Shape::kMesh:
      case EnvironmentPart::Shape::kField: {
        // Mesh parts are in their frame; field parts' meshes are in world (X_WP is identity).
        const std::vector<BoxPiece> boxes = DecomposeIntoBoxes(part.mesh, part.name, pieces);
        pieces_.push_back({part.name, &part.mesh, boxes, settings.environment_voxel});
        const std::vector<std::vector<int>> clusters =
            ClusterPieces(boxes, BalancedClusterSize(boxes.size()));
        for (size_t c = 0; c < clusters.size(); ++c) {
          std::string geoms;
          for (int k : clusters[c]) {
            geoms += BoxGeom(prefix + std::to_string(k),
                             part.X_WP * Eigen::Translation3d(boxes[k].centre), boxes[k].size,
                             env_friction);
          }
          xml << static_body(prefix + "c" + std::to_string(c), geoms);
        }
        break;
      }
    }
  }

  // The object: a free body of box pieces, its clusters after the first in child bodies welded
  // to it (MuJoCo sums their inertia into the one rigid body).
  pieces.voxel = settings.object_voxel;
  object_pieces_ = DecomposeIntoBoxes(scene.object.mesh_O, "the object", pieces);
  pieces_.push_back({"object", &scene.object.mesh_O, object_pieces_, settings.object_voxel});
  const std::string object_material = "density=\"" + std::to_string(settings.object_density) +
                                      "\" friction=\"" + std::to_string(settings.object_friction) +
                                      " 0.005 0.0001\"";
  const std::vector<std::vector<int>> clusters =
      ClusterPieces(object_pieces_, BalancedClusterSize(object_pieces_.size()));
  const auto object_geoms = [&](const std::vector<int>& cluster) {
    std::string geoms;
    for (int k : cluster) {
      geoms += BoxGeom("obj_" + std::to_string(k),
                       Eigen::Isometry3d(Eigen::Translation3d(object_pieces_[k].centre)),
                       object_pieces_[k].size, object_material);
    }
    return geoms;
  };
  object_bodies.push_back("object");
  xml << "<body name=\"object\" " << PoseAttributes(scene.object.X_WO0) << ">\n<freejoint/>\n"
      << object_geoms(clusters[0]);
  for (size_t c = 1; c < clusters.size(); ++c) {
    object_bodies.push_back("object_c" + std::to_string(c));
    xml << "<body name=\"" << object_bodies.back() << "\">\n"
        << object_geoms(clusters[c]) << "</body>\n";
  }
  xml << "</body>\n";

  // The hand: a mocap target and the free hand welded to it; fingers closed at q = 0, their
  // inner faces at y = ±q. A mesh gripper's parts are mesh geoms, which MuJoCo collides as
  // their convex hulls.
  const double half_open = 0.5 * scene.gripper.max_opening;
  xml << "<body name=\"target\" mocap=\"true\"/>\n<body name=\"hand\">\n<freejoint/>\n";
  const std::string finger = "friction=\"" + std::to_string(settings.finger_friction) +
                             " 0.01 0.0001\" condim=\"4\" density=\"2000\"";
  const std::vector<HandPiece> hand = HandPieces(gripper);
  const auto geom = [&](const HandPiece& piece, const std::string& name) {
    if (piece.mesh_asset.empty()) return BoxGeom(name, piece.X_GP, piece.box_size, finger);
    return "<geom name=\"" + name + "\" type=\"mesh\" mesh=\"" + piece.mesh_asset + "\" " +
           PoseAttributes(piece.X_GP) + " " + finger + "/>\n";
  };
  for (const HandPiece& piece : hand) {
    if (piece.side == GripperSide::kPalm) xml << geom(piece, piece.name);
  }
  for (const GripperSide jaw : {GripperSide::kLeft, GripperSide::kRight}) {
    const bool left = jaw == GripperSide::kLeft;
    const std::string side = left ? "left" : "right";
    xml << "<body name=\"" << side << "_finger\">\n<joint name=\"" << side
        << "\" type=\"slide\" axis=\"0 " << (left ? 1 : -1) << " 0\" range=\"0 " << half_open
        << "\" damping=\"100\" armature=\"1\"/>\n";
    for (const HandPiece& piece : hand) {
      if (piece.side == jaw) xml << geom(piece, piece.name);
    }
    xml << "</body>\n";
  }
  xml << "</body>\n</worldbody>\n"
      << "<equality>\n<weld name=\"drive\" body1=\"hand\" body2=\"target\" solref=\""
      << 2 * settings.timestep << " 1\"/>\n"
      << "<joint joint1=\"right\" joint2=\"left\" polycoef=\"0 1 0 0 0\" solref=\""
      << 2 * settings.timestep << " 1\"/>\n</equality>\n"
      << "<contact><exclude body1=\"hand\" body2=\"left_finger\"/>"
      << "<exclude body1=\"hand\" body2=\"right_finger\"/>"
      << "<exclude body1=\"left_finger\" body2=\"right_finger\"/>\n"
      << ExcludePairs(static_bodies) << ExcludePairs(object_bodies) << "</contact>\n"
      << "<actuator><position name=\"squeeze\" joint=\"left\" kp=\""
      << settings.grasp_force / kSqueezeTravel << "\" forcelimited=\"true\" forcerange=\""
      << -settings.grasp_force << " " << settings.grasp_force
      << "\" ctrllimited=\"true\" ctrlrange=\"" << -kSqueezeTravel << " " << half_open
      << "\"/></actuator>\n</mujoco>\n";
  mjcf_ = xml.str();

  InstallMujocoCallbacks();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(mjcf_.size())) != 0) {
    throw std::invalid_argument("the physics model is too large for MuJoCo's virtual file system");
  }
  const int file = mj_findFileVFS(vfs.get(), kModelFile);
  std::memcpy(vfs->filedata[file], mjcf_.data(), mjcf_.size());
  char error[1000] = "";
  model_ = mj_loadXML(kModelFile, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model_)
    throw std::invalid_argument(std::string("MuJoCo refused the scene's model: ") + error);

  roles_.resize(model_->ngeom);
  for (int g = 0; g < model_->ngeom; ++g) {
    const std::string name = mj_id2name(model_, mjOBJ_GEOM, g);
    GeomRole& role = roles_[g];
    if (name.rfind("env", 0) == 0) {
      role.kind = GeomRole::Kind::kEnvironment;
      role.part = std::stoi(name.substr(3));
    } else if (name.rfind("obj_", 0) == 0) {
      role.kind = GeomRole::Kind::kObject;
    } else if (name.rfind("palm", 0) == 0) {
      role.kind = GeomRole::Kind::kPalm;
    } else {
      role.kind = GeomRole::Kind::kFinger;
    }
  }
  object_body_ = mj_name2id(model_, mjOBJ_BODY, "object");
  hand_body_ = mj_name2id(model_, mjOBJ_BODY, "hand");
  target_mocap_ = model_->body_mocapid[mj_name2id(model_, mjOBJ_BODY, "target")];
  weld_ = mj_name2id(model_, mjOBJ_EQUALITY, "drive");
  finger_actuator_ = mj_name2id(model_, mjOBJ_ACTUATOR, "squeeze");
  finger_joint_ = mj_name2id(model_, mjOBJ_JOINT, "left");
}

std::vector<std::pair<std::string, DecompositionError>> PhysicsModel::MeasurePieces() const {
  std::vector<std::pair<std::string, DecompositionError>> out;
  for (const Pieces& p : pieces_) {
    out.emplace_back(p.name, MeasureDecomposition(*p.mesh, p.boxes, p.voxel, 0.002));
  }
  return out;
}

PhysicsModel::~PhysicsModel() {
  if (model_) mj_deleteModel(model_);
}

PhysicsState::PhysicsState(const PhysicsModel& model) : model_(model) {
  m_ = mj_copyModel(nullptr, model.model());
  try {
    data_ = mj_makeData(m_);
  } catch (...) {  // MuJoCo's errors throw (mujoco_callbacks.h)
    mj_deleteModel(m_);
    throw;
  }
}

PhysicsState::~PhysicsState() {
  mj_deleteData(data_);
  mj_deleteModel(m_);
}

namespace {

void SetFreePose(const mjModel* m, mjData* d, int body, const Eigen::Isometry3d& X) {
  const int q = m->jnt_qposadr[m->body_jntadr[body]];
  const Eigen::Quaterniond r(X.linear());
  const double values[7] = {
      X.translation().x(), X.translation().y(), X.translation().z(), r.w(), r.x(), r.y(), r.z()};
  std::memcpy(d->qpos + q, values, sizeof values);
}

Eigen::Isometry3d BodyPose(const mjData* d, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  X.linear() = Eigen::Quaterniond(d->xquat[4 * body], d->xquat[4 * body + 1],
                                  d->xquat[4 * body + 2], d->xquat[4 * body + 3])
                   .normalized()
                   .toRotationMatrix();
  return X;
}

}  // namespace

void PhysicsState::Reset(const Eigen::Isometry3d& X_WO, const Eigen::Isometry3d& X_WG,
                         double width) {
  const mjModel* m = m_;
  mj_resetData(m, data_);
  SetFreePose(m, data_, model_.object_body(), X_WO);
  SetFreePose(m, data_, model_.hand_body(), X_WG);
  const int left = m->jnt_qposadr[model_.finger_joint()];
  data_->qpos[left] = data_->qpos[left + 1] = 0.5 * width;  // the right finger's slide follows
  data_->ctrl[model_.finger_actuator()] = 0.5 * width;
  SetCompliantWrist(false);
  SetEnvironmentCollisions(true);
  Step(X_WG, width);
  mj_forward(m, data_);
}

void PhysicsState::SetEnvironmentCollisions(bool on) {
  const mjModel* original = model_.model();
  for (int g = 0; g < m_->ngeom; ++g) {
    if (model_.role(g).kind != GeomRole::Kind::kEnvironment) continue;
    m_->geom_contype[g] = on ? original->geom_contype[g] : 0;
    m_->geom_conaffinity[g] = on ? original->geom_conaffinity[g] : 0;
  }
}

void PhysicsState::SetCompliantWrist(bool compliant) {
  const PhysicsSettings& s = model_.settings();
  m_->eq_solref[mjNREF * model_.weld()] = compliant ? s.compliance_time : 2 * s.timestep;
}

void PhysicsState::Step(const Eigen::Isometry3d& X_WG_target, double width) {
  const mjModel* m = m_;
  const int mocap = model_.target_mocap();
  const Eigen::Quaterniond r(X_WG_target.linear());
  Eigen::Map<Eigen::Vector3d>(data_->mocap_pos + 3 * mocap) = X_WG_target.translation();
  const double wxyz[4] = {r.w(), r.x(), r.y(), r.z()};
  std::memcpy(data_->mocap_quat + 4 * mocap, wxyz, sizeof wxyz);
  // The fingers' command moves at the hand's finger speed (as a real hand's does), so they
  // cannot tunnel through a thin wall within a step.
  // Closing aims 1 cm past closed, so the squeeze reaches the force limit wherever the fingers
  // stop.
  double& command = data_->ctrl[model_.finger_actuator()];
  const double most = 0.5 * model_.settings().finger_speed * m->opt.timestep;
  const double aim = width > 0 ? 0.5 * width : -kSqueezeTravel;
  const double now = data_->qpos[m->jnt_qposadr[model_.finger_joint()]];
  if (aim > command) command = std::max(command, now);  // opening starts where the fingers are
  command += std::clamp(aim - command, -most, most);
  // A robot arm carries the hand: its weight is cancelled at each of its bodies' centres.
  for (int b = model_.hand_body(); b < m->nbody; ++b) {
    if (b != model_.hand_body() && m->body_rootid[b] != model_.hand_body()) continue;
    for (int k = 0; k < 3; ++k) {
      data_->xfrc_applied[6 * b + k] = -m->body_mass[b] * m->opt.gravity[k];
    }
  }
  mj_step(m, data_);
  // MuJoCo drops what does not fit, or resets a diverged simulation, and only counts a
  // warning: such a step is not physics.
  if (data_->warning[mjWARN_CONTACTFULL].number || data_->warning[mjWARN_CNSTRFULL].number) {
    throw std::runtime_error(
        "the physics ran out of room for contacts (over " + std::to_string(kMaxContacts) +
        " at once); use coarser box pieces (--object-voxel, --environment-voxel)");
  }
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
    if (data_->warning[w].number) {
      throw std::runtime_error(
          "the physics diverged (MuJoCo met a non-finite state); try a smaller --timestep");
    }
  }
}

double PhysicsState::time() const { return data_->time; }
Eigen::Isometry3d PhysicsState::ObjectPose() const { return BodyPose(data_, model_.object_body()); }
Eigen::Isometry3d PhysicsState::HandPose() const { return BodyPose(data_, model_.hand_body()); }
double PhysicsState::FingerWidth() const {
  const int left = m_->jnt_qposadr[model_.finger_joint()];
  return data_->qpos[left] + data_->qpos[left + 1];  // the right finger's slide follows
}
double PhysicsState::SqueezeForce() const {
  return -data_->actuator_force[model_.finger_actuator()];  // the actuator opens the left finger
}
Eigen::Vector3d PhysicsState::ObjectCentreOfMass() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->subtree_com + 3 * model_.object_body());
}
double PhysicsState::ObjectSpeed() const {
  const int v = m_->jnt_dofadr[m_->body_jntadr[model_.object_body()]];
  return Eigen::Map<const Eigen::Vector3d>(data_->qvel + v).norm();
}
double PhysicsState::ObjectAngularSpeed() const {
  const int v = m_->jnt_dofadr[m_->body_jntadr[model_.object_body()]];
  return Eigen::Map<const Eigen::Vector3d>(data_->qvel + v + 3).norm();
}

std::vector<PhysicsState::Contact> PhysicsState::Contacts() const {
  std::vector<Contact> out;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    out.push_back({model_.role(c.geom1), model_.role(c.geom2),
                   Eigen::Map<const Eigen::Vector3d>(c.pos), c.dist});
  }
  return out;
}

}  // namespace placegrasp
