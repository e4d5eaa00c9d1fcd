"""Experiments as shards (README "Experiments as shards"): the serial run, `--jobs 2` and a Dask
LocalCluster of 2 workers merge to the same bytes; a run killed after some shards resumes; a
worker killed in mid-shard loses nothing; an edited config makes the old shards refuse; a
failing shard is reported by its ID while the others finish."""
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

TABLES = ["success.csv", "recall.csv", "ablation.csv", "per_grasp.csv"]
CONFIG = """experiment: paper_tables
tasks: [mug-hanging, mug-placing]
meshes: [procedural]
scenarios: 2
seed: 1
grasps: 20
top_k: 4
methods: [vanilla, sodg, discrete]
ablation_tasks: [mug-hanging]
ablation_sets: [L, R]
noise: {draws: 4}
"""
SHARDS = ["mug-hanging.procedural.0", "mug-hanging.procedural.1", "mug-placing.procedural.0",
          "mug-placing.procedural.1"]


def cli():
    path = os.environ.get("PLACEGRASP_CLI")
    if not path:
        pytest.skip("PLACEGRASP_CLI is not set (run these tests through ctest / make test)")
    return path


def experiment(config, out, *extra):
    return subprocess.run([cli(), "experiment", str(config), "--out", str(out), "--quiet", *extra],
                          capture_output=True, text=True)


