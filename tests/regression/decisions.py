#!/usr/bin/env python3
"""Decisions of the placegrasp CLI against files committed before a change of structure.

    decisions.py capture   writes tests/regression/baseline/*.json from the current build
    decisions.py check     reruns the same commands and fails on any decision that differs

A decision is what a grasp was told: feasible or not, the reason, the witness (placement index
and theta, x_f at 1e-9) and the clearances at 1e-9 m; for `compare`, each method's status,
feasibility and theta per grasp. Timings and counts of work done are left out: they are not
decisions. The CLI is PLACEGRASP_CLI; the real-mesh config is run when ../shared/data is there.
Every command runs with `--motion none`: the baseline holds the paper's two-pose decisions, which
the motion checks (on by default since) must leave exactly as they were when switched off.
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
BASELINE = os.path.join(HERE, "baseline")
CLI = os.environ.get("PLACEGRASP_CLI", os.path.join(SOURCE, "build", "cli", "placegrasp"))
DATA = os.environ.get("PLACEGRASP_DATA", os.path.join(SOURCE, "..", "shared", "data"))
REAL_CONFIG = os.path.join(SOURCE, "experiments", "configs", "ycb_mug_ndf_rack.yaml")
# Deterministic solver settings: an iteration cap that binds before the time cap.
COMPARE_METHODS = "discrete,hybrid,nlopt-slsqp,nlopt-cobyla,ceres"
COMPARE_FLAGS = ["--max-seconds", "1000", "--max-iterations", "60", "--step-linear", "0.01",
                 "--step-angle", "0.2"]


def rounded(value, digits=9):
    return None if value is None else round(float(value), digits)


def filter_digest(result_path):
    with open(result_path) as f:
        result = json.load(f)
    grasps = []
    for g in result["grasps"]:
        entry = {"id": g["id"], "feasible": g["feasible"], "reason": g["reason"],
                 "pick_clearance": rounded(g["pick_clearance"])}
        w = g.get("witness")
        if w:
            entry["witness"] = {
                "placement_index": w["placement_index"],
                "theta": [rounded(t) for t in w["theta"]],
                "x_f": [[rounded(v) for v in row] for row in w["x_f"]["matrix"]],
                "place_clearance": rounded(w["place_clearance"])}
        grasps.append(entry)
    selected = result["selected"]["id"] if result["selected"] else None
    return {"method": result["method"], "mode": result["mode"], "d_safe": result["d_safe"],
            "selected": selected, "grasps": grasps}


def compare_digest(per_grasp_path):
    rows = []
    with open(per_grasp_path) as f:
        for r in csv.DictReader(f):
            rows.append({k: r[k] for k in ("grasp_id", "method", "status",
                                           "feasible", "reference_feasible", "theta")})
    return rows


def run(args):
    if args[0] != "demo":
        args = args + ["--motion", "none"]
    done = subprocess.run([CLI] + args + ["--quiet"], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("command failed: %s\n%s" % (" ".join(args), done.stderr))


def real_config(tmp):
    """The real-mesh config with its mesh paths (../shared/data beside the repository) at DATA."""
    with open(REAL_CONFIG) as f:
        text = f.read().replace("../../../shared/data", os.path.abspath(DATA))
    path = os.path.join(tmp, "real.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def digests(tmp):
    out = {}
    run(["demo", "--out", os.path.join(tmp, "demo")])
    scene = os.path.join(tmp, "demo", "scene.yaml")
    run(["filter", scene, "--out", os.path.join(tmp, "demo.json")])
    out["demo"] = filter_digest(os.path.join(tmp, "demo.json"))
    run(["filter", scene, "--all-placements", "--mode", "nominal",
         "--out", os.path.join(tmp, "all.json")])
    out["demo_all_placements_nominal"] = filter_digest(os.path.join(tmp, "all.json"))
    run(["filter", scene, "--method", "hybrid", "--max-seconds", "1000",
         "--out", os.path.join(tmp, "hybrid.json")])
    out["demo_hybrid"] = filter_digest(os.path.join(tmp, "hybrid.json"))
    run(["compare", scene, "--methods", COMPARE_METHODS, "--out", os.path.join(tmp, "s.csv"),
         "--per-grasp", os.path.join(tmp, "p.csv")] + COMPARE_FLAGS)
    out["demo_compare"] = compare_digest(os.path.join(tmp, "p.csv"))
    if os.path.isdir(os.path.join(DATA, "meshes")):
        run(["filter", real_config(tmp), "--out", os.path.join(tmp, "real.json")])
        out["real_mesh"] = filter_digest(os.path.join(tmp, "real.json"))
    else:
        print("decisions: the real-mesh config is skipped: no meshes under " + DATA)
    return out


def main():
    if len(sys.argv) != 2 or sys.argv[1] not in ("capture", "check"):
        sys.exit(__doc__)
    with tempfile.TemporaryDirectory() as tmp:
        now = digests(tmp)
    if sys.argv[1] == "capture":
        os.makedirs(BASELINE, exist_ok=True)
        for name, digest in now.items():
            with open(os.path.join(BASELINE, name + ".json"), "w") as f:
                json.dump(digest, f, indent=0, sort_keys=True)
                f.write("\n")
        print("decisions: captured " + ", ".join(sorted(now)))
        return
    failed = []
    for name, digest in now.items():
        with open(os.path.join(BASELINE, name + ".json")) as f:
            before = json.load(f)
        if before != json.loads(json.dumps(digest)):
            failed.append(name)
            items = before["grasps"] if isinstance(before, dict) else before
            items_now = digest["grasps"] if isinstance(digest, dict) else digest
            for a, b in zip(items, items_now):
                if a != b:
                    print("%s: first difference\n  before %s\n  now    %s" % (name, a, b))
                    break
    if failed:
        sys.exit("decisions differ from the committed baseline in: " + ", ".join(failed))
    print("decisions: %d of %d runs identical to the baseline" % (len(now), len(now)))


if __name__ == "__main__":
    main()
