#!/usr/bin/python3
"""Draws paper/'s LaTeX tables and figures from the measured trial tables.

Reads the paper's protocol on physics trials (README "The paper's protocol on trials"):
success.csv, recall.csv, ablation.csv, in_hand_noise.csv, quality.csv, trials.csv and
manifest.json of each results folder, and success.csv / recall.csv of the solvers judged by
trials. Writes paper/tables/*.tex (every rate with its 95 % interval, the paper's robot figures
beside it; how each method's failed trials end), paper/tables/provenance.tex (the commit and
config of every input) and paper/figures/*.pdf (and .png for the READMEs).

    /usr/bin/python3 paper/make_paper.py [--trials DIR ...] [--solvers DIR] [--out DIR] [--check]

`--out` writes DIR/tables and DIR/figures (default paper/). `--check` writes nothing: it makes
the tables in a temporary folder and fails unless they equal OUT/tables, so that the committed
tables are the committed results'. Every input is read and checked before anything is written.

The default inputs are notebooks_data/paper_trials_full when its tables are there, else the
two pilots (notebooks_data/paper_trials and notebooks_data/paper_trials_real), and
notebooks_data/solver_trials. Run from anywhere; paths are relative to the repository.
"""
import argparse
import csv
import filecmp
import json
import os
import re
import sys
import tempfile
from collections import Counter, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "notebooks_data")
PAPER = os.path.join(ROOT, "paper")

TASKS = ["mug-hanging", "mug-placing", "connector-insertion"]
TASK_TITLES = {"mug-hanging": "Hanging", "mug-placing": "Placing",
               "connector-insertion": "Insertion"}
METHOD_TITLES = {"vanilla": "Vanilla", "sodg": "SODG rules (stand-in)",
                 "discrete": "Ours, discrete", "hybrid": "Ours, hybrid"}
SET_TITLES = {"L": "$L$", "R": "$R$", "LxR": "$L \\times R$", "ndf": "ndf (R-NDF stand-in)"}


# The columns each input must have (a results folder's CSVs; README "The paper's protocol on
# trials" describes them).
SUCCESS_COLUMNS = ["task", "meshes", "perception", "method", "executed", "successes",
                   "success_rate", "ci_low", "ci_high", "paper"]
RECALL_COLUMNS = ["task", "meshes", "perception", "method", "vanilla_achievable",
                  "recall_vanilla_hits", "recall_vanilla", "recall_vanilla_low",
                  "recall_vanilla_high", "achievable", "recall_all_hits", "recall_all",
                  "recall_all_low", "recall_all_high", "paper"]
INPUTS = {
    "success": SUCCESS_COLUMNS,
    "recall": RECALL_COLUMNS,
    "ablation": ["task", "meshes", "perception", "placing_set", "executed", "successes",
                 "success_rate", "ci_low", "ci_high", "achievable", "recall_all_hits",
                 "recall_all", "recall_all_low", "recall_all_high", "paper"],
    "in_hand_noise": ["task", "meshes", "sigma_translation", "method", "executed", "successes",
                      "success_rate", "ci_low", "ci_high"],
    "quality": ["task", "meshes", "quality_low", "quality_high", "candidates", "achievable"],
    "trials": ["task", "meshes", "scenario", "grasp_seed", "perception", "method", "grasp",
               "success", "stage", "reason"],
}
# Keys that name one row; two input folders giving the same one are refused.
ROW_KEYS = {"success": ("task", "meshes", "perception", "method"),
            "recall": ("task", "meshes", "perception", "method"),
            "ablation": ("task", "meshes", "perception", "placing_set"),
            "in_hand_noise": ("task", "meshes", "sigma_translation", "method"),
            "quality": ("task", "meshes", "quality_low"),
            "trials": ("task", "meshes", "scenario", "grasp_seed", "perception", "method",
                       "grasp")}


def fail(sentence):
    sys.exit(f"make_paper.py: {sentence}")


