"""The malformed-input matrix (README "Guarantees"): scene files, meshes, grasp files, command-line
arguments and resource limits, each refused with its exact one-sentence error on stderr, an exit
code in 1..127, and no output file or temporary left behind."""
import json
import os
import subprocess

import numpy as np
import pytest

BASE = """object:
  procedural: {type: mug}
  pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
environment:
  - {name: table, box: {size: [0.6, 0.6, 0.04]}, pose: {xyz: [0, 0, -0.02], rpy: [0, 0, 0]}}
  - {name: post, cylinder: {radius: 0.01, length: 0.3}, pose: {xyz: [0.25, 0, 0.15], rpy: [0, 0, 0]}}
placing_set:
  nominal: {xyz: [0.2, 0, 0.25], rpy: [0, 0, 0]}
  factors:
    - linear: {axis: [1, 0, 0], range: [-0.02, 0.02], step: 0.01}
    - rotation: {axis: [0, 0, 1], point: [0.2, 0, 0.25], range: [-0.5, 0.5], step: 0.25}
gripper: {preset: generic}
d_safe: 0.005
grasps: {detector: antipodal, count: 20, seed: 1}
sdf: {voxel: 0.004}
"""
TETRA = "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\n"
CLOSED = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
TETRA_PLY_HEADER = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                    "end_header\n")
I = np.eye(4)
I[:3, 3] = [0.1, 0, 0.2]
ROW17 = np.concatenate([[0.8, 0.04, 0.02, 0.02], np.eye(3).ravel(), [0.1, 0, 0.2], [-1]])


def scene(replacements=None, append=""):
    text = BASE
    for old, new in (replacements or {}).items():
        assert old in text, old
        text = text.replace(old, new)
    return text + append


def with_object_mesh(name):
    return scene({"  procedural: {type: mug}\n": f"  mesh: {name}\n"})


# A box-only parallel gripper as a URDF: two 8 mm fingers on prismatic joints of range
# [0, UPPER], the second mimicking the first; PALM is the palm's geometry.
JAWS_URDF = """<robot name="jaws">
<link name="palm"><collision><origin xyz="0 0 -0.02"/><geometry>PALM</geometry></collision></link>
<link name="left"><collision><origin xyz="0 0.004 0.02"/><geometry><box size="0.01 0.008 0.04"/></geometry></collision></link>
<link name="right"><collision><origin xyz="0 -0.004 0.02"/><geometry><box size="0.01 0.008 0.04"/></geometry></collision></link>
<joint name="j1" type="prismatic"><parent link="palm"/><child link="left"/><axis xyz="0 1 0"/><limit lower="0" upper="UPPER" effort="1" velocity="1"/></joint>
<joint name="j2" type="prismatic"><parent link="palm"/><child link="right"/><axis xyz="0 -1 0"/><limit lower="0" upper="UPPER" effort="1" velocity="1"/><MIMIC/></joint>
</robot>
"""


def jaws_urdf(palm='<box size="0.03 0.12 0.04"/>', upper="0.04", mimic='mimic joint="j1"'):
    return JAWS_URDF.replace("PALM", palm).replace("UPPER", upper).replace("MIMIC", mimic)


def with_urdf_gripper(extra=""):
    return scene({"gripper: {preset: generic}": "gripper:\n  urdf: g.urdf\n"
                  "  tcp: {link: palm, pose: {xyz: [0, 0, 0.02]}}\n"
                  "  fingers: [{link: left, pad: [0, 0, 0.02]}, {link: right, pad: [0, 0, 0.02]}]"
                  + extra})


def with_grasps_file(name):
    return scene({"grasps: {detector: antipodal, count: 20, seed: 1}": f"grasps: {{file: {name}}}"})


def grasps_json(width=0.04, quality=0.5, pose=I):
    return json.dumps({"frame": "world", "grasps": [
        {"pose": {"matrix": pose.tolist()}, "width": width, "quality": quality}]})


def skewed():
    m = I.copy()
    m[0, 0] = 1.3
    return m


def npy_with_nan():
    rows = np.stack([ROW17, ROW17])
    rows[1, 12] = np.nan
    return rows


