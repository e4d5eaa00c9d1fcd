#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "core/geometry/procedural_meshes.h"
#include "core/io/npy_array.h"
#include "core/scene/scene.h"
#include "core/sensing/depth_image_io.h"
#include "test_utilities/gripper_urdfs.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

// A valid scene touching every section; malformed variants replace one line of it.
const char* const kValidScene = R"(object:
  procedural: {type: mug, radius: 0.04, height: 0.095}
  pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}
environment:
  - name: table
    box: {size: [0.8, 0.8, 0.04]}
    pose: {xyz: [0.0, 0.0, -0.02]}
  - cylinder: {radius: 0.01, length: 0.3}
    pose: {xyz: [0.25, 0.1, 0.15], quat_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - mesh: block.obj
    scale: 1.0
    pose: {xyz: [0.3, -0.2, 0.05]}
placing_set:
  nominal: {xyz: [0.2, 0.1, 0.2], rpy: [1.5707963267948966, 0.0, 0.0]}
  factors:
    - linear: {axis: [1.0, 0.0, 0.0], range: [-0.03, 0.03], step: 0.01}
    - rotation: {axis: [1.0, 0.0, 0.0], point: [0.25, 0.1, 0.28], range: [-0.4, 0.4], step: 0.1}
gripper: {preset: franka_panda, finger_length: 0.05}
d_safe: 0.005
grasps: {detector: antipodal, count: 20, seed: 3}
sdf: {voxel: 0.003, padding: 0.02}
)";

class SceneFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream obj(dir_.File("block.obj"));
    const TriangleMesh box = BoxMesh({0.05, 0.05, 0.1});
    for (const auto& v : box.vertices) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& f : box.faces)
      obj << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  }

  std::string Write(const std::string& text, const std::string& name = "scene.yaml") {
    std::ofstream(dir_.File(name)) << text;
    return dir_.File(name);
  }

  // kValidScene with the line containing `old_line` replaced by `new_line`.
  static std::string Replace(const std::string& old_line, const std::string& new_line) {
    std::string text = kValidScene;
    const size_t at = text.find(old_line);
    EXPECT_NE(at, std::string::npos) << old_line;
    return text.replace(at, old_line.size(), new_line);
  }

  static int LineOf(const std::string& text, const std::string& snippet) {
    const size_t at = text.find(snippet);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  }

  // Writes `text`, expects LoadScene to refuse it with one line that starts
  // "FILE:LINE: key_and_message", LINE being the line holding `line_snippet`.
  void ExpectRefused(const std::string& text, const std::string& line_snippet,
                     const std::string& key_and_message, const std::string& name) {
    const std::string path = Write(text);
    try {
      LoadScene(path);
      ADD_FAILURE() << name << ": accepted";
    } catch (const std::invalid_argument& e) {
      const std::string expected =
          path + ":" + std::to_string(LineOf(text, line_snippet)) + ": " + key_and_message;
      EXPECT_EQ(std::string(e.what()).substr(0, expected.size()), expected) << name;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << name << ": one line";
    }
  }

  test::TemporaryDirectory dir_;
};

TEST_F(SceneFile, LoadsEverySection) {
  const Scene scene = LoadScene(Write(kValidScene));
  ASSERT_TRUE(scene.object.procedural_mug.has_value());
  EXPECT_DOUBLE_EQ(scene.object.procedural_mug->radius, 0.04);
  EXPECT_NEAR(scene.object.X_WO0.translation().y(), -0.1, 1e-15);
  ASSERT_EQ(scene.environment.size(), 3u);
  EXPECT_EQ(scene.environment[0].name, "table");
  EXPECT_EQ(scene.environment[1].name, "environment[1]");
  EXPECT_EQ(scene.environment[2].shape, EnvironmentPart::Shape::kMesh);
  EXPECT_EQ(scene.environment[2].mesh.faces.size(), 12u);
  EXPECT_EQ(scene.placing_set.dimension(), 2);
  EXPECT_EQ(scene.placing_set.SampleCount(), 7u * 9u);
  EXPECT_EQ(scene.gripper.preset, "franka_panda");
  EXPECT_DOUBLE_EQ(scene.gripper.finger_length, 0.05);  // override of the preset
  EXPECT_DOUBLE_EQ(scene.gripper.max_opening, 0.08);
  EXPECT_EQ(scene.grasps.detector, "antipodal");
  EXPECT_EQ(scene.grasps.count, 20);
  EXPECT_DOUBLE_EQ(scene.sdf.voxel, 0.003);
  EXPECT_DOUBLE_EQ(scene.sdf.sample_spacing, 0.004);  // default
}

