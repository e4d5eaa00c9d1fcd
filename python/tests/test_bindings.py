"""The Python bindings against the C++ library and the command line: same decisions, same
error sentences, arrays of the documented shapes, and the geometry the filter promises."""
import inspect
import json
import os

import numpy as np
import pytest

import placegrasp


def public_callables():
    for name, value in vars(placegrasp).items():
        if name.startswith("_"):
            continue
        if inspect.isclass(value):
            yield name, value
            for member, attribute in vars(value).items():
                if not member.startswith("_"):
                    yield f"{name}.{member}", attribute
        elif callable(value):
            yield name, value


def test_every_function_and_property_has_a_docstring():
    missing = []
    for name, value in public_callables():
        doc = (getattr(value, "__doc__", None) or "").strip()
        if callable(value) and not isinstance(value, type):
            doc = "\n".join(doc.splitlines()[1:]).strip()  # pybind11 puts the signature first
        if not doc:
            missing.append(name)
    # Plain data members of SolverOptions mirror the C++ struct's fields.
    missing = [m for m in missing if not m.startswith("SolverOptions.")]
    assert missing == []


def write_box_scene(folder, d_safe=0.005):
    """A scene with one box (0.4 x 0.3 x 0.2 m centred at (0.5, 0, 0.1)) and a mug."""
    path = os.path.join(folder, "box.yaml")
    with open(path, "w") as f:
        f.write(f"""object:
  procedural: {{type: mug}}
  pose: {{xyz: [0, 0, 0], rpy: [0, 0, 0]}}
environment:
  - box: {{size: [0.4, 0.3, 0.2]}}
    pose: {{xyz: [0.5, 0, 0.1], rpy: [0, 0, 0]}}
placing_set:
  nominal: {{xyz: [0.5, 0, 0.35], rpy: [0, 0, 0]}}
  factors:
    - rotation: {{axis: [0, 0, 1], point: [0.5, 0, 0.35], range: [0, 6.0], step: 0.5}}
gripper: {{preset: generic}}
d_safe: {d_safe}
grasps: {{detector: antipodal, count: 30, seed: 3}}
""")
    return path


def box_distance(points, centre, half):
    q = np.abs(points - centre) - half
    outside = np.linalg.norm(np.maximum(q, 0), axis=1)
    inside = np.minimum(np.max(q, axis=1), 0)
    return outside + inside


def test_environment_field_is_the_exact_box_distance_with_unit_gradients(tmp_path):
    scene = placegrasp.Scene.load(write_box_scene(str(tmp_path)))
    field = placegrasp.environment_field(scene)
    rng = np.random.default_rng(1)
    points = rng.uniform([0.1, -0.4, -0.2], [0.9, 0.4, 0.5], size=(2000, 3))
    d, g = field.distance_and_gradient(points)
    assert d.shape == (2000,) and g.shape == (2000, 3)
    expected = box_distance(points, np.array([0.5, 0, 0.1]), np.array([0.2, 0.15, 0.1]))
    np.testing.assert_allclose(d, expected, atol=1e-9)
    np.testing.assert_allclose(field.distance(points), d)
    np.testing.assert_allclose(np.linalg.norm(g, axis=1), 1.0, atol=1e-6)
    # The gradient is the derivative of the distance (central differences, away from edges).
    h = 1e-6
    for k in range(3):
        step = np.zeros(3)
        step[k] = h
        numeric = (field.distance(points + step) - field.distance(points - step)) / (2 * h)
        smooth = np.abs(numeric - g[:, k]) < 1e-4
        assert smooth.mean() > 0.99
    np.testing.assert_allclose(field.bounds(), [[0.3, -0.15, 0.0], [0.7, 0.15, 0.2]], atol=1e-12)


def test_points_must_be_finite_n_by_3(demo_scene):
    field = placegrasp.environment_field(demo_scene)
    with pytest.raises(ValueError, match=r"points must be an N x 3 array, got shape \(5, 2\)"):
        field.distance(np.zeros((5, 2)))
    with pytest.raises(ValueError, match="points row 1 is not finite"):
        field.distance(np.array([[0, 0, 0], [np.nan, 0, 0]]))