def read(path, columns):
    """The rows of a CSV that has at least `columns`."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in columns if c not in (reader.fieldnames or [])]
        if missing:
            fail(f"{path} has no column {', '.join(missing)}; it is not a table of the "
                 "protocol on trials, or predates this column (rerun it or name another folder)")
        return list(reader)


def read_manifest(folder):
    path = os.path.join(folder, "manifest.json")
    if not os.path.exists(path):
        fail(f"{path} is missing; a results folder holds the manifest its run wrote")
    with open(path) as f:
        return json.load(f)


def read_inputs(folders, solvers):
    """Every table of the trial folders (rows of one key from one folder only), the solvers'
    success and recall, and each folder's manifest; refuses what it cannot read."""
    for folder in folders + [solvers]:
        for name in ("success", "recall"):
            if not os.path.exists(os.path.join(folder, f"{name}.csv")):
                fail(f"{folder}/{name}.csv is missing; run the experiment (README \"The "
                     "paper's protocol on trials\") or name another folder")
    tables = {name: [] for name in INPUTS}
    for name, rows in tables.items():
        seen = {}
        for folder in folders:
            path = os.path.join(folder, f"{name}.csv")
            if not os.path.exists(path):
                continue
            for row in read(path, INPUTS[name]):
                key = tuple(row[k] for k in ROW_KEYS[name])
                if key in seen:
                    fail(f"{seen[key]} and {path} both have the {name} row {', '.join(key)}; "
                         "name folders of different tasks or meshes")
                seen[key] = path
                rows.append(row)
    solver_tables = (read(os.path.join(solvers, "success.csv"),
                          SUCCESS_COLUMNS + ["seconds_per_grasp"]),
                     read(os.path.join(solvers, "recall.csv"), RECALL_COLUMNS))
    manifests = [(folder, read_manifest(folder)) for folder in folders + [solvers]]
    return tables, solver_tables, manifests


def default_trials():
    full = os.path.join(DATA, "paper_trials_full")
    if os.path.exists(os.path.join(full, "success.csv")):
        return [full]
    return [os.path.join(DATA, "paper_trials"), os.path.join(DATA, "paper_trials_real")]


def method_title(method):
    if method in METHOD_TITLES:
        return METHOD_TITLES[method]
    return "Ours, " + method


def rate_cell(row, hits, total, low="ci_low", high="ci_high", value="success_rate"):
    """'0.97 [0.92, 1.00] (35/36)', or '--' when nothing was executed."""
    if int(row[total]) == 0:
        return "--"
    return f"{float(row[value]):.2f} [{float(row[low]):.2f}, {float(row[high]):.2f}] " \
           f"({row[hits]}/{row[total]})"


TEX_SPECIAL = {"\\": "\\textbackslash{}", "&": "\\&", "%": "\\%", "$": "\\$", "#": "\\#",
               "_": "\\_", "{": "\\{", "}": "\\}", "~": "\\textasciitilde{}",
               "^": "\\textasciicircum{}"}


def tex(text):
    """`text` as LaTeX prints it."""
    return "".join(TEX_SPECIAL.get(c, c) for c in str(text))


class Output:
    """Where the tables and figures go: OUT/tables and OUT/figures."""
    tables = os.path.join(PAPER, "tables")
    figures = os.path.join(PAPER, "figures")


def write(name, text):
    os.makedirs(Output.tables, exist_ok=True)
    with open(os.path.join(Output.tables, name), "w") as f:
        f.write(text)


def save(fig, name):
    """Saves the figure as PDF (for report.tex) and PNG (for the READMEs)."""
    os.makedirs(Output.figures, exist_ok=True)
    for ext in ("pdf", "png"):
        # No creation date, so that the same results give the same files.
        metadata = {"CreationDate": None} if ext == "pdf" else None
        fig.savefig(os.path.join(Output.figures, f"{name}.{ext}"), dpi=120, metadata=metadata)
    plt.close(fig)


def tabular(columns, header, body, spec=None):
    """A booktabs tabular: a label column, then `columns` right-aligned ones (or `spec`)."""
    spec = spec or "l" + "r" * columns
    return "\n".join(["\\begin{tabular}{" + spec + "}", "\\toprule", header,
                      "\\midrule"] + body + ["\\bottomrule", "\\end{tabular}", ""])


def heading(text, columns):
    """A row naming the group of rows below it, across the label and `columns` columns."""
    return f"\\multicolumn{{{columns + 1}}}{{l}}{{\\emph{{{tex(text)}}}}} \\\\"


def paper_rows(rows, tasks, methods, cells_per_task=1):
    """The paper's robot figures of `methods` (its column `paper`), one row each below a rule,
    in the first of each task's `cells_per_task` columns."""
    papers = {}
    for r in rows:
        if r["paper"]:
            papers.setdefault((r["task"], r["method"]), r["paper"])
    titles = {"vanilla": "Vanilla", "sodg": "SODG", "discrete": "Ours"}
    padding = " & " * (cells_per_task - 1)
    return ["\\midrule"] + [
        f"paper's robot, {titles[m]} & " +
        " & ".join(tex(papers.get((t, m), "")) + padding for t in tasks) + " \\\\"
        for m in methods]


