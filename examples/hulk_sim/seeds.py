#!/usr/bin/env python3
"""Runs hulk_sim on a scenario for several seeds and prints each metric as mean +- sd.

Usage:
  python3 examples/hulk_sim/seeds.py [--hulk-sim PATH] [--seeds N] [--alpha A] SCENARIO.json

Prints one line per metric of hulk_sim's output (response time, plan times, T/W/X agents,
success rate, replans, missions done), over seeds 1..N (default 5). Standard library only.
"""
import argparse
import glob
import os
import re
import statistics
import subprocess
import sys


def find_hulk_sim():
    found = sorted(glob.glob("build/*/examples/hulk_sim"), key=os.path.getmtime)
    return found[-1] if found else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario")
    ap.add_argument("--hulk-sim", default=None)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--alpha", type=float, default=None)
    a = ap.parse_args()
    exe = a.hulk_sim or find_hulk_sim()
    if not exe:
        print("seeds.py: no hulk_sim found under build/*/examples; pass --hulk-sim", file=sys.stderr)
        return 2
    values = {}
    for seed in range(1, a.seeds + 1):
        cmd = [exe, a.scenario, "--quiet", "--seed", str(seed)]
        if a.alpha is not None:
            cmd += ["--alpha", str(a.alpha)]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode not in (0, 1):
            print(out.stderr, file=sys.stderr)
            return 2
        for line in out.stdout.splitlines():
            key, _, rest = line.partition(": ")
            if key == "agents_T_W_X":
                t, w, x = rest.split(" ")[0].split("/")
                for k, v in (("T", t), ("W", w), ("X", x)):
                    values.setdefault("agents_" + k, []).append(float(v))
            elif key == "missions_done":
                done, total = rest.split("/")
                values.setdefault("missions_done", []).append(float(done) / float(total) * 100.0)
            elif re.fullmatch(r"[-+0-9.e]+", rest):
                values.setdefault(key, []).append(float(rest))
    alpha = "" if a.alpha is None else f", alpha {a.alpha}"
    print(f"{os.path.basename(a.scenario)}, seeds 1..{a.seeds}{alpha}")
    for key, v in values.items():
        sd = statistics.stdev(v) if len(v) > 1 else 0.0
        print(f"  {key}: {statistics.mean(v):.3f} +- {sd:.3f}  (min {min(v):.3f}, max {max(v):.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
