#!/usr/bin/env python3
"""Regrouping after a partition, over many cut times: a benchmark, not a test.

Runs each partition scenario of missions/network (the middle vehicle, the leader, a 2/3 split)
with its cut moved to every start time given, in calm water and in wind, with convoy_bench's
deterministic runner, and prints per scenario the median and worst time from the heal until
every follower is back in range, how many runs made it within --within-s, collisions and the
closest approach. Arguments after -- go to every convoy_bench run (e.g. -- --mission FILE).

  scripts/regroup_matrix.py                       # 3 scenarios x 8 cut times x 2 winds
  scripts/regroup_matrix.py --starts 200 --winds 0 -- --mission missions/close_quarters.pbtxt
"""

import argparse
import concurrent.futures
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIOS = ["partition_follower", "partition_leader", "split_2_3"]


def run_cell(bench, scenario_text, at_s, wind, seed, extra):
    text = re.sub(r"at_s:\s*[0-9.]+", f"at_s: {at_s}", scenario_text, count=1)
    with tempfile.NamedTemporaryFile("w", suffix=".pbtxt", delete=False) as f:
        f.write(text)
        path = f.name
    try:
        cmd = [bench, "--policy", "pd_psc", "--scenario", path, "--seed", str(seed),
               "--wind-mps", str(wind), "--json"] + extra
        out = subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=ROOT).stdout
    finally:
        os.unlink(path)
    run = json.loads(out)["runs"][0]
    back = run["rejoins"][0]["back_after_s"] if run.get("rejoins") else None
    return {"back_s": back, "collisions": run["collisions"], "min_sep_m": run["min_separation_m"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--starts", type=float, nargs="+",
                    default=[150, 185, 220, 255, 290, 325, 360, 400])
    ap.add_argument("--winds", type=float, nargs="+", default=[0.0, 2.5])
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--within-s", type=float, default=30.0)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--bench", default=os.path.join(ROOT, "build", "bin", "convoy_bench"))
    ap.add_argument("extra", nargs="*", help="after --: arguments for convoy_bench")
    args = ap.parse_args()
    if not os.access(args.bench, os.X_OK):
        sys.exit(f"regroup_matrix: {args.bench}: not built (run scripts/build)")
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = {}
        for name in SCENARIOS:
            with open(os.path.join(ROOT, "missions", "network", name + ".pbtxt")) as f:
                text = f.read()
            for at_s in args.starts:
                for wind in args.winds:
                    futures[(name, at_s, wind)] = pool.submit(
                        run_cell, args.bench, text, at_s, wind, args.seed, args.extra)
        results = {k: f.result() for k, f in futures.items()}
    print(f"| scenario | runs | median (s) | within {args.within_s:g} s | worst (s) | "
          "collisions | closest (m) |")
    print("|---|---|---|---|---|---|---|")
    for name in SCENARIOS:
        cells = [v for (n, _, _), v in results.items() if n == name]
        backs = [c["back_s"] if c["back_s"] is not None else float("inf") for c in cells]
        within = sum(b <= args.within_s for b in backs)
        print(f"| {name} | {len(cells)} | {statistics.median(backs):.1f} | {within} | "
              f"{max(backs):.1f} | {sum(c['collisions'] for c in cells)} | "
              f"{min(c['min_sep_m'] for c in cells):.2f} |")
    for (name, at_s, wind), c in sorted(results.items()):
        back = "never" if c["back_s"] is None else f"{c['back_s']:.1f}"
        print(f"  {name} at {at_s:g} s wind {wind:g}: back after {back} s, "
              f"min separation {c['min_sep_m']:.2f} m", file=sys.stderr)


if __name__ == "__main__":
    main()
