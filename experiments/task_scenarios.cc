#include "experiments/task_scenarios.h"

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

#include "core/mesh_io.h"
#include "core/part_labels.h"
#include "core/pose.h"
#include "experiments/scene_building.h"

namespace placegrasp {
namespace {

// FNV-1a: a string hash fixed by its definition (std::hash may change between library versions).
std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

// Uniform draws from one seeded engine, so a scenario depends on (task, index, seed) only.
class Draw {
 public:
  Draw(const std::string& task, int index, std::uint64_t seed) {
    std::seed_seq sequence{Fnv1a(task), static_cast<std::uint64_t>(index), seed};
    engine_.seed(sequence);
  }
  double operator()(double lower, double upper) {
    return std::uniform_real_distribution<double>(lower, upper)(engine_);
  }
  bool Chance(double p) { return (*this)(0, 1) < p; }
  int Integer(int lower, int upper) {
    return std::uniform_int_distribution<int>(lower, upper)(engine_);
  }
  std::uint64_t Seed() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

constexpr double kDegree = M_PI / 180;

PlacingFactor Factor(PlacingFactor::Kind kind, const Eigen::Vector3d& axis,
                     const Eigen::Vector3d& point, double lower, double upper, double step) {
  PlacingFactor f;
  f.kind = kind, f.axis = axis.normalized(), f.point = point;
  f.lower = lower, f.upper = upper, f.step = step;
  return f;
}

// What every task shares: the table (top at z = 0), the gripper, d_safe and the grasp source.
Scene BaseScene(std::uint64_t grasp_seed, int grasp_count) {
  Scene scene;
  scene.environment.push_back(Box("table", {1.2, 1.0, 0.04}, Translation(0.1, 0.0, -0.02)));
  scene.gripper = GripperGeometry::FromPreset("franka_panda");
  scene.d_safe = 0.005;
  scene.grasps.detector = "antipodal";
  scene.grasps.count = grasp_count;
  scene.grasps.seed = grasp_seed;
  return scene;
}

// The procedural mug standing on the table (1 mm above it) at a random place and turn in front
// of the robot.
void PlaceMugOnTable(Draw& draw, Scene* scene) {
  const MugParameters mug;
  scene->object.procedural_mug = mug;
  scene->object.kind = ObjectKind::kMug;
  scene->object.mesh_O = MugMesh(mug);
  scene->object.X_WO0 = YawAt(draw(0, 2 * M_PI), {draw(-0.1, 0.04), draw(-0.2, -0.08), 0.001});
}

// A square collar of four boxes around a square hole (side `hole`), `outer` wide and `height`
// tall, standing at X_WS (its bottom centre).
void AddCollar(const std::string& name, const Eigen::Isometry3d& X_WS, double hole, double outer,
               double height, Scene* scene) {
  const double rim = 0.5 * (outer - hole), offset = 0.5 * (hole + rim);
  for (int side = -1; side <= 1; side += 2) {
    scene->environment.push_back(Box(name + (side < 0 ? "_south" : "_north"), {outer, rim, height},
                                     X_WS * Translation(0, side * offset, 0.5 * height)));
    scene->environment.push_back(Box(name + (side < 0 ? "_west" : "_east"), {rim, hole, height},
                                     X_WS * Translation(side * offset, 0, 0.5 * height)));
  }
}

TaskScenario MugHanging(Draw& draw, TaskScenario s) {
  PlaceMugOnTable(draw, &s.scene);
  const MugParameters mug = *s.scene.object.procedural_mug;
  const double post_radius = 0.012, post_height = 0.32, peg_height = 0.28;
  const double peg_radius = 0.006, peg_length = 0.13, peg_tilt = draw(10, 20) * kDegree;
  const double rack_yaw = draw(-0.3, 0.3);
  const Eigen::Vector3d rack(0.25 + draw(-0.03, 0.03), 0.12 + draw(-0.03, 0.03), 0.0);
  s.scene.environment.push_back(
      Box("rack_base", {0.14, 0.14, 0.015}, YawAt(rack_yaw, rack + Eigen::Vector3d(0, 0, 0.0075))));
  s.scene.environment.push_back(
      Cylinder("rack_post", post_radius, post_height,
               Translation(rack + Eigen::Vector3d(0, 0, 0.015 + 0.5 * post_height))));
  const Eigen::Vector3d root = rack + Eigen::Vector3d(0, 0, peg_height);
  // Three pegs 100° apart; the first (pointing at the robot) is the target, and each other one
  // holds a mug (its body, as a cylinder) with probability 0.7, at a random place and swing.
  int hanging = 0;
  for (int k = 0; k < 3; ++k) {
    const double yaw = rack_yaw + (k == 0 ? 0.0 : k == 1 ? 100 : -100) * kDegree;
    const Eigen::Vector3d axis(-std::cos(peg_tilt) * std::cos(yaw),
                               -std::cos(peg_tilt) * std::sin(yaw), std::sin(peg_tilt));
    s.scene.environment.push_back(Cylinder("rack_peg_" + std::to_string(k), peg_radius, peg_length,
                                           FrameWithZ(axis, root + 0.5 * peg_length * axis)));
    if (k == 0) {
      s.nominal = HangingPose(mug, root, axis, peg_radius, 0.085);
      s.linear = Factor(PlacingFactor::Kind::kLinear, axis, root, -0.03, 0.03, 0.005);
      s.rotation = Factor(PlacingFactor::Kind::kRotation, axis, root, -0.4, 0.4, 0.1);
      s.approach_W = -axis;  // onto the peg from beyond its tip
      s.approach_distance = 0.09;
    } else if (draw.Chance(0.7)) {
      ++hanging;
      const Eigen::Isometry3d body = RotationAboutLine(axis, root, draw(-0.3, 0.3)) *
                                     HangingPose(mug, root, axis, peg_radius, draw(0.08, 0.1)) *
                                     Translation(0, 0, 0.5 * mug.height);
      s.scene.environment.push_back(
          Cylinder("hanging_mug_" + std::to_string(k), mug.radius, mug.height, body));
    }
  }
  s.description = "rack turned " + std::to_string(rack_yaw) + " rad, pegs tilted " +
                  std::to_string(peg_tilt / kDegree) + " deg, " + std::to_string(hanging) +
                  " other mugs hanging";
  return s;
}

TaskScenario MugPlacing(Draw& draw, TaskScenario s) {
  PlaceMugOnTable(draw, &s.scene);
  const MugParameters mug = *s.scene.object.procedural_mug;
  // Shelf frame S: x_S into the compartments (their openings at x_S = 0 face the robot), y_S
  // across, z_S up. Three compartments side by side on a plinth.
  const Eigen::Isometry3d X_WS =
      YawAt(draw(-0.25, 0.25), {0.27 + draw(-0.03, 0.03), 0.1 + draw(-0.03, 0.03), 0.0});
  const double depth = 0.22, width = 0.2, board = 0.015, floor = 0.04, height = draw(0.17, 0.21);
  const double total = 3 * width + 4 * board, mid = floor + 0.5 * height;
  const auto add = [&](const std::string& name, const Eigen::Vector3d& size,
                       const Eigen::Vector3d& centre_S) {
    s.scene.environment.push_back(Box(name, size, X_WS * Translation(centre_S)));
  };
  add("shelf_floor", {depth, total, floor}, {0.5 * depth, 0, 0.5 * floor});
  add("shelf_top", {depth, total, board}, {0.5 * depth, 0, floor + height + 0.5 * board});
  add("shelf_back", {board, total, height}, {depth + 0.5 * board, 0, mid});
  for (int k = 0; k < 4; ++k) {
    const double y = (k - 1.5) * (width + board);
    add("shelf_wall_" + std::to_string(k), {depth, board, height}, {0.5 * depth, y, mid});
  }
  // Other objects: against the target compartment's side walls, and in the outer ones.
  int others = 0;
  for (int compartment = -1; compartment <= 1; ++compartment) {
    const int count = compartment == 0 ? draw.Integer(0, 2) : draw.Integer(0, 1);
    for (int n = 0; n < count; ++n, ++others) {
      const Eigen::Vector3d size(draw(0.03, 0.05), draw(0.03, 0.05), draw(0.05, 0.12));
      const double side = (n % 2 == 0) ? 1 : -1;
      const double y =
          compartment * (width + board) + side * (0.5 * width - 0.5 * size.y() - draw(0.0, 0.01));
      add("shelf_object_" + std::to_string(others), size,
          {draw(0.04, 0.18), y, floor + 0.5 * size.z()});
    }
  }
  // The mug lies in the middle compartment, its opening at the front (where a hand can reach it),
  // 1 mm above the floor, its handle turned ψ0 from up towards +y_S.
  const double psi = draw(-0.6, 0.6);
  const Eigen::Vector3d z_O = -Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x_O(0, std::sin(psi), std::cos(psi));
  Eigen::Isometry3d X_SO = Translation(draw(0.1, 0.12), 0.0, floor + mug.radius + 0.001);
  X_SO.linear() << x_O, z_O.cross(x_O), z_O;
  s.nominal = X_WS * X_SO;
  const Eigen::Vector3d axis_W = X_WS.linear() * z_O, centre_W = s.nominal.translation();
  s.linear = Factor(PlacingFactor::Kind::kLinear, X_WS.linear() * Eigen::Vector3d::UnitY(),
                    centre_W, -0.04, 0.04, 0.01);
  s.rotation = Factor(PlacingFactor::Kind::kRotation, axis_W, centre_W, -1.2, 1.2, 0.15);
  s.approach_W = X_WS.linear() * Eigen::Vector3d::UnitX();  // into the compartment
  s.approach_distance = 0.22;
  s.description = "compartments " + std::to_string(height) + " m tall, handle at " +
                  std::to_string(psi) + " rad, " + std::to_string(others) + " other objects";
  return s;
}

// A rigid motion of world: turning by `yaw` about the vertical line through `point`.
Eigen::Isometry3d TurnAbout(double yaw, const Eigen::Vector3d& point) {
  return RotationAboutLine(Eigen::Vector3d::UnitZ(), point, yaw);
}

PlacingFactor Moved(const Eigen::Isometry3d& T, PlacingFactor f) {
  f.axis = T.linear() * f.axis;
  f.point = T * f.point;
  return f;
}

// The YCB mug on the NDF rack, from the hanging scene file: the rack, its placing set and the
// nominal turned about the rack's post, the mug turned in place on the table.
TaskScenario RealMugHanging(Draw& draw, TaskScenario s, const RealMeshSources& real) {
  const Scene file = LoadScene(real.hanging_scene);
  if (!file.placing_set.parametrised() || file.placing_set.dimension() != 2 ||
      file.placing_set.factors()[0].kind != PlacingFactor::Kind::kLinear ||
      file.placing_set.factors()[1].kind != PlacingFactor::Kind::kRotation) {
    throw std::invalid_argument(real.hanging_scene +
                                ": the hanging scene needs a placing set of a linear factor and "
                                "a rotation about the same axis");
  }
  const std::uint64_t grasp_seed = s.scene.grasps.seed;
  const int count = s.scene.grasps.count;
  s.scene = file;  // its grasp detector too (multi-view: the antipodal sampler is weak on scans)
  s.scene.grasps.seed = grasp_seed, s.scene.grasps.count = count;
  const double yaw = draw(-0.4, 0.4);
  Eigen::Vector3d post = Eigen::Vector3d::Zero();
  for (const EnvironmentPart& part : file.environment) {
    if (part.name != "table") post = part.X_WP.translation();
  }
  const Eigen::Isometry3d T = TurnAbout(yaw, post);
  for (EnvironmentPart& part : s.scene.environment) {
    if (part.name != "table") part.X_WP = T * part.X_WP;
  }
  s.scene.object.X_WO0 =
      TurnAbout(draw(0, 2 * M_PI), file.object.X_WO0.translation()) * file.object.X_WO0;
  s.nominal = T * file.placing_set.nominal();
  s.linear = Moved(T, file.placing_set.factors()[0]);
  s.rotation = Moved(T, file.placing_set.factors()[1]);
  s.approach_W = -s.linear.axis;
  s.approach_distance = 0.1;
  s.description = "real: YCB mug on the NDF rack turned " + std::to_string(yaw) + " rad";
  return s;
}

// A Google Scanned Objects mug laid on its side on the NDF shelf's board (an L of back panel and
// board, 0.215 m up), its axis along the board, 2 mm above it, its handle turned ψ0 from up.
TaskScenario RealMugPlacing(Draw& draw, TaskScenario s, const RealMeshSources& real) {
  const std::string mug_path =
      real.data_dir + "/meshes/google_scanned_objects/Room_Essentials_Mug_White_Yellow/model.obj";
  const std::string shelf_path = real.data_dir + "/meshes/ndf_robot/shelf_back.obj";
  s.scene.object.kind = ObjectKind::kMug;
  s.scene.object.mesh_path = mug_path;
  s.scene.object.mesh_O = LoadMesh(mug_path);
  const MugFrame frame = EstimateMugFrame(s.scene.object.mesh_O);
  s.scene.object.mug_frame = frame;
  // Upright on the table, turned at random.
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& v : s.scene.object.mesh_O.vertices) lowest = std::min(lowest, v.z());
  s.scene.object.X_WO0 =
      YawAt(draw(0, 2 * M_PI), {draw(-0.1, 0.04), draw(-0.2, -0.08), 0.001 - lowest});
  // The shelf: its board (local y ∈ [0, 0.14]) turned towards the robot.
  EnvironmentPart shelf;
  shelf.name = "shelf", shelf.shape = EnvironmentPart::Shape::kMesh;
  shelf.mesh_path = shelf_path, shelf.mesh = LoadMesh(shelf_path);
  shelf.X_WP =
      YawAt(M_PI + draw(-0.25, 0.25), {0.3 + draw(-0.03, 0.03), 0.3 + draw(-0.03, 0.03), 0});
  s.scene.environment.push_back(shelf);
  const double board_top = 0.225, board_middle = 0.07;
  // The handle's direction: from the axis towards the points beyond the body.
  Eigen::Vector3d handle = Eigen::Vector3d::Zero();
  for (const auto& v : s.scene.object.mesh_O.vertices) {
    Eigen::Vector3d r = v - frame.base;
    r -= r.dot(frame.axis) * frame.axis;
    if (r.norm() > frame.body_radius + 0.01) handle += r.normalized();
  }
  if (handle.norm() == 0) throw std::invalid_argument(mug_path + ": found no handle on the mug");
  handle.normalize();
  // In the shelf frame S the axis runs along x_S and the handle points ψ0 from up.
  const double psi = draw(-0.6, 0.6);
  const Eigen::Vector3d to_axis = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d to_handle(0, -std::sin(psi), std::cos(psi));
  Eigen::Matrix3d in_mesh, in_shelf;
  in_mesh << handle, frame.axis.cross(handle), frame.axis;
  in_shelf << to_handle, to_axis.cross(to_handle), to_axis;
  Eigen::Isometry3d X_SO = Eigen::Isometry3d::Identity();
  X_SO.linear() = in_shelf * in_mesh.transpose();
  // Centre the axis over the board's middle and set the lowest point 2 mm above the board.
  const Eigen::Vector3d axis_point = X_SO.linear() * (frame.base + 0.5 * frame.height * frame.axis);
  double low = std::numeric_limits<double>::infinity();
  for (const auto& v : s.scene.object.mesh_O.vertices) low = std::min(low, (X_SO.linear() * v).z());
  X_SO.translation() = Eigen::Vector3d(draw(-0.05, 0.05) - axis_point.x(),
                                       board_middle - axis_point.y(), board_top + 0.002 - low);
  s.nominal = shelf.X_WP * X_SO;
  const Eigen::Vector3d centre = s.nominal * (frame.base + 0.5 * frame.height * frame.axis);
  const Eigen::Vector3d along = shelf.X_WP.linear() * Eigen::Vector3d::UnitX();
  s.linear = Factor(PlacingFactor::Kind::kLinear, along, centre, -0.04, 0.04, 0.01);
  s.rotation = Factor(PlacingFactor::Kind::kRotation, s.nominal.linear() * frame.axis, centre, -0.8,
                      0.8, 0.1);
  s.approach_W = shelf.X_WP.linear() * Eigen::Vector3d::UnitY();  // onto the board from its front
  s.approach_distance = 0.16;
  s.description = "real: GSO mug on the NDF shelf, handle at " + std::to_string(psi) + " rad";
  return s;
}

// What the insertion task inserts and into what: the plug (tip at its origin, inserted along
// −z_O), how high its origin sits above the socket's base when seated (1 mm from its support),
// how far its socket or body reaches sideways (components keep clear of that), how far the set
// lifts it, and how to build a socket (also the holder it starts in).
struct Plug {
  TriangleMesh mesh_O;
  std::string mesh_path;  ///< empty for the procedural plug
  double seated = 0, reach = 0, lift = 0;
  std::function<void(const std::string&, const Eigen::Isometry3d&, Scene*)> add_socket;
};

Plug ProceduralPlug() {
  const ConnectorParameters c;
  Plug plug;
  plug.mesh_O = ConnectorMesh(c);
  const double hole = c.prong_width + 0.002, collar = c.prong_length;
  plug.seated = collar + 0.001 - c.prong_length;  // the body 1 mm above the collar
  plug.reach = c.body_width / std::sqrt(2.0);
  plug.lift = 0.006;
  plug.add_socket = [=](const std::string& name, const Eigen::Isometry3d& X_WS, Scene* scene) {
    AddCollar(name, X_WS, hole, 0.03, collar, scene);
  };
  return plug;
}

// The Factory 8 mm round peg (50 mm long) through a Factory hole block (25 × 25 × 9 mm, its
// hole 8.1 mm and through), resting 1 mm above what is under the block.
Plug FactoryPlug(const std::string& data_dir) {
  const std::string folder = data_dir + "/meshes/isaacgymenvs_factory/";
  Plug plug;
  plug.mesh_path = folder + "factory_round_peg_8mm_loose.obj";
  plug.mesh_O = LoadMesh(plug.mesh_path);
  const TriangleMesh block = LoadMesh(folder + "factory_round_hole_8mm_subdiv_3x.obj");
  plug.seated = 0.001;
  plug.reach = 0.0125 * std::sqrt(2.0);
  plug.lift = 0.004;
  const std::string path = folder + "factory_round_hole_8mm_subdiv_3x.obj";
  plug.add_socket = [=](const std::string& name, const Eigen::Isometry3d& X_WS, Scene* scene) {
    EnvironmentPart part;
    part.name = name, part.shape = EnvironmentPart::Shape::kMesh;
    part.mesh = block, part.mesh_path = path, part.X_WP = X_WS;
    scene->environment.push_back(part);
  };
  return plug;
}

TaskScenario ConnectorInsertion(Draw& draw, TaskScenario s, const Plug& plug) {
  s.scene.object.kind = ObjectKind::kConnector;
  s.scene.object.mesh_O = plug.mesh_O;
  s.scene.object.mesh_path = plug.mesh_path;
  s.scene.object.insertion_axis_O = -Eigen::Vector3d::UnitZ();
  // The plug stands in a holder on the table: a socket like the one it goes into.
  const Eigen::Isometry3d X_WH =
      YawAt(draw(0, 2 * M_PI), {draw(-0.08, 0.04), draw(-0.2, -0.1), 0.0});
  plug.add_socket("holder", X_WH, &s.scene);
  s.scene.object.X_WO0 = X_WH * Translation(0, 0, plug.seated);
  // The case: floor plate, back and side walls (open to the robot); the socket on its floor.
  const Eigen::Isometry3d X_WC =
      YawAt(draw(-0.3, 0.3), {0.28 + draw(-0.03, 0.03), 0.08 + draw(-0.03, 0.03), 0.0});
  const double plate = 0.01, wall = 0.12;
  s.scene.environment.push_back(
      Box("case_floor", {0.3, 0.25, plate}, X_WC * Translation(0, 0, 0.005)));
  s.scene.environment.push_back(
      Box("case_back", {0.01, 0.25, wall}, X_WC * Translation(0.155, 0, plate + 0.5 * wall)));
  for (int side = -1; side <= 1; side += 2) {
    s.scene.environment.push_back(Box(side < 0 ? "case_right" : "case_left", {0.3, 0.01, wall},
                                      X_WC * Translation(0, side * 0.13, plate + 0.5 * wall)));
  }
  const Eigen::Isometry3d X_WS = X_WC * YawAt(draw.Integer(0, 3) * 0.5 * M_PI + draw(-0.3, 0.3),
                                              {draw(-0.05, 0.05), draw(-0.05, 0.05), plate});
  plug.add_socket("socket", X_WS, &s.scene);
  // Components around the socket: capacitors (cylinders) and chips (boxes), each at least 6 mm
  // from the plug's or socket's footprint, so the placement itself is free.
  const double body_reach = plug.reach;
  const int components = draw.Integer(3, 6);
  for (int n = 0; n < components; ++n) {
    const double angle = draw(0, 2 * M_PI);
    const Eigen::Vector3d direction(std::cos(angle), std::sin(angle), 0);
    const std::string name = "component_" + std::to_string(n);
    if (draw.Chance(0.5)) {
      const double radius = draw(0.004, 0.008), length = draw(0.015, 0.05);
      const double reach = body_reach + radius + draw(0.006, 0.035);
      s.scene.environment.push_back(
          Cylinder(name, radius, length,
                   X_WS * Translation(reach * direction) * Translation(0, 0, 0.5 * length)));
    } else {
      const Eigen::Vector3d size(draw(0.01, 0.03), draw(0.01, 0.03), draw(0.005, 0.04));
      const double reach = body_reach + 0.5 * size.head<2>().norm() + draw(0.006, 0.035);
      s.scene.environment.push_back(Box(
          name, size, X_WS * Translation(reach * direction) * Translation(0, 0, 0.5 * size.z())));
    }
  }
  s.nominal = X_WS * Translation(0, 0, plug.seated);
  const Eigen::Vector3d up = X_WS.linear().col(2), centre = X_WS.translation();
  s.linear = Factor(PlacingFactor::Kind::kLinear, up, centre, 0.0, plug.lift, 0.002);
  s.rotation = Factor(PlacingFactor::Kind::kRotation, up, centre, -0.08, 0.08, 0.04);
  s.approach_W = -up;  // down into the socket
  s.approach_distance = 0.06;
  s.description = std::to_string(components) + " components around the socket";
  return s;
}

}  // namespace

std::vector<std::string> PaperTaskNames() {
  return {"mug-hanging", "mug-placing", "connector-insertion"};
}

const char* ToString(PlacingSetKind kind) {
  switch (kind) {
    case PlacingSetKind::kLinear:
      return "L";
    case PlacingSetKind::kRotation:
      return "R";
    case PlacingSetKind::kProduct:
      return "LxR";
    case PlacingSetKind::kDemonstrations:
      return "demo";
  }
  return "?";
}

PlacingSetKind PlacingSetKindFromString(const std::string& name) {
  for (PlacingSetKind kind : {PlacingSetKind::kLinear, PlacingSetKind::kRotation,
                              PlacingSetKind::kProduct, PlacingSetKind::kDemonstrations}) {
    if (name == ToString(kind)) return kind;
  }
  throw std::invalid_argument("unknown placing set '" + name + "'; use L, R, LxR or demo");
}

TaskScenario MakeTaskScenario(const std::string& task, int index, std::uint64_t seed,
                              int grasp_count, const RealMeshSources* real) {
  if (index < 0) throw std::invalid_argument("a scenario index must be 0 or more");
  Draw draw(task, index, seed);
  TaskScenario s;
  s.task = task, s.index = index, s.seed = seed;
  s.scene = BaseScene(draw.Seed(), grasp_count);
  if (task == "mug-hanging") {
    s = real ? RealMugHanging(draw, s, *real) : MugHanging(draw, s);
  } else if (task == "mug-placing") {
    s = real ? RealMugPlacing(draw, s, *real) : MugPlacing(draw, s);
  } else if (task == "connector-insertion") {
    s = ConnectorInsertion(draw, s, real ? FactoryPlug(real->data_dir) : ProceduralPlug());
    if (real) s.description = "real: Factory peg and hole, " + s.description;
  } else {
    throw std::invalid_argument("unknown task '" + task +
                                "'; use mug-hanging, mug-placing or connector-insertion");
  }
  s.scene.placing_set = ScenarioPlacingSet(s, PlacingSetKind::kProduct);
  return s;
}

PlacingSet ScenarioPlacingSet(const TaskScenario& s, PlacingSetKind kind, int demonstrations,
                              double sigma_translation, double sigma_rotation) {
  switch (kind) {
    case PlacingSetKind::kLinear:
      return PlacingSet::Parametrised(s.nominal, {s.linear});
    case PlacingSetKind::kRotation:
      return PlacingSet::Parametrised(s.nominal, {s.rotation});
    case PlacingSetKind::kProduct:
      return PlacingSet::Parametrised(s.nominal, {s.rotation, s.linear});
    case PlacingSetKind::kDemonstrations:
      break;
  }
  if (demonstrations < 1) throw std::invalid_argument("demonstrations must be 1 or more");
  Draw draw(s.task + "/demonstrations", s.index, s.seed);
  std::mt19937_64 engine(draw.Seed());
  std::normal_distribution<double> normal;
  const PlacingSet product = PlacingSet::Parametrised(s.nominal, {s.rotation, s.linear});
  std::vector<Eigen::Isometry3d> poses;
  for (int n = 0; n < demonstrations; ++n) {
    Eigen::VectorXd theta(2);
    theta << draw(s.rotation.lower, s.rotation.upper), draw(s.linear.lower, s.linear.upper);
    const Eigen::Vector3d shift(normal(engine), normal(engine), normal(engine));
    const Eigen::Vector3d turn(normal(engine), normal(engine), normal(engine));
    Eigen::Isometry3d pose = Translation(sigma_translation * shift) * product.Pose(theta);
    pose.linear() =
        pose.linear() *
        Eigen::AngleAxisd(sigma_rotation * turn.norm(), turn.normalized()).toRotationMatrix();
    poses.push_back(pose);
  }
  return PlacingSet::Discrete(poses);
}

}  // namespace placegrasp
