#!/usr/bin/env python3
"""Keeps flotsam's speed record (issue #6): appends measured rows to tests/bench/results/.

  python3 tests/bench/record.py history [--machine NAME] [--repeats 5]
      `flotsam bench --particles 100000 --steps 100 --threads T` and the C yardstick on the same
      particles and threads (T = every core), interleaved REPEATS times; appends the medians, the
      ratio and the stage shares to results/NAME.csv.
  python3 tests/bench/record.py scaling [--machine NAME] [--repeats 3]
      the same bench for 10^4, 10^5 and 10^6 particles on 1 .. T threads; appends to
      results/NAME-scaling.csv (particle-steps/s, per-thread efficiency, memory per particle).

Run from the repository root after building (build/ by default, --build DIR otherwise). NAME
defaults to the host name. Medians, because other work on the machine only ever slows a run.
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


def run_json(cmd):
    out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def flotsam_bench(build, particles, steps, threads):
    return run_json([os.path.join(build, "flotsam"), "bench", "--particles", str(particles),
                     "--steps", str(steps), "--threads", str(threads)])


def yardstick(build, particles, steps, threads):
    return run_json([os.path.join(build, "tests", "bench", "yardstick_wcsph"), str(particles),
                     str(steps), str(threads)])


def append(path, row):
    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(row))
        if new:
            w.writeheader()
        w.writerow(row)
    print(f"appended to {os.path.relpath(path)}: {row}")


def history(a):
    threads = a.threads or os.cpu_count()
    runs, yard = [], []
    for _ in range(a.repeats):  # interleaved, so that both see the same load
        runs.append(flotsam_bench(a.build, 100000, 100, threads))
        yard.append(yardstick(a.build, 100000, 100, threads))
    med = statistics.median
    best = sorted(runs, key=lambda r: r["particle_steps_per_s"])[len(runs) // 2]
    total = sum(best["stages_s"].values())
    f_pss = med(r["particle_steps_per_s"] for r in runs)
    y_pss = med(r["particle_steps_per_s"] for r in yard)
    row = {
        "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
        "commit": commit(), "machine": a.machine, "cpu": cpu_name(), "threads": threads,
        "particles": best["particles"], "steps": best["steps"], "repeats": a.repeats,
        "flotsam_particle_steps_per_s": round(f_pss),
        "flotsam_max_particle_steps_per_s": round(max(r["particle_steps_per_s"] for r in runs)),
        "yardstick_particle_steps_per_s": round(y_pss),
        "ratio_to_yardstick": round(f_pss / y_pss, 3),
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
            one = one or pss
            r = runs[0]
            append(os.path.join(HERE, "results", a.machine + "-scaling.csv"), {
                "date_utc": date, "commit": commit(), "machine": a.machine, "cpu": cpu_name(),
                "particles": r["particles"], "steps": steps, "threads": threads,
                "repeats": a.repeats, "particle_steps_per_s": round(pss),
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
    a = p.parse_args()
    global COMMIT
    COMMIT = a.commit
    if a.repeats is None:
        a.repeats = 5 if a.what == "history" else 3
    (history if a.what == "history" else scaling)(a)


if __name__ == "__main__":
    sys.exit(main())
