#!/usr/bin/env python3
"""Before and after, interleaved: runs parameters/ss2a.prm (its first END_TIME, default
3 ms) with each of several rc_fdem binaries in turn, on 1 and on 2 threads, for ROUNDS
rounds, and prints triangle-steps/s and the cost of each effect per step (summary.json
"effects"). Alternating the binaries in one run is the fair comparison on a noisy machine:
each round sees the same load. Copy a binary before rebuilding (cp build/rc_fdem /tmp/old).

  interleaved.py BINARY [BINARY ...] [--end-time T] [--rounds N] [--threads 1 2] [--work DIR]

Writes only into the work folder (default benchmarks/speed/work-interleaved): the scene
written once (speed/effects_off.py's write_scene: ss2a.prm and saatci_common.prm with the end
time), and per run its output folder. doc/performance.md.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from effects_off import write_scene  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binaries", nargs="+")
    parser.add_argument("--end-time", type=float, default=0.003)
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--work", default=os.path.join(here, "work-interleaved"))
    args = parser.parse_args()
    binaries = [os.path.abspath(b) for b in args.binaries]
    for b in binaries:
        if not os.access(b, os.X_OK):
            sys.exit(f"interleaved.py: {b} is not an executable")
    scene = os.path.join(args.work, "scene")
    write_scene(scene, {}, args.end_time)
    env = dict(os.environ, OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "PASSIVE"))
    rows = []
    for r in range(args.rounds):
        for threads in args.threads:
            for k, binary in enumerate(binaries):
                out = os.path.join(args.work, f"run-{r}-{threads}-{k}")
                if os.path.exists(out):
                    shutil.rmtree(out)  # our own work folder only
                run = subprocess.run([binary, "--threads", str(threads), "ss2a.prm"], cwd=scene,
                                     capture_output=True, text=True, env=env)
                summary_file = os.path.join(scene, "output", "ss2a", "summary.json")
                if run.returncode != 0 or not os.path.exists(summary_file):
                    sys.exit(f"interleaved.py: {binary} failed (exit {run.returncode}):\n{run.stderr}")
                shutil.move(os.path.join(scene, "output", "ss2a"), out)
                summary = json.load(open(os.path.join(out, "summary.json")))
                rows.append((r, threads, k, summary))
                speed = summary.get("triangle_steps_per_second", 0.0)
                print(f"round {r + 1}, {threads} thread(s), binary {k + 1}: "
                      f"{summary.get('steps')} steps in {summary.get('wall_time_s', 0.0):.2f} s, "
                      f"{speed / 1e6:.2f} M triangle-steps/s", flush=True)
    print(f"\nus per step by effect (mean of {args.rounds} rounds); binaries: "
          + ", ".join(f"{k + 1} = {b}" for k, b in enumerate(binaries)))
    for threads in args.threads:
        names = []
        for _, t, _, s in rows:
            if t == threads:
                names += [e["name"] for e in s.get("effects", []) if e["name"] not in names]
        print(f"\n{threads} thread(s)" + "".join(f" | binary {k + 1:>2}" for k in range(len(binaries))))
        for name in names + ["whole step"]:
            cells = []
            for k in range(len(binaries)):
                values = []
                for _, t, kk, s in rows:
                    if t != threads or kk != k:
                        continue
                    if name == "whole step":
                        values.append(1e6 * s.get("wall_time_s", 0.0) / max(1, s.get("steps", 1)))
                    else:
                        values += [e["us_per_step"] for e in s.get("effects", []) if e["name"] == name]
                cells.append(f"{sum(values) / len(values):9.1f}" if values else f"{'-':>9}")
            print(f"  {name[:52]:52s}" + "".join(f" | {c}" for c in cells))


if __name__ == "__main__":
    main()
