#!/usr/bin/python3
"""Whole-system tests of the ground station's commands on a live five-vehicle DDS fleet
(sim_server, five convoy_agents and convoy_gs as separate processes; loopback, domains of
their own). What is checked is what the fleet does, read from the ground station's fleet log
(node reports: where each hull is and how fast it goes; statuses: what each vehicle says it is
doing), not what a command prints.

  commands  the convoy forms; the console, driven through a pseudo-terminal, names an unknown
            command, halts the tail alone (only it stops) and resumes it; `halt` stops every
            hull below 0.1 m/s within 5 sim s and every vehicle acknowledges; after 60 sim s
            `resume` brings every follower back in range within 90 sim s; `return` sends every
            vehicle to its start, where it holds; no collision in the whole run; a command to
            a vehicle that does not exist, and one that a vehicle of the mission never
            acknowledges, exit non-zero naming it.
  convoy    four vehicles form a convoy on a mission whose tail never re-opens it; a fifth
            starts late and stays free until `task convoy` opens the convoy to it, and then
            joins at the tail.

Every process is stopped at the end; the test fails if any outlives it or leaves /dev/shm files.
"""

import argparse
import math
import os
import re
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
import convoy_fleet  # noqa: E402

WARP_SCALE = float(os.environ.get("CONVOY_TEST_WARP_SCALE", "1"))
# Warp 5: a halt's 5 sim s are 1 s of wall time, of which the hull's coasting from 1.2 m/s to
# 0.1 m/s takes about 4.3 sim s.
WARP = 5.0 * WARP_SCALE
STOP_WITHIN_S = 5.0      # halt: every hull below STOPPED_MPS this long after the command
STOPPED_MPS = 0.1
HALT_FOR_S = 60.0
REFORM_WITHIN_S = 90.0   # resume: every follower in range again within this
HOME_RADIUS_M = 5.0      # return: the hold radius round each vehicle's start
FAILURES = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)


def wait_sim(fleet, t_s):
    while True:
        now = fleet.sim_now()
        if now >= t_s:
            return now
        time.sleep(max(0.2, min(5.0, (t_s - now) / WARP)))


def issued_at(text):
    m = re.search(r"at t = ([\d.]+) s", text)
    return float(m.group(1)) if m else None


class Log:
    """The fleet log's node reports and statuses, by vehicle, in time order."""

    def __init__(self, path):
        self.reports = {}
        self.statuses = {}
        for r in convoy_fleet.dump_records(path, "node_report"):
            self.reports.setdefault(r["vehicle"], []).append(r)
        for s in convoy_fleet.dump_records(path, "status"):
            self.statuses.setdefault(s["vehicle"], []).append(s)
        for d in (self.reports, self.statuses):
            for v in d:
                d[v].sort(key=lambda r: r["stamp_s"])

    def max_speed(self, vehicle, t0, t1):
        return max([r.get("speed_mps", 0.0) for r in self.reports.get(vehicle, [])
                    if t0 <= r["stamp_s"] <= t1] or [float("nan")])

    def status_at(self, vehicle, t):
        last = None
        for s in self.statuses.get(vehicle, []):
            if s["stamp_s"] > t:
                break
            last = s
        return last

    def all_in_range_time(self, t0, t1):
        """First status time in [t0, t1] at which every follower convoys in range at once."""
        times = sorted({s["stamp_s"] for v in self.statuses.values() for s in v
                        if t0 <= s["stamp_s"] <= t1})
        for t in times:
            now = [self.status_at(v, t) for v in self.statuses]
            followers = [s for s in now if s and s.get("role") == "follower"]
            if followers and len(followers) == len(now) - 1 and all(
                    s.get("activity") == "convoying" and s.get("in_range") for s in followers):
                return t
        return None