def tasks_of(rows):
    return [t for t in TASKS if any(r["task"] == t for r in rows)]


def table_success(rows, meshes):
    """Table I: task success per perception and method, the paper's counts last."""
    tasks = tasks_of(rows)
    by = {(r["task"], r["perception"], r["method"]): r for r in rows}
    body = []
    for perception in dict.fromkeys(r["perception"] for r in rows):
        body.append(heading(perception, len(tasks)))
        for method in dict.fromkeys(r["method"] for r in rows if r["perception"] == perception):
            cells = [rate_cell(by[(t, perception, method)], "successes", "executed")
                     if (t, perception, method) in by else "--" for t in tasks]
            body.append(tex(method_title(method)) + " & " + " & ".join(cells) + " \\\\")
    body += paper_rows(rows, tasks, ("vanilla", "sodg", "discrete"))
    header = "Method & " + " & ".join(TASK_TITLES[t] for t in tasks) + " \\\\"
    write(f"table1_success_{meshes}.tex", tabular(len(tasks), header, body))


def table_recall(rows, meshes):
    """Table II: recall over Vanilla's achievable executed grasps (the paper's definition) and
    over every achievable candidate."""
    tasks = tasks_of(rows)
    by = {(r["task"], r["perception"], r["method"]): r for r in rows}
    body = []
    for perception in dict.fromkeys(r["perception"] for r in rows):
        body.append(heading(perception, 2 * len(tasks)))
        for method in dict.fromkeys(r["method"] for r in rows
                                    if r["perception"] == perception and r["method"] != "vanilla"):
            cells = []
            for t in tasks:
                r = by.get((t, perception, method))
                cells.append(rate_cell(r, "recall_vanilla_hits", "vanilla_achievable",
                                       "recall_vanilla_low", "recall_vanilla_high",
                                       "recall_vanilla") if r else "--")
                cells.append(rate_cell(r, "recall_all_hits", "achievable", "recall_all_low",
                                       "recall_all_high", "recall_all") if r else "--")
            body.append(tex(method_title(method)) + " & " + " & ".join(cells) + " \\\\")
    body += paper_rows(rows, tasks, ("sodg", "discrete"), cells_per_task=2)
    header = ("Method & " + " & ".join(f"\\multicolumn{{2}}{{c}}{{{TASK_TITLES[t]}}}"
                                       for t in tasks) + " \\\\\n" +
              " & " + " & ".join(["of Vanilla's & of all"] * len(tasks)) + " \\\\")
    write(f"table2_recall_{meshes}.tex", tabular(2 * len(tasks), header, body))


def table_ablation(rows, meshes):
    """Table III: the discrete search on each placing set, success and recall over all."""
    tasks = tasks_of(rows)
    by = {(r["task"], r["perception"], r["placing_set"]): r for r in rows}
    body = []
    for perception in dict.fromkeys(r["perception"] for r in rows):
        body.append(heading(perception, 3 * len(tasks)))
        for s in dict.fromkeys(r["placing_set"] for r in rows if r["perception"] == perception):
            cells = []
            for t in tasks:
                r = by.get((t, perception, s))
                cells += [rate_cell(r, "successes", "executed") if r else "--",
                          rate_cell(r, "recall_all_hits", "achievable", "recall_all_low",
                                    "recall_all_high", "recall_all") if r else "--",
                          tex(r["paper"]) if r else ""]
            body.append(SET_TITLES.get(s, tex(s)) + " & " + " & ".join(cells) + " \\\\")
    header = ("$S_f$ & " + " & ".join(f"\\multicolumn{{3}}{{c}}{{{TASK_TITLES[t]}}}"
                                      for t in tasks) + " \\\\\n" +
              " & " + " & ".join(["success & recall & paper"] * len(tasks)) + " \\\\")
    write(f"table3_ablation_{meshes}.tex", tabular(3 * len(tasks), header, body))


def table_in_hand(rows, meshes):
    """Success against the in-hand error σ of x0 (the true environment)."""
    sigmas = list(dict.fromkeys(r["sigma_translation"] for r in rows))
    by = {(r["task"], r["sigma_translation"], r["method"]): r for r in rows}
    body = []
    for t in tasks_of(rows):
        body.append(heading(TASK_TITLES[t], len(sigmas)))
        for method in dict.fromkeys(r["method"] for r in rows if r["task"] == t):
            cells = [rate_cell(by[(t, s, method)], "successes", "executed")
                     if (t, s, method) in by else "--" for s in sigmas]
            body.append(tex(method_title(method)) + " & " + " & ".join(cells) + " \\\\")
    header = "Method & " + " & ".join(f"$\\sigma$ = {1000 * float(s):g}\\,mm"
                                      for s in sigmas) + " \\\\"
    write(f"table4_in_hand_{meshes}.tex", tabular(len(sigmas), header, body))


