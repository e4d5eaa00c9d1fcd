"""Ctrl-C and kill in the middle of a run: the command ends by the signal and leaves no output
file and no temporary behind (README "Guarantees")."""
import os
import signal
import subprocess
import time

import pytest


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupted_run_leaves_nothing(tmp_path, sig):
    cli = os.environ.get("PLACEGRASP_CLI")
    if not cli:
        pytest.skip("PLACEGRASP_CLI is not set (run these tests through ctest / make test)")
    assert subprocess.run([cli, "demo", "--out", "demo", "--quiet"], cwd=tmp_path,
                          capture_output=True).returncode == 0
    before = sorted(os.listdir(tmp_path))
    # Ipopt on every grasp takes tens of seconds: long enough to be interrupted.
    run = subprocess.Popen([cli, "compare", "demo/scene.yaml", "--methods", "discrete,ipopt",
                            "--out", "summary.csv", "--per-grasp", "per_grasp.csv", "--quiet"],
                           cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    time.sleep(3)
    assert run.poll() is None, "the run ended before it could be interrupted"
    run.send_signal(sig)
    run.wait(timeout=60)
    assert run.returncode == -sig  # ended by the signal itself
    assert sorted(os.listdir(tmp_path)) == before
    assert not [f for f in os.listdir(tmp_path / "demo") if ".tmp." in f]