def commands(out, domain):
    fleet = convoy_fleet.Fleet(os.path.join(out, "processes"), domain, warp=WARP)
    log_path = os.path.join(out, "fleet.log")
    starts = {}
    with open(fleet.mission) as f:
        for m in re.finditer(r'name: "(\w+)" x_m: ([-\d.]+) y_m: ([-\d.]+)', f.read()):
            starts[m.group(1)] = (float(m.group(2)), float(m.group(3)))
    times = {}
    try:
        # Three laps: the route must not end (the leader then stops) before the return.
        for v in fleet.vehicles:
            fleet.start_agent(v)
        fleet.start_gs("gs_log", "log", "--out", log_path)
        time.sleep(1.0)
        fleet.start_sim()
        code, text = fleet.gs("task", "waypoint", "--at-s", "1", "--laps", "3", timeout=120)
        check(code == 0, "waypoint task taken: " + text.strip())
        wait_sim(fleet, 170.0)  # the convoy has formed (about 130 s on this circuit)

        code, text = fleet.gs("status", "--once")
        ranks = {m.group(1): int(m.group(2)) for m in
                 re.finditer(r"^(\w+)\s+(?:leader|follower)\s+(\d+)", text, re.M)}
        tail = max(ranks, key=ranks.get) if ranks else "ben"
        print("convoy at t = %.0f s: %s" % (fleet.sim_now(), " > ".join(
            sorted(ranks, key=ranks.get))), flush=True)

        # No --mission: the console, started in /, finds the default mission itself.
        console = convoy_fleet.Console([os.path.join(convoy_fleet.BIN, "convoy_gs")] +
                                       fleet.common + ["console"], cwd="/")
        try:
            reply = console.run("bogus")
            check("unknown command 'bogus'" in reply, "console names an unknown command")
            reply = console.run("halt --vehicle %s" % tail)
            print(reply.strip(), flush=True)
            times["halt_one"] = issued_at(reply)
            check("acknowledged by %s" % tail in reply and "NOT" not in reply,
                  "console: %s acknowledged its halt" % tail)
            wait_sim(fleet, times["halt_one"] + 20.0 if times["halt_one"] else 0)
            reply = console.run("resume --vehicle %s" % tail)
            print(reply.strip(), flush=True)
            times["resume_one"] = issued_at(reply)
            check("acknowledged by %s" % tail in reply, "console: %s acknowledged resume" % tail)
        finally:
            console.close()
        wait_sim(fleet, (times.get("resume_one") or 0) + 60.0)

        code, text = fleet.gs("halt")
        print(text.strip(), flush=True)
        times["halt"] = issued_at(text)
        check(code == 0 and "acknowledged by abe, ben, cal, deb, eve" in text,
              "halt: every vehicle acknowledged (exit %d)" % code)
        wait_sim(fleet, (times["halt"] or 0) + HALT_FOR_S)
        code, text = fleet.gs("resume")
        print(text.strip(), flush=True)
        times["resume"] = issued_at(text)
        check(code == 0, "resume: every vehicle acknowledged (exit %d)" % code)
        wait_sim(fleet, (times["resume"] or 0) + REFORM_WITHIN_S + 10.0)

        code, text = fleet.gs("return")
        print(text.strip(), flush=True)
        times["return"] = issued_at(text)
        check(code == 0, "return: every vehicle acknowledged (exit %d)" % code)

        code, text = fleet.gs("halt", "--vehicle", "zed", "--ack-timeout-s", "2")
        lines = [l for l in text.splitlines() if l.strip()]
        check(code != 0 and len(lines) == 1 and "'zed'" in lines[0],
              "a command to a vehicle that does not exist: exit %d, %s" % (code, lines))
        code, text = fleet.gs("--agents", "6", "resume", "--ack-timeout-s", "2")
        check(code == 1 and "NOT acknowledged by v06" in text,
              "a vehicle of the mission that never answers is named: exit %d, %s"
              % (code, text.strip().splitlines()[-1:]))
        wait_sim(fleet, (times["return"] or 0) + 200.0)
    finally:
        fleet.stop()

    log = Log(log_path)
    vehicles = fleet.vehicles
    if times.get("halt_one"):
        t = times["halt_one"]
        check(log.max_speed(tail, t + STOP_WITHIN_S, t + 18.0) < STOPPED_MPS,
              "%s alone halted: %.2f m/s from %.0f s after" % (
                  tail, log.max_speed(tail, t + STOP_WITHIN_S, t + 18.0), STOP_WITHIN_S))
        others = {v: log.max_speed(v, t + STOP_WITHIN_S, t + 18.0) for v in vehicles if v != tail}
        check(all(s > 0.5 for s in others.values()),
              "the others drove on: " + ", ".join("%s %.2f" % kv for kv in sorted(others.items())))
        halted = [v for v in vehicles if v != tail and (log.status_at(v, t + 10) or {}).get(
            "halted")]
        check(not halted, "no other vehicle reports halted: %s" % halted)
    if times.get("halt"):
        t = times["halt"]
        top = {v: log.max_speed(v, t + STOP_WITHIN_S, t + HALT_FOR_S - 1) for v in vehicles}
        first_stop = {}
        for v in vehicles:
            moving = [r["stamp_s"] for r in log.reports.get(v, [])
                      if t <= r["stamp_s"] <= t + HALT_FOR_S and r["speed_mps"] >= STOPPED_MPS]
            first_stop[v] = (max(moving) - t) if moving else 0.0
        print("halt at %.1f s: each hull below %.1f m/s after %s" % (t, STOPPED_MPS, ", ".join(
            "%s %.1f s" % kv for kv in sorted(first_stop.items()))))
        check(all(s < STOPPED_MPS for s in top.values()),
              "every hull below %.1f m/s within %.0f sim s of the halt and until the resume: %s"
              % (STOPPED_MPS, STOP_WITHIN_S, ", ".join("%s %.2f" % kv for kv in sorted(top.items()))))
    if times.get("resume"):
        t = times["resume"]
        moving = {v: log.max_speed(v, t, t + 30.0) for v in vehicles}
        check(all(s > 0.5 for s in moving.values()), "every hull under way again within 30 sim s "
              "of the resume: " + ", ".join("%s %.2f" % kv for kv in sorted(moving.items())))
        back = log.all_in_range_time(t, t + REFORM_WITHIN_S)
        check(back is not None, "every follower in range again within %.0f sim s of resume%s"
              % (REFORM_WITHIN_S, " (after %.1f s)" % (back - t) if back is not None else ""))
    if times.get("return"):
        for v in vehicles:
            last = log.reports.get(v, [{}])[-1]
            sx, sy = starts.get(v, (1e9, 1e9))
            d = math.hypot(last.get("x_m", 0) - sx, last.get("y_m", 0) - sy)
            st = log.statuses.get(v, [{}])[-1]
            check(d <= HOME_RADIUS_M and last.get("speed_mps", 1) < STOPPED_MPS and
                  st.get("activity") == "home",
                  "%s home: %.1f m from its start, %.2f m/s, %s" % (
                      v, d, last.get("speed_mps", -1), st.get("activity")))
        home_at = max((next((s["stamp_s"] for s in log.statuses.get(v, [])
                             if s["stamp_s"] >= times["return"] and s.get("activity") == "home"),
                            float("nan")) for v in vehicles))
        print("every vehicle home %.0f s after the return" % (home_at - times["return"]))
    report = convoy_fleet.report_json(log_path)
    convoy_fleet.print_collisions(report)
    check(report["collisions"] == 0, "no collision in the whole run (min separation %.2f m)"
          % report["min_separation_m"])


