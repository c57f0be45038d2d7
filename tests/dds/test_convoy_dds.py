#!/usr/bin/python3
"""Whole-system DDS tests: sim_server, five convoy_agents and ground stations as separate
processes on this machine (loopback and shared memory only, domains of their own, warp 20).

  nominal  one lap: the convoy forms by auction, no collision, PTIC(all) within
           PTIC_TOLERANCE of convoy_bench on the same mission; malformed samples injected
           mid-run are dropped and counted by every receiver, and nothing acts on them; a
           second agent abe and a second sim server started on the same domain (a second
           fleet) each refuse with one line, and `convoy_gs peers` shows the domain taken.
  faults   a vehicle that starts late still gets the task and its points and joins; killing
           the ground station does not stop the convoy; killing a follower's target makes
           that follower re-target the vehicle ahead and close the gap; no hull collides
           (the sim server's truth).
  restarts the sim server killed and resumed from its checkpoint (the agents hold with zero
           thrust meanwhile), the ground station killed and restarted appending to its log
           past a torn last record, a follower killed and restarted under its own name
           (rejoins at the tail), the leader killed (a follower takes the route), then a fresh
           sim server (the agents start afresh); nothing else dies, no hull collides.

Degraded networks are the network suite's (tests/network/test_network_cells.py).

Every process is stopped at the end (SIGINT, then SIGKILL) and shared memory left by killed
processes is removed; the test fails if any of its processes or /dev/shm files outlive it.
"""

import argparse
import json
import os
import re
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
import convoy_fleet  # noqa: E402

# A sanitizer build runs every process 2-3x slower: ctest scales the warps down for it.
WARP_SCALE = float(os.environ.get("CONVOY_TEST_WARP_SCALE", "1"))
WARP = 20.0 * WARP_SCALE
PTIC_TOLERANCE = 0.10  # |PTIC(all) over DDS - PTIC(all) of convoy_bench|, one lap
FAILURES = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)


def sim_time(fleet, timeout=30):
    """Current sim time, from the ground station's status snapshot."""
    code, text = fleet.gs("status", "--once", timeout=timeout)
    for line in text.splitlines():
        if line.startswith("sim t = "):
            return float(line.split()[3])
    return -1.0


def wait_sim(fleet, t_s):
    while True:
        now = sim_time(fleet)
        if now >= t_s:
            return now
        time.sleep(max(0.2, (t_s - now) / WARP))


def bench_ptic(laps):
    r = subprocess.run([os.path.join(convoy_fleet.BIN, "convoy_bench"), "--policy", "pd_psc",
                        "--laps", str(laps), "--json"], capture_output=True, text=True,
                       cwd=convoy_fleet.ROOT, timeout=300)
    return json.loads(r.stdout)["runs"][0]


def check_floors(log_path, label):
    """The one-lap floors of a DDS run from its log: formed, no collision, PTIC(all) within
    PTIC_TOLERANCE of convoy_bench on the same mission."""
    dds = convoy_fleet.report_json(log_path)
    bench = bench_ptic(1)
    for name, r in ((label, dds), ("convoy_bench", bench)):
        print("%-14s PTIC(all) %.3f  I_s %.3f  I_t %.3f  collisions %d  chain %s"
              % (name + ":", r["all"]["ptic"], r["all"]["I_s"], r["all"]["I_t"],
                 r["collisions"], " > ".join(r["chain"])))
    check(dds["convoy_formed"], "%s: the convoy formed by auction" % label)
    convoy_fleet.print_collisions(dds)
    check(dds["collisions"] == 0, "%s: no collision" % label)
    check(abs(dds["all"]["ptic"] - bench["all"]["ptic"]) <= PTIC_TOLERANCE,
          "%s: PTIC(all) %.3f within %.2f of convoy_bench's %.3f"
          % (label, dds["all"]["ptic"], PTIC_TOLERANCE, bench["all"]["ptic"]))


