"""paper/make_paper.py on hand-made trial tables: every rate with its interval and count in its
task's column, the paper's figures beside them, the ablation, in-hand and failure tables, the
provenance of each input, --check passing on its own output and failing on a changed table, and
clear refusals of a folder without tables, a table without a column and a row given twice."""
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
ABLATION = ["task", "meshes", "perception", "placing_set", "executed", "successes",
            "success_rate", "ci_low", "ci_high", "achievable", "recall_all_hits", "recall_all",
            "recall_all_low", "recall_all_high", "paper"]
IN_HAND = ["task", "meshes", "sigma_translation", "method", "executed", "successes",
           "success_rate", "ci_low", "ci_high"]
TRIALS = ["task", "meshes", "scenario", "grasp_seed", "perception", "method", "grasp", "quality",
          "achievable", "success", "stage", "reason", "position_error"]


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)


def results(folder, commit, meshes="procedural", success_header=SUCCESS):
    os.makedirs(folder)
    write_csv(os.path.join(folder, "success.csv"), success_header, [
        ["mug-hanging", meshes, "perfect", "vanilla", 4, 1, 0.25, 0.0, 0.5, 0.0001, "52/60"],
        ["mug-hanging", meshes, "perfect", "discrete", 2, 1, 0.5, 0.25, 0.75, 0.0004, "58/60"],
        ["connector-insertion", meshes, "perfect", "discrete", 5, 4, 0.8, 0.6, 1.0, 0.0002,
         "57/58"]])
    write_csv(os.path.join(folder, "recall.csv"), RECALL, [
        ["mug-hanging", meshes, "perfect", "discrete", 3, 2, 0.6667, 0.5, 1.0, 10, 7, 0.7, 0.6,
         0.8, "52/52"]])
    write_csv(os.path.join(folder, "ablation.csv"), ABLATION, [
        ["mug-hanging", meshes, "perfect", "L", 6, 3, 0.5, 0.3, 0.7, 10, 4, 0.4, 0.2, 0.6,
         "57/60"]])
    write_csv(os.path.join(folder, "in_hand_noise.csv"), IN_HAND, [
        ["connector-insertion", meshes, 0.002, "discrete", 8, 2, 0.25, 0.1, 0.4]])
    write_csv(os.path.join(folder, "trials.csv"), TRIALS, [
        ["mug-hanging", meshes, 0, 0, "perfect", "discrete", 0, 0.9, 1, 1, "done", "ok", 0.01],
        ["mug-hanging", meshes, 0, 0, "perfect", "discrete", 1, 0.8, 1, 0, "place",
         "the gripper hits rack_peg_3", 0.02],
        ["mug-hanging", meshes, 1, 0, "perfect", "discrete", 1, 0.8, 0, 0, "place",
         "the gripper hits rack_peg_0", 0.02],
        ["mug-hanging", meshes, 1, 0, "perfect", "discrete", 2, 0.7, 1, 0, "settle",
         "fell: rests on table", 0.2],
        ["mug-hanging", meshes, 1, 0, "perfect", "discrete", 3, 0.7, 1, 0, "approach",
         "the gripper pushed the object 5.6 mm, 0.10 rad", 0.01],
        ["mug-hanging", meshes, 1, 0, "perfect", "ablation L", 2, 0.7, 1, 0, "settle",
         "fell: rests on table", 0.2]])
    with open(os.path.join(folder, "manifest.json"), "w") as f:
        json.dump({"config": "experiments/configs/tiny_pilot.yaml", "commit": commit,
                   "date": "2026-12-23T20:00:00Z"}, f)
    return folder


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


@pytest.fixture
def made(tmp_path):
    trials = results(str(tmp_path / "trials"), "abc1234")
    solvers = results(str(tmp_path / "solvers"), "def5678")
    out = tmp_path / "paper"
    done = run("--trials", trials, "--solvers", solvers, "--out", str(out))
    assert done.returncode == 0, done.stderr
    return trials, solvers, out


