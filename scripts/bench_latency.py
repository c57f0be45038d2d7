#!/usr/bin/python3
"""Trajectory-point latency leader -> follower (point_latency_bench, two processes, loopback)
while the five-vehicle convoy runs on the same machine (sim_server, five convoy_agents and a
logging ground station at --warp, on domains of their own), as issue 15 asks: each rate is
run --runs times in a row with --count points, and p50 / p99 / p99.9 / max are printed per
run. Without --fleet-warp 0 the fleet runs for as long as the points take (laps enough).

  scripts/bench_latency.py                      100 Hz, 10 000 points, three runs
  scripts/bench_latency.py --rate-hz 10 100     both rates
  scripts/bench_latency.py --fleet-warp 0       on an idle machine
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convoy_fleet  # noqa: E402

LAP_SIM_S = 420.0  # one lap of the stress circuit at the route speed, about


def one(rate_hz, count, domain):
    argv = [os.path.join(convoy_fleet.BIN, "point_latency_bench"), "--rate-hz", str(rate_hz),
            "--count", str(count), "--domain", str(domain)]
    r = subprocess.run(argv, capture_output=True, text=True, cwd=convoy_fleet.ROOT,
                       timeout=count / rate_hz + 180)
    m = re.search(r"\((\d+) points.*p50 (\d+) us, p99 (\d+) us, p99.9 (\d+) us, max (\d+) us, "
                  r"lost (-?\d+)", r.stdout)
    if r.returncode != 0 or not m:
        raise RuntimeError("point_latency_bench failed (exit %d): %s%s"
                           % (r.returncode, r.stdout.strip(), r.stderr.strip()[-300:]))
    keys = ("points", "p50_us", "p99_us", "p999_us", "max_us", "lost")
    return dict(zip(keys, (int(g) for g in m.groups())))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rate-hz", type=float, nargs="+", default=[100.0])
    ap.add_argument("--count", type=int, default=10000)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--fleet-warp", type=float, default=10.0, help="0: no fleet running")
    ap.add_argument("--domain", type=int, default=86, help="fleet domain (+1 its bus); the "
                    "latency pair uses domain + 2")
    ap.add_argument("--out", default=os.path.join(convoy_fleet.OUT_ROOT, "bench_latency"))
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if a.count < 1 or a.runs < 1 or any(r <= 0 for r in a.rate_hz):
        ap.error("--count, --runs and --rate-hz must be positive")
    wall_s = sum(a.runs * (a.count / r + 3.0) for r in a.rate_hz) + 30.0
    fleet = None
    rows = []
    try:
        if a.fleet_warp > 0:
            fleet = convoy_fleet.Fleet(os.path.join(a.out, "fleet"), a.domain, warp=a.fleet_warp)
            sim_s = wall_s * a.fleet_warp
            laps = max(1, math.ceil(sim_s / LAP_SIM_S))
            convoy_fleet.run_convoy(fleet, os.path.join(a.out, "fleet", "fleet.log"), laps=laps,
                                    sim_extra=["--duration-s", "%.0f" % (sim_s + 120.0)])
        for rate in a.rate_hz:
            for run in range(a.runs):
                alive = fleet.running()[0] if fleet else None
                r = one(rate, a.count, a.domain + 2)
                r.update({"rate_hz": rate, "run": run + 1, "fleet_warp": a.fleet_warp,
                          "fleet_running": bool(fleet) and "sim_server" in alive})
                rows.append(r)
                if not a.json:
                    print("%5.0f Hz  run %d  %5d points  p50 %5d us  p99 %5d us  p99.9 %5d us  "
                          "max %6d us  lost %d%s"
                          % (rate, run + 1, r["points"], r["p50_us"], r["p99_us"], r["p999_us"],
                             r["max_us"], r["lost"],
                             "  (fleet at warp %g)" % a.fleet_warp if r["fleet_running"]
                             else "  (idle machine)" if not fleet else "  (fleet had ended)"),
                          flush=True)
    finally:
        if fleet:
            fleet.stop()
    if a.json:
        print(json.dumps({"runs": rows}))


if __name__ == "__main__":
    main()
