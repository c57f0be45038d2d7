#!/usr/bin/python3
"""Benchmarks of the distributed convoy (the figures in README): for each warp and fleet
size asked, runs sim_server + N convoy_agents + a logging ground station as separate
processes on this machine and prints, per run: CPU-seconds per sim-second of all processes
together (from each process's own getrusage at exit), fleet payload bytes per second per
vehicle, and the ground station's metrics (PTIC(all), I_s, I_t, collisions, formed).

  scripts/bench_dds.py --warp 10                 the five-vehicle stress circuit at warp 10
  scripts/bench_dds.py --warp 10 20 40 80 --laps 1   where the convoy stops behaving
  scripts/bench_dds.py --agents 10 20 --laps 1       larger fleets
  scripts/bench_dds.py --secure --wire-bytes     secured, with the bytes on the wire counted
  scripts/bench_dds.py --census                  the datagrams on lo by topic and kind (root)
  scripts/bench_dds.py --variant before=bin:/tmp/old_bin --repeat 3
                         this build against other binaries (or qos:FILE), runs alternating
With --wire-bytes (a scenario without impairment) or --network-scenario every fleet
participant runs through the in-process emulation, which also counts the datagrams each
sends: that figure includes RTPS headers, discovery, and under --secure the handshakes, MACs
and encryption. "posted at" is when the task went out: the sim
time at which every vehicle had discovered (and, secured, authenticated) all the others.
"""

import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convoy_fleet  # noqa: E402
import rtps_wire  # noqa: E402


def one_run(warp, agents, laps, domain, out, profile, secure=None, scenario=None, census=False,
            qos=None, label=""):
    names = ["abe", "ben", "cal", "deb", "eve"][:agents] + ["v%02d" % i
                                                            for i in range(6, agents + 1)]
    work = os.path.join(out, "w%g_n%d%s%s" % (warp, agents, "_secure" if secure else "",
                                             "_" + label if label else ""))
    keystore = None
    if secure:
        keystore = convoy_fleet.make_keystore(secure, agents=agents)
    fleet = convoy_fleet.Fleet(work, domain, warp=warp, agents=agents if agents != 5 else None,
                               vehicles=names, participant_profile=profile, secure=keystore,
                               network_scenario=scenario, qos=qos)
    log_path = os.path.join(work, "fleet.log")
    recorder = None
    if census:  # from before discovery: the topics are read from it
        recorder = rtps_wire.Recorder((domain, domain + 1), limit=2_000_000, seconds=3600.0)
        recorder.start()
    try:
        posted = convoy_fleet.run_convoy(fleet, log_path, laps=laps, hold_s=1.0 + 0.1 * agents)
        fleet.wait("gs_log", timeout=3600)
    finally:
        fleet.stop()
        if recorder:
            recorder.stop()
    st = fleet.stats()
    sim_s = st.get("sim_server", {}).get("sim_s", 0.0)
    cpu = sum(s.get("cpu_s", 0.0) for s in st.values())
    agents_st = [s for k, s in st.items() if k.startswith("agent_")]
    bps = [s["published_bytes"] / s["sim_s"] for s in agents_st if s.get("sim_s", 0) > 0]
    wire = [s["net_sent_bytes"] / s["sim_s"] for s in agents_st
            if s.get("sim_s", 0) > 0 and "net_sent_bytes" in s]
    m = re.search(r"posted at t = ([\d.]+) s", posted)
    rep = convoy_fleet.report_json(log_path)
    return {"warp": warp, "agents": agents, "laps": laps, "sim_s": sim_s,
            "cpu_s": cpu, "cpu_s_per_sim_s": cpu / sim_s if sim_s else None,
            "sim_cpu_s": st.get("sim_server", {}).get("cpu_s"),
            "sim_late_steps": st.get("sim_server", {}).get("late_steps"),
            "sim_max_behind_s": st.get("sim_server", {}).get("max_behind_s"),
            "gs_cpu_s": st.get("gs_log", {}).get("cpu_s"),
            "bytes_per_s_per_vehicle": sum(bps) / len(bps) if bps else None,
            "wire_bytes_per_s_per_vehicle": sum(wire) / len(wire) if wire else None,
            "agent_cpu_s_per_sim_s": (sum(s.get("cpu_s", 0.0) for s in agents_st) / len(agents_st)
                                      / sim_s if agents_st and sim_s else None),
            "posted_s": float(m.group(1)) if m else None, "secure": bool(secure),
            "ptic_all": rep["all"]["ptic"], "I_s": rep["all"]["I_s"], "I_t": rep["all"]["I_t"],
            "collisions": rep["collisions"], "formed": rep["convoy_formed"],
            "chain": rep["chain"],
            "census": wire_census(recorder.packets, domain, sim_s) if recorder else None}