TEST_F(SceneFile, RoundTripsThroughSceneToYaml) {
  const Scene scene = LoadScene(Write(kValidScene));
  const Scene again = LoadScene(Write(SceneToYaml(scene), "again.yaml"));
  EXPECT_TRUE(again.object.X_WO0.isApprox(scene.object.X_WO0, 1e-15));
  EXPECT_TRUE(again.placing_set.nominal().isApprox(scene.placing_set.nominal(), 1e-15));
  EXPECT_EQ(again.placing_set.SampleCount(), scene.placing_set.SampleCount());
  EXPECT_EQ(again.environment.size(), scene.environment.size());
  EXPECT_DOUBLE_EQ(again.gripper.finger_length, 0.05);
  EXPECT_EQ(again.grasps.seed, scene.grasps.seed);
}

// A URDF gripper and a list of meshes, each written back (absolute paths) and read again.
TEST_F(SceneFile, MeshGrippersRoundTripThroughSceneToYaml) {
  std::ofstream(dir_.File("jaws.urdf"))
      << test::PrismaticUrdf(0.04, "", "<mesh filename=\"block.obj\" scale=\"0.6 1.2 0.4\"/>");
  const std::string urdf =
      Replace("gripper: {preset: franka_panda, finger_length: 0.05}",
              "gripper:\n  urdf: jaws.urdf\n  tcp: {link: palm, pose: {xyz: [0, 0, 0.02]}}\n"
              "  fingers: [{link: left, pad: [0, 0, 0.02]}, {link: right, pad: [0, 0, 0.02]}]\n"
              "  max_opening: 0.06");
  const std::string list = Replace(
      "gripper: {preset: franka_panda, finger_length: 0.05}",
      "gripper:\n  meshes:\n    - {mesh: block.obj, pose: {xyz: [0, 0, -0.05]}, moves_with: palm}\n"
      "    - {mesh: block.obj, scale: 0.2, pose: {xyz: [0, 0.005, 0]}, moves_with: left}\n"
      "  max_opening: 0.07");
  for (const std::string& text : {urdf, list}) {
    const Scene scene = LoadScene(Write(text));
    ASSERT_TRUE(scene.gripper.mesh);
    const Scene again = LoadScene(Write(SceneToYaml(scene), "again.yaml"));
    ASSERT_TRUE(again.gripper.mesh);
    EXPECT_EQ(again.gripper.preset, scene.gripper.preset);
    EXPECT_DOUBLE_EQ(again.gripper.max_opening, scene.gripper.max_opening);
    ASSERT_EQ(again.gripper.mesh->parts().size(), scene.gripper.mesh->parts().size());
    const TriangleMesh a = scene.gripper.mesh->Mesh(0.03), b = again.gripper.mesh->Mesh(0.03);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (size_t i = 0; i < a.vertices.size(); ++i) {
      EXPECT_TRUE(a.vertices[i].isApprox(b.vertices[i], 1e-12)) << i;
    }
  }
  EXPECT_EQ(LoadScene(Write(urdf)).gripper.preset, "urdf");
  EXPECT_EQ(LoadScene(Write(list)).gripper.preset, "meshes");
}