def test_tables_hold_each_rate_with_its_interval_count_and_the_papers_figure(made):
    _, _, out = made
    success = (out / "tables" / "table1_success_procedural.tex").read_text()
    # Hanging is the first column, insertion the second (the paper's task order).
    assert "Ours, discrete & 0.50 [0.25, 0.75] (1/2) & 0.80 [0.60, 1.00] (4/5)" in success
    assert "Vanilla & 0.25 [0.00, 0.50] (1/4) & --" in success
    assert "paper's robot, Ours & 58/60 & 57/58" in success
    recall = (out / "tables" / "table2_recall_procedural.tex").read_text()
    assert "0.67 [0.50, 1.00] (2/3) & 0.70 [0.60, 0.80] (7/10)" in recall
    ablation = (out / "tables" / "table3_ablation_procedural.tex").read_text()
    assert "$L$ & 0.50 [0.30, 0.70] (3/6) & 0.40 [0.20, 0.60] (4/10) & 57/60" in ablation
    in_hand = (out / "tables" / "table4_in_hand_procedural.tex").read_text()
    assert "$\\sigma$ = 2\\,mm" in in_hand and "0.25 [0.10, 0.40] (2/8)" in in_hand
    # Failures count by cause, without part numbers and measurements; the ablation's sets are
    # not methods of their own.
    failures = (out / "tables" / "table5_failures_procedural.tex").read_text()
    assert ("perfect, Ours, discrete & 4/5 & 2 the gripper hits rack\\_peg (place); "
            "1 fell (settle); 1 the gripper pushed the object (approach) \\\\") in failures
    assert "ablation" not in failures
    provenance = (out / "tables" / "provenance.tex").read_text()
    assert "abc1234" in provenance and "def5678" in provenance
    assert "tiny\\_pilot.yaml" in provenance and "pilots'" in provenance
    assert (out / "figures" / "solvers_vs_time.pdf").exists()


def test_check_passes_on_its_own_tables_and_fails_on_a_changed_one(made):
    trials, solvers, out = made
    check = ["--trials", trials, "--solvers", solvers, "--out", str(out), "--check"]
    assert run(*check).returncode == 0
    table = out / "tables" / "table1_success_procedural.tex"
    table.write_text(table.read_text().replace("(1/2)", "(2/2)"))
    done = run(*check)
    assert done.returncode != 0
    assert "table1_success_procedural.tex" in done.stderr and "is not what the results give" \
        in done.stderr


def test_a_table_left_by_an_earlier_run_is_removed(made, tmp_path):
    trials, solvers, out = made
    stale = out / "tables" / "table3_ablation_real.tex"
    stale.write_text("old")
    assert run("--trials", trials, "--solvers", solvers, "--out", str(out)).returncode == 0
    assert not stale.exists()


def test_a_folder_without_tables_is_refused_by_name(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    solvers = results(str(tmp_path / "solvers"), "def5678")
    done = run("--trials", str(empty), "--solvers", solvers, "--out", str(tmp_path / "paper"))
    assert done.returncode != 0
    assert f"{empty}/success.csv is missing" in done.stderr
    assert not (tmp_path / "paper").exists()


def test_a_table_without_a_column_is_refused_before_anything_is_written(tmp_path):
    trials = results(str(tmp_path / "trials"), "abc1234")
    solvers = results(str(tmp_path / "solvers"), "def5678",
                      success_header=[c if c != "seconds_per_grasp" else "seconds"
                                      for c in SUCCESS])
    done = run("--trials", trials, "--solvers", solvers, "--out", str(tmp_path / "paper"))
    assert done.returncode != 0
    assert "success.csv has no column seconds_per_grasp" in done.stderr
    assert "Traceback" not in done.stderr
    assert not (tmp_path / "paper").exists()


def test_a_row_given_by_two_folders_is_refused(tmp_path):
    one = results(str(tmp_path / "one"), "abc1234")
    two = results(str(tmp_path / "two"), "abc1234")
    done = run("--trials", one, two, "--solvers", one, "--out", str(tmp_path / "paper"))
    assert done.returncode != 0
    assert "both have the success row mug-hanging, procedural, perfect, vanilla" in done.stderr


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))