def dask(config, out, *extra):
    return subprocess.Popen([sys.executable, "-m", "placegrasp.distributed", str(config), "--out",
                             str(out), "--workers", "2", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def tables(out):
    return {name: (out / name).read_bytes() for name in TABLES}


def no_temporaries(out):
    return not [f for f in os.listdir(out / "shards") if ".tmp." in f]


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """The serial run's folder and tables."""
    root = tmp_path_factory.mktemp("serial")
    (root / "c.yaml").write_text(CONFIG)
    run = experiment(root / "c.yaml", root / "out")
    assert run.returncode == 0, run.stderr
    assert sorted(os.listdir(root / "out" / "shards")) == [s + ".json" for s in SHARDS]
    return root, tables(root / "out")


def test_shards_are_listed_in_merge_order(serial):
    root, _ = serial
    listed = experiment(root / "c.yaml", root / "fresh", "--list-shards")
    assert listed.stdout.split() == SHARDS
    assert experiment(root / "c.yaml", root / "out", "--list-shards", "--pending").stdout == ""


def test_jobs_and_dask_merge_to_the_serial_tables(serial, tmp_path):
    root, expected = serial
    run = experiment(root / "c.yaml", tmp_path / "jobs", "--jobs", "2")
    assert run.returncode == 0, run.stderr
    assert tables(tmp_path / "jobs") == expected
    driver = dask(root / "c.yaml", tmp_path / "dask")
    out, err = driver.communicate(timeout=600)
    assert driver.returncode == 0, out + err
    assert tables(tmp_path / "dask") == expected
    # A merge alone rebuilds the same tables from the shard files.
    os.remove(tmp_path / "dask" / "success.csv")
    assert experiment(root / "c.yaml", tmp_path / "dask", "--merge").returncode == 0
    assert tables(tmp_path / "dask") == expected


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_a_killed_run_resumes_and_ends_identical(serial, tmp_path, jobs):
    root, expected = serial
    out = tmp_path / "out"
    run = subprocess.Popen([cli(), "experiment", str(root / "c.yaml"), "--out", str(out),
                            "--quiet", "--jobs", jobs],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while run.poll() is None and not (out / "shards").is_dir():
        time.sleep(0.05)
    while run.poll() is None and not os.listdir(out / "shards"):
        time.sleep(0.05)
    run.send_signal(signal.SIGINT)
    run.wait(timeout=60)
    assert run.returncode == -signal.SIGINT, "the run ended before it could be interrupted"
    time.sleep(1)  # with --jobs, the children end on their parent's death
    assert not shard_processes(root / "c.yaml")
    assert no_temporaries(out)
    kept = len([f for f in os.listdir(out / "shards") if f.endswith(".json")])
    assert 1 <= kept < len(SHARDS)
    assert not (out / "success.csv").exists()
    resumed = subprocess.run([cli(), "experiment", str(root / "c.yaml"), "--out", str(out)],
                             capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    assert f"{kept} of {len(SHARDS)} shards are done already" in resumed.stdout
    assert tables(out) == expected


def shard_processes(config):
    """(pid, parent pid) of every placegrasp process running a shard of `config`."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                argv = f.read().split(b"\0")
            with open(f"/proc/{pid}/stat") as f:
                parent = int(f.read().rsplit(")", 1)[1].split()[1])
        except OSError:
            continue
        if b"--shard" in argv and str(config).encode() in argv:
            found.append((int(pid), parent))
    return found


def test_a_worker_killed_in_mid_shard_loses_nothing(serial, tmp_path):
    root, expected = serial
    config = tmp_path / "c.yaml"
    shutil.copy(root / "c.yaml", config)
    driver = dask(config, tmp_path / "out")
    victims = []
    while driver.poll() is None and not victims:
        victims = shard_processes(config)
        time.sleep(0.05)
    assert victims, "the run ended before a worker could be killed"
    shard, worker = victims[0]
    os.kill(worker, signal.SIGKILL)  # the machine goes: the worker and the shard it runs
    os.kill(shard, signal.SIGKILL)
    out, err = driver.communicate(timeout=600)
    assert driver.returncode == 0, out + err
    assert tables(tmp_path / "out") == expected
    assert no_temporaries(tmp_path / "out")


def test_an_edited_config_makes_the_old_shards_refuse(serial, tmp_path):
    root, _ = serial
    shutil.copytree(root / "out", tmp_path / "out")
    config = tmp_path / "c.yaml"
    config.write_text(CONFIG.replace("grasps: 20", "grasps: 21"))
    for extra in ([], ["--merge"], ["--list-shards"]):
        run = experiment(config, tmp_path / "out", *extra)
        assert run.returncode == 2
        assert "stale shard: the config or a scene file it names has changed" in run.stderr
        assert "mug-hanging.procedural.0.json" in run.stderr
    other_commit = experiment(root / "c.yaml", tmp_path / "out", "--commit", "abc1234")
    assert "it was written by commit unknown, and this run is commit abc1234" in other_commit.stderr
    driver = dask(config, tmp_path / "out")
    out, err = driver.communicate(timeout=600)
    assert driver.returncode != 0 and "stale shard" in err


@pytest.mark.parametrize("engine", ["serial", "jobs", "dask"])
def test_a_failing_shard_is_reported_and_the_others_finish(serial, tmp_path, engine):
    root, _ = serial
    out = tmp_path / "out"
    os.makedirs(out / "shards" / "mug-placing.procedural.0.json")  # its file cannot be written
    if engine != "dask":
        run = experiment(root / "c.yaml", out, "--jobs", "2" if engine == "jobs" else "1")
        code, err = run.returncode, run.stderr
    else:
        driver = dask(root / "c.yaml", out)
        _, err = driver.communicate(timeout=600)
        code = driver.returncode
    assert code != 0
    assert "1 of 4 shards failed" in err and "mug-placing.procedural.0" in err
    written = sorted(f for f in os.listdir(out / "shards") if f.endswith(".json"))
    assert written == [s + ".json" for s in SHARDS]  # three files and the directory
    assert not (out / "success.csv").exists()


def test_two_shards_with_one_id_are_refused(tmp_path):
    config = tmp_path / "c.yaml"
    config.write_text(CONFIG.replace("[mug-hanging, mug-placing]", "[mug-hanging, mug-hanging]"))
    run = experiment(config, tmp_path / "out")
    assert run.returncode == 2
    assert run.stderr == (f"placegrasp: error: {config}: two shards share the ID "
                          "'mug-hanging.procedural.0': list each task, scene and setting once\n")
    assert not (tmp_path / "out").exists()
