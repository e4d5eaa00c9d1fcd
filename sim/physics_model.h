#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "sim/box_decomposition.h"
#include "sim/physics_settings.h"

struct mjModel_;
struct mjData_;

namespace placegrasp {

/// Which body a collision geom belongs to.
struct GeomRole {
  enum class Kind { kEnvironment, kObject, kPalm, kFinger };
  Kind kind = Kind::kEnvironment;
  int part = -1;  ///< environment parts: the index in Scene::environment
};

/// The scene as a MuJoCo model (MJCF written in memory, DESIGN §9): the environment static
/// (primitives as MuJoCo primitives, meshes as box pieces), the object a free body of box pieces
/// with its density and friction, and the gripper a free hand pulled by a weld to a mocap target
/// (the kinematic drive), its palm and fingers the boxes of the scene's GripperModel, the two
/// fingers on slide joints coupled as the Franka Hand's are and squeezed by one position
/// actuator with a force limit. The hand's weight is cancelled each step (a robot arm carries it).
class PhysicsModel {
 public:
  /// @throws std::invalid_argument naming the scene part whose pieces fail, or MuJoCo's own
  /// error for a model it refuses.
  PhysicsModel(const Scene& scene, const PhysicsSettings& settings);
  ~PhysicsModel();
  PhysicsModel(const PhysicsModel&) = delete;
  PhysicsModel& operator=(const PhysicsModel&) = delete;

  const mjModel_* model() const { return model_; }
  const std::string& mjcf() const { return mjcf_; }
  const PhysicsSettings& settings() const { return settings_; }
  const GeomRole& role(int geom) const { return roles_[geom]; }
  int object_body() const { return object_body_; }
  int hand_body() const { return hand_body_; }
  int target_mocap() const { return target_mocap_; }
  int weld() const { return weld_; }
  int finger_actuator() const { return finger_actuator_; }
  int finger_joint() const { return finger_joint_; }
  /// The object's box pieces in its frame (the predicates test their corners).
  const std::vector<BoxPiece>& object_pieces() const { return object_pieces_; }
  /// Every mesh that became box pieces: "object" and the environment's mesh parts. The meshes
  /// are the scene's (it must outlive the model for MeasurePieces).
  struct Pieces {
    std::string name;
    const TriangleMesh* mesh;
    std::vector<BoxPiece> boxes;
    double voxel;
  };
  const std::vector<Pieces>& pieces() const { return pieces_; }
  /// The decomposition error of every entry of pieces(), measured at 2 mm samples.
  std::vector<std::pair<std::string, DecompositionError>> MeasurePieces() const;

 private:
  PhysicsSettings settings_;
  std::string mjcf_;
  mjModel_* model_ = nullptr;
  std::vector<GeomRole> roles_;
  std::vector<BoxPiece> object_pieces_;
  std::vector<Pieces> pieces_;
  int object_body_ = -1, hand_body_ = -1, target_mocap_ = -1, weld_ = -1;
  int finger_actuator_ = -1, finger_joint_ = -1;
};

/// One simulation of a PhysicsModel, for one trial at a time; Reset starts the next. It holds
/// its own copy of the mjModel (the wrist's stiffness is a model parameter in MuJoCo 2.2) and
/// its own mjData, so states on different threads share one PhysicsModel, and a worker
/// allocates its state once rather than per trial.
class PhysicsState {
 public:
  explicit PhysicsState(const PhysicsModel& model);
  ~PhysicsState();
  PhysicsState(const PhysicsState&) = delete;
  PhysicsState& operator=(const PhysicsState&) = delete;

  /// Object at X_WO, hand and its target at X_WG with the fingers `width` apart, all at rest.
  void Reset(const Eigen::Isometry3d& X_WO, const Eigen::Isometry3d& X_WG, double width);
  /// One step with the hand's target at X_WG_target and the fingers commanded `width` apart.
  void Step(const Eigen::Isometry3d& X_WG_target, double width);
  /// The hand's drive: stiff (a weld of two time steps), or the compliant wrist of insertion
  /// (PhysicsSettings::compliance_time).
  void SetCompliantWrist(bool compliant);

  /// Whether the environment collides (with the hand and the object). Off for the transfer,
  /// which a motion planner would route around the environment (README "Physics trials").
  void SetEnvironmentCollisions(bool on);

  const PhysicsModel& model() const { return model_; }

  double time() const;
  Eigen::Isometry3d ObjectPose() const;
  Eigen::Isometry3d HandPose() const;
  double FingerWidth() const;
  double SqueezeForce() const;  ///< the fingers' actuator force, positive closing [N]
  /// The object's centre of mass in world (of all its pieces).
  Eigen::Vector3d ObjectCentreOfMass() const;
  double ObjectSpeed() const;         ///< linear [m/s]
  double ObjectAngularSpeed() const;  ///< [rad/s]

  struct Contact {
    GeomRole first, second;
    Eigen::Vector3d point;
    double distance;  ///< negative: penetration
    bool Involves(GeomRole::Kind kind) const { return first.kind == kind || second.kind == kind; }
    bool InvolvesGripper() const {
      return Involves(GeomRole::Kind::kPalm) || Involves(GeomRole::Kind::kFinger);
    }
    /// The environment part it touches, or −1.
    int EnvironmentPart() const {
      return first.kind == GeomRole::Kind::kEnvironment    ? first.part
             : second.kind == GeomRole::Kind::kEnvironment ? second.part
                                                           : -1;
    }
  };
  std::vector<Contact> Contacts() const;

 private:
  const PhysicsModel& model_;
  mjModel_* m_ = nullptr;  // this state's copy of model_.model()
  mjData_* data_ = nullptr;
};

}  // namespace placegrasp
