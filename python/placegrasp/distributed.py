"""Runs an experiment's shards on a Dask cluster, then merges them (README "Experiments as shards").

    python3 -m placegrasp.distributed CONFIG --out DIR [--scheduler tcp://HOST:8786 |
        --scheduler-file FILE] [--workers 2] [--sweep] [--commit C] [--placegrasp PATH]

Every shard still to run becomes one task, which runs `placegrasp experiment CONFIG --out DIR
--shard ID` on a worker. The workers write the shard files themselves, so DIR must be shared
storage that every worker sees at the same path, as must the config, the files it names and the
executable. When all shards are there, the client merges them with `--merge`.

Without --scheduler or --scheduler-file the driver starts a LocalCluster of --workers processes
on this machine. The scheduler reruns the task of a worker that dies in mid-shard on another
worker. A shard that fails is reported with its ID and error while the others finish; nothing
is merged then, and a rerun runs only the shards that have no file yet.
"""
import argparse
import contextlib
import os
import shutil
import subprocess
import sys
import time


class ShardFailed(Exception):
    """A shard's command ended with an error; the message is its last line of output."""


def find_cli(explicit=None):
    """The placegrasp executable: --placegrasp, $PLACEGRASP_CLI, the build tree's beside this
    package (build/python/placegrasp -> build/cli/placegrasp), or placegrasp on the PATH."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [explicit, os.environ.get("PLACEGRASP_CLI"),
                  os.path.join(here, "..", "..", "cli", "placegrasp"), shutil.which("placegrasp")]
    for path in candidates:
        if path and os.path.isfile(path) and os.access(path, os.X_OK):
            return os.path.abspath(path)
    raise SystemExit("placegrasp.distributed: error: cannot find the placegrasp executable: "
                     "build it (make build) or pass --placegrasp PATH")


def experiment_command(cli, args, *extra):
    """The command line of `placegrasp experiment` (or `sweep`) on this run's config and DIR."""
    return [cli, "sweep" if args.sweep else "experiment", args.config, "--out", args.out,
            "--commit", args.commit, *extra]


def run_shard(command, shard):
    """Runs one shard on a worker; returns (shard, worker address, seconds)."""
    from distributed import get_worker
    start = time.monotonic()
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        lines = [line for line in done.stdout.splitlines() if line.strip()]
        raise ShardFailed(lines[-1] if lines else f"exit status {done.returncode}")
    return shard, get_worker().address, time.monotonic() - start


def pending_shards(cli, args):
    listed = subprocess.run(experiment_command(cli, args, "--list-shards", "--pending"),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if listed.returncode != 0:
        raise SystemExit(listed.stderr.strip() or f"--list-shards failed ({listed.returncode})")
    return listed.stdout.split()


@contextlib.contextmanager
def connect(args):
    """A client of the scheduler the arguments name, or of a LocalCluster closed at the end."""
    from distributed import Client, LocalCluster
    if args.scheduler or args.scheduler_file:
        with Client(args.scheduler, scheduler_file=args.scheduler_file, timeout=30) as client:
            yield client
        return
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        yield client


def run_on(client, cli, args, shards):
    """Submits one task per shard and reports each as it ends; returns the failed ones."""
    from distributed import as_completed
    # pure=False: a shard is work to do, not a value to cache. When a worker dies, the scheduler
    # runs its task again elsewhere (distributed.scheduler.allowed-failures); the dead worker's
    # shard process, if it lives on, writes the same file, by rename.
    futures = {client.submit(run_shard, experiment_command(cli, args, "--shard", s, "--quiet"),
                             s, key=f"shard-{s}", pure=False): s for s in shards}
    failures = []
    for done, future in enumerate(as_completed(futures), 1):
        shard = futures[future]
        try:
            _, worker, seconds = future.result()
            print(f"[{done}/{len(shards)}] {shard} done on {worker} ({seconds:.1f} s)", flush=True)
        except Exception as error:  # ShardFailed, KilledWorker, ...
            failures.append((shard, f"{type(error).__name__}: {error}"))
            print(f"[{done}/{len(shards)}] {shard} FAILED: {error}", flush=True)
    return failures


def run(args):
    """Runs the pending shards on the cluster and merges; returns the exit status."""
    cli = find_cli(args.placegrasp)
    args.config, args.out = os.path.abspath(args.config), os.path.abspath(args.out)
    shards = pending_shards(cli, args)
    print(f"{len(shards)} shards to run", flush=True)
    failures = []
    if shards:
        try:
            with connect(args) as client:
                failures = run_on(client, cli, args, shards)
        except (OSError, TimeoutError) as error:
            where = args.scheduler or args.scheduler_file or "a LocalCluster"
            raise SystemExit(f"placegrasp.distributed: error: cannot reach {where} ({error}): "
                             "check that the scheduler runs and its address")
    if failures:
        print(f"placegrasp.distributed: error: {len(failures)} of {len(shards)} shards failed, "
              "so nothing was merged; the other shards' files are kept, and a rerun runs only "
              "the failed ones:", file=sys.stderr)
        for shard, error in failures:
            print(f"  {shard}: {error}", file=sys.stderr)
        return 1
    return subprocess.run(experiment_command(cli, args, "--merge")).returncode


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m placegrasp.distributed",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("config", help="experiment file (YAML)")
    parser.add_argument("--out", required=True, help="output folder, on storage every worker sees")
    parser.add_argument("--scheduler", help="a running scheduler's address, tcp://HOST:8786 "
                        "(default: a LocalCluster on this machine)")
    parser.add_argument("--scheduler-file", help="the file a scheduler wrote its address to "
                        "(dask-scheduler --scheduler-file, as in a Slurm job)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    parser.add_argument("--sweep", action="store_true", help="the config's sweep (placegrasp sweep)")
    parser.add_argument("--commit", default="unknown", help="code version recorded in the shards")
    parser.add_argument("--placegrasp", help="the placegrasp executable (default: the build's)")
    args = parser.parse_args(argv)
    if args.workers < 1:
        parser.error("--workers must be 1 or more")
    if args.scheduler and args.scheduler_file:
        parser.error("give --scheduler or --scheduler-file, not both")
    return run(args)


if __name__ == "__main__":
    sys.exit(main())
