# %% [markdown]
# # The demo scene through the Python bindings
#
# The mug-hanging demo task, loaded and filtered with `placegrasp` from Python: the environment's
# signed distance on a slice through the selected grasp's placing pose, the clearance of that
# grasp over the whole sampled placing set, and the solver comparison and d_safe sweep results of
# `notebooks_data/` when they are present. `demo_analysis.ipynb` is this file as a notebook
# (written by `make_notebook.py`); run either from anywhere. Figures go to
# `$PLACEGRASP_FIGURES` (default `notebooks_data/figures`).

# %%
import csv
import os
import pathlib
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

# This folder, whether run as a script or as the notebook (whose working folder it is).
HERE = pathlib.Path(globals().get("__file__", "demo_analysis.ipynb")).resolve().parent
try:
    import placegrasp
except ImportError:  # not on PYTHONPATH: the module `make python` builds in this checkout
    sys.path.insert(0, str(HERE.parent / "build" / "python"))
    import placegrasp

FIGURES = pathlib.Path(os.environ.get("PLACEGRASP_FIGURES", HERE / "figures"))
FIGURES.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## Load the demo scene and filter its grasps

# %%
scene = placegrasp.Scene.default_task("mug-hanging")
run = placegrasp.filter(scene)
chosen = run.selected
print(f"{run.feasible.sum()} of {len(run)} grasps task-feasible at d_safe {run.d_safe} m; "
      f"selected grasp {chosen}, {len(run.placements)} placements sampled")

# %% [markdown]
# ## The environment's signed distance on a slice, with the gripper at g_f
#
# The vertical plane y = const through the selected grasp's placing pose g_f. The white line is
# d_safe; the gripper's boxes at g_f (projected onto the plane) must stay outside it.

# %%
field = placegrasp.environment_field(scene)
g_f = run.g_f[chosen]
centre = g_f[:3, 3]
xs = np.linspace(centre[0] - 0.15, centre[0] + 0.15, 241)
zs = np.linspace(centre[2] - 0.15, centre[2] + 0.15, 241)
X, Z = np.meshgrid(xs, zs)
points = np.column_stack([X.ravel(), np.full(X.size, centre[1]), Z.ravel()])
distance = field.distance(points).reshape(X.shape)

fig, ax = plt.subplots(figsize=(6, 5))
image = ax.contourf(X, Z, distance, levels=30, cmap="RdBu")
fig.colorbar(image, ax=ax, label="signed distance [m]")
ax.contour(X, Z, distance, levels=[0], colors="k", linewidths=1.5)
ax.contour(X, Z, distance, levels=[run.d_safe], colors="w", linewidths=1)
vertices, faces = scene.gripper_mesh(run.grasps.widths[chosen], g_f)
ax.add_collection(PolyCollection(vertices[faces][:, :, [0, 2]], facecolor="gold", alpha=0.15,
                                 edgecolor="none"))
ax.set(xlabel="x [m]", ylabel="z [m]", aspect="equal",
       title=f"environment SDF at y = {centre[1]:.3f} m, gripper at g_f")
fig.savefig(FIGURES / "sdf_slice.png", dpi=120, bbox_inches="tight")

# %% [markdown]
# ## Clearance of the selected grasp over the placing set
#
# Every sampled x_f of S_f (translation along the peg × rotation about it), coloured by the
# clearance of g_f = x_f · x0⁻¹ · g0. The grasp is task-feasible because some placement clears
# d_safe (circled).

# %%
theta = placegrasp.placements(scene)["theta"]
clearance = run.placement_clearances(chosen)
fig, ax = plt.subplots(figsize=(6, 4))
dots = ax.scatter(theta[:, 0], theta[:, 1], c=clearance, cmap="viridis", s=40)
clear = clearance >= run.d_safe
ax.scatter(theta[clear, 0], theta[clear, 1], facecolors="none", edgecolors="r", s=90,
           label=f"clearance ≥ d_safe ({clear.sum()} of {len(clear)})")
fig.colorbar(dots, ax=ax, label="clearance [m]")
ax.set(xlabel="translation along the peg [m]", ylabel="rotation about the peg [rad]",
       title=f"grasp {chosen}: clearance over S_f")
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), fontsize=8)
fig.savefig(FIGURES / "placing_set_clearance.png", dpi=120, bbox_inches="tight")
print(f"clearance over S_f: min {clearance.min():.4f} m, max {clearance.max():.4f} m")

# %% [markdown]
# ## Solver comparison (when `make experiment-solvers` has written it)

# %%
summary_csv = HERE / "solver_comparison" / "summary.csv"
if summary_csv.exists():
    rows = [r for r in csv.DictReader(open(summary_csv)) if r["available"] == "1"]
    best = {}  # per scene and method, the setting with the most agreement
    for r in rows:
        key = (r["scene"], r["method"])
        if key not in best or int(r["agree_with_reference"]) > int(best[key]["agree_with_reference"]):
            best[key] = r
    scenes = sorted({s for s, _ in best})
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for k, s in enumerate(scenes):
        methods = [m for (sc, m) in best if sc == s]
        agree = [int(best[s, m]["agree_with_reference"]) / int(best[s, m]["grasps"]) for m in methods]
        ms = [float(best[s, m]["median_ms_per_grasp"]) for m in methods]
        offset = (k - (len(scenes) - 1) / 2) * 0.8 / len(scenes)
        axes[0].bar(np.arange(len(methods)) + offset, agree, 0.8 / len(scenes), label=s)
        axes[1].bar(np.arange(len(methods)) + offset, ms, 0.8 / len(scenes), label=s)
    for ax, label in zip(axes, ["agreement with the fine discrete reference", "median ms per grasp"]):
        ax.set_xticks(np.arange(len(methods)), methods, rotation=45, ha="right")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    axes[1].set_yscale("log")
    fig.savefig(FIGURES / "solver_comparison.png", dpi=120, bbox_inches="tight")
    print(f"solver comparison: {len(rows)} rows from {summary_csv}")
else:
    print(f"no {summary_csv}: run make experiment-solvers")

# %% [markdown]
# ## The d_safe sweep (when `make experiment-paper` has written it)

# %%
sweep_csv = HERE / "sweeps" / "sweep.csv"
if sweep_csv.exists():
    curves = defaultdict(list)
    for r in csv.DictReader(open(sweep_csv)):
        if float(r["step_scale"]) == 1:
            # No executed grasp leaves the success rate empty: a gap in the curve.
            rate = float(r["success_rate"]) if r["success_rate"] else np.nan
            curves[r["task"], r["method"]].append((float(r["d_safe"]), rate))
    fig, ax = plt.subplots(figsize=(6, 4))
    for (task, method), points in sorted(curves.items()):
        d, rate = zip(*sorted(points))
        ax.plot(np.array(d) * 1e3, rate, marker="o", label=f"{task}, {method}")
    ax.set(xlabel="d_safe [mm]", ylabel="success rate", title="sweep at the default set steps")
    ax.legend(fontsize=7)
    fig.savefig(FIGURES / "sweep.png", dpi=120, bbox_inches="tight")
    print(f"sweep: {len(curves)} curves from {sweep_csv}")
else:
    print(f"no {sweep_csv}: run make experiment-paper")