def nominal(out, domain):
    fleet = convoy_fleet.Fleet(os.path.join(out, "processes"), domain, warp=WARP)
    log_path = os.path.join(out, "fleet.log")
    try:
        print(convoy_fleet.run_convoy(fleet, log_path, laps=1), flush=True)
        wait_sim(fleet, 60.0)
        inj = subprocess.run([os.path.join(convoy_fleet.BIN, "inject_faults"), "--domain",
                              str(domain), "--vehicle", "abe", "--recipient", "deb",
                              "--rounds", "3"], capture_output=True, text=True, timeout=60)
        check(inj.returncode == 0, "malformed samples injected: " + inj.stdout.strip())
        second_fleet(fleet, domain)
        fleet.wait("gs_log", timeout=600 / WARP * 20)
    finally:
        fleet.stop()
    check_floors(log_path, "DDS run")
    stats = fleet.stats()
    # The second abe must not have written a sample under the name: its node report alone
    # makes the fleet take abe for restarted, and the chain re-forms around it. Counted while
    # the log ran (the ground station's sim seconds, from its start at t >= 0): once it has
    # stopped, the fleet is taken down and the survivors re-form as their peers leave.
    logged_s = stats.get("gs_log", {}).get("sim_s", 0.0)
    for v in fleet.vehicles:
        places = []
        for ln in fleet.log_text("agent_" + v).splitlines():
            m = re.search(r": t = ([0-9.]+) s, (leader|follower)", ln)
            if m and float(m.group(1)) <= logged_s:
                places.append(ln.strip())
        check(len(places) == 1, "%s took one place and kept it while the log ran (%s)"
              % (v, "; ".join(places)))
    for v in fleet.vehicles:
        s = stats.get("agent_" + v, {})
        check(s.get("rejected", 0) >= 6, "%s dropped and counted %d malformed fleet samples"
              % (v, s.get("rejected", 0)))
    check(stats.get("gs_log", {}).get("rejected", 0) >= 6,
          "the ground station dropped and counted %d malformed samples (none logged)"
          % stats.get("gs_log", {}).get("rejected", 0))
    check(stats.get("agent_abe", {}).get("rejected_nav", 0) >= 1,
          "abe dropped malformed navigation on its bus")
    check(stats.get("sim_server", {}).get("rejected_commands", 0) >= 1,
          "the sim server dropped malformed thruster commands")


def second_fleet(fleet, domain):
    """A second agent abe and a second sim server on the running fleet's domain."""
    peers = convoy_fleet.domain_peers(domain)
    check("agent_abe" in peers and "sim_server_clock" in peers,
          "convoy_gs peers shows the domain taken (%s)" % ", ".join(sorted(set(peers))))
    for argv, who in (([os.path.join(convoy_fleet.BIN, "convoy_agent"), "--name", "abe"], "agent"),
                      ([os.path.join(convoy_fleet.BIN, "sim_server"), "--warp", "20", "--quiet"], "sim")):
        r = subprocess.run(argv + ["--domain", str(domain)], capture_output=True, text=True,
                           timeout=60, cwd=convoy_fleet.ROOT)
        lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
        check(r.returncode == 2 and len(lines) == 1 and "started first" in lines[0],
              "a second %s on the domain refuses (exit %d): %s"
              % (who, r.returncode, " | ".join(lines)[:200]))


def faults(out, domain):
    late = "ben"
    fleet = convoy_fleet.Fleet(os.path.join(out, "processes"), domain, warp=WARP)
    log_a = os.path.join(out, "fleet_a.log")
    log_b = os.path.join(out, "fleet_b.log")
    try:
        early = [v for v in fleet.vehicles if v != late]
        print(convoy_fleet.run_convoy(fleet, log_a, laps=1, start_vehicles=early), flush=True)
        wait_sim(fleet, 50.0)
        fleet.start_agent(late)
        print("started %s late" % late, flush=True)
        wait_sim(fleet, 110.0)
        fleet.kill("gs_log")  # the ground station dies (SIGKILL)
        print("killed the ground station", flush=True)
        wait_sim(fleet, 125.0)
        fleet.start_gs("gs_log_b", "log", "--out", log_b, "--until-complete")
        t_b = wait_sim(fleet, 150.0)
        # The convoy order so far, from the statuses the new ground station hears.
        statuses = convoy_fleet.dump_records(log_b, "status")
        ranks = {}
        for s in statuses:
            if s.get("role") in ("leader", "follower"):
                ranks[s["vehicle"]] = int(s.get("rank", 0))
        chain = [v for v, _ in sorted(ranks.items(), key=lambda kv: kv[1])]
        print("chain heard by the new ground station at t = %.0f s: %s"
              % (t_b, " > ".join(chain)), flush=True)
        check(len(chain) == 5 and late in chain, "the late vehicle joined the convoy")
        victim = chain[2] if len(chain) >= 4 else None
        if victim:
            fleet.kill("agent_" + victim)
            print("killed %s (k = 2)" % victim, flush=True)
        fleet.wait("gs_log_b", timeout=600)
        _, gone = fleet.running()
    finally:
        fleet.stop()
    crashed = {k: c for k, c in gone.items()
               if k not in ("gs_log", "agent_%s" % victim) and not (k == "gs_log_b" and c == 0)}
    check(not crashed, "nothing else in the fleet died (exited: %s)" % gone)
    check_truth(fleet, ("sim_server",))
    statuses = convoy_fleet.dump_records(log_b, "status")
    if victim:  # it died right after its last node report
        t_kill = max(r["stamp_s"] for r in convoy_fleet.dump_records(log_b, "node_report")
                     if r["vehicle"] == victim)
        print("%s's last report: t = %.1f s" % (victim, t_kill))
    late_status = [s for s in statuses if s["vehicle"] == late]
    check(any(s.get("role") == "follower" and s.get("queue_length", 0) > 0 for s in late_status),
          "%s follows with trajectory points in its queue" % late)
    check(any(s.get("in_range") for s in late_status), "%s gets in range" % late)
    check(any(s.get("route_complete") for s in statuses),
          "the leader finished the route with the first ground station dead")
    if victim:
        behind, ahead = chain[3], chain[1]
        after = [s for s in statuses if s["vehicle"] == behind and s["stamp_s"] > t_kill]
        retarget = [s for s in after if s.get("target") == ahead]
        check(bool(retarget), "%s re-targeted %s after %s died" % (behind, ahead, victim))
        if retarget:
            t_re = retarget[0]["stamp_s"]
            closed = [s for s in retarget if s.get("in_range")]
            check(bool(closed), "%s closed the gap to %s (re-targeted %.0f s after the kill%s)"
                  % (behind, ahead, t_re - t_kill,
                     ", in range %.0f s after" % (closed[0]["stamp_s"] - t_kill)
                     if closed else ""))


