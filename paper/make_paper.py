#!/usr/bin/python3
"""Draws paper/'s LaTeX tables and figures from the measured CSVs.

Reads notebooks_data/paper_tables/{success,recall,ablation}.csv and, when present,
notebooks_data/sweeps/sweep.csv (written by `make experiment-paper`), and writes
paper/tables/*_{procedural,real}.tex (each measured figure beside the paper's) and
paper/figures/*.pdf.
Run from the repository root: /usr/bin/python3 paper/make_paper.py
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TABLES = os.path.join(ROOT, "notebooks_data", "paper_tables")
SWEEPS = os.path.join(ROOT, "notebooks_data", "sweeps")
OUT_TABLES = os.path.join(ROOT, "paper", "tables")
OUT_FIGURES = os.path.join(ROOT, "paper", "figures")

TASKS = ["mug-hanging", "mug-placing", "connector-insertion"]
TASK_TITLES = {"mug-hanging": "Hanging", "mug-placing": "Placing",
               "connector-insertion": "Insertion"}
# The paper's Tables I-III (robot experiments), as counts.
PAPER_SUCCESS = {"vanilla": ["52/60", "40/60", "16/58"], "sodg": ["47/60", "43/60", "16/58"],
                 "ours": ["58/60", "59/60", "57/58"]}
PAPER_RECALL = {"sodg": ["22/52", "14/40", "15/16"], "ours": ["52/52", "39/40", "16/16"]}
PAPER_ABLATION = {"mug-hanging": {"L": "57/60", "R": "58/60", "LxR": "58/60", "demo": "53/60"},
                  "mug-placing": {"L": "14/60", "R": "18/60", "LxR": "59/60", "demo": "57/60"}}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def method_title(method):
    if method == "vanilla":
        return "Vanilla"
    if method == "sodg":
        return "SODG rules (stand-in)"
    return "Ours, " + method


def paper_key(method):
    return method if method in ("vanilla", "sodg") else "ours"


def count(hits, total):
    return f"{hits}/{total}"


def save(fig, name):
    """Saves the figure as PDF (for report.tex) and PNG (for the READMEs)."""
    for ext in ("pdf", "png"):
        fig.savefig(os.path.join(OUT_FIGURES, f"{name}.{ext}"), dpi=120)
    plt.close(fig)


def write(name, text):
    os.makedirs(OUT_TABLES, exist_ok=True)
    with open(os.path.join(OUT_TABLES, name), "w") as f:
        f.write(text)


def table_success(rows, suffix):
    by = {(r["task"], r["method"]): r for r in rows}
    methods = list(dict.fromkeys(r["method"] for r in rows))
    lines = ["\\begin{tabular}{l" + "rr" * len(TASKS) + "}", "\\toprule",
             "Method & " + " & ".join(f"\\multicolumn{{2}}{{c}}{{{TASK_TITLES[t]}}}"
                                      for t in TASKS) + " \\\\",
             " & " + " & ".join(["measured & paper"] * len(TASKS)) + " \\\\", "\\midrule"]
    for m in methods:
        cells = []
        for i, t in enumerate(TASKS):
            r = by.get((t, m))
            cells.append(count(r["successes"], r["executed"]) if r else "--")
            paper = PAPER_SUCCESS.get(paper_key(m))
            cells.append(paper[i] if paper and (m in ("vanilla", "sodg", "discrete")) else "")
        lines.append(method_title(m) + " & " + " & ".join(cells) + " \\\\")
    lines += ["\\bottomrule", "\\end{tabular}", ""]
    write(f"table1_success_{suffix}.tex", "\n".join(lines))

    noise = ["\\begin{tabular}{l" + "r" * len(TASKS) + "}", "\\toprule",
             "Method & " + " & ".join(TASK_TITLES[t] for t in TASKS) + " \\\\", "\\midrule"]
    for m in methods:
        cells = []
        for t in TASKS:
            r = by.get((t, m))
            cells.append(count(r["noise_successes"], r["noise_draws"]) if r else "--")
        noise.append(method_title(m) + " & " + " & ".join(cells) + " \\\\")
    noise += ["\\bottomrule", "\\end{tabular}", ""]
    write(f"table1b_noise_{suffix}.tex", "\n".join(noise))


def table_recall(rows, suffix):
    by = {(r["task"], r["method"]): r for r in rows}
    methods = [m for m in dict.fromkeys(r["method"] for r in rows) if m != "vanilla"]
    lines = ["\\begin{tabular}{l" + "rrr" * len(TASKS) + "}", "\\toprule",
             "Method & " + " & ".join(f"\\multicolumn{{3}}{{c}}{{{TASK_TITLES[t]}}}"
                                      for t in TASKS) + " \\\\",
             " & " + " & ".join(["of Vanilla's & paper & of all"] * len(TASKS)) + " \\\\",
             "\\midrule"]
    for m in methods:
        cells = []
        for i, t in enumerate(TASKS):
            r = by.get((t, m))
            cells.append(count(r["recall_vanilla_hits"], r["vanilla_successful"]) if r else "--")
            paper = PAPER_RECALL.get(paper_key(m))
            cells.append(paper[i] if paper and m in ("sodg", "discrete") else "")
            cells.append(count(r["recall_all_hits"], r["all_successful"]) if r else "--")
        lines.append(method_title(m) + " & " + " & ".join(cells) + " \\\\")
    lines += ["\\bottomrule", "\\end{tabular}", ""]
    write(f"table2_recall_{suffix}.tex", "\n".join(lines))


def table_ablation(rows, suffix):
    sets = list(dict.fromkeys(r["placing_set"] for r in rows))
    tasks = list(dict.fromkeys(r["task"] for r in rows))
    by = {(r["task"], r["placing_set"]): r for r in rows}
    names = {"L": "$L$", "R": "$R$", "LxR": "$L \\times R$", "demo": "demo (R-NDF stand-in)"}
    lines = ["\\begin{tabular}{l" + "rr" * len(tasks) + "}", "\\toprule",
             "$S_f$ & " + " & ".join(f"\\multicolumn{{2}}{{c}}{{{TASK_TITLES[t]}}}"
                                     for t in tasks) + " \\\\",
             " & " + " & ".join(["measured & paper"] * len(tasks)) + " \\\\", "\\midrule"]
    for s in sets:
        cells = []
        for t in tasks:
            r = by[(t, s)]
            cells.append(count(r["successes"], r["executed"]))
            cells.append(PAPER_ABLATION.get(t, {}).get(s, ""))
        lines.append(names.get(s, s) + " & " + " & ".join(cells) + " \\\\")
    lines += ["\\bottomrule", "\\end{tabular}", ""]
    write(f"table3_ablation_{suffix}.tex", "\n".join(lines))


def rate(hits, total):
    return float(hits) / float(total) if float(total) > 0 else float("nan")


def figures_sweep(rows):
    os.makedirs(OUT_FIGURES, exist_ok=True)
    rows = [r for r in rows if r["meshes"] == "procedural"]
    methods = list(dict.fromkeys(r["method"] for r in rows))
    for varied, fixed_key, fixed_value, xlabel, name in [
            ("d_safe", "step_scale", 1.0, "$d_{safe}$ [mm]", "sweep_d_safe"),
            ("step_scale", "d_safe", 0.005, "set step (multiple of the default)",
             "sweep_step")]:
        fig, axes = plt.subplots(2, len(TASKS), figsize=(11, 5.5), sharex=True, sharey=True)
        for j, t in enumerate(TASKS):
            for m in methods:
                sel = sorted((r for r in rows if r["task"] == t and r["method"] == m
                              and abs(float(r[fixed_key]) - fixed_value) < 1e-12),
                             key=lambda r: float(r[varied]))
                if not sel:
                    continue
                x = [float(r[varied]) * (1000 if varied == "d_safe" else 1) for r in sel]
                axes[0][j].plot(x, [rate(r["successes"], r["executed"]) for r in sel], "o-",
                                label=m)
                axes[1][j].plot(x, [rate(r["recall_all_hits"], r["all_successful"]) for r in sel],
                                "o-", label=m)
            axes[0][j].set_title(TASK_TITLES[t])
            axes[1][j].set_xlabel(xlabel)
        axes[0][0].set_ylabel("task success")
        axes[1][0].set_ylabel("recall over all candidates")
        if axes[0][0].get_legend_handles_labels()[0]:
            axes[0][0].legend()
        for ax in axes.flat:
            ax.set_ylim(-0.05, 1.05)
            ax.grid(alpha=0.3)
        fig.tight_layout()
        save(fig, name)


def method_seconds(timings):
    """Each (task, meshes, method)'s seconds over its scenarios, from timings.csv."""
    total = {}
    for r in timings:
        key = (r["task"], r["meshes"], r["stage"])
        total[key] = total.get(key, 0.0) + float(r["seconds"])
    return total