def wire_census(packets, domain, sim_s):
    """The recorded datagrams per sim s by domain, topic (or builtin endpoint) and the kind of
    their first submessage, most first."""
    rows = []
    for (d, what, kind), (datagrams, size, subs) in rtps_wire.census(packets).items():
        rows.append({"domain": "fleet" if d == domain else "bus" if d == domain + 1 else str(d),
                     "what": what, "kind": kind, "datagrams_per_sim_s": datagrams / sim_s,
                     "bytes_per_sim_s": size / sim_s, "submessages_per_sim_s": subs / sim_s})
    return sorted(rows, key=lambda r: -r["datagrams_per_sim_s"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--warp", type=float, nargs="+", default=[10.0])
    ap.add_argument("--agents", type=int, nargs="+", default=[5])
    ap.add_argument("--laps", type=int, default=None)
    ap.add_argument("--domain", type=int, default=80)
    ap.add_argument("--participant-profile", default=None)
    ap.add_argument("--secure", nargs="?", const="", default=None, metavar="KEYSTORE",
                    help="run secured (default keystore: OUT/keystore, made if missing)")
    ap.add_argument("--network-scenario", default=None,
                    help="fleet network scenario for every process (counts the wire bytes)")
    ap.add_argument("--wire-bytes", action="store_true",
                    help="count the bytes on the wire through a scenario that impairs nothing")
    ap.add_argument("--out", default=os.path.join(convoy_fleet.OUT_ROOT, "bench_dds"))
    ap.add_argument("--census", action="store_true",
                    help="record the datagrams on lo (root) and count them by topic and kind")
    ap.add_argument("--variant", action="append", default=[], metavar="LABEL=bin:DIR|qos:FILE",
                    help="also run with these binaries or this QoS file (repeatable); the "
                    "runs of this build and the variants alternate")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each (variant) config")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    rows = []
    if a.wire_bytes and not a.network_scenario:
        os.makedirs(a.out, exist_ok=True)
        a.network_scenario = os.path.join(a.out, "clean.pbtxt")
        with open(a.network_scenario, "w") as f:
            f.write('name: "clean"\ndescription: "no impairment: the emulation only counts"\n')
    variants = [("this build", None, None)]
    for v in a.variant:
        label, _, spec = v.partition("=")
        kind, _, value = spec.partition(":")
        if not label or kind not in ("bin", "qos") or not os.path.exists(value):
            ap.error("--variant %r: want LABEL=bin:DIR or LABEL=qos:FILE, an existing path" % v)
        variants.append((label, value if kind == "bin" else None, value if kind == "qos" else None))
    if a.repeat < 1:
        ap.error("--repeat must be at least 1")
    own_bin = convoy_fleet.BIN
    runs = [(n, w, rep, v) for n in a.agents for w in a.warp for rep in range(a.repeat)
            for v in variants]
    for n, w, rep, (label, bin_dir, qos) in runs:
        secure = None
        if a.secure is not None:
            secure = a.secure or os.path.join(a.out, "keystore")
        convoy_fleet.BIN = bin_dir or own_bin
        tag = "" if len(variants) == 1 else re.sub(r"\W", "_", label)
        r = one_run(w, n, a.laps, a.domain, a.out, a.participant_profile, secure,
                    a.network_scenario, a.census, qos, tag)
        r.update({"variant": label, "repeat": rep + 1})
        rows.append(r)
        if not a.json:
            if len(variants) > 1:
                print("[%s, run %d] " % (label, rep + 1), end="")
            print("warp %5.1f  N %3d  sim %6.0f s  CPU %6.1f s = %.4f CPU-s/sim-s  "
                  "(sim %.1f, gs %.1f)  %5.0f B/s/vehicle  PTIC(all) %4.0f%%  I_s %.2f  "
                  "I_t %.2f  collisions %d  formed %s  posted at %.1f s  late steps %d "
                  "(max %.2f s behind)%s%s"
                  % (w, n, r["sim_s"], r["cpu_s"], r["cpu_s_per_sim_s"] or 0,
                     r["sim_cpu_s"] or 0, r["gs_cpu_s"] or 0,
                     r["bytes_per_s_per_vehicle"] or 0, 100 * r["ptic_all"], r["I_s"],
                     r["I_t"], r["collisions"], r["formed"], r["posted_s"] or -1,
                     int(r["sim_late_steps"] or 0), r["sim_max_behind_s"] or 0.0,
                     "  wire %.0f B/s/vehicle" % r["wire_bytes_per_s_per_vehicle"]
                     if r["wire_bytes_per_s_per_vehicle"] else "",
                     "  secured" if r["secure"] else ""), flush=True)
            if r["census"]:
                total = sum(c["datagrams_per_sim_s"] for c in r["census"])
                print("  datagrams on lo: %.1f per sim s; by domain, what, first submessage:"
                      % total)
                for c in r["census"]:
                    if c["datagrams_per_sim_s"] >= 0.01 * total:
                        print("    %-5s %-28s %-10s %7.1f/sim-s %8.0f B/sim-s  (%.1f "
                              "submessages)" % (c["domain"], c["what"], c["kind"],
                                                c["datagrams_per_sim_s"],
                                                c["bytes_per_sim_s"],
                                                c["submessages_per_sim_s"]), flush=True)
    convoy_fleet.BIN = own_bin
    if len(variants) > 1 and not a.json:
        print("side by side (mean of %d run(s) each):" % a.repeat)
        for n in a.agents:
            for w in a.warp:
                for label, _, _ in variants:
                    mine = [r for r in rows if r["variant"] == label and r["agents"] == n
                            and r["warp"] == w]
                    cpu = [r["cpu_s_per_sim_s"] for r in mine if r["cpu_s_per_sim_s"]]
                    ptic = [r["ptic_all"] for r in mine]
                    print("  warp %5.1f  N %3d  %-16s %.4f CPU-s/sim-s (%s)  PTIC(all) %.3f"
                          % (w, n, label, sum(cpu) / len(cpu) if cpu else 0,
                             " ".join("%.4f" % c for c in cpu), sum(ptic) / len(ptic)))
    if a.json:
        print(json.dumps({"runs": rows}))


if __name__ == "__main__":
    main()
