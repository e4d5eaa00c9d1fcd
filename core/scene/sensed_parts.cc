// The build step of a scene's sensor entries (DESIGN §6: `points:` and `depth:` environment
// entries, an object of `points:` or `views:`), apart from reading the file.
#include <stdexcept>

#include "core/scene/scene.h"

namespace placegrasp {

void BuildSensedParts(Scene* scene, bool progress) {
  SensingOptions sensing = scene->sensing;
  sensing.progress = sensing.poisson.progress = progress;
  SceneObject& object = scene->object;
  if (object.sensed && !scene->object_sensing) {
    SensingReport report;
    try {
      object.mesh_O = ReconstructSensedObject(object.sensors, sensing, &report)
                          .Transformed(object.X_WO0.inverse());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(object.sensors.origin + ": " + e.what());
    }
    scene->object_sensing = report;
    object.mesh_path = "Poisson reconstruction of " + std::to_string(report.poisson.used_points) +
                       " sensed points";
  }
  const SensorData& environment = scene->environment_sensors;
  if (!environment.empty() && !scene->environment_sensing) {
    SensingReport report;
    try {
      scene->environment.push_back(BuildSensedEnvironment(environment, sensing, &report));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(environment.origin + ": " + e.what());
    }
    scene->environment_sensing = report;
  }
}

}  // namespace placegrasp
