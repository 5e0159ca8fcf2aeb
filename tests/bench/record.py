#!/usr/bin/env python3
"""Keeps flotsam's speed record (issue #6): appends measured rows to tests/bench/results/.

  python3 tests/bench/record.py history [--machine NAME] [--repeats 5]
      `flotsam bench --particles 100000 --steps 100 --threads T` and the C yardstick on the same
      particles and threads (T = 1 and every core), interleaved REPEATS times; appends the
      medians and bests, their ratios and the stage shares of the best run to results/NAME.csv.
  python3 tests/bench/record.py scaling [--machine NAME] [--repeats 3]
      the same bench for 10^4, 10^5 and 10^6 particles on 1 .. T threads; appends to
      results/NAME-scaling.csv (particle-steps/s, per-thread efficiency, memory per particle).

Run from the repository root after building (build/ by default, --build DIR otherwise). NAME
defaults to the host name. Medians and bests (other work on a shared machine only ever slows a
run, so the best is the least disturbed), with the load average when the row was taken.
"""
import argparse
import csv
import datetime
import json
import os
import platform
import socket
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


COMMIT = None


def commit():
    if COMMIT:
        return COMMIT
    try:
        out = subprocess.run(["git", "-C", HERE, "describe", "--always", "--dirty"],
                             capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


WAIT_POLICY = "passive"


def run_json(cmd):
    # Passive OpenMP waiting, for both programs: on a machine shared with other work, threads
    # that spin at barriers take the core from the thread they wait for (flotsam bench on 2
    # threads of a loaded 2-core machine: 0.47 M particle-steps/s spinning, 1.95 M passive).
    env = dict(os.environ, OMP_WAIT_POLICY=WAIT_POLICY)
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


def flotsam_bench(build, particles, steps, threads):
    return run_json([os.path.join(build, "flotsam"), "bench", "--particles", str(particles),
                     "--steps", str(steps), "--threads", str(threads)])


def yardstick(build, particles, steps, threads):
    return run_json([os.path.join(build, "tests", "bench", "yardstick_wcsph"), str(particles),
                     str(steps), str(threads)])


def append(path, row):
    rows = []
    if os.path.exists(path):
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    fields = list(rows[0].keys()) if rows else []
    fields += [k for k in row if k not in fields]  # a new column: earlier rows leave it empty
    rows.append(row)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, restval="")
        w.writeheader()
        w.writerows(rows)
    print(f"appended to {os.path.relpath(path)}: {row}")


def load_average():
    try:
        return round(os.getloadavg()[0], 2)
    except OSError:
        return ""


def history(a):
    cores = a.threads or os.cpu_count()
    for threads in sorted({1, cores}):
        runs, yard = [], []
        for _ in range(a.repeats):  # interleaved, so that both see the same load
            runs.append(flotsam_bench(a.build, 100000, 100, threads))
            yard.append(yardstick(a.build, 100000, 100, threads))
        med = statistics.median
        best = max(runs, key=lambda r: r["particle_steps_per_s"])
        total = sum(best["stages_s"].values())
        f_med = med(r["particle_steps_per_s"] for r in runs)
        y_med = med(r["particle_steps_per_s"] for r in yard)
        f_max = best["particle_steps_per_s"]
        y_max = max(r["particle_steps_per_s"] for r in yard)
        row = {
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
            "commit": commit(), "machine": a.machine, "cpu": cpu_name(), "threads": threads,
            "particles": best["particles"], "steps": best["steps"], "repeats": a.repeats,
            "load_average": load_average(), "omp_wait_policy": WAIT_POLICY,
            "flotsam_median": round(f_med), "flotsam_best": round(f_max),
            "yardstick_median": round(y_med), "yardstick_best": round(y_max),
            "ratio_median": round(f_med / y_med, 3), "ratio_best": round(f_max / y_max, 3),
            "neighbours_per_particle": round(best["neighbours_per_particle"], 2),
            "candidates_inside": round(best.get("candidates_inside", 0.0), 3),
            "memory_bytes_per_particle": round(best.get("memory_bytes_per_particle", 0.0), 1),
        }
        for stage, seconds in sorted(best["stages_s"].items()):
            row["share_" + stage] = round(seconds / total, 4) if total else 0.0
        append(os.path.join(HERE, "results", a.machine + ".csv"), row)


def scaling(a):
    cores = a.threads or os.cpu_count()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M")
    for particles, steps in ((10000, 200), (100000, 100), (1000000, 20)):
        one = None
        for threads in range(1, cores + 1):
            runs = [flotsam_bench(a.build, particles, steps, threads) for _ in range(a.repeats)]
            pss = statistics.median(r["particle_steps_per_s"] for r in runs)
            best = max(r["particle_steps_per_s"] for r in runs)
            one = one or pss
            r = max(runs, key=lambda x: x["particle_steps_per_s"])  # the least disturbed
            append(os.path.join(HERE, "results", a.machine + "-scaling.csv"), {
                "date_utc": date, "commit": commit(), "machine": a.machine, "cpu": cpu_name(),
                "particles": r["particles"], "steps": steps, "threads": threads,
                "repeats": a.repeats, "load_average": load_average(),
                "omp_wait_policy": WAIT_POLICY,
                "particle_steps_per_s": round(pss), "best_particle_steps_per_s": round(best),
                "per_thread_efficiency": round(pss / (one * threads), 3),
                "memory_bytes_per_particle": round(r["memory_bytes_per_particle"], 1),
                "max_rss_bytes_per_particle": round(r["max_rss_bytes"] / r["particles"], 1),
                "share_fluid_rates": round(r["stages_s"]["fluid-rates"] /
                                           sum(r["stages_s"].values()), 4),
            })


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("what", choices=["history", "scaling"])
    p.add_argument("--machine", default=socket.gethostname())
    p.add_argument("--build", default="build")
    p.add_argument("--repeats", type=int, default=None)
    p.add_argument("--threads", type=int, default=0, help="cores to use (default: all)")
    p.add_argument("--commit", help="record this commit name (default: git describe)")
    p.add_argument("--wait-policy", default="passive", choices=["passive", "active"],
                   help="OMP_WAIT_POLICY of the runs (default: passive, for shared machines)")
    a = p.parse_args()
    global COMMIT, WAIT_POLICY
    COMMIT = a.commit
    WAIT_POLICY = a.wait_policy
    if a.repeats is None:
        a.repeats = 5 if a.what == "history" else 3
    (history if a.what == "history" else scaling)(a)


if __name__ == "__main__":
    sys.exit(main())
