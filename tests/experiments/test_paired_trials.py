"""experiments/evaluation/paired_trials.py on hand-made trials."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SCRIPT = os.path.join(ROOT, "experiments", "evaluation", "paired_trials.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import paired_trials  # noqa: E402

HEADER = ",".join(paired_trials.COLUMNS)


def row(method, grasp, success, perception="sensed", scenario=0, stage=None):
    stage = stage or ("done" if success else "settle")
    reason = "" if success else "fell: rests on table"
    return "mug-hanging,real,%d,0,%s,%s,%d,0.7,0,%d,%s,%s,0.001" % (
        scenario, perception, method, grasp, success, stage, reason)


# Grasps 1-3 fall at a's witness and hang at b's, grasp 4 the other way round, grasp 5 hangs at
# both, grasp 6 only a executes; a perfect-perception pair that differs is left out by the filter.
ROWS = [row("a", 1, 0), row("b", 1, 1), row("a", 2, 0), row("b", 2, 1), row("a", 3, 0, scenario=1),
        row("b", 3, 1, scenario=1), row("a", 4, 1), row("b", 4, 0, stage="retreat"),
        row("a", 5, 1), row("b", 5, 1), row("a", 6, 1), row("a", 7, 0, "perfect"),
        row("b", 7, 1, "perfect")]


def test_the_sign_test_by_hand():
    assert paired_trials.sign_test(5, 0) == pytest.approx(2 / 32)
    assert paired_trials.sign_test(3, 1) == pytest.approx(2 * 5 / 16)
    assert paired_trials.sign_test(1, 1) == 1.0
    assert paired_trials.sign_test(0, 0) == 1.0


def test_pairs_count_same_grasp_scenario_and_perception(tmp_path):
    path = tmp_path / "trials.csv"
    path.write_text(HEADER + "\n" + "\n".join(ROWS) + "\n")
    outcome, ends, count_a, count_b = paired_trials.pair(
        paired_trials.read_trials(str(path)), "a", "b", perception="sensed")
    assert (count_a, count_b) == (6, 5)
    assert outcome[(True, True)] == 1 and outcome[(False, True)] == 3
    assert outcome[(True, False)] == 1 and outcome[(False, False)] == 0
    assert ends["a"] == {"settle: fell: rests on table": 3}
    assert ends["b"] == {"retreat: fell: rests on table": 1}


def test_a_folder_of_shard_files_reads_as_its_trials(tmp_path):
    for k, rows in enumerate((ROWS[:6], ROWS[6:])):
        (tmp_path / ("s%d.json" % k)).write_text(
            json.dumps({"result": {"trials": "\n".join(rows) + "\n"}}))
    out = subprocess.run([sys.executable, SCRIPT, str(tmp_path), "--a", "a", "--b", "b",
                          "--perception", "sensed"], capture_output=True, text=True, check=True)
    assert "; 5 pairs" in out.stdout
    assert "only a 1, only b 3" in out.stdout
    assert "p = 0.62" in out.stdout


def test_a_row_without_trials_is_one_sentence(tmp_path):
    path = tmp_path / "trials.csv"
    path.write_text(HEADER + "\n" + "\n".join(ROWS) + "\n")
    out = subprocess.run([sys.executable, SCRIPT, str(path), "--a", "a", "--b", "sodg"],
                         capture_output=True, text=True)
    assert out.returncode != 0
    assert out.stderr.strip() == "paired_trials: no trials of row 'sodg'"