def failure_cause(reason):
    """A failed trial's reason without its measurements and part numbers, so that trials that
    end alike count together: 'the gripper hits rack_peg_3' -> 'the gripper hits rack_peg',
    'fell: rests on table' -> 'fell', 'the gripper pushed the object 5.6 mm, 0.10 rad' -> 'the
    gripper pushed the object'."""
    head = re.sub(r"_[0-9]+$", "", reason.split(":")[0])
    return re.sub(r"\s*-?[0-9.]+\s*(mm|m|rad|deg)\b.*$", "", head)


def table_failures(rows, meshes):
    """How the failed trials of each method end: each cause (the trial's reason, see
    failure_cause) with the stage it ended in, most frequent first."""
    executed, causes = Counter(), defaultdict(Counter)
    for r in rows:
        if r["method"] not in METHOD_TITLES:
            continue  # the ablation's sets are the discrete search's, counted in its row
        key = (r["task"], r["perception"], r["method"])
        executed[key] += 1
        if r["success"] != "1":
            causes[key][(failure_cause(r["reason"]), r["stage"])] += 1
    body = []
    for t in tasks_of(rows):
        body.append(heading(TASK_TITLES[t], 2))
        for perception in dict.fromkeys(r["perception"] for r in rows):
            for method in METHOD_TITLES:
                if (t, perception, method) not in executed:
                    continue
                ends = causes[(t, perception, method)]
                listed = "; ".join(f"{n} {tex(cause)} ({tex(stage)})" for (cause, stage), n in
                                   sorted(ends.items(), key=lambda item: (-item[1], item[0])))
                body.append(f"{tex(perception)}, {tex(method_title(method))} & "
                            f"{sum(ends.values())}/{executed[(t, perception, method)]} & "
                            f"{listed or '--'} \\\\")
    header = "Perception, method & failed & how they end (stage) \\\\"
    write(f"table5_failures_{meshes}.tex", tabular(2, header, body, "lrp{0.55\\textwidth}"))


def figure_quality(rows):
    """The quality–success relation: the share of candidates achievable per quality bin."""
    fig, axes = plt.subplots(1, len(TASKS), figsize=(11, 3.4), sharey=True)
    for j, t in enumerate(TASKS):
        for meshes in dict.fromkeys(r["meshes"] for r in rows):
            sel = [r for r in rows if r["task"] == t and r["meshes"] == meshes
                   and int(r["candidates"]) > 0]
            x = [(float(r["quality_low"]) + float(r["quality_high"])) / 2 for r in sel]
            y = [int(r["achievable"]) / int(r["candidates"]) for r in sel]
            axes[j].plot(x, y, "o-", label=meshes)
        axes[j].set_title(TASK_TITLES[t])
        axes[j].set_xlabel("grasp quality (bin centre)")
        axes[j].set_xlim(0, 1)
        axes[j].grid(alpha=0.3)
    axes[0].set_ylabel("share achievable")
    axes[0].set_ylim(-0.05, 1.05)
    axes[0].legend()
    fig.tight_layout()
    save(fig, "quality_vs_achievable")


def figure_solvers(success, recall):
    """Success and recall over every achievable candidate against each method's decision time
    per grasp: the solvers judged by trials at equal time."""
    recall_of = {(r["task"], r["perception"], r["method"]): r for r in recall}
    methods = [m for m in dict.fromkeys(r["method"] for r in success)
               if m not in ("vanilla", "sodg")]
    markers = "osD^vP*Xh<>"
    fig, axes = plt.subplots(2, len(TASKS), figsize=(11, 6.2), sharey=True)
    for j, t in enumerate(TASKS):
        for r in success:
            if r["task"] != t or r["method"] not in methods:
                continue
            k = methods.index(r["method"])
            style = dict(color=f"C{k % 10}", marker=markers[k % len(markers)], linestyle="")
            seconds = 1000 * float(r["seconds_per_grasp"])
            axes[0][j].plot(seconds, float(r["success_rate"]), label=r["method"], **style)
            rr = recall_of.get((t, r["perception"], r["method"]))
            if rr:
                axes[1][j].plot(seconds, float(rr["recall_all"]), **style)
        axes[0][j].set_title(TASK_TITLES[t])
        axes[1][j].set_xlabel("decision time per grasp [ms]")
        for row in (0, 1):
            axes[row][j].set_xscale("log")
            axes[row][j].grid(alpha=0.3)
    axes[0][0].set_ylabel("task success")
    axes[1][0].set_ylabel("recall over all achievable")
    axes[0][0].set_ylim(-0.05, 1.05)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 5), fontsize=8)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    save(fig, "solvers_vs_time")


