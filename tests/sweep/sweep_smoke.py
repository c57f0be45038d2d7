#!/usr/bin/python3
"""A few cells of the sweep (missions/sweep/smoke.pbtxt) through convoy_sweep: every cell ran
and has figures in range, the summary covers both policies and counts what the cells say,
the Markdown names the worst cells, one worst cell's re-run command gives the same figures
through convoy_bench, and a bad option or matrix is a one-line error with a non-zero exit.

Usage: sweep_smoke.py SWEEP_BINARY SOURCE_DIR
"""
import json
import os
import shlex
import subprocess
import sys
import tempfile


def main():
    sweep, src = sys.argv[1], sys.argv[2]
    bench = os.path.join(os.path.dirname(sweep), "convoy_bench")
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory(prefix="sweep_smoke_") as out:
        run = subprocess.run([sweep, "--matrix", src + "/missions/sweep/smoke.pbtxt", "--jobs",
                              "2", "--out", out, "--no-progress"], capture_output=True,
                             text=True, cwd=src, timeout=600)
        check(run.returncode == 0, "convoy_sweep exits 0 (%d: %s)" % (run.returncode,
                                                                      run.stderr.strip()[-300:]))
        report = json.load(open(os.path.join(out, "summary.json")))
        md = open(os.path.join(out, "summary.md")).read()
    cells = report["cells"]
    check(len(cells) == 8, "8 cells (%d)" % len(cells))
    check(all("error" not in c for c in cells), "no cell failed")
    check(all(0.0 <= c["ptic_all"] <= 1.0 and c["min_separation_m"] > 0.0 for c in cells),
          "every PTIC(all) in [0, 1] and every separation > 0")
    check(len({c["label"] for c in cells}) == 8, "labels unique")
    summary = {s["policy"]: s for s in report["summary"]}
    check(set(summary) == {"pd_psc", "baseline"}, "a summary per policy (%s)" % sorted(summary))
    for name, s in summary.items():
        mine = [c for c in cells if c["policy"] == name]
        mean = sum(c["ptic_all"] for c in mine) / len(mine)
        check(abs(s["ptic_all"]["mean"] - mean) < 1e-9,
              "%s: mean PTIC(all) %.3f is the cells' mean" % (name, mean))
        check(s["collisions"] == sum(c["collisions"] for c in mine),
              "%s: collisions summed (%d)" % (name, s["collisions"]))
        check(s["near_misses"] == sum(c["min_separation_m"] < 2.0 for c in mine),
              "%s: near misses counted (%d)" % (name, s["near_misses"]))
        check(sum(s["separation_histogram"].values()) == len(mine),
              "%s: the separation histogram holds every cell" % name)
    check(summary["pd_psc"]["ptic_all"]["mean"] > summary["baseline"]["ptic_all"]["mean"],
          "pd_psc %.3f beats baseline %.3f on mean PTIC(all)" %
          (summary["pd_psc"]["ptic_all"]["mean"], summary["baseline"]["ptic_all"]["mean"]))
    worst = summary["pd_psc"]["worst_ptic"][0]
    check("`%s`" % worst in md, "the Markdown names the worst cell %s" % worst)

    cell = next(c for c in cells if c["label"] == worst)
    argv = shlex.split(cell["rerun"])
    argv[0] = bench
    rerun = subprocess.run(argv + ["--json"], capture_output=True, text=True, cwd=src,
                           timeout=300)
    again = json.loads(rerun.stdout)["runs"][0] if rerun.returncode == 0 else None
    check(again is not None and abs(again["all"]["ptic"] - cell["ptic_all"]) < 1e-12 and
          abs(again["min_separation_m"] - cell["min_separation_m"]) < 1e-12,
          "the re-run command gives the same figures (%s)" % cell["rerun"])

    for args, what in ((["--agents", "1"], "--agents"),
                       (["--circuits", "nowhere"], "nowhere"),
                       (["--matrix", src + "/missions/stress_circuit.pbtxt"], "stress_circuit")):
        bad = subprocess.run([sweep, "--no-progress"] + args, capture_output=True, text=True,
                             cwd=src, timeout=60)
        lines = bad.stderr.strip().splitlines()
        check(bad.returncode != 0 and len(lines) == 1 and what in lines[0],
              "%s: one-line error, exit %d (%s)" % (" ".join(args), bad.returncode,
                                                    bad.stderr.strip()))
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