# (name, files {name: text | bytes | array}, arguments, the sentence after "placegrasp: error: ")
CASES = [
    # Scene files.
    ("scene: not YAML", {"s.yaml": "object: [unclosed\n"}, ["filter", "s.yaml"],
     "s.yaml:2: not valid YAML: end of sequence flow not found"),
    ("scene: a tab in an indent", {"s.yaml": "object:\n\tprocedural: {type: mug}\n"}, ["filter", "s.yaml"],
     "s.yaml:2: not valid YAML: illegal map value (the line is indented with a tab, which YAML "
     "does not allow: indent with spaces)"),
    ("scene: rpy in degrees", {"s.yaml": scene({"pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}":
                                                "pose: {xyz: [0, 0, 0], rpy: [0, 0, 90]}"})},
     ["filter", "s.yaml"],
     "s.yaml:3: object.pose.rpy: has an angle of 90 rad, more than a full turn; give rpy in radians "
     "(degrees × π/180)"),
    ("scene: d_safe in millimetres", {"s.yaml": scene({"d_safe: 0.005": "d_safe: 5"})},
     ["filter", "s.yaml"],
     "s.yaml:13: d_safe: is 5 m, more than the 1 m any gripper clearance needs; d_safe is in metres "
     "(5 mm is 0.005)"),
    ("scene: unknown key", {"s.yaml": scene(append="colour: red\n")}, ["filter", "s.yaml"],
     "s.yaml:16: colour: unknown key; expected one of d_safe, environment, grasps, gripper, "
     "motion, object, object_clearance, placing_set, sdf, sensing, task"),
    ("scene: an experiment config given to filter",
     {"e.yaml": "experiment: paper_trials\ntasks: []\n"}, ["filter", "e.yaml"],
     "e.yaml:1: experiment: this is an experiment config, not a scene; run it with "
     "`placegrasp experiment e.yaml --out DIR`"),
    ("experiment: a scene file given to experiment", {"s.yaml": scene()}, ["experiment", "s.yaml"],
     "s.yaml:1: experiment: missing; this is a scene file, not an experiment config; run it with "
     "`placegrasp filter s.yaml --out FILE`"),
    ("scene: object_clearance excepts a part that is not there",
     {"s.yaml": scene(append="object_clearance: {except: peg}\n")}, ["filter", "s.yaml"],
     "s.yaml:16: object_clearance.except: no environment part is named 'peg'; the parts are: "
     "table, post"),
    ("filter: negative --object-margin", {"s.yaml": scene()},
     ["filter", "s.yaml", "--object-margin", "-0.002"],
     "--object-margin must be a non-negative length in metres, got -0.002"),
    ("scene: NaN d_safe", {"s.yaml": scene({"d_safe: 0.005": "d_safe: .nan"})}, ["filter", "s.yaml"],
     "s.yaml:13: d_safe: must be a finite number, got .nan"),
    ("scene: negative d_safe", {"s.yaml": scene({"d_safe: 0.005": "d_safe: -0.01"})},
     ["filter", "s.yaml"], "s.yaml:13: d_safe: must be a non-negative length in metres, got -0.01"),
    ("scene: non-orthonormal rotation",
     {"s.yaml": scene({"pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}":
                       "pose: {matrix: [[0.7, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}"})},
     ["filter", "s.yaml"], "s.yaml:3: object.pose: has a rotation that is not orthonormal (error 0.51 > 1e-06); give an exact rotation, it is not repaired"),
    ("scene: quaternion not of unit length",
     {"s.yaml": scene({"pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}":
                       "pose: {xyz: [0, 0, 0], quat_wxyz: [1, 1, 0, 0]}"})},
     ["filter", "s.yaml"], "s.yaml:3: object.pose.quat_wxyz: has norm 1.41421356, not 1; give a unit quaternion, it is not normalised"),
    ("scene: NaN position", {"s.yaml": scene({"pose: {xyz: [0, 0, 0], rpy": "pose: {xyz: [.nan, 0, 0], rpy"})},
     ["filter", "s.yaml"], "s.yaml:3: object.pose.xyz[0]: must be a finite number, got .nan"),
    ("scene: two parts of one name", {"s.yaml": scene({"name: post": "name: table"})},
     ["filter", "s.yaml"],
     "s.yaml:6: environment[1].name: 'table' names an earlier part too; give each part its own name"),
    ("scene: a second YAML document", {"s.yaml": scene(append="---\nd_safe: 0.01\n")},
     ["filter", "s.yaml"], "s.yaml: holds 2 YAML documents (separated by `---`); a scene file holds one"),
    ("scene: a position in millimetres",
     {"s.yaml": scene({"pose: {xyz: [0, 0, 0], rpy": "pose: {xyz: [0, 0, 2000], rpy"})},
     ["filter", "s.yaml"], "s.yaml:3: object.pose.xyz: lies 2000 m from the origin, beyond the 1000 m any robot scene spans; give positions in metres"),
    ("scene: reversed range", {"s.yaml": scene({"range: [-0.02, 0.02]": "range: [0.02, -0.02]"})},
     ["filter", "s.yaml"],
     "s.yaml:10: placing_set.factors[0].linear.range: is reversed; give [lower, upper] with "
     "lower < upper"),
    ("scene: empty range", {"s.yaml": scene({"range: [-0.02, 0.02]": "range: [0.02, 0.02]"})},
     ["filter", "s.yaml"], "s.yaml:10: placing_set.factors[0].linear.range: is empty; give [lower, upper] with lower < upper"),
    ("scene: zero step", {"s.yaml": scene({"step: 0.01": "step: 0"})}, ["filter", "s.yaml"],
     "s.yaml:10: placing_set.factors[0].linear.step: must be positive, got 0"),
    ("scene: axis not of unit length", {"s.yaml": scene({"axis: [1, 0, 0]": "axis: [1, 1, 0]"})},
     ["filter", "s.yaml"], "s.yaml:10: placing_set.factors[0].linear.axis: must be a unit vector, got norm 1.41421; normalise it"),
    ("scene: no object", {"s.yaml": BASE[BASE.index("environment:"):]}, ["filter", "s.yaml"],
     "s.yaml:1: object: missing; this key is required"),
    ("scene: missing mesh file", {"s.yaml": with_object_mesh("nowhere.obj")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: file 'nowhere.obj' does not exist"),
    # Meshes.
    ("mesh: empty file", {"m.obj": "", "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: mesh file 'm.obj' could not be read: OBJ-file is too small."),
    ("mesh: degenerate", {"m.obj": "v 0 0 0\nv 0.05 0 0\nv 0.1 0 0\nf 1 2 3\nf 1 3 2\n",
                          "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: mesh 'm.obj' has only degenerate (zero-area) triangles"),
    ("mesh: NaN vertices", {"m.obj": TETRA.replace("v 0.05 0 0", "v nan 0 0") + CLOSED,
                            "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: mesh 'm.obj' has NaN or infinite vertex coordinates; fix the file"),
    ("mesh: not watertight", {"m.obj": TETRA + "f 1 3 2\nf 1 2 4\nf 1 4 3\n",
                              "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"], "the object mesh 'm.obj' is not closed (3 boundary edges), so grasp contacts are undefined; close its holes, or give grasps from a file"),
    # Grippers from URDF.
    ("gripper: URDF mesh missing",
     {"g.urdf": jaws_urdf(palm='<mesh filename="meshes/palm.stl"/>'), "s.yaml": with_urdf_gripper()},
     ["filter", "s.yaml"], "s.yaml:13: gripper.urdf: gripper URDF g.urdf: link 'palm' collision 0: mesh "
     "'meshes/palm.stl' is not a file (looked for meshes/palm.stl)"),
    ("gripper: URDF mimic names no joint",
     {"g.urdf": jaws_urdf(mimic='mimic joint="j9"'), "s.yaml": with_urdf_gripper()},
     ["filter", "s.yaml"], "s.yaml:13: gripper.urdf: gripper URDF g.urdf: joint 'j2' mimics 'j9', which is not a "
     "joint of this URDF"),
    ("gripper: URDF limits cannot reach max_opening",
     {"g.urdf": jaws_urdf(upper="0.02"), "s.yaml": with_urdf_gripper("\n  max_opening: 0.08")},
     ["filter", "s.yaml"], "s.yaml:16: gripper.max_opening: gripper URDF g.urdf: the limits [0, 0.02] of joint "
     "'j1' open the pads at most 0.04 m apart, less than max_opening 0.08 m"),
    ("gripper: URDF without a tcp", {"g.urdf": jaws_urdf(), "s.yaml": scene(
        {"gripper: {preset: generic}": "gripper: {urdf: g.urdf}"})}, ["filter", "s.yaml"],
     "s.yaml:12: gripper.tcp: missing; this key is required"),
    ("filter: --gripper file with a preset key",
     {"s.yaml": scene(), "g.yaml": "gripper: {urdf: g.urdf, preset: generic}\n", "g.urdf": jaws_urdf()},
     ["filter", "s.yaml", "--gripper", "g.yaml"], "g.yaml:1: gripper.preset: unknown key; expected one of fingers, max_opening, packages, "
     "tcp, urdf"),
    # Non-manifold edges alone are accepted (scans have a few: the YCB mug has 3; README
    # "Guarantees"); with holes too, the mesh is refused for having no inside.
    ("mesh: non-manifold with holes",
     {"m.obj": TETRA + "v 0.05 0.05 0.05\n" + CLOSED + "f 2 3 5\nf 2 5 4\n",
      "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"],
     "the object mesh 'm.obj' is not closed (2 boundary edges), so grasp contacts are undefined; "
     "close its holes, or give grasps from a file"),
    ("mesh: faces pointing inward", {"m.obj": TETRA + "f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n",
                                     "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: mesh 'm.obj' is closed but its faces point inward (volume -2.08333e-05 m^3); flip its face orientation in the file"),
    ("mesh: millimetres", {"m.obj": TETRA.replace("0.05", "50") + CLOSED,
                           "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: mesh 'm.obj' spans 50 m, too large for a graspable object; it is "
     "probably not in metres: set `scale: 0.001` (e.g. 0.001 for millimetres, 0.01 for "
     "centimetres)"),
    ("mesh: huge", {"m.obj": TETRA.replace("0.05", "500") + CLOSED,
                    "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: mesh 'm.obj' spans 500 m, too large for a graspable object; it is "
     "probably not in metres: set `scale: 0.0001` (e.g. 0.001 for millimetres, 0.01 for "
     "centimetres)"),
    ("mesh: not a mesh", {"m.stl": b"\x00\x01garbage\xff" * 10, "s.yaml": with_object_mesh("m.stl")},
     ["filter", "s.yaml"], "s.yaml:2: object.mesh: mesh file 'm.stl' is a binary STL of 100 bytes, but the 1634140416 "
     "triangles its header declares take 81707020884; the file looks truncated or is not an STL: "
     "export the mesh again"),
    ("mesh: a flipped face", {"m.obj": TETRA + CLOSED.replace("f 2 3 4", "f 2 4 3"),
                              "s.yaml": with_object_mesh("m.obj")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: mesh 'm.obj' has 3 edges whose two faces are oriented against each "
     "other (flipped faces), so signed distances near them have the wrong sign; orient its faces "
     "consistently in the file"),
    ("mesh: a PLY short of the faces its header declares",
     {"m.ply": TETRA_PLY_HEADER + TETRA.replace("v ", "") + "3 0 2 1\n3 0 1 3\n3 0 3 2\n",
      "s.yaml": with_object_mesh("m.ply")}, ["filter", "s.yaml"],
     "s.yaml:2: object.mesh: mesh file 'm.ply' ends after 3 of the 4 'face' entries its PLY "
     "header declares; the file looks truncated or hand-edited: export the mesh again"),
    ("mesh: an ASCII STL cut before its end", {"m.stl": "solid m\nfacet normal 0 0 1\n outer loop\n"},
     ["inspect", "m.stl"], "mesh file 'm.stl' is an ASCII STL without its closing 'endsolid' "
     "line; the file looks truncated or hand-edited: export the mesh again"),
    ("mesh: an ASCII STL that starts with SOLID",
     {"m.stl": "SOLID m\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"
               " endloop\nendfacet\nendsolid m\n"},
     ["inspect", "m.stl"], "mesh file 'm.stl' starts with 'SOLID', and assimp reads an ASCII STL only "
     "when its first line starts with lower-case 'solid'; write 'solid' there or export the mesh again"),
    ("mesh: inspect a missing file", {}, ["inspect", "nowhere.ply"], "mesh file 'nowhere.ply' does not exist or is not a file"),
    # Grasp files.
    ("grasps: .npy of the wrong shape", {"g.npy": np.zeros((3, 5)), "s.yaml": with_grasps_file("g.npy")},
     ["filter", "s.yaml"],
     "g.npy: a grasps .npy is N x 17 (graspnetAPI) or N x 18 (Contact-GraspNet), this one is (3, 5)"),
    ("grasps: a file with no grasps", {"g.json": '{"frame": "world", "grasps": []}',
                                        "s.yaml": with_grasps_file("g.json")}, ["filter", "s.yaml"],
     "grasps file 'g.json' holds no grasps; give a file with at least one grasp, or drop "
     "grasps.file to propose grasps with a detector"),
    ("grasps: a .npy with no rows", {"g.npy": np.zeros((0, 17)), "s.yaml": with_grasps_file("g.npy")},
     ["filter", "s.yaml"],
     "grasps file 'g.npy' holds no grasps; give a file with at least one grasp, or drop "
     "grasps.file to propose grasps with a detector"),
    ("grasps: one-dimensional .npy", {"g.npy": np.zeros(17), "s.yaml": with_grasps_file("g.npy")},
     ["filter", "s.yaml"],
     "g.npy: a grasps .npy is N x 17 (graspnetAPI) or N x 18 (Contact-GraspNet), this one is (17)"),
    ("grasps: NaN in a .npy", {"g.npy": npy_with_nan(), "s.yaml": with_grasps_file("g.npy")},
     ["filter", "s.yaml"], "g.npy: row 1: not finite"),
    ("grasps: non-orthonormal rotation", {"g.json": grasps_json(pose=skewed()),
                                          "s.yaml": with_grasps_file("g.json")}, ["filter", "s.yaml"],
     "g.json:1: grasps[0].pose: has a rotation that is not orthonormal (error 0.69 > 1e-06); give an exact rotation, it is not repaired"),
    ("grasps: width outside the opening", {"g.json": grasps_json(width=0.5),
                                           "s.yaml": with_grasps_file("g.json")}, ["filter", "s.yaml"],
     "g.json:1: grasps[0].width: is 0.5 m, outside the gripper's opening [0, 0.08]"),
    ("grasps: quality above 1", {"g.json": grasps_json(quality=1.5),
                                 "s.yaml": with_grasps_file("g.json")}, ["filter", "s.yaml"],
     "g.json:1: grasps[0].quality: is 1.5, outside [0, 1]; rescale the scores before importing"),
    ("grasps: no grasps list", {"g.json": '{"frame": "world"}', "s.yaml": with_grasps_file("g.json")},
     ["filter", "s.yaml"], "g.json:1: grasps: missing; this key is required"),
    ("grasps: not JSON", {"g.json": '{"grasps": [', "s.yaml": with_grasps_file("g.json")},
     ["filter", "s.yaml"], "g.json:1: not valid JSON: end of sequence flow not found"),
    # Command-line arguments.
    ("cli: unknown method", {"s.yaml": scene()}, ["filter", "s.yaml", "--method", "simplex"],
     "--method 'simplex' is unknown; the methods are: discrete, bnb, ipopt, nlopt-slsqp, nlopt-mma, "
     "nlopt-ccsaq, nlopt-cobyla, nlopt-auglag, nlopt-direct, ceres, hybrid"),
    ("cli: negative d_safe", {"s.yaml": scene()}, ["filter", "s.yaml", "--d-safe", "-0.01"],
     "--d-safe must be a non-negative length in metres, got -0.01"),
    ("cli: zero linear step", {"s.yaml": scene()}, ["filter", "s.yaml", "--step-linear", "0"],
     "--step-linear must be positive, got 0"),
    ("cli: zero angle step", {"s.yaml": scene()}, ["filter", "s.yaml", "--step-angle", "0"], "--step-angle must be positive, got 0"),
    ("cli: unknown mode", {"s.yaml": scene()}, ["filter", "s.yaml", "--mode", "exact"],
     "--mode 'exact' is unknown; use conservative or nominal"),
    ("cli: zero solver time", {"s.yaml": scene()},
     ["filter", "s.yaml", "--method", "hybrid", "--max-seconds", "0"], "--max-seconds must be positive, got 0"),
    ("cli: a view of a file that is no result", {"r.json": '{"grasps": []}'}, ["view", "r.json"],
     "result file 'r.json': the result has no 'scene'; give a result file written by placegrasp "
     "filter or demo"),
    ("cli: a view of a result whose method is a number",
     {"r.json": '{"scene": "s.yaml", "method": 3, "mode": "nominal", "d_safe": 0.005, '
                '"selected": null, "placing_set": {"steps": [0.01, 0.25]}, "grasps": []}',
      "s.yaml": scene()}, ["view", "r.json"],
     "result file 'r.json' has a value of the wrong type ([json.exception.type_error.302] type "
     "must be string, but is number); give a result file written by placegrasp filter or demo"),
    ("cli: d_safe in millimetres", {"s.yaml": scene()}, ["filter", "s.yaml", "--d-safe", "5"],
     "--d-safe is 5 m, more than the 1 m any gripper clearance needs; d_safe is in metres (5 mm "
     "is 0.005)"),
    ("cli: a continuous-solver flag with the discrete search", {"s.yaml": scene()},
     ["filter", "s.yaml", "--max-seconds", "1"], "--max-seconds applies to the continuous methods only"),
    ("cli: --starts with a method other than hybrid", {"s.yaml": scene()},
     ["compare", "s.yaml", "--methods", "discrete,ipopt", "--starts", "5"],
     "--starts applies to the hybrid method only"),
    ("cli: a mesh-input flag with a scene", {"s.yaml": scene()}, ["grasps", "s.yaml", "--scale", "0.001"],
     "--scale applies to a mesh input only; a scene sets object.scale"),
    ("cli: a view of a result whose selected grasp is a number",
     {"r.json": '{"scene": "s.yaml", "method": "discrete", "mode": "nominal", "d_safe": 0.005, '
                '"selected": 9999, "placing_set": {"steps": [0.01, 0.25]}, "grasps": []}',
      "s.yaml": scene()}, ["view", "r.json"],
     "result file 'r.json': the result's 'selected' must be null or a grasp"),
    ("sense: a negative seed", {"s.yaml": scene()}, ["sense", "s.yaml", "--seed", "-1"],
     "--seed must be ≥ 0, got -1"),
    ("sense: a Poisson solver with TSDF fusion", {"s.yaml": scene()},
     ["sense", "s.yaml", "--solver", "iterative"], "--solver applies to --method poisson only"),
    ("sense: a voxel the written scene could not fuse", {}, ["sense", "mug-hanging", "--voxel", "1e-6"],
     "the TSDF volume at voxel 1e-06 m over sensing.region needs 1.28796e+12 MB, more than the "
     "2048 MB cap; use sensing.voxel 0.0009 or larger, or a smaller region"),
    # Physics trials.
    ("trial: a scene without task", {"s.yaml": scene(), "r.json": '{"grasps": [], "selected": null}'},
     ["trial", "s.yaml", "--result", "r.json"],
     "s.yaml states no task, so a trial has nothing to judge; add `task: {type: hanging, support: "
     "PART}`, `{type: placing, region: {size, pose}}` or `{type: insertion, entry, axis, depth, "
     "tolerance}` (README \"Scene file\")"),
    ("trial: unknown task", {"s.yaml": scene(append="task: {type: stacking}\n"), "r.json": "{}"},
     ["trial", "s.yaml", "--result", "r.json"],
     "s.yaml:16: task.type: unknown task 'stacking'; use hanging, placing or insertion"),
    ("trial: hanging without support", {"s.yaml": scene(append="task: {type: hanging}\n"),
                                        "r.json": "{}"},
     ["trial", "s.yaml", "--result", "r.json"], "s.yaml:16: task.support: missing; this key is required"),
    ("trial: a key of another task", {"s.yaml": scene(append="task: {type: placing, support: post}\n"),
                                      "r.json": "{}"},
     ["trial", "s.yaml", "--result", "r.json"], "s.yaml:16: task.support: applies to `type: hanging` only"),
    ("trial: a result that selected nothing",
     {"s.yaml": scene(append="task: {type: hanging, support: post}\n"),
      "r.json": '{"grasps": [], "selected": null}'}, ["trial", "s.yaml", "--result", "r.json"],
     "the result selected no grasp (none is feasible); name one with --grasp ID"),
    ("trial: one grasp and all", {"s.yaml": scene(), "r.json": "{}"},
     ["trial", "s.yaml", "--result", "r.json", "--grasp", "3", "--all"],
     "--grasp and --all exclude each other; give one"),
    # Resource limits.
    ("limit: SDF grid memory", {"s.yaml": scene({"sdf: {voxel: 0.004}": "sdf: {voxel: 0.0001}"})},
     ["filter", "s.yaml"], "the SDF grid at voxel 0.0001 m over a region of 0.486659 x 0.357778 x 0.352277 m needs 245589 MB, more than the 2048 MB cap; use `sdf: {voxel: 0.0005}` or larger, or raise the cap (sdf.max_memory_mb)"),
    ("limit: placements", {"s.yaml": scene()}, ["filter", "s.yaml", "--step-linear", "1e-9"], "a placing-set step of 1e-09 over a range of 0.04 gives 40000001 samples, more than the cap of 1000000 placements; use a larger step"),
    ("limit: grasps x placements of a full map",
     {"s.yaml": scene({"count: 20": "count: 200"})},
     ["filter", "s.yaml", "--all-placements", "--step-linear", "4e-5", "--step-angle", "0.0017"],
     "--all-placements would check 200 grasps x 590590 placements = 118118000 gripper poses, more than the cap of 100000000; use larger steps or fewer grasps, or stop at the first feasible placement"),
    # Output paths, refused before the work.
    ("output: an output replaces the input", {"s.yaml": scene()},
     ["filter", "s.yaml", "--export-ply", "s.yaml"],
     "output 's.yaml' is the input 's.yaml'; writing it would replace the input, so name another file"),
    ("output: two outputs at one path", {"s.yaml": scene()},
     ["filter", "s.yaml", "--export-ply", "./out.json"],
     "'./out.json' is named for two outputs; give each output its own file"),
    ("output: a folder as the output file", {"s.yaml": scene()},
     ["filter", "s.yaml", "--export-ply", "."],
     "output '.' exists and is not a regular file (a folder or a device); name a file to write"),
    ("output: a missing folder", {"s.yaml": scene()},
     ["filter", "s.yaml", "--export-ply", "nowhere/s.ply"],
     "cannot write 'nowhere/s.ply': its folder 'nowhere' does not exist; create it or name another"),
    ("output: a file as the output folder", {"out.json": "x"}, ["demo"],
     "--out 'out.json' exists and is not a folder; name a folder (it is created when missing)"),
    ("cli: a method named twice", {"s.yaml": scene()},
     ["compare", "s.yaml", "--methods", "discrete,discrete"],
     "--methods names 'discrete' twice; name each method once"),
    ("cli: a negative grasp id", {"s.yaml": scene()},
     ["trial", "s.yaml", "--result", "r.json", "--grasp", "-1"],
     "--grasp must be a grasp id (0 or more)"),
    ("cli: an unknown flag", {"s.yaml": scene()}, ["filter", "s.yaml", "--frobnicate"],
     "The following argument was not expected: --frobnicate; run with --help for the options"),
]


def write(folder, files):
    for name, content in files.items():
        path = os.path.join(folder, name)
        if isinstance(content, np.ndarray):
            np.save(path, content)
        elif isinstance(content, bytes):
            open(path, "wb").write(content)
        else:
            open(path, "w").write(content)


@pytest.mark.parametrize("name, files, arguments, sentence", CASES, ids=[c[0] for c in CASES])
def test_refused_with_one_sentence_and_no_output(tmp_path, name, files, arguments, sentence):
    cli = os.environ.get("PLACEGRASP_CLI")
    if not cli:
        pytest.skip("PLACEGRASP_CLI is not set (run these tests through ctest / make test)")
    write(tmp_path, files)
    before = set(os.listdir(tmp_path))
    out = "out.html" if arguments[0] == "view" else "out.json"
    outputs = [] if arguments[0] == "inspect" else ["--out", out]
    run = subprocess.run([cli, *arguments, *outputs, "--quiet"] if arguments[0] == "filter"
                         else [cli, *arguments, *outputs], cwd=tmp_path, capture_output=True,
                         text=True, timeout=300)
    assert 0 < run.returncode < 128, run.stderr
    assert run.stderr == f"placegrasp: error: {sentence}\n"
    assert set(os.listdir(tmp_path)) == before  # no output, no temporary


def test_the_matrix_has_at_least_thirty_cases():
    assert len(CASES) >= 30
