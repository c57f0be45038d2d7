#!/usr/bin/python3
"""An installed tree runs with no source checkout.

cmake --install BUILD --prefix P, then, from a directory outside both trees: the installed
convoy_bench (JSON and the plots), the installed demo (sim server, five agents and the ground
station over DDS on a domain of its own, one lap) and the installed convoy_gs report of the
demo's log. Every data file must come from P/share/convoy-dds.
"""

import argparse
import glob
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import convoy_fleet  # noqa: E402  (the source tree's, for the leftover checks only)

DOMAIN = 86  # fleet 86, vehicle bus 87: no other test uses them
FAILURES = []


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAIL", what), flush=True)
    if not ok:
        FAILURES.append(what)


def run(argv, cwd, env, timeout):
    print("$ " + " ".join(argv), flush=True)
    return subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--cmake", default="cmake")
    ap.add_argument("--out", required=True)
    ap.add_argument("--warp", type=float, default=20.0)
    a = ap.parse_args()

    out = os.path.abspath(a.out)
    shutil.rmtree(out, ignore_errors=True)
    prefix = os.path.join(out, "prefix")
    work = os.path.join(out, "elsewhere")
    os.makedirs(work)
    r = subprocess.run([a.cmake, "--install", a.build, "--prefix", prefix],
                       capture_output=True, text=True)
    check(r.returncode == 0, "cmake --install exits 0 (%s)" % r.stderr.strip()[-300:])
    if r.returncode != 0:
        return 1
    share = os.path.join(prefix, "share", "convoy-dds")
    for rel in ["bin/convoy_bench", "bin/convoy_agent", "bin/sim_server", "bin/convoy_gs",
                "share/convoy-dds/missions/stress_circuit.pbtxt",
                "share/convoy-dds/qos/convoy_qos.xml", "share/convoy-dds/scripts/plot_convoy.py",
                "share/convoy-dds/scripts/demo_dds.py"]:
        check(os.path.isfile(os.path.join(prefix, rel)), "installed " + rel)

    # Nothing may lead back to the build or source tree.
    env = {k: v for k, v in os.environ.items()
           if k not in ("CONVOY_BIN", "FASTDDS_DEFAULT_PROFILES_FILE",
                        "FASTRTPS_DEFAULT_PROFILES_FILE")}
    env["PATH"] = os.path.join(prefix, "bin") + ":/usr/bin:/bin"
    bench = os.path.join(prefix, "bin", "convoy_bench")

    r = run([bench, "--policy", "pd", "--laps", "1", "--json"], work, env, 300)
    check(r.returncode == 0, "installed convoy_bench --json exits 0 (%s)" % r.stderr.strip())
    try:
        runs = json.loads(r.stdout)["runs"]
        check(len(runs) == 1 and runs[0]["policy"] == "pd" and runs[0]["agents"] == 5
              and runs[0]["convoy_formed"], "convoy_bench ran the installed default mission "
              "(5 agents, pd, convoy formed)")
    except (ValueError, KeyError) as e:
        check(False, "convoy_bench JSON: %s" % e)

    r = run([bench, "--policy", "pd", "--laps", "1", "--out", "bench"], work, env, 300)
    pngs = glob.glob(os.path.join(work, "bench", "*.png"))
    check(r.returncode == 0 and len(pngs) >= 2,
          "installed convoy_bench --out plots with the installed script (%d PNGs; %s)"
          % (len(pngs), r.stderr.strip()[-300:]))

    shm_before = convoy_fleet.shm_files()
    demo = os.path.join(share, "scripts", "demo_dds.py")
    r = run(["/usr/bin/python3", demo, "--laps", "1", "--warp", str(a.warp), "--quiet",
             "--domain", str(DOMAIN)], work, env, 600)
    log = os.path.join(work, "out", "demo", "fleet.log")
    check(r.returncode == 0 and os.path.isfile(log),
          "installed demo ran the fleet and logged it (exit %d; %s)"
          % (r.returncode, r.stderr.strip()[-400:]))
    convoy_fleet.check_clean(check, DOMAIN, shm_before)

    if os.path.isfile(log):
        elsewhere = os.path.join(out, "report")
        os.makedirs(elsewhere)
        r = run([os.path.join(prefix, "bin", "convoy_gs"), "report", log, "--json"], elsewhere,
                env, 120)
        check(r.returncode == 0, "installed convoy_gs report exits 0 (%s)" % r.stderr.strip())
        try:
            rep = json.loads(r.stdout)["runs"][0]
            check(len(rep["chain"]) == 5 and rep["convoy_formed"],
                  "the report's convoy of five formed (chain %s, PTIC(all) %s)"
                  % (rep["chain"], rep["all"]["ptic"]))
        except (ValueError, KeyError, IndexError) as e:
            check(False, "convoy_gs report JSON: %s" % e)
        pngs = glob.glob(os.path.join(work, "out", "demo", "*.png"))
        check(len(pngs) >= 2, "the demo's report drew its plots (%d PNGs)" % len(pngs))

    print("install tree: %d failure(s)" % len(FAILURES))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