// A URDF gripper's error names the key at fault: the link the URDF lacks, the max_opening its
// joints cannot reach, else the urdf key.
TEST_F(SceneFile, UrdfGripperErrorsPointAtTheKeyAtFault) {
  std::ofstream(dir_.File("jaws.urdf")) << test::PrismaticUrdf(0.04);
  std::ofstream(dir_.File("broken.urdf")) << "<robot name=\"x\"><link name=\"palm\"></robot>";
  const std::string gripper =
      "gripper:\n  urdf: jaws.urdf\n  tcp: {link: palm, pose: {xyz: [0, 0, 0.02]}}\n"
      "  fingers: [{link: left, pad: [0, 0, 0.02]}, {link: right, pad: [0, 0, 0.02]}]\n"
      "  max_opening: 0.06";
  const struct {
    std::string old_text, new_text, line_snippet, key_and_message;
  } cases[] = {
      {"tcp: {link: palm", "tcp: {link: flange", "tcp:",
       "gripper.tcp.link: gripper URDF " + dir_.File("jaws.urdf") +
           ": tcp link 'flange' is not a link of this URDF"},
      {"{link: right,", "{link: thumb,", "fingers:",
       "gripper.fingers[1].link: gripper URDF " + dir_.File("jaws.urdf") +
           ": right finger link 'thumb' is not a link of this URDF"},
      {"max_opening: 0.06", "max_opening: 0.5", "max_opening:",
       "gripper.max_opening: gripper URDF " + dir_.File("jaws.urdf") +
           ": the limits [0, 0.04] of joint 'j1' open the pads at most 0.08 m apart"},
      {"urdf: jaws.urdf", "urdf: broken.urdf", "urdf:",
       "gripper.urdf: gripper URDF " + dir_.File("broken.urdf") + ": is not a valid URDF ("},
  };
  for (const auto& c : cases) {
    std::string text = Replace("gripper: {preset: franka_panda, finger_length: 0.05}", gripper);
    text.replace(text.find(c.old_text), c.old_text.size(), c.new_text);
    ExpectRefused(text, c.line_snippet, c.key_and_message, c.new_text);
  }
}

TEST_F(SceneFile, TaskAndMotionRoundTripThroughSceneToYaml) {
  for (const std::string task :
       {"task: {type: hanging, support: [table, rack]}",
        "task: {type: placing, region: {size: [0.2, 0.3, 0.1], pose: {xyz: [0.1, 0.2, 0.3], "
        "rpy: [0, 0, 0.4]}}}",
        "task: {type: insertion, entry: [0.1, 0.2, 0.01], axis: [0, 0, -1], depth: 0.008, "
        "tolerance: 0.001}"}) {
    const Scene scene = LoadScene(Write(
        std::string(kValidScene) + task +
        "\nmotion: {approach: 0.12, lift: 0.04, place_leg: 0.09, place_direction: [1, 0, 0]}\n"));
    const Scene again = LoadScene(Write(SceneToYaml(scene), "again.yaml"));
    ASSERT_TRUE(scene.task && again.task) << task;
    EXPECT_EQ(again.task->type, scene.task->type);
    EXPECT_EQ(again.task->support, scene.task->support);
    EXPECT_EQ(again.task->region_size, scene.task->region_size);
    EXPECT_TRUE(again.task->region_pose.isApprox(scene.task->region_pose, 1e-15));
    EXPECT_EQ(again.task->entry, scene.task->entry);
    EXPECT_EQ(again.task->axis, scene.task->axis);
    EXPECT_EQ(again.task->depth, scene.task->depth);
    EXPECT_EQ(again.task->tolerance, scene.task->tolerance);
    EXPECT_EQ(again.motion.approach, 0.12);
    EXPECT_EQ(again.motion.lift, 0.04);
    EXPECT_EQ(again.motion.place_leg, 0.09);
    EXPECT_EQ(again.motion.retreat, MotionSettings().retreat);
    EXPECT_EQ(again.motion.place_direction, Eigen::Vector3d::UnitX());
  }
}

// Without place_direction the leg runs along the placing set's first linear factor (+x here);
// `motion: none` turns the checks off and survives a round trip; release is read and written.
TEST_F(SceneFile, MotionDefaultsNoneAndReleaseRoundTrip) {
  const Scene plain = LoadScene(Write(kValidScene));
  EXPECT_TRUE(plain.motion.check);
  EXPECT_EQ(plain.motion.place_direction, Eigen::Vector3d::UnitX());
  const Scene none = LoadScene(Write(std::string(kValidScene) + "motion: none\n"));
  EXPECT_FALSE(none.motion.check);
  EXPECT_FALSE(LoadScene(Write(SceneToYaml(none), "again.yaml")).motion.check);
  const Scene released =
      LoadScene(Write(std::string(kValidScene) + "motion: {release: 0.01, lift: 0.03}\n"));
  EXPECT_EQ(released.motion.place_direction, Eigen::Vector3d::UnitX());
  const Scene again = LoadScene(Write(SceneToYaml(released), "again.yaml"));
  EXPECT_EQ(again.motion.release, 0.01);
  EXPECT_EQ(again.motion.lift, 0.03);
  EXPECT_TRUE(again.motion.check);
}