def chain_at(statuses, t_from, t_to):
    """The convoy order (vehicle names by rank) and each vehicle's ranks as the statuses from
    t_from to t_to sim s show them (the newest status of each vehicle)."""
    newest = {}
    for st in statuses:
        if t_from <= st["stamp_s"] <= t_to:
            newest[st["vehicle"]] = st
    members = {v: st for v, st in newest.items() if st.get("role") in ("leader", "follower")}
    chain = [v for v, _ in sorted(members.items(), key=lambda kv: int(kv[1].get("rank", 0)))]
    return chain, [int(st.get("rank", 0)) for st in members.values()]


def check_truth(fleet, servers):
    """No collision among the hulls as the sim servers saw them (the physics' truth, which a
    log cannot tell of a hull whose agent died); prints the closest approach."""
    stats = fleet.stats()
    seen = [stats[k] for k in servers if k in stats]
    check(len(seen) == len(servers), "every sim server reported its stats")
    closest = min((s.get("min_separation_m", float("inf")) for s in seen), default=float("inf"))
    collisions = sum(int(s.get("collisions", 0)) for s in seen)
    for k in servers:
        for line in fleet.log_text(k).splitlines():
            if "collision of" in line:
                print(line)
    check(collisions == 0, "no collision of the hulls (sim servers' truth; closest %.2f m)"
          % closest)