def convoy_task(out, domain):
    mission = os.path.join(out, "no_reopen.pbtxt")
    with open(convoy_fleet.DEFAULT_MISSION) as f:
        text = f.read()
    with open(mission, "w") as f:
        f.write(text + "\n# The tail never re-opens the convoy: only `task convoy` does.\n"
                "auction { reopen_period_s: 0 }\n")
    late = "ben"
    fleet = convoy_fleet.Fleet(os.path.join(out, "processes"), domain, warp=WARP, mission=mission)
    log_path = os.path.join(out, "fleet.log")
    try:
        early = [v for v in fleet.vehicles if v != late]
        print(convoy_fleet.run_convoy(fleet, log_path, laps=2, start_vehicles=early), flush=True)
        wait_sim(fleet, 100.0)
        fleet.start_agent(late)
        wait_sim(fleet, 160.0)
        code, text = fleet.gs("status", "--once")
        m = re.search(r"^%s\s+(\w+)" % late, text, re.M)
        check(m is not None and m.group(1) == "idle", "%s is free while nobody opens the convoy "
              "(%s)" % (late, m.group(1) if m else "not heard"))
        code, text = fleet.gs("task", "convoy", timeout=120)
        print(text.strip(), flush=True)
        check(code == 0 and "won by %s" % late in text, "task convoy: %s took the place" % late)
        t_task = issued_at(text) or fleet.sim_now()
        wait_sim(fleet, fleet.sim_now() + 90.0)
    finally:
        fleet.stop()
    log = Log(log_path)
    after = [s for s in log.statuses.get(late, []) if s["stamp_s"] >= t_task]
    ranks = {v: (log.statuses[v][-1].get("rank"), log.statuses[v][-1].get("role"))
             for v in log.statuses}
    check(any(s.get("role") == "follower" and s.get("rank") == 4 for s in after),
          "%s follows at the tail (k = 4): %s" % (late, ranks))
    check(any(s.get("activity") == "convoying" for s in after), "%s reached the trail" % late)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario", choices=["commands", "convoy"])
    ap.add_argument("--out", required=True)
    ap.add_argument("--domain", type=int, default=None)
    a = ap.parse_args()
    domain = a.domain if a.domain is not None else {"commands": 72, "convoy": 76}[a.scenario]
    os.makedirs(a.out, exist_ok=True)
    shm_before = convoy_fleet.shm_files()
    start = time.time()
    {"commands": commands, "convoy": convoy_task}[a.scenario](a.out, domain)
    convoy_fleet.check_clean(check, domain, shm_before)
    print("%s: %.0f s wall, %d failure(s)" % (a.scenario, time.time() - start, len(FAILURES)))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