// `object_clearance:` is off by default; a map turns it on, `except` stays unset unless stated
// (the filter then excepts the task's support), and both survive a round trip.
TEST_F(SceneFile, ObjectClearanceOffByDefaultAndRoundTrips) {
  EXPECT_FALSE(LoadScene(Write(kValidScene)).object_clearance.check);
  const Scene plain =
      LoadScene(Write(std::string(kValidScene) + "object_clearance: {margin: 0}\n"));
  EXPECT_TRUE(plain.object_clearance.check);
  EXPECT_EQ(plain.object_clearance.margin, 0);
  EXPECT_FALSE(plain.object_clearance.except.has_value());
  EXPECT_FALSE(LoadScene(Write(SceneToYaml(plain), "again.yaml")).object_clearance.except);
  const Scene stated =
      LoadScene(Write(std::string(kValidScene) +
                      "object_clearance: {margin: 0.002, spacing: 0.003, except: table}\n"));
  const Scene again = LoadScene(Write(SceneToYaml(stated), "again.yaml"));
  EXPECT_TRUE(again.object_clearance.check);
  EXPECT_EQ(again.object_clearance.margin, 0.002);
  EXPECT_EQ(again.object_clearance.spacing, 0.003);
  EXPECT_EQ(again.object_clearance.except, std::vector<std::string>{"table"});
  const Scene off = LoadScene(Write(std::string(kValidScene) + "object_clearance: off\n"));
  EXPECT_FALSE(LoadScene(Write(SceneToYaml(off), "again.yaml")).object_clearance.check);
}

TEST_F(SceneFile, ReadsObjectKindMugFrameAndDetectorSettings) {
  std::string text = kValidScene;
  const std::string pose = "pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}";
  text.replace(text.find(pose), pose.size(),
               pose +
                   "\n  mug_frame: {base: [0, 0, 0.001], axis: [0, 0, 1], height: 0.09, "
                   "body_radius: 0.041}");
  const std::string grasps = "grasps: {detector: antipodal, count: 20, seed: 3}";
  text.replace(text.find(grasps), grasps.size(),
               "grasps: {detector: multiview, count: 20, seed: 3, friction: 0.3, views: 5}");
  const Scene scene = LoadScene(Write(text));
  EXPECT_EQ(scene.object.kind, ObjectKind::kMug);  // procedural mugs are mugs
  ASSERT_TRUE(scene.object.mug_frame.has_value());
  EXPECT_DOUBLE_EQ(scene.object.mug_frame->body_radius, 0.041);
  EXPECT_EQ(scene.grasps.detector, "multiview");
  EXPECT_DOUBLE_EQ(scene.grasps.friction, 0.3);
  EXPECT_EQ(scene.grasps.views, 5);
  const Scene again = LoadScene(Write(SceneToYaml(scene), "again.yaml"));
  ASSERT_TRUE(again.object.mug_frame.has_value());
  EXPECT_TRUE(again.object.mug_frame->base.isApprox(scene.object.mug_frame->base));
  EXPECT_EQ(again.grasps.views, 5);
  EXPECT_DOUBLE_EQ(again.grasps.friction, 0.3);
}

struct Malformed {
  const char* name;
  const char* old_line;
  const char* new_line;
  const char* key_and_message;  // expected after "scene.yaml:LINE: "
  const char* line_snippet;     // the line the error must point at
};

