#include "core/scene/sensor_entries.h"

#include <set>

#include "core/sensing/depth_image_io.h"

namespace placegrasp {
namespace {

CameraIntrinsics ReadIntrinsics(const YamlReader& in, const YAML::Node& node,
                                const std::string& key) {
  in.ExpectMap(node, key, {"width", "height", "fx", "fy", "cx", "cy"});
  CameraIntrinsics K;
  K.width =
      static_cast<int>(in.Integer(in.Required(node, "width", key), key + ".width", 1, 100000));
  K.height =
      static_cast<int>(in.Integer(in.Required(node, "height", key), key + ".height", 1, 100000));
  K.fx = in.Positive(in.Required(node, "fx", key), key + ".fx");
  K.fy = in.Positive(in.Required(node, "fy", key), key + ".fy");
  K.cx = in.Number(in.Required(node, "cx", key), key + ".cx");
  K.cy = in.Number(in.Required(node, "cy", key), key + ".cy");
  return K;
}

}  // namespace

DepthImage ReadDepthView(const YamlReader& in, const YAML::Node& node, const std::string& key,
                         bool object_view) {
  std::set<std::string> keys = {"depth", "intrinsics", "pose", "depth_scale", "name"};
  if (object_view) keys.insert("mask");
  in.ExpectMap(node, key, keys);
  const std::string path = in.ExistingFile(in.Required(node, "depth", key), key + ".depth");
  const double scale =
      node["depth_scale"] ? in.Positive(node["depth_scale"], key + ".depth_scale") : 0.0;
  ImageValues values;
  try {
    values = ReadDepthImageFile(path, scale);
  } catch (const std::invalid_argument& e) {
    in.Fail(node["depth"], key + ".depth", e.what());
  }
  DepthImage image;
  const YAML::Node intrinsics = in.Required(node, "intrinsics", key);
  image.intrinsics = ReadIntrinsics(in, intrinsics, key + ".intrinsics");
  if (image.intrinsics.width != values.width || image.intrinsics.height != values.height) {
    in.Fail(intrinsics, key + ".intrinsics",
            "says " + std::to_string(image.intrinsics.width) + " x " +
                std::to_string(image.intrinsics.height) + " pixels but the image '" + path +
                "' has " + std::to_string(values.width) + " x " + std::to_string(values.height));
  }
  image.X_WC = in.Pose(in.Required(node, "pose", key), key + ".pose");
  image.depth.assign(values.values.begin(), values.values.end());
  image.mask.assign(image.depth.size(), 0);
  if (object_view) {
    const YAML::Node mask_node = in.Required(node, "mask", key);
    const std::string mask_path = in.ExistingFile(mask_node, key + ".mask");
    int width = 0, height = 0;
    try {
      image.mask = ReadMaskFile(mask_path, &width, &height);
    } catch (const std::invalid_argument& e) {
      in.Fail(mask_node, key + ".mask", e.what());
    }
    if (width != values.width || height != values.height) {
      in.Fail(mask_node, key + ".mask",
              "is " + std::to_string(width) + " x " + std::to_string(height) +
                  " pixels but its depth image is " + std::to_string(values.width) + " x " +
                  std::to_string(values.height));
    }
  }
  return image;
}

PointCloud ReadCloud(const YamlReader& in, const YAML::Node& node, const YAML::Node& scale_node,
                     const std::string& key) {
  const std::string path = in.ExistingFile(node, key + ".points");
  const double scale = scale_node ? in.Positive(scale_node, key + ".scale") : 1.0;
  try {
    return LoadPointCloud(path, scale);
  } catch (const std::invalid_argument& e) {
    in.Fail(node, key + ".points", e.what());
  }
}

void ReadSensorEntry(const YamlReader& in, const YAML::Node& node, const std::string& key,
                     SensorData* data) {
  if (node["points"] && node["depth"]) in.Fail(node, key, "give either points or depth, not both");
  if (node["points"]) {
    in.ExpectMap(node, key, {"points", "scale", "name"});
    const PointCloud cloud = ReadCloud(in, node["points"], node["scale"], key);
    try {
      data->cloud.Append(cloud);
    } catch (const std::invalid_argument& e) {
      in.Fail(node["points"], key + ".points", e.what());
    }
    return;
  }
  data->views.push_back(ReadDepthView(in, node, key, false));
  data->view_names.push_back(key + " (" + node["depth"].Scalar() + ")");
}

bool IsSensorEntry(const YAML::Node& node) {
  return node.IsMap() && (node["points"] || node["depth"]);
}

SensingOptions ReadSensing(const YamlReader& in, const YAML::Node& node) {
  in.ExpectMap(node, "sensing",
               {"method", "voxel", "truncation", "unobserved", "region", "padding", "max_memory_mb",
                "poisson"});
  SensingOptions o;
  if (node["method"]) {
    try {
      o.method = SensedFieldMethodFromString(in.String(node["method"], "sensing.method"));
    } catch (const std::invalid_argument& e) {
      in.Fail(node["method"], "sensing.method", e.what());
    }
  }
  if (node["voxel"]) o.tsdf.voxel = in.Positive(node["voxel"], "sensing.voxel");
  if (node["truncation"]) o.tsdf.truncation = in.Positive(node["truncation"], "sensing.truncation");
  if (node["max_memory_mb"]) {
    o.tsdf.max_memory_mb = in.Positive(node["max_memory_mb"], "sensing.max_memory_mb");
  }
  if (node["padding"]) {
    o.region_padding = in.Number(node["padding"], "sensing.padding");
    if (o.region_padding < 0) in.Fail(node["padding"], "sensing.padding", "must be ≥ 0 metres");
  }
  if (node["unobserved"]) {
    const std::string u = in.String(node["unobserved"], "sensing.unobserved");
    if (u != "occupied" && u != "free") {
      in.Fail(node["unobserved"], "sensing.unobserved",
              "must be occupied (conservative) or free, got '" + u + "'");
    }
    o.unobserved_occupied = u == "occupied";
  }
  if (node["region"]) {
    const YAML::Node r = node["region"];
    in.ExpectMap(r, "sensing.region", {"min", "max"});
    const Eigen::Vector3d lo =
        in.Vector3(in.Required(r, "min", "sensing.region"), "sensing.region.min");
    const Eigen::Vector3d hi =
        in.Vector3(in.Required(r, "max", "sensing.region"), "sensing.region.max");
    if (!(lo.array() < hi.array()).all()) {
      in.Fail(r, "sensing.region", "needs min < max on every axis");
    }
    o.tsdf.region = Eigen::AlignedBox3d(lo, hi);
  }
  if (node["poisson"]) {
    const YAML::Node p = node["poisson"];
    in.ExpectMap(p, "sensing.poisson",
                 {"solver", "cell", "normal_neighbours", "angle", "radius", "distance"});
    if (p["solver"]) {
      try {
        o.poisson.solver =
            PoissonSolverFromString(in.String(p["solver"], "sensing.poisson.solver"));
      } catch (const std::invalid_argument& e) {
        in.Fail(p["solver"], "sensing.poisson.solver", e.what());
      }
    }
    const std::pair<const char*, double PoissonOptions::*> lengths[] = {
        {"cell", &PoissonOptions::cell},
        {"angle", &PoissonOptions::angle},
        {"radius", &PoissonOptions::radius},
        {"distance", &PoissonOptions::distance}};
    for (const auto& [name, member] : lengths) {
      if (p[name]) o.poisson.*member = in.Positive(p[name], std::string("sensing.poisson.") + name);
    }
    if (p["normal_neighbours"]) {
      o.poisson.normal_neighbours = static_cast<int>(
          in.Integer(p["normal_neighbours"], "sensing.poisson.normal_neighbours", 6, 1000));
    }
  }
  try {
    o.poisson.Validate();
    if (!o.tsdf.region.isEmpty()) o.tsdf.Validate();
  } catch (const std::invalid_argument& e) {
    in.Fail(node, "sensing", e.what());
  }
  return o;
}

}  // namespace placegrasp
