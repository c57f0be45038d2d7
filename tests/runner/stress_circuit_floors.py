#!/usr/bin/python3
"""The stress circuit's Table I (issue 3, item 9; margins from issue 13), checked on
`convoy_bench --policy all --json` with the shipped mission: the baseline clearly below both
ConvoyPD policies on PTIC(all) (by 0.3 or more) while each of its followers behind the first
is in range at least 45 % of the time (the paper's Table I 36-49 %, the authors' behaviour in
MOOS-IvP here 75-86 %; ours 68-74 %), pd_psc no worse than pd beyond the spread the
sweep measures between them (0.05), pd_psc's PTIC(all) >= 0.70 with I_s(all) >= 0.97, every
ConvoyPD follower's I_s >= 0.95, pd's I_t(all) >= 0.85, no collision and no separation under
2 m, and the convoy formed by auction in every run. The runner is deterministic, so these are
regression checks of the tuned mission; the spread over starts, circuits and fleets is the
sweep's (docs/autonomy.md).
Usage: stress_circuit_floors.py BENCH_BINARY SOURCE_DIR
"""
import json
import subprocess
import sys


def main():
    bench, src = sys.argv[1], sys.argv[2]
    out = subprocess.run([bench, "--mission", src + "/missions/stress_circuit.pbtxt",
                          "--policy", "all", "--json"], capture_output=True, text=True,
                         check=True).stdout
    runs = {r["policy"]: r for r in json.loads(out)["runs"]}
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    ptic = {p: runs[p]["all"]["ptic"] for p in ("baseline", "pd", "pd_psc")}
    check(ptic["baseline"] + 0.3 <= min(ptic["pd"], ptic["pd_psc"]),
          "PTIC(all) baseline %.3f at least 0.3 under pd %.3f and pd_psc %.3f" %
          (ptic["baseline"], ptic["pd"], ptic["pd_psc"]))
    for a in runs["baseline"]["per_agent"]:
        if a["k"] >= 2:
            check(a["ptic"] >= 0.45, "baseline k=%d (%s) PTIC %.3f >= 0.45" % (a["k"], a["name"],
                                                                                a["ptic"]))
    check(ptic["pd_psc"] >= ptic["pd"] - 0.05,
          "PTIC(all) pd_psc %.3f >= pd %.3f - 0.05" % (ptic["pd_psc"], ptic["pd"]))
    for p in ("pd", "pd_psc"):
        for a in runs[p]["per_agent"]:
            check(a["I_s"] >= 0.95, "%s k=%d (%s) I_s %.3f >= 0.95" % (p, a["k"], a["name"],
                                                                       a["I_s"]))
    check(runs["pd"]["all"]["I_t"] >= 0.85, "pd I_t(all) %.3f >= 0.85" % runs["pd"]["all"]["I_t"])
    check(ptic["pd_psc"] >= 0.70, "pd_psc PTIC(all) %.3f >= 0.70" % ptic["pd_psc"])
    check(runs["pd_psc"]["all"]["I_s"] >= 0.97,
          "pd_psc I_s(all) %.4f >= 0.97" % runs["pd_psc"]["all"]["I_s"])
    for p, r in runs.items():
        check(r["collisions"] == 0, "%s: %d collisions" % (p, r["collisions"]))
        check(r["min_separation_m"] >= 2.0,
              "%s: min separation %.2f m >= 2 m" % (p, r["min_separation_m"]))
        check(r["convoy_formed"], "%s: convoy formed by auction" % p)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