TEST_F(SceneFile, EveryMalformedSceneGetsOneSentenceNamingFileLineAndKey) {
  const Malformed cases[] = {
      {"unknown top-level key", "d_safe: 0.005", "d_saf: 0.005",
       "d_saf: unknown key; expected one of d_safe, environment, grasps, gripper, motion, "
       "object, object_clearance, placing_set, sdf",
       "d_saf"},
      {"unknown pose key", "pose: {xyz: [0.0, 0.0, -0.02]}", "pose: {xyzz: [0.0, 0.0, -0.02]}",
       "environment[0].pose.xyzz: unknown key; expected one of matrix, quat_wxyz, rpy, xyz",
       "xyzz"},
      {"motion neither none nor a map", "d_safe: 0.005", "d_safe: 0.005\nmotion: all",
       "motion: must be `none` (the two-pose check) or a map of the motions", "motion: all"},
      {"object_clearance neither off nor a map", "d_safe: 0.005",
       "d_safe: 0.005\nobject_clearance: yes",
       "object_clearance: must be `off` or a map {margin, spacing, except}", "object_clearance"},
      {"object_clearance excepting an unknown part", "d_safe: 0.005",
       "d_safe: 0.005\nobject_clearance: {except: [table, peg]}",
       "object_clearance.except: no environment part is named 'peg'; the parts are: table, "
       "environment[1], environment[2]",
       "object_clearance"},
      {"negative object margin", "d_safe: 0.005", "d_safe: 0.005\nobject_clearance: {margin: -1}",
       "object_clearance.margin: must be", "object_clearance"},
      {"repeated key", "d_safe: 0.005", "d_safe: 0.005\nd_safe: 0.5",
       "d_safe: is given twice; keep one", "d_safe: 0.5"},
      {"wrong type", "d_safe: 0.005", "d_safe: five", "d_safe: expected a number, got 'five'",
       "d_safe"},
      {"NaN", "d_safe: 0.005", "d_safe: .nan", "d_safe: must be a finite number, got .nan",
       "d_safe"},
      {"negative d_safe", "d_safe: 0.005", "d_safe: -0.001",
       "d_safe: must be a non-negative length in metres, got -0.001", "d_safe"},
      {"NaN in a pose", "pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}",
       "pose: {xyz: [0.0, .nan, 0.0], rpy: [0.0, 0.0, 0.5]}",
       "object.pose.xyz[1]: must be a finite number, got .nan", "pose: {xyz: [0.0, .nan"},
      {"non-orthonormal matrix",
       "nominal: {xyz: [0.2, 0.1, 0.2], rpy: [1.5707963267948966, 0.0, 0.0]}",
       "nominal: {matrix: [[1, 0, 0, 0.2], [0, 1.01, 0, 0.1], [0, 0, 1, 0.2], [0, 0, 0, 1]]}",
       "placing_set.nominal: has a rotation that is not orthonormal (error 0.0201 > 1e-06); give "
       "an exact rotation, it is not repaired",
       "nominal:"},
      {"quaternion not unit", "quat_wxyz: [1.0, 0.0, 0.0, 0.0]", "quat_wxyz: [1.0, 0.0, 0.0, 0.1]",
       "environment[1].pose.quat_wxyz: has norm 1.00498756, not 1; give a unit quaternion, it is "
       "not normalised",
       "quat_wxyz"},
      {"reversed range", "range: [-0.03, 0.03]", "range: [0.03, -0.03]",
       "placing_set.factors[0].linear.range: is reversed; give [lower, upper] with lower < upper",
       "range: [0.03, -0.03]"},
      {"empty range", "range: [-0.4, 0.4]", "range: [0.4, 0.4]",
       "placing_set.factors[1].rotation.range: is empty; give [lower, upper] with lower < upper",
       "range: [0.4, 0.4]"},
      {"zero step", "step: 0.01}", "step: 0}",
       "placing_set.factors[0].linear.step: must be positive, got 0", "step: 0}"},
      {"non-unit axis", "linear: {axis: [1.0, 0.0, 0.0]", "linear: {axis: [2.0, 0.0, 0.0]",
       "placing_set.factors[0].linear.axis: must be a unit vector, got norm 2; normalise it",
       "axis: [2.0"},
      {"missing mesh file", "mesh: block.obj", "mesh: missing.obj", "environment[2].mesh: file '",
       "mesh: missing.obj"},
      {"two shapes", "box: {size: [0.8, 0.8, 0.04]}",
       "box: {size: [0.8, 0.8, 0.04]}\n    sphere: {radius: 0.1}",
       "environment[0]: needs exactly one of mesh, box, sphere, cylinder, capsule", "name: table"},
      {"short vector", "box: {size: [0.8, 0.8, 0.04]}", "box: {size: [0.8, 0.8]}",
       "environment[0].box.size: expected 3 numbers, got 2", "size: [0.8, 0.8]"},
      {"flat box", "box: {size: [0.8, 0.8, 0.04]}", "box: {size: [0.8, 0.0, 0.04]}",
       "environment[0].box.size: every side must be positive", "size: [0.8, 0.0, 0.04]"},
      {"missing required section", "grasps: {detector: antipodal, count: 20, seed: 3}", "",
       "grasps: missing; this key is required", "object:"},
      {"unknown preset", "gripper: {preset: franka_panda", "gripper: {preset: ur5e",
       "gripper.preset: unknown gripper preset 'ur5e'; use generic, franka_panda or robotiq_2f85",
       "gripper:"},
      {"palm too narrow", "finger_length: 0.05}", "palm_size: [0.06, 0.05, 0.06]}",
       "gripper: gripper palm_size[1] = 0.05 m is narrower than the open fingers", "gripper:"},
      {"negative palm side", "finger_length: 0.05}", "palm_size: [0.06, 0.2, -0.06]}",
       "gripper.palm_size: every side must be positive", "gripper:"},
      {"unknown detector", "detector: antipodal", "detector: graspnet",
       "grasps.detector: unknown detector 'graspnet'; use antipodal or multiview", "grasps:"},
      {"views for the sampler", "seed: 3}", "seed: 3, views: 2}",
       "grasps.views: applies to `detector: multiview` only", "grasps:"},
      {"negative friction", "seed: 3}", "seed: 3, friction: -0.2}",
       "grasps.friction: must be positive, got -0.2", "grasps:"},
      {"unknown object kind", "pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}",
       "pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}\n  kind: cup",
       "object.kind: unknown object kind 'cup'; use mug, connector or none", "kind: cup"},
      {"insertion axis on a mug", "pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}",
       "pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}\n  insertion_axis: [0, 0, -1]",
       "object.insertion_axis: applies to `kind: connector` only", "insertion_axis"},
      {"mug axis not unit", "pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}",
       "pose: {xyz: [0.0, -0.1, 0.0], rpy: [0.0, 0.0, 0.5]}\n  mug_frame: {base: [0, 0, 0], "
       "axis: [0, 0, 2], height: 0.1, body_radius: 0.04}",
       "object.mug_frame.axis: must be a unit vector, got length 2", "mug_frame"},
      {"count not a whole number", "count: 20", "count: 2.5",
       "grasps.count: expected a whole number in [1, 1000000], got 2.5", "grasps:"},
      {"scale on a primitive", "pose: {xyz: [0.0, 0.0, -0.02]}",
       "pose: {xyz: [0.0, 0.0, -0.02]}\n    scale: 2.0",
       "environment[0].scale: applies to meshes only", "scale: 2.0"},
      {"empty environment",
       "  - name: table\n    box: {size: [0.8, 0.8, 0.04]}\n    pose: {xyz: [0.0, 0.0, -0.02]}\n"
       "  - cylinder: {radius: 0.01, length: 0.3}\n    pose: {xyz: [0.25, 0.1, 0.15], quat_wxyz: "
       "[1.0, 0.0, 0.0, 0.0]}\n  - mesh: block.obj\n    scale: 1.0\n    pose: {xyz: [0.3, -0.2, "
       "0.05]}\n",
       "", "environment: has no value", "environment:"},
      {"empty list",
       "factors:\n    - linear: {axis: [1.0, 0.0, 0.0], range: [-0.03, 0.03], step: 0.01}\n"
       "    - rotation: {axis: [1.0, 0.0, 0.0], point: [0.25, 0.1, 0.28], range: [-0.4, 0.4], "
       "step: 0.1}",
       "factors: []", "placing_set.factors: expected a non-empty list of factors", "factors: []"},
  };
  for (const Malformed& c : cases)
    ExpectRefused(Replace(c.old_line, c.new_line), c.line_snippet, c.key_and_message, c.name);
}

