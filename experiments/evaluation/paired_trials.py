#!/usr/bin/python3
"""Pairs two method rows of the paper's protocol on trials, grasp by grasp.

Two rows that execute the same grasp of the same scenario and grasp seed under the same
perception saw the same candidates, estimates and cameras, so where their trials differ, the
method's placement made the difference. This counts the pairs, the four outcomes and the exact
two-sided sign test over the discordant pairs (under the null hypothesis, either row wins a
discordant pair with probability 1/2), and how the discordant trials that failed ended.

    /usr/bin/python3 experiments/evaluation/paired_trials.py RESULTS --a ROW --b ROW
        [--perception sensed] [--task mug-hanging] [--meshes real]

RESULTS is a trials.csv or a folder of shard files (an experiment's shards/, merged or not).
ROW is a method row's name in trials.csv: vanilla, sodg, discrete, "discrete nominal-outward".
"""
import argparse
import csv
import io
import json
import math
import os
import signal
import sys
from collections import Counter

KEY = ("task", "meshes", "scenario", "grasp_seed", "perception", "grasp")
# trials.csv's columns; a shard file's trials are its rows without the header.
COLUMNS = ("task,meshes,scenario,grasp_seed,perception,method,grasp,quality,achievable,success,"
           "stage,reason,position_error").split(",")


def read_trials(path):
    """The rows of a trials.csv, or of every shard file's trials in a folder, as dicts."""
    if os.path.isdir(path):
        names = sorted(n for n in os.listdir(path) if n.endswith(".json"))
        if not names:
            raise ValueError("%s holds no shard files (*.json)" % path)
        rows = []
        for name in names:
            with open(os.path.join(path, name)) as f:
                shard = json.load(f)
            try:
                trials = shard["result"]["trials"]
            except (KeyError, TypeError):
                raise ValueError("%s: not a shard file of the protocol on trials (no "
                                 "result.trials)" % os.path.join(path, name))
            rows += list(csv.DictReader(io.StringIO(trials), fieldnames=COLUMNS))
        return rows
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def sign_test(wins_a, wins_b):
    """Exact two-sided sign test: P(a split at least this uneven) when each side wins with 1/2."""
    n = wins_a + wins_b
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, k) for k in range(min(wins_a, wins_b) + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def pair(rows, a, b, perception=None, task=None, meshes=None):
    """Outcome counts of the pairs of rows `a` and `b`, and the failed trials' ends by side."""
    wanted = [r for r in rows if (perception is None or r["perception"] == perception)
              and (task is None or r["task"] == task) and (meshes is None or r["meshes"] == meshes)]
    by_row = {a: {}, b: {}}
    for r in wanted:
        if r["method"] in by_row:
            key = tuple(r[k] for k in KEY)
            if key in by_row[r["method"]]:
                raise ValueError("row %s executes grasp %s twice" % (r["method"], key))
            by_row[r["method"]][key] = r
    for name, executed in by_row.items():
        if not executed:
            raise ValueError("no trials of row '%s'%s" % (
                name, "" if perception is None else " under %s perception" % perception))
    outcome = Counter()
    ends = {a: Counter(), b: Counter()}
    for key in sorted(by_row[a].keys() & by_row[b].keys()):
        ra, rb = by_row[a][key], by_row[b][key]
        sa, sb = ra["success"] == "1", rb["success"] == "1"
        outcome[(sa, sb)] += 1
        if sa != sb:
            failed = rb if sa else ra
            ends[failed["method"]][failed["stage"] + ": " + failed["reason"]] += 1
    return outcome, ends, len(by_row[a]), len(by_row[b])


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", help="a trials.csv or a folder of shard files")
    parser.add_argument("--a", required=True, help="one method row")
    parser.add_argument("--b", required=True, help="the other method row")
    parser.add_argument("--perception")
    parser.add_argument("--task")
    parser.add_argument("--meshes")
    args = parser.parse_args(argv)
    try:
        outcome, ends, count_a, count_b = pair(read_trials(args.results), args.a, args.b,
                                               args.perception, args.task, args.meshes)
    except (OSError, ValueError, KeyError) as e:
        sys.exit("paired_trials: %s" % e)
    pairs = sum(outcome.values())
    only_a, only_b = outcome[(True, False)], outcome[(False, True)]
    print("%s: %d trials, %s: %d trials; %d pairs (same grasp, scenario, grasp seed and "
          "perception)" % (args.a, count_a, args.b, count_b, pairs))
    print("  both succeed %d, only %s %d, only %s %d, neither %d" % (
        outcome[(True, True)], args.a, only_a, args.b, only_b, outcome[(False, False)]))
    print("  %s succeeds in %d of the pairs, %s in %d" % (
        args.a, outcome[(True, True)] + only_a, args.b, outcome[(True, True)] + only_b))
    print("  exact two-sided sign test over the %d discordant pairs: p = %.2g" % (
        only_a + only_b, sign_test(only_a, only_b)))
    for name in (args.a, args.b):
        for end, count in ends[name].most_common():
            print("  %s fails where the other succeeds, %d: %s" % (name, count, end))


if __name__ == "__main__":
    # Output cut short by `| head` ends the script quietly, as it does a command line tool.
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    main(sys.argv[1:])