def restarts(out, domain):
    """Processes that die and come back, one after the other in one run: the sim server
    (killed, resumed from its checkpoint), the ground station (killed, restarted appending to
    its log, whose torn last record it cuts), a follower (killed, restarted under its name),
    the leader (killed for good), and at the end a fresh sim server (a new sim run)."""
    fleet = convoy_fleet.Fleet(os.path.join(out, "processes"), domain, warp=WARP)
    state = os.path.join(out, "sim_state.bin")
    log_path = os.path.join(out, "fleet.log")
    if os.path.exists(state):
        os.unlink(state)
    sim_args = ["--state-file", state]
    killed = set()
    try:
        print(convoy_fleet.run_convoy(fleet, log_path, laps=1, sim_extra=sim_args), flush=True)
        # 1. The sim server dies; the agents hold; a new one resumes from the checkpoint.
        wait_sim(fleet, 60.0)
        fleet.kill("sim_server")
        killed.add("sim_server")
        print("killed the sim server", flush=True)
        time.sleep(3.0)
        fleet.start_sim(extra=sim_args, key="sim_server_2")
        t = wait_sim(fleet, 70.0)
        print("restarted the sim server; sim t = %.1f s" % t, flush=True)
        # 2. The ground station dies mid-record; a new one goes on with the same log.
        wait_sim(fleet, 90.0)
        fleet.kill("gs_log")
        killed.add("gs_log")
        size = os.path.getsize(log_path)
        with open(log_path, "r+b") as f:
            f.truncate(size - 3)  # the last record torn, as a kill inside write() leaves it
        code, text = fleet.gs("report", log_path)
        check(code == 0 and "cut short and is skipped" in text,
              "report reads the log with a torn last record (exit %d)" % code)
        fleet.start_gs("gs_log_2", "log", "--out", log_path, "--append", "--until-complete")
        wait_sim(fleet, 130.0)
        statuses = convoy_fleet.dump_records(log_path, "status")
        chain, _ = chain_at(statuses, 110.0, 130.0)
        print("chain at t = 130 s: %s" % " > ".join(chain), flush=True)
        check(len(chain) == 5, "the convoy of five formed")
        # 3. A follower in the middle dies and is started again under its own name.
        victim = chain[2] if len(chain) == 5 else fleet.vehicles[2]
        fleet.kill("agent_" + victim)
        killed.add("agent_" + victim)
        t_victim = sim_time(fleet)
        print("killed %s (k = 2); sim t = %.1f s" % (victim, t_victim), flush=True)
        time.sleep(1.0)
        fleet.start_agent(victim, key="agent_%s_2" % victim)
        print("restarted %s" % victim, flush=True)
        wait_sim(fleet, t_victim + 120.0)
        statuses = convoy_fleet.dump_records(log_path, "status")
        chain2, ranks2 = chain_at(statuses, t_victim + 100.0, t_victim + 120.0)
        print("chain at t = %.0f s: %s" % (t_victim + 120.0, " > ".join(chain2)), flush=True)
        check(chain2[-1:] == [victim] and len(chain2) == 5 and sorted(ranks2) == list(range(5)),
              "%s rejoined at the tail under its own name, no rank twice (ranks %s)"
              % (victim, sorted(ranks2)))
        # 4. The leader dies for good: the next vehicle takes the route.
        leader = chain2[0] if chain2 else chain[0]
        fleet.kill("agent_" + leader)
        killed.add("agent_" + leader)
        print("killed the leader %s" % leader, flush=True)
        fleet.wait("gs_log_2", timeout=600 / WARP * 20)
        # 5. A fresh sim server (a new sim run): the agents start afresh. The second one is
        # stopped, not killed, so that it reports what it saw.
        fleet.kill("sim_server_2", signal.SIGINT)
        killed.add("sim_server_2")
        os.unlink(state)
        fleet.start_sim(duration_s=100, key="sim_server_3")
        fleet.wait("sim_server_3", timeout=120)
        alive, gone = fleet.running()
    finally:
        fleet.stop()
    crashed = {k: c for k, c in gone.items()
               if k not in killed and k not in ("gs_log_2", "sim_server_3")}
    check(not crashed and gone.get("gs_log_2") == 0 and gone.get("sim_server_3") == 0,
          "nothing else in the fleet died (exited: %s)" % gone)

    sim2 = fleet.log_text("sim_server_2")
    check("resumed from" in sim2, "the second sim server resumed from the checkpoint: %s"
          % next((ln for ln in sim2.splitlines() if "resumed from" in ln), "no")[:120])
    stats = fleet.stats()
    survivors = [v for v in fleet.vehicles if v not in (victim, leader)]
    for v in survivors:
        text = fleet.log_text("agent_" + v)
        check("holding, zero thrust" in text and "navigation back" in text,
              "%s held with zero thrust while the sim server was gone, and went on" % v)
        check("starting afresh" in text and stats.get("agent_" + v, {}).get("ticks", 0) > 0,
              "%s started afresh on the new sim run and ticked" % v)
    gs2 = fleet.log_text("gs_log_2")
    check("appending to" in gs2 and "cut off" in gs2,
          "the second ground station appended to the log after cutting its torn record")

    check_truth(fleet, ("sim_server_2",))  # it carried on the first one's count
    report = convoy_fleet.report_json(log_path)
    print("the log's view (a killed hull frozen at its last report): %d collision(s)"
          % report["collisions"])
    convoy_fleet.print_collisions(report)
    # The leader died right after its last node report.
    t_leader = max(r["stamp_s"] for r in convoy_fleet.dump_records(log_path, "node_report")
                   if r["vehicle"] == leader)
    print("%s's last report: t = %.1f s" % (leader, t_leader))
    statuses = convoy_fleet.dump_records(log_path, "status")
    after = [st for st in statuses if st["stamp_s"] > t_leader + 5.0]
    heirs = [st for st in after if st.get("role") == "leader" and st["vehicle"] != leader]
    check(bool(heirs), "a follower took the lead after %s died (%s)"
          % (leader, heirs[0]["vehicle"] if heirs else "nobody"))
    if heirs:
        heir = heirs[0]["vehicle"]
        check(any(st.get("route_complete") and st["vehicle"] == heir for st in after),
              "%s completed the route" % heir)
        behind = [st for st in after if st.get("target") == heir and st["vehicle"] != heir]
        check(bool(behind), "the vehicle behind %s follows it" % heir)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario", choices=["nominal", "faults", "restarts"])
    ap.add_argument("--out", required=True)
    ap.add_argument("--domain", type=int, default=None)
    a = ap.parse_args()
    domain = (a.domain if a.domain is not None
              else {"nominal": 60, "faults": 64, "restarts": 68}[a.scenario])
    os.makedirs(a.out, exist_ok=True)
    shm_before = convoy_fleet.shm_files()
    start = time.time()
    {"nominal": nominal, "faults": faults, "restarts": restarts}[a.scenario](a.out, domain)
    convoy_fleet.check_clean(check, domain, shm_before)
    print("%s: %.0f s wall, %d failure(s)" % (a.scenario, time.time() - start, len(FAILURES)))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