def figure_solver_time(rows, seconds, suffix):
    os.makedirs(OUT_FIGURES, exist_ok=True)
    fig, axes = plt.subplots(1, len(TASKS), figsize=(11, 3.6), sharey=True)
    for j, t in enumerate(TASKS):
        for r in rows:
            if r["task"] != t or r["method"] in ("vanilla", "sodg"):
                continue
            spent = seconds[(r["task"], r["meshes"], r["method"])]
            axes[j].scatter(spent, rate(r["successes"], r["executed"]))
            axes[j].annotate(r["method"], (spent, rate(r["successes"], r["executed"])),
                             fontsize=7)
        axes[j].set_xscale("log")
        axes[j].set_title(TASK_TITLES[t])
        axes[j].set_xlabel("time over the 5 scenarios [s]")
        axes[j].grid(alpha=0.3)
    axes[0].set_ylabel("task success")
    fig.tight_layout()
    save(fig, f"solver_time_vs_success_{suffix}")


def main():
    if not os.path.exists(os.path.join(TABLES, "success.csv")):
        sys.exit(f"make_paper.py: {TABLES}/success.csv is missing; run `make experiment-paper`")
    success = read(os.path.join(TABLES, "success.csv"))
    recall = read(os.path.join(TABLES, "recall.csv"))
    ablation = read(os.path.join(TABLES, "ablation.csv"))
    timings = os.path.join(TABLES, "timings.csv")
    seconds = method_seconds(read(timings)) if os.path.exists(timings) else None
    if seconds is None:
        print(f"make_paper.py: no {timings}; the solver-time figures are not drawn")
    for meshes in dict.fromkeys(r["meshes"] for r in success):
        def only(rows):
            return [r for r in rows if r["meshes"] == meshes]
        table_success(only(success), meshes)
        table_recall(only(recall), meshes)
        if only(ablation):
            table_ablation(only(ablation), meshes)
        if seconds is not None:
            figure_solver_time(only(success), seconds, meshes)
    sweep = os.path.join(SWEEPS, "sweep.csv")
    if os.path.exists(sweep):
        figures_sweep(read(sweep))
    else:
        print(f"make_paper.py: no {sweep}; the sweep figures are not drawn")
    print(f"wrote {OUT_TABLES} and {OUT_FIGURES}")


if __name__ == "__main__":
    main()
