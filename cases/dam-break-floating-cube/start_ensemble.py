#!/usr/bin/env python3
"""The flagship's events over starts of the cube a fraction of a spacing apart.

Which way the strike on obstacle 2 sends the cube decides the later events (passing the obstacle,
moving back), and a 1 mm shift of its start changes that (README, "Status"). One run cannot
validate those events; this runs the scene once per start y and impact model, with `flotsam run`
and the scene's own validation events, and collates each run's events.csv:

    start_ensemble.py --flotsam build/flotsam -o out/ensemble \
        [--y 0.307 0.308 0.309 0.310 0.311 0.313] [--models boundary-force bullet] \
        [--set KEY=VALUE ...] [--threads 2]

It writes OUT/ensemble.csv (model, y, event, reference_s, run_s, error_s; run_s empty where the
run never reached the event) and prints, per model and event, how many runs reached it and the
range of their times, beside the reference's. Each run is in OUT/<model>-y<Y>. A run that stops
early (exit code not 0) is reported and left out. Python 3, no packages.
"""
import argparse
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "scene.yaml")
CUBE_X, CUBE_Z = 2.532, 0.027  # the scene's start of the cube; only y is varied


def read_events(path):
    """event -> (reference_s, run_s), None where a time is absent."""
    def time(text):
        try:
            value = float(text)
        except ValueError:
            return None
        return None if value != value else value  # NaN: never reached
    with open(path, newline="") as f:
        return {r["event"]: (time(r["reference_s"]), time(r["run_s"])) for r in csv.DictReader(f)}


def run_one(args, model, y):
    out = os.path.join(args.out, "%s-y%.4f" % (model, y))
    command = [args.flotsam, "run", SCENE, "-o", out, "--quiet", "--threads", str(args.threads),
               "--set", "impact.model=" + model,
               "--set", "bodies.1.position=[%.6f,%.6f,%.6f]" % (CUBE_X, y, CUBE_Z)]
    for s in args.set:
        command += ["--set", s]
    print("running", model, "y =", y, "->", out, flush=True)
    code = subprocess.call(command)
    if code != 0:
        print("  stopped with exit code %d: left out (see %s/run.log)" % (code, out), flush=True)
        return None
    return read_events(os.path.join(out, "events.csv"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--flotsam", required=True, help="the flotsam executable")
    parser.add_argument("-o", "--out", required=True, help="output folder")
    parser.add_argument("--y", type=float, nargs="+",
                        default=[0.307, 0.308, 0.309, 0.310, 0.311, 0.313],
                        help="start y of the cube's centre [m] (scene: 0.309)")
    parser.add_argument("--models", nargs="+", default=["boundary-force", "bullet"])
    parser.add_argument("--set", action="append", default=[], help="scene override KEY=VALUE")
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    results = {}  # (model, y) -> events
    for model in args.models:
        for y in args.y:
            events = run_one(args, model, y)
            if events is not None:
                results[(model, y)] = events
    if not results:
        sys.exit("no run finished")

    with open(os.path.join(args.out, "ensemble.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["model", "y", "event", "reference_s", "run_s", "error_s"])
        for (model, y), events in results.items():
            for name, (ref, t) in events.items():
                error = "" if ref is None or t is None else "%.4f" % (t - ref)
                w.writerow([model, "%.4f" % y, name, "" if ref is None else ref,
                            "" if t is None else "%.4f" % t, error])

    names = list(next(iter(results.values())).keys())
    print("\n| model | event | reference [s] | runs that reached it | their times [s] |")
    print("|---|---|---|---|---|")
    for model in args.models:
        runs = [e for (m, _), e in results.items() if m == model]
        for name in names:
            times = sorted(e[name][1] for e in runs if e[name][1] is not None)
            ref = runs[0][name][0]
            span = "%.2f-%.2f" % (times[0], times[-1]) if times else "-"
            print("| %s | %s | %s | %d of %d | %s |" % (model, name, "" if ref is None else ref,
                                                       len(times), len(runs), span))
    print("\nwrote", os.path.join(args.out, "ensemble.csv"))


if __name__ == "__main__":
    main()