def test_placements_sample_the_set_in_documented_order(tmp_path):
    scene = placegrasp.Scene.load(write_box_scene(str(tmp_path)))
    sampled = placegrasp.placements(scene)
    poses, theta = sampled["poses"], sampled["theta"]
    assert poses.shape == (len(theta), 4, 4) and theta.shape[1] == 1
    np.testing.assert_allclose(theta[:, 0], np.arange(len(theta)) * 0.5, atol=1e-9)
    for pose, angle in zip(poses, theta[:, 0]):
        np.testing.assert_allclose(pose[:3, 3], [0.5, 0, 0.35], atol=1e-12)
        np.testing.assert_allclose(pose[:2, 0], [np.cos(angle), np.sin(angle)], atol=1e-9)
        np.testing.assert_allclose(pose[:3, :3] @ pose[:3, :3].T, np.eye(3), atol=1e-9)
    finer = placegrasp.placements(scene, [0.25])
    assert len(finer["poses"]) > len(poses)
    with pytest.raises(ValueError):
        placegrasp.placements(scene, [0.1, 0.2])  # one step per factor


def test_filter_decisions_obey_the_method(demo_scene, demo_run):
    run = demo_run
    n = len(run)
    assert n == 200 and run.feasible.shape == (n,) and run.g0.shape == (n, 4, 4)
    d_safe = run.d_safe
    feasible = run.feasible
    reasons = run.reasons
    assert set(reasons) <= {"ok", "pick_collision", "approach_collision", "lift_collision",
                            "no_feasible_placement", "place_leg_collision", "retreat_collision"}
    assert (feasible == (np.array(reasons) == "ok")).all()
    assert (run.pick_clearance[feasible] >= d_safe).all()
    assert (run.place_clearance[feasible] >= d_safe).all()
    assert np.isnan(run.place_clearance[~feasible]).all()
    # g_f = x_f x0^-1 g0 for every witness.
    x0_inv = np.linalg.inv(demo_scene.x0)
    for i in np.flatnonzero(feasible):
        np.testing.assert_allclose(run.g_f[i], run.x_f[i] @ x0_inv @ run.g0[i], atol=1e-9)
    # The executed grasp is the best-quality feasible one.
    qualities = run.grasps.qualities
    assert run.selected is not None and feasible[run.selected]
    assert qualities[run.selected] == qualities[feasible].max()
    # A grasp without a feasible placement clears d_safe at none of the sampled placements;
    # a feasible one at some.
    placements_rejected = [i for i, r in enumerate(reasons) if r == "no_feasible_placement"]
    assert placements_rejected
    for i in placements_rejected[:5]:
        assert (run.placement_clearances(i) < d_safe).all()
    assert (run.placement_clearances(run.selected) >= d_safe).any()
    with pytest.raises(ValueError, match="grasp index 200 is outside"):
        run.placement_clearances(200)


def test_python_and_cli_decide_the_same(tmp_path, cli):
    out = tmp_path / "demo"
    assert cli("demo", "--out", str(out), "--quiet").returncode == 0
    result = json.loads((out / "result.json").read_text())
    run = placegrasp.filter(placegrasp.Scene.load(str(out / "scene.yaml")))
    assert list(run.feasible) == [g["feasible"] for g in result["grasps"]]
    assert json.loads(run.to_json())["counts"] == result["counts"]


def test_object_clearance_keywords_are_the_flags(tmp_path, cli):
    out = tmp_path / "demo"
    assert cli("demo", "--out", str(out), "--quiet").returncode == 0
    scene_path = str(out / "scene.yaml")
    completed = cli("filter", scene_path, "--out", str(tmp_path / "r.json"), "--quiet",
                    "--object-clearance", "on", "--object-margin", "0.002")
    assert completed.returncode == 0, completed.stderr
    result = json.loads((tmp_path / "r.json").read_text())
    assert result["object_clearance"]["margin"] == 0.002
    assert result["object_clearance"]["except"] == ["rack_peg"]  # the task's support
    run = placegrasp.filter(placegrasp.Scene.load(scene_path), object_clearance="on",
                            object_margin=0.002)
    from_python = json.loads(run.to_json())
    assert from_python["object_clearance"] == result["object_clearance"]
    assert from_python["counts"] == result["counts"]
    off = json.loads(placegrasp.filter(placegrasp.Scene.load(scene_path),
                                       object_clearance="off").to_json())
    assert off["object_clearance"] == "off"


