#pragma once

#include <nlohmann/json.hpp>

namespace placegrasp {

/// Everything a trial's physics depends on besides the scene; every value is written into
/// trial.json. The defaults are the ones the convergence check of tests/sim chose (halving the
/// time step changes no verdict on the hand-made cases); README "Physics trials".
struct PhysicsSettings {
  double timestep = 0.002;  ///< [s]
  int iterations = 50;      ///< constraint solver iterations per step
  /// MuJoCo's no-slip pass: soft contacts otherwise let a held object creep in the fingers.
  int noslip_iterations = 0;
  /// The contacts' time constant (MuJoCo solref): stiff enough that 70 N of squeeze sinks no
  /// more than a fraction of a millimetre, soft enough to stay stable at the time step.
  double contact_time = 0.01;  ///< [s]
  /// The cells of the box pieces (sim/box_decomposition.h) of the object and of the
  /// environment's meshes [m]: the pieces reach at most h·√3/2 beyond the mesh.
  double object_voxel = 0.001, environment_voxel = 0.0015;
  double object_density = 1000;  ///< [kg/m³], over the object's box pieces
  double object_friction = 0.5, finger_friction = 1.0, environment_friction = 0.5;  ///< μ
  /// Rolling resistance of environment contacts [m] (torque per newton of normal force): what
  /// stops a mug swinging on a peg for ever.
  double rolling_friction = 0.002;
  double grasp_force = 70;      ///< the fingers' squeeze limit [N] (Franka Hand: 70 N continuous)
  double hand_speed = 0.25;     ///< of the approach, lift, place leg and retreat [m/s]
  double transfer_speed = 0.4;  ///< of the transfer [m/s]
  double turn_speed = 3.0;      ///< of the transfer's rotation [rad/s]
  double finger_speed = 0.05;   ///< how fast the opening width changes [m/s]
  /// The object free after the retreat, before the verdict: until it has been at rest for
  /// 0.3 s, for at most this long [s].
  double settle_time = 2.0;
  /// Insertion's compliant place: the hand follows its target through a soft weld of this time
  /// constant (a compliant wrist: lateral and rotational give), and stops advancing once it
  /// lags by `push_limit` along the leg (a force limit).
  double compliance_time = 0.03;  ///< [s]
  double insertion_speed = 0.03;  ///< of the compliant place [m/s]
  double push_limit = 0.004;      ///< [m]
  /// @throws InvalidField naming the first field out of range.
  void Validate() const;
  nlohmann::json ToJson() const;
};

}  // namespace placegrasp
