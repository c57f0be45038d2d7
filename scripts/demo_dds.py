#!/usr/bin/python3
"""The main job: the five-vehicle convoy as separate DDS processes on this machine.

Starts the sim server, one convoy_agent per vehicle and the ground station (DDS over
loopback and shared memory, no other server), posts the waypoint task, lets the convoy form
by auction over DDS, shows the ground station's live status while it runs the stress circuit,
and ends with Table I and the Fig. 7/8 plots from the ground station's log (out/demo/).
While it runs, the ground station also serves the live map at http://127.0.0.1:8080/
(`convoy_gs serve`; --no-serve to skip, --port for another port). Ctrl-C stops everything
cleanly.
"""

import argparse
import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convoy_fleet  # noqa: E402


def interrupt(signum, frame):
    raise KeyboardInterrupt


def serve_map(fleet, a):
    """Starts convoy_gs serve (the live map) and prints its URL; on a port that is taken, on
    a free one. A map that cannot start is said, and the demo goes on without it."""
    extra = ["--allow-commands"] if a.allow_commands else []
    for port in (a.port, 0):
        key = "gs_serve" if port == a.port else "gs_serve_any_port"
        p = fleet.start_gs(key, "serve", "--port", str(port), *extra)
        path = os.path.join(fleet.workdir, key + ".log")
        for _ in range(100):
            text = open(path).read()
            m = re.search(r"convoy_gs serve: (http://\S+/)", text)
            if m:
                print("demo: the live map is at %s" % m.group(1), flush=True)
                return
            if p.poll() is not None:
                break
            time.sleep(0.1)
        print("demo: the live map did not start on port %d: %s"
              % (port, (text.strip().splitlines() or ["no output"])[-1]), flush=True)


def main():
    # Ctrl-C, and SIGTERM from a supervisor, both end in the clean stop below (SIGINT is set
    # explicitly: a shell starting this in the background may have left it ignored).
    signal.signal(signal.SIGINT, interrupt)
    signal.signal(signal.SIGTERM, interrupt)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mission", default=convoy_fleet.DEFAULT_MISSION)
    ap.add_argument("--warp", type=float, default=10.0, help="sim seconds per wall second")
    ap.add_argument("--laps", type=int, default=None, help="laps (default: the mission's)")
    ap.add_argument("--agents", type=int, default=None, help="vehicles (default: the mission's 5)")
    ap.add_argument("--domain", type=int, default=None,
                    help="fleet DDS domain (the vehicle bus is domain + 1); default: "
                         "$CONVOY_DOMAIN, else the first free one of 0, 2, 4, ...")
    ap.add_argument("--out", default=os.path.join(convoy_fleet.OUT_ROOT, "demo"))
    ap.add_argument("--quiet", action="store_true", help="no live status table")
    ap.add_argument("--secure", nargs="?", const="", default=None, metavar="KEYSTORE",
                    help="run with DDS-Security from KEYSTORE (default: OUT/keystore, made with "
                         "scripts/make-keystore if missing)")
    ap.add_argument("--no-serve", action="store_true", help="no live map in the browser")
    ap.add_argument("--port", type=int, default=8080,
                    help="the live map's port on 127.0.0.1 (a free one if it is taken)")
    ap.add_argument("--allow-commands", action="store_true",
                    help="halt / resume buttons on the live map")
    a = ap.parse_args()

    os.makedirs(a.out, exist_ok=True)
    log_path = os.path.join(a.out, "fleet.log")
    vehicles = None
    if a.agents and a.agents != 5:
        vehicles = ["abe", "ben", "cal", "deb", "eve"][: a.agents] + [
            "v%02d" % i for i in range(6, a.agents + 1)]
    keystore = None
    if a.secure is not None:
        keystore = convoy_fleet.make_keystore(a.secure or os.path.join(a.out, "keystore"),
                                              mission=a.mission, agents=a.agents)
    # Another fleet on the domain would answer to the same vehicle names: find a free one.
    asked = a.domain if a.domain is not None else os.environ.get("CONVOY_DOMAIN")
    a.domain = int(asked) if asked is not None else 0
    while True:
        busy = convoy_fleet.domain_peers(a.domain, keystore)
        if not busy:
            break
        if asked is not None or a.domain >= 230:
            print("demo: fleet domain %d is busy (%s heard): another fleet runs there; pick a "
                  "free one with --domain" % (a.domain, ", ".join(sorted(set(busy)))),
                  file=sys.stderr)
            return 1
        print("demo: fleet domain %d is busy (another fleet runs there); trying %d"
              % (a.domain, a.domain + 2), flush=True)
        a.domain += 2
    fleet = convoy_fleet.Fleet(os.path.join(a.out, "processes"), a.domain, mission=a.mission,
                               warp=a.warp, agents=a.agents, vehicles=vehicles, secure=keystore)
    try:
        print("demo: sim server, %d agents and the ground station on DDS domains %d/%d, warp %g%s"
              % (len(fleet.vehicles), a.domain, a.domain + 1, a.warp,
                 ", secured from " + keystore if keystore else ""), flush=True)
        if not a.no_serve:
            serve_map(fleet, a)
        print("demo: " + convoy_fleet.run_convoy(fleet, log_path, laps=a.laps), flush=True)
        status = ["status", "--until-complete"]
        out = subprocess.DEVNULL if a.quiet else None
        subprocess.run(fleet.gs_argv(*status), cwd=convoy_fleet.ROOT, stdout=out, check=False)
        fleet.wait("gs_log", timeout=120)
    except KeyboardInterrupt:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C must not cut the stop
        print("\ndemo: interrupted; stopping every process", flush=True)
        fleet.stop()
        return 130
    finally:
        fleet.stop()
    print("demo: the ground station's report of %s" % os.path.relpath(log_path), flush=True)
    r = subprocess.run([os.path.join(convoy_fleet.BIN, "convoy_gs"), "report", log_path,
                        "--out", a.out], cwd=convoy_fleet.ROOT)
    print("demo: plots and CSV in %s; the log replays with convoy_gs report %s --json, and in "
          "the browser with convoy_gs serve --log %s"
          % (os.path.relpath(a.out), os.path.relpath(log_path), os.path.relpath(log_path)))
    return r.returncode


if __name__ == "__main__":
    sys.exit(main())