def test_errors_carry_the_cli_sentences_with_the_keyword_for_the_flag(tmp_path, cli):
    scene_path = write_box_scene(str(tmp_path))
    cases = [
        (["--method", "simplex"], dict(method="simplex")),
        (["--mode", "optimistic"], dict(mode="optimistic")),
        (["--d-safe", "-0.1"], dict(d_safe=-0.1)),
        (["--step-angle", "0"], dict(step_angle=0.0)),
        (["--object-margin", "-0.001"], dict(object_margin=-0.001)),
        (["--object-clearance", "maybe"], dict(object_clearance="maybe")),
    ]
    for args, kwargs in cases:
        out = tmp_path / "r.json"
        completed = cli("filter", scene_path, "--out", str(out), *args)
        assert completed.returncode == 2 and not out.exists()
        sentence = completed.stderr.strip().removeprefix("placegrasp: error: ")
        keyword = next(iter(kwargs))
        if sentence.startswith(args[0]):  # a field's error: the CLI names the flag
            sentence = keyword + sentence[len(args[0]):]
        with pytest.raises(ValueError) as raised:
            placegrasp.filter(placegrasp.Scene.load(scene_path), **kwargs)
        assert str(raised.value) == sentence
    missing = str(tmp_path / "nowhere.yaml")
    completed = cli("filter", missing, "--out", str(tmp_path / "r.json"))
    with pytest.raises(ValueError) as raised:
        placegrasp.Scene.load(missing)
    assert str(raised.value) == completed.stderr.strip().removeprefix("placegrasp: error: ")


def test_grasps_from_arrays_are_validated(demo_scene):
    good = placegrasp.scene_grasps(demo_scene)
    poses, widths, qualities = good.poses[:3], good.widths[:3], good.qualities[:3]
    grasps = placegrasp.Grasps.from_arrays(poses, widths, qualities, demo_scene)
    np.testing.assert_allclose(grasps.poses, poses)
    skewed = poses.copy()
    skewed[1, 0, 0] += 0.1
    with pytest.raises(ValueError, match="grasp 1 pose"):
        placegrasp.Grasps.from_arrays(skewed, widths, qualities, demo_scene)
    with pytest.raises(ValueError, match="N x 4 x 4"):
        placegrasp.Grasps.from_arrays(poses[:, :3], widths, qualities, demo_scene)
    with pytest.raises(ValueError, match="one per pose"):
        placegrasp.Grasps.from_arrays(poses, widths[:2], qualities, demo_scene)
    with pytest.raises(ValueError, match="width"):
        placegrasp.Grasps.from_arrays(poses, widths + 1.0, qualities, demo_scene)
    nan_pose = poses.copy()
    nan_pose[0, 0, 3] = np.nan
    with pytest.raises(ValueError):
        placegrasp.Grasps.from_arrays(nan_pose, widths, qualities, demo_scene)


def test_propose_grasps_is_seeded_and_fits_the_gripper(tmp_path):
    scene = placegrasp.Scene.load(write_box_scene(str(tmp_path)))
    a = placegrasp.propose_grasps(scene, "antipodal", count=25, seed=7)
    b = placegrasp.propose_grasps(scene, "antipodal", count=25, seed=7)
    assert 0 < len(a) <= 25
    np.testing.assert_array_equal(a.poses, b.poses)
    assert ((a.widths >= 0) & (a.widths <= 0.08)).all()
    assert set(a.parts) <= {"handle", "rim", "body", "bottom"}
    with pytest.raises(ValueError):
        placegrasp.propose_grasps(scene, "telepathy")


