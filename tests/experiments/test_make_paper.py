"""paper/make_paper.py on hand-made trial tables: every rate with its interval and count, the
paper's figures beside them, the provenance of each input, and a clear refusal of a folder
without tables."""
import csv
import json
import os
import subprocess
import sys

import pytest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "paper", "make_paper.py")

SUCCESS = ["task", "meshes", "perception", "method", "executed", "successes", "success_rate",
           "ci_low", "ci_high", "seconds_per_grasp", "paper"]
RECALL = ["task", "meshes", "perception", "method", "vanilla_achievable", "recall_vanilla_hits",
          "recall_vanilla", "recall_vanilla_low", "recall_vanilla_high", "achievable",
          "recall_all_hits", "recall_all", "recall_all_low", "recall_all_high", "paper"]


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)


def results(folder, commit):
    os.makedirs(folder)
    write_csv(os.path.join(folder, "success.csv"), SUCCESS, [
        ["mug-hanging", "procedural", "perfect", "vanilla", 4, 1, 0.25, 0.0, 0.5, 0.0001,
         "52/60"],
        ["mug-hanging", "procedural", "perfect", "discrete", 2, 1, 0.5, 0.25, 0.75, 0.0004,
         "58/60"]])
    write_csv(os.path.join(folder, "recall.csv"), RECALL, [
        ["mug-hanging", "procedural", "perfect", "discrete", 3, 2, 0.6667, 0.5, 1.0, 10, 7,
         0.7, 0.6, 0.8, "52/52"]])
    with open(os.path.join(folder, "manifest.json"), "w") as f:
        json.dump({"config": "experiments/configs/tiny.yaml", "commit": commit,
                   "date": "2026-12-23T20:00:00Z"}, f)
    return folder


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def test_tables_hold_each_rate_with_its_interval_count_and_the_papers_figure(tmp_path):
    trials = results(str(tmp_path / "trials"), "abc1234")
    solvers = results(str(tmp_path / "solvers"), "def5678")
    out = tmp_path / "paper"
    done = run("--trials", trials, "--solvers", solvers, "--out", str(out))
    assert done.returncode == 0, done.stderr
    success = (out / "tables" / "table1_success_procedural.tex").read_text()
    assert "Ours, discrete & 0.50 [0.25, 0.75] (1/2)" in success
    assert "Vanilla & 0.25 [0.00, 0.50] (1/4)" in success
    assert "paper's robot, Ours & 58/60" in success
    recall = (out / "tables" / "table2_recall_procedural.tex").read_text()
    assert "0.67 [0.50, 1.00] (2/3) & 0.70 [0.60, 0.80] (7/10)" in recall
    provenance = (out / "tables" / "provenance.tex").read_text()
    assert "abc1234" in provenance and "def5678" in provenance
    assert (out / "figures" / "solvers_vs_time.pdf").exists()


def test_a_folder_without_tables_is_refused_by_name(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    solvers = results(str(tmp_path / "solvers"), "def5678")
    done = run("--trials", str(empty), "--solvers", solvers, "--out", str(tmp_path / "paper"))
    assert done.returncode != 0
    assert f"{empty}/success.csv is missing" in done.stderr
    assert not (tmp_path / "paper").exists()


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))