TEST_F(SceneFile, MillimetreMeshesAskForAScale) {
  std::ofstream obj(dir_.File("big.obj"));
  const TriangleMesh box = BoxMesh({50, 50, 100});
  for (const auto& v : box.vertices) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : box.faces)
    obj << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  obj.close();
  const std::string text = Replace("mesh: block.obj", "mesh: big.obj");
  try {
    LoadScene(Write(text));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spans 100 m, too large for an environment part"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("set `scale: 0.01`"), std::string::npos) << e.what();
  }
}

TEST_F(SceneFile, InvalidYamlAndMissingFileAreOneSentence) {
  try {
    LoadScene(Write("object: [unclosed\n"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos) << e.what();
  }
  try {
    LoadScene(dir_.File("nope.yaml"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nope.yaml' does not exist"), std::string::npos);
  }
}

}  // namespace
}  // namespace placegrasp

namespace placegrasp {
namespace {

// A scene whose environment is a depth image of a floor 0.8 m below a camera looking down, with
// a box beside it, and whose object is a point cloud; malformed variants replace one line.
const char* const kSensedScene = R"(object:
  points: ball.npy
  pose: {xyz: [0.0, 0.0, 0.0]}
environment:
  - depth: floor.png
    depth_scale: 0.001
    intrinsics: {width: 40, height: 40, fx: 40, fy: 40, cx: 19.5, cy: 19.5}
    pose: {xyz: [0.0, 0.0, 1.0], rpy: [3.141592653589793, 0.0, 0.0]}
  - box: {size: [0.1, 0.1, 0.1]}
    pose: {xyz: [0.5, 0.0, 0.05]}
placing_set:
  poses: [{xyz: [0.0, 0.0, 0.3]}]
grasps: {detector: antipodal, count: 5}
sensing: {method: tsdf, voxel: 0.02, unobserved: occupied, region: {min: [-0.3, -0.3, -0.1], max: [0.3, 0.3, 0.4]}}
)";

class SensedSceneFile : public ::testing::Test {
 protected:
  void SetUp() override {
    // The floor at 0.8 m with a 10 cm step up in the middle (Poisson needs more than a plane).
    std::vector<float> floor(1600, 0.8f);
    for (int v = 10; v < 30; ++v) {
      for (int u = 10; u < 30; ++u) floor[v * 40 + u] = 0.7f;
    }
    WriteDepthPng(dir_.File("floor.png"), 40, 40, floor, 0.001);
    WriteDepthPng(dir_.File("small.png"), 20, 20, std::vector<float>(400, 0.8f), 0.001);
    std::vector<double> ball;  // 2,000 points on a 3 cm sphere with outward normals
    std::mt19937 rng(1);
    std::normal_distribution<double> gauss;
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d n = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      const Eigen::Vector3d p = Eigen::Vector3d(0, 0, 0.23) + 0.03 * n;
      ball.insert(ball.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
    }
    WriteNpy(dir_.File("ball.npy"), {2000, 6}, ball);
  }
  std::string Write(const std::string& text) {
    std::ofstream(dir_.File("scene.yaml")) << text;
    return dir_.File("scene.yaml");
  }
  static std::string Replace(const std::string& old_text, const std::string& new_text) {
    std::string text = kSensedScene;
    const size_t at = text.find(old_text);
    EXPECT_NE(at, std::string::npos) << old_text;
    return text.replace(at, old_text.size(), new_text);
  }
  test::TemporaryDirectory dir_;
};

TEST_F(SensedSceneFile, BuildsTheSensedEnvironmentAndObject) {
  const Scene scene = LoadScene(Write(kSensedScene));
  ASSERT_EQ(scene.environment.size(), 2u);  // the box, then the fused images
  const EnvironmentPart& sensed = scene.environment[1];
  EXPECT_EQ(sensed.shape, EnvironmentPart::Shape::kField);
  EXPECT_TRUE(sensed.sensed);
  ASSERT_TRUE(scene.environment_sensing.has_value());
  EXPECT_GT(scene.environment_sensing->occupied_voxels, 0u);
  // The step is seen at z = 0.3: above it free, below it occupied (behind the surface).
  EXPECT_GT(sensed.field->Distance(Eigen::Vector3d(0, 0, 0.38)), 0.05);
  EXPECT_LT(sensed.field->Distance(Eigen::Vector3d(0, 0, 0.1)), 0);
  EXPECT_TRUE(scene.object.sensed);
  EXPECT_FALSE(scene.object.mesh_O.faces.empty());
  EXPECT_NEAR(scene.object.mesh_O.Bounds().sizes().x(), 0.06, 0.006);
  EXPECT_THROW(SceneToYaml(scene), std::invalid_argument);
}

TEST_F(SensedSceneFile, PoissonTurnsTheImagesIntoAMesh) {
  const Scene scene = LoadScene(Write(Replace("method: tsdf", "method: poisson")));
  EXPECT_EQ(scene.environment[1].shape, EnvironmentPart::Shape::kMesh);
  EXPECT_GT(scene.environment_sensing->poisson.used_points, 10u);
}

TEST_F(SensedSceneFile, EveryMalformedSensorEntryGetsOneSentence) {
  WriteNpy(dir_.File("nan.npy"), {1, 3}, {0, std::numeric_limits<double>::quiet_NaN(), 0});
  const std::pair<std::pair<std::string, std::string>, std::string> cases[] = {
      {{"    intrinsics: {width: 40, height: 40, fx: 40, fy: 40, cx: 19.5, cy: 19.5}\n", ""},
       "environment[0].intrinsics: missing; this key is required"},
      {{"depth: floor.png", "depth: small.png"},
       "environment[0].intrinsics: says 40 x 40 pixels but the image"},
      {{"    depth_scale: 0.001\n", ""}, "holds 16-bit sensor units; give depth_scale"},
      {{"fx: 40, fy", "fx: -40, fy"}, "environment[0].intrinsics.fx: must be positive"},
      {{"points: ball.npy", "points: nan.npy"}, "has a non-finite point (index 0)"},
      {{"unobserved: occupied", "unobserved: maybe"},
       "sensing.unobserved: must be occupied (conservative) or free, got 'maybe'"},
      {{"method: tsdf", "method: voxblox"},
       "sensing.method: unknown sensing method 'voxblox'; use tsdf or poisson"},
      {{"min: [-0.3, -0.3, -0.1]", "min: [0.3, -0.3, -0.1]"},
       "sensing.region: needs min < max on every axis"},
      {{"voxel: 0.02", "voxel: 0.0001"}, "more than the 2048 MB cap; use sensing.voxel"},
      {{"  - depth: floor.png", "  - points: ball.npy\n    depth: floor.png"},
       "environment[0]: give either points or depth, not both"},
      {{"sensing: {method: tsdf,", "sensing: {colour: red, method: tsdf,"},
       "sensing.colour: unknown key; expected one of"},
  };
  for (const auto& [edit, sentence] : cases) {
    const std::string path = Write(Replace(edit.first, edit.second));
    try {
      LoadScene(path);
      ADD_FAILURE() << sentence << ": accepted";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(sentence), std::string::npos) << message;
      EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

TEST_F(SensedSceneFile, ObjectViewsNeedMasksAndPointsNeedPoisson) {
  const std::string views =
      "  views:\n    - depth: floor.png\n      depth_scale: 0.001\n      intrinsics: {width: 40, "
      "height: 40, fx: 40, fy: 40, cx: 19.5, cy: 19.5}\n      pose: {xyz: [0.0, 0.0, 1.0]}\n";
  try {
    LoadScene(Write(Replace("  points: ball.npy\n", views)));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("object.views[0].mask: missing; this key is required"),
              std::string::npos)
        << e.what();
  }
  try {
    LoadScene(
        Write(Replace("  - depth: floor.png\n    depth_scale: 0.001\n    intrinsics: {width: "
                      "40, height: 40, fx: 40, fy: 40, cx: 19.5, cy: 19.5}\n    pose: "
                      "{xyz: [0.0, 0.0, 1.0], rpy: [3.141592653589793, 0.0, 0.0]}\n",
                      "  - points: ball.npy\n")));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("have no viewpoint, so TSDF fusion cannot use them"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace placegrasp