def test_a_continuous_solver_verifies_its_placements(demo_scene):
    grasps = placegrasp.scene_grasps(demo_scene)
    few = placegrasp.Grasps.from_arrays(grasps.poses[:24], grasps.widths[:24],
                                        grasps.qualities[:24], demo_scene)
    run = placegrasp.filter(demo_scene, few, method="ipopt", max_seconds=0.5)
    assert run.method == "ipopt" and len(run) == 24
    assert run.feasible.any()
    assert (run.place_clearance[run.feasible] >= run.d_safe).all()
    with pytest.raises(ValueError, match="^max_iterations must be at least 1, got 0$"):
        placegrasp.filter(demo_scene, few, method="ipopt", max_iterations=0)
    with pytest.raises(ValueError, match="^starts applies to the hybrid method only$"):
        placegrasp.filter(demo_scene, few, method="ipopt", starts=5)


def test_compare_reports_every_method(demo_scene):
    result = placegrasp.compare(demo_scene, ["discrete", "nlopt-slsqp"], reference_refinement=2)
    names = [m["method"] for m in result["methods"]]
    assert names == ["discrete", "nlopt-slsqp"]
    assert result["reference"]["placements"] > 0
    discrete = result["methods"][0]
    assert discrete["false_feasible"] == 0 and discrete["grasps"] == 200
    assert len(result["per_grasp"]) == 2 * 200
    strict = placegrasp.compare(demo_scene, ["discrete"], reference_refinement=2, d_safe=0.2)
    assert strict["methods"][0]["feasible"] == 0  # the keywords reach the run, d_safe included


def test_results_and_views_are_written_whole(tmp_path, demo_run):
    result = tmp_path / "result.json"
    demo_run.write(str(result))
    assert json.loads(result.read_text())["counts"]["grasps"] == 200
    page = tmp_path / "view.html"
    demo_run.write_view(str(page))
    assert "placegrasp-data" in page.read_text()
    bad = tmp_path / "bad.json"
    bad.write_text("{\"grasps\": []}")
    with pytest.raises(ValueError, match="has no 'scene'"):
        placegrasp.write_view(str(bad), str(tmp_path / "bad.html"))
    assert not (tmp_path / "bad.html").exists()


def test_run_experiment_writes_its_files(tmp_path):
    config = tmp_path / "c.yaml"
    config.write_text("experiment: solver_comparison\nscenes:\n  - task: mug-hanging\n"
                      "methods: [discrete]\ndiscrete_step_scales: [1]\nreference_refinement: 2\n")
    files = placegrasp.run_experiment(str(config), str(tmp_path / "out"), commit="test")
    assert files == ["summary.csv", "per_grasp.csv", "timings.csv", "manifest.json"]
    for name in files:
        assert (tmp_path / "out" / name).stat().st_size > 0
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())
    assert manifest["commit"] == "test"
    assert os.listdir(tmp_path / "out" / "shards") == ["mug-hanging.discrete.json"]
    # Run again: the shard is there, so nothing is rerun and the tables come out the same.
    summary = (tmp_path / "out" / "summary.csv").read_bytes()
    assert placegrasp.run_experiment(str(config), str(tmp_path / "out"), commit="test") == files
    assert (tmp_path / "out" / "summary.csv").read_bytes() == summary


def test_trial_runs_the_selected_grasp_as_the_cli_does(tmp_path, cli):
    """placegrasp.trial and `placegrasp trial` execute the same grasp to the same verdict."""
    out = tmp_path / "demo"
    assert cli("demo", "--out", str(out), "--quiet").returncode == 0
    scene = placegrasp.Scene.load(str(out / "scene.yaml"))
    report = placegrasp.trial(scene, str(out / "result.json"), keyframes=True)
    (trial,) = report["trials"]
    assert trial["stage"] in {"pregrasp", "approach", "close", "lift", "transfer", "pre-place",
                              "place", "open", "retreat", "settle", "done"}
    assert trial["success"] == (trial["stage"] == "done")
    assert trial["keyframes"] and report["physics"]["timestep"] > 0
    run = cli("trial", str(out / "scene.yaml"), "--result", str(out / "result.json"), "--out",
              str(tmp_path / "trial.json"), "--quiet")
    assert run.returncode == 0, run.stderr
    import json
    (from_cli,) = json.loads((tmp_path / "trial.json").read_text())["trials"]
    assert (from_cli["grasp"], from_cli["stage"], from_cli["reason"]) == (
        trial["grasp"], trial["stage"], trial["reason"])