def provenance(manifests):
    """Where every table and figure comes from, and whether the trials are pilots."""
    lines = ["% Written by paper/make_paper.py: where every table and figure comes from.",
             "\\begin{itemize}"]
    for folder, manifest in manifests:
        lines.append(f"\\item \\texttt{{{tex(os.path.relpath(folder, ROOT))}}}: config "
                     f"\\texttt{{{tex(manifest.get('config', '?'))}}}, commit "
                     f"\\texttt{{{tex(manifest.get('commit', '?'))}}}, "
                     f"{tex(str(manifest.get('date', '?'))[:10])}.")
    lines.append("\\end{itemize}")
    pilots = [m for _, m in manifests[:-1] if "pilot" in os.path.basename(m.get("config", ""))]
    if pilots:
        lines.append("The trial tables are pilots' (their configs above), not the full protocol "
                     "of \\texttt{experiments/configs/paper\\_trials.yaml}: fewer scenarios "
                     "and one grasp seed.")
    write("provenance.tex", "\n".join(lines + [""]))


def files_ending(folder, endings):
    if not os.path.isdir(folder):
        return []
    return [os.path.join(folder, n) for n in sorted(os.listdir(folder)) if n.endswith(endings)]


def make(folders, solvers):
    """Reads every input, then writes the tables and figures (after removing the ones an
    earlier run wrote, so none outlives its input)."""
    tables, (solver_success, solver_recall), manifests = read_inputs(folders, solvers)
    for path in files_ending(Output.tables, ".tex") + files_ending(Output.figures,
                                                                   (".pdf", ".png")):
        os.remove(path)
    for meshes in dict.fromkeys(r["meshes"] for r in tables["success"]):
        def only(rows):
            return [r for r in rows if r["meshes"] == meshes]
        table_success(only(tables["success"]), meshes)
        if only(tables["recall"]):
            table_recall(only(tables["recall"]), meshes)
        if only(tables["ablation"]):
            table_ablation(only(tables["ablation"]), meshes)
        if only(tables["in_hand_noise"]):
            table_in_hand(only(tables["in_hand_noise"]), meshes)
        if only(tables["trials"]):
            table_failures(only(tables["trials"]), meshes)
    if tables["quality"]:
        figure_quality(tables["quality"])
    figure_solvers(solver_success, solver_recall)
    provenance(manifests)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trials", nargs="+", default=None,
                        help="paper_trials results folders (default: the full run, else the "
                             "two pilots)")
    parser.add_argument("--solvers", default=os.path.join(DATA, "solver_trials"),
                        help="solver_trials results folder")
    parser.add_argument("--out", default=PAPER, help="folder of tables/ and figures/")
    parser.add_argument("--check", action="store_true",
                        help="write nothing; fail unless OUT/tables is what the inputs give")
    args = parser.parse_args()
    folders = args.trials or default_trials()
    committed = os.path.join(args.out, "tables")
    if args.check:
        with tempfile.TemporaryDirectory() as scratch:
            Output.tables = os.path.join(scratch, "tables")
            Output.figures = os.path.join(scratch, "figures")
            make(folders, args.solvers)
            names = sorted(os.listdir(Output.tables))
            present = os.listdir(committed) if os.path.isdir(committed) else []
            _, differ, missing = filecmp.cmpfiles(Output.tables, committed, names, shallow=False)
            extra = sorted(set(present) - set(names))
            if differ or missing or extra:
                fail(f"{committed} is not what the results give (differ: {differ + missing}, "
                     f"extra: {extra}); run /usr/bin/python3 paper/make_paper.py and commit "
                     "paper/")
        print(f"{committed} is what the results give")
        return
    Output.tables = committed
    Output.figures = os.path.join(args.out, "figures")
    make(folders, args.solvers)
    print(f"wrote {Output.tables} and {Output.figures} from " +
          ", ".join(os.path.relpath(f, ROOT) for f in folders + [args.solvers]))


if __name__ == "__main__":
    main()
