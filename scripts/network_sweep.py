#!/usr/bin/python3
"""The network-degradation sweep: the distributed convoy (sim_server, N convoy_agents and a
logging ground station as processes on this machine) over a matrix of degraded fleet networks
crossed with the QoS profile sets, judged from the ground station's log. Writes
OUT/report.md, OUT/report.json and plots (PTIC(all) and collisions vs loss per QoS set, r_e
of every follower through each partition).

  scripts/network_sweep                  the whole matrix (a benchmark: hours, not minutes)
  scripts/network_sweep --only loss_30 partition_follower   some cells (names: --list)
  scripts/network_sweep --qos-sets lossy_radio --laps 1      one QoS set, shorter runs

Every cell degrades the fleet network in-process (the transport decorator, --network-scenario
on every process) as a generated scenario file says; the vehicle bus is never touched. Each
cell's reference is convoy_bench on the same mission without loss (and, for loss and delay
cells, convoy_bench with the same loss or latency on its in-memory bus).
"""

import argparse
import csv
import json
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convoy_fleet  # noqa: E402
import network_kernel  # noqa: E402

QOS_SETS = ["default", "lossy_radio", "narrow_radio"]
# narrow_radio is sized for warp 1 (its heartbeats and leases run on wall time) and for caps:
# the sweep runs it on the cap cells only, unless --only names other cells.
SET_GROUPS = {"narrow_radio": {"cap"}}
NAMES = ["abe", "ben", "cal", "deb", "eve"]
UDP_IP_HEADER_BYTES = 28  # per datagram on the wire, beyond the RTPS bytes counted
PAYLOAD_BPS = 478  # fleet payload per vehicle per sim second, measured (docs/network.md)


def vehicle_names(agents):
    return NAMES[:agents] + ["v%02d" % i for i in range(6, agents + 1)]


# ---- the matrix ----
def phase(link, at_s=0.0, for_s=0.0, every_s=0.0):
    p = "phase {"
    if at_s:
        p += " at_s: %g" % at_s
    if for_s:
        p += " for_s: %g" % for_s
    if every_s:
        p += " every_s: %g" % every_s
    return p + " link { %s } }\n" % link


def cells(laps):
    """name -> cell: scenario text, fleet size, the metric it is judged on."""
    out = {}

    def add(name, group, x, text, agents=5, cut=None, bench=None):
        out[name] = {"name": name, "group": group, "x": x, "agents": agents, "laps": laps,
                     "scenario": 'name: "%s"\ndescription: "network sweep cell"\n%s'
                                 % (name, text),
                     "cut": cut, "bench": bench or {}}

    # A rule that changes nothing, so that the lossless cells run through the same decorator
    # (and count the same bytes) as the others.
    nothing = phase("loss: 1e-12")

    for pct in (0, 10, 20, 30, 40, 50):
        add("loss_%d" % pct, "loss", pct,
            phase("loss: %g" % (pct / 100.0)) if pct else nothing, bench={"loss": pct / 100.0})
        add("loss_%d_n10" % pct, "loss_n10", pct,
            phase("loss: %g" % (pct / 100.0)) if pct else nothing, agents=10,
            bench={"loss": pct / 100.0})
    for burst_s in (0.5, 2, 5):
        add("bursts_%gs" % burst_s, "bursts", burst_s,
            phase("cut: true", at_s=60, for_s=burst_s, every_s=10))
    for ms in (0, 100, 300, 1000):
        add("delay_%dms" % ms, "delay", ms,
            phase("delay_ms: %g jitter_ms: %g" % (ms, 0.2 * ms)) if ms else nothing,
            bench={"latency_s": ms / 1000.0})
    for kbit in (1000, 256, 128, 64):
        add("cap_%dk" % kbit, "cap", kbit, phase("cap { kbit_per_s: %d queue_ms: 500 }" % kbit))
    hosts = " ".join('from: "%s"' % v for v in NAMES) + ' from: "ground_station"'
    add("cap_64k_shared", "cap", "64 shared",
        phase("%s cap { kbit_per_s: 64 queue_ms: 500 shared: true }" % hosts))
    # Partitions once the convoy runs (stress circuit order: cal > eve > deb > abe > ben).
    cut = 'both_ways: true cut: true'
    add("partition_follower", "partition", "deb",
        phase('from: "deb" ' + cut, at_s=200, for_s=30), cut=(200, 230, ["deb"]))
    add("partition_leader", "partition", "cal",
        phase('from: "cal" ' + cut, at_s=200, for_s=30), cut=(200, 230, ["cal"]))
    add("ground_station_cut", "partition", "ground_station",
        phase('from: "ground_station" ' + cut, at_s=150, for_s=60),
        cut=(150, 210, ["ground_station"]))
    add("split_2_3", "partition", "cal,eve | rest",
        phase('from: "cal" from: "eve" to: "deb" to: "abe" to: "ben" to: "ground_station" '
              + cut, at_s=200, for_s=30), cut=(200, 230, ["cal", "eve"]))
    return out


# ---- one cell ----
def bench(laps, agents, loss=0.0, latency_s=0.0):
    argv = [os.path.join(convoy_fleet.BIN, "convoy_bench"), "--policy", "pd_psc", "--laps",
            str(laps), "--json"]
    if agents != 5:
        argv += ["--agents", str(agents)]
    if loss:
        argv += ["--loss", str(loss)]
    if latency_s:
        argv += ["--latency-s", str(latency_s)]
    r = subprocess.run(argv, capture_output=True, text=True, cwd=convoy_fleet.ROOT, timeout=600)
    return json.loads(r.stdout)["runs"][0]


def range_series(log_path, out_dir):
    """The ground station's own r_e / in-range series per follower (convoy_gs report --out)."""
    subprocess.run([os.path.join(convoy_fleet.BIN, "convoy_gs"), "report", log_path, "--out",
                    out_dir], capture_output=True, text=True, cwd=convoy_fleet.ROOT, timeout=300)
    rows = []
    for name in os.listdir(out_dir):
        if name.startswith("range_error_") and name.endswith(".csv"):
            with open(os.path.join(out_dir, name)) as f:
                rows = [{"t": float(r["t_s"]), "k": int(r["k"]), "vehicle": r["vehicle"],
                         "r_e": float(r["range_error_m"]), "in": r["in_range"] == "1"}
                        for r in csv.DictReader(f)]
    return rows


# After a heal the convoy counts as back once every follower is in range at the same time
# and stays so this long (sim s): a follower passing through its range on the way does not.
BACK_HOLD_S = 10.0


def back_in_range_s(series, heal_s, hold_s=BACK_HOLD_S):
    """Seconds after heal_s until every follower is in range at once and stays in range for
    hold_s (or to the end of the run); None if that never happens."""
    by_t = {}
    for r in series:
        if r["t"] >= heal_s:
            by_t.setdefault(r["t"], []).append(r["in"])
    times = sorted(by_t)
    start = None
    for t in times:
        if not all(by_t[t]):
            start = None
            continue
        if start is None:
            start = t
        if t - start >= hold_s:
            return start - heal_s
    return None if start is None else start - heal_s


def noticed_lost_s(workdir, cut_start_s, cut_hosts):
    """Seconds from the cut until the first follower of a cut vehicle re-targeted (from the
    agents' own logs); None if none did."""
    first = None
    for name in os.listdir(workdir):
        if not name.startswith("agent_") or name in ("agent_%s.log" % h for h in cut_hosts):
            continue
        for line in open(os.path.join(workdir, name), errors="replace"):
            m = re.search(r"t = ([\d.]+) s, follower of (\w+)", line)
            if m and float(m.group(1)) >= cut_start_s and m.group(2) not in cut_hosts:
                t = float(m.group(1)) - cut_start_s
                first = t if first is None else min(first, t)
                break
    return first


def run_cell(cell, qos_set, out, domain, warp, backend="inprocess"):
    work = os.path.join(out, "cells", "%s.%s%s" % (cell["name"], qos_set,
                                                   ".kernel" if backend == "kernel" else ""))
    os.makedirs(work, exist_ok=True)
    scenario = os.path.join(work, "scenario.pbtxt")
    with open(scenario, "w") as f:
        f.write(cell["scenario"])
    agents = cell["agents"]
    names = vehicle_names(agents)
    net = None
    kwargs = {"network_scenario": scenario}
    if backend == "kernel":
        net = network_kernel.KernelNetwork(names + ["ground_station", "sim_server"], domain, warp)
        net.apply(network_kernel.load_scenario(scenario), 0.0)
        kwargs = {"network_scenario": net.process_scenario(scenario, work),
                  "wrapper": net.wrapper, "participant_profile": "convoy_participant_udp"}
    fleet = convoy_fleet.Fleet(os.path.join(work, "processes"), domain, warp=warp,
                               agents=agents if agents != 5 else None, vehicles=names,
                               qos_set=None if qos_set == "default" else qos_set, **kwargs)
    log_path = os.path.join(work, "fleet.log")
    start = time.time()
    error = None
    discovery_s = None
    kernel_counts = {}
    try:
        convoy_fleet.run_convoy(fleet, log_path, laps=cell["laps"], hold_s=1.0 + 0.1 * agents)
        discovery_s = time.time() - start
        if net is not None:
            net.follow(scenario, fleet.gs_argv("clock"))
        fleet.wait("gs_log", timeout=3600)
        if net is not None:
            kernel_counts = net.counters()
            error = net.error
    except Exception as e:  # a cell that cannot even start is a result, not a crash
        error = str(e)
    finally:
        fleet.stop()
        if net is not None:
            net.close()
    row = {"cell": cell["name"], "group": cell["group"], "x": cell["x"], "qos_set": qos_set,
           "backend": backend, "agents": agents, "laps": cell["laps"], "warp": warp,
           "wall_s": round(time.time() - start, 1), "error": error,
           "discovery_wall_s": round(discovery_s, 2) if discovery_s else None}
    if error:
        return row
    rep = convoy_fleet.report_json(log_path)
    row.update({"ptic_all": rep["all"]["ptic"], "I_s": rep["all"]["I_s"], "I_t": rep["all"]["I_t"],
                "per_follower_ptic": {a["name"]: a["ptic"] for a in rep["per_agent"]
                                      if a.get("k", 0) > 0} if rep.get("per_agent") else {},
                "collisions": rep["collisions"], "min_separation_m": rep["min_separation_m"],
                "formed": rep["convoy_formed"], "chain": rep["chain"]})
    st = fleet.stats()
    agents_st = {k[6:]: s for k, s in st.items() if k.startswith("agent_")}
    wire = [(s.get("net_sent_bytes", 0) + UDP_IP_HEADER_BYTES * s.get("net_sent", 0)) / s["sim_s"]
            for s in agents_st.values() if s.get("sim_s", 0) > 0]
    payload = [s["published_bytes"] / s["sim_s"] for s in agents_st.values()
               if s.get("sim_s", 0) > 0]
    if kernel_counts:  # the kernel's own count of what left each vehicle's interface
        sim_s = st.get("sim_server", {}).get("sim_s", 0.0) or 1.0
        wire = [kernel_counts[v].get("fleet_out", (0, 0))[1] / sim_s for v in names
                if v in kernel_counts]
        row["kernel_counts"] = kernel_counts
        row["kernel_dropped"] = sum(c.get("cut", (0, 0))[0] + c.get("lost", (0, 0))[0]
                                    for c in kernel_counts.values())
    row.update({
        "wire_bytes_per_sim_s_per_vehicle": sum(wire) / len(wire) if wire else None,
        "payload_bytes_per_sim_s_per_vehicle": sum(payload) / len(payload) if payload else None,
        "datagrams_lost": sum(s.get("net_lost", 0) for s in agents_st.values()),
        "datagrams_cut": sum(s.get("net_cut", 0) for s in agents_st.values()),
        "cap_dropped": sum(s.get("net_cap_dropped", 0) for s in agents_st.values()),
        "write_failures": sum(s.get("write_failures", 0) for s in agents_st.values()),
        # Trajectory points the followers queued, and the seqs skipped between them (lost and
        # never repaired, or never sent to them across a re-formation).
        "points_queued": int(sum(s.get("points_queued", 0) for s in agents_st.values())),
        "points_missing": int(sum(s.get("points_missing", 0) for s in agents_st.values())),
    })
    series = range_series(log_path, os.path.join(work, "report"))
    if cell["cut"] is not None:
        cut_s, heal_s, cut_hosts = cell["cut"]
        row["back_in_range_s"] = back_in_range_s(series, heal_s)
        row["noticed_lost_s"] = noticed_lost_s(os.path.join(work, "processes"), cut_s, cut_hosts)
        row["series"] = [(r["t"], "k = %d" % r["k"], r["r_e"]) for r in series[::4]]
    return row


# ---- the report ----
def fmt(v, pattern="%.2f"):
    return "–" if v is None else pattern % v


def write_report(rows, refs, out):
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump({"cells": rows, "references": refs}, f, indent=1)
    lines = ["# Network-degradation sweep", "",
             "Five-vehicle (ten for loss_*_n10) pd_psc convoy on the stress circuit, every process "
             "on this machine, the fleet network degraded in-process. PTIC(all), I_s and "
             "collisions from the ground station's log; `bench` is convoy_bench's PTIC(all) with "
             "the same loss or latency on its in-memory bus.", "",
             "| cell | QoS set | PTIC(all) | bench | I_s | collisions | min sep (m) | formed | "
             "back in range (s) | wire B/s/vehicle | lost / cut datagrams | points missing / "
             "queued | discovery (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r.get("error"):
            lines.append("| %s | %s | failed: %s |" % (r["cell"], r["qos_set"], r["error"]))
            continue
        ref = refs.get(r["cell"], {})
        lines.append("| %s | %s | %.3f | %s | %.3f | %d | %s | %s | %s | %s | %d / %d | %s / %s "
                     "| %s |" % (
                         r["cell"], r["qos_set"], r["ptic_all"], fmt(ref.get("ptic"), "%.3f"),
                         r["I_s"], r["collisions"], fmt(r["min_separation_m"]),
                         "yes" if r["formed"] else "NO", fmt(r.get("back_in_range_s"), "%.0f"),
                         fmt(r.get("wire_bytes_per_sim_s_per_vehicle"), "%.0f"),
                         r["datagrams_lost"], r["datagrams_cut"], r.get("points_missing", "–"),
                         r.get("points_queued", "–"), fmt(r.get("discovery_wall_s"), "%.1f")))
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    plot(rows, out)


def plot(rows, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("network_sweep: no matplotlib: plots skipped", file=sys.stderr)
        return
    ok = [r for r in rows if not r.get("error")]
    for group, fname in (("loss", "ptic_vs_loss.png"), ("loss_n10", "ptic_vs_loss_n10.png")):
        sel = [r for r in ok if r["group"] == group]
        if not sel:
            continue
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        for qs in sorted({r["qos_set"] for r in sel}):
            pts = sorted((r["x"], r["ptic_all"], r["collisions"]) for r in sel
                         if r["qos_set"] == qs)
            a1.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=qs)
            a2.plot([p[0] for p in pts], [p[2] for p in pts], "o-", label=qs)
        a1.set_xlabel("random loss (%)")
        a1.set_ylabel("PTIC(all)")
        a1.set_ylim(0, 1)
        a2.set_xlabel("random loss (%)")
        a2.set_ylabel("collisions (< 1 m)")
        a1.legend()
        a1.grid(True)
        a2.grid(True)
        fig.tight_layout()
        fig.savefig(os.path.join(out, fname), dpi=90)
        plt.close(fig)
    for r in ok:
        if not r.get("series"):
            continue
        fig, ax = plt.subplots(figsize=(8, 3.5))
        for v in sorted({s[1] for s in r["series"]}):
            pts = [s for s in r["series"] if s[1] == v]
            ax.plot([p[0] for p in pts], [p[2] for p in pts], label=v)
        ax.axhspan(-4, 4, color="green", alpha=0.1)
        ax.set_ylim(-30, 30)
        ax.set_xlabel("sim time (s)")
        ax.set_ylabel("r_e (m) of follower k")
        ax.set_title("%s, %s" % (r["cell"], r["qos_set"]))
        ax.legend(ncol=5, fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "timeline_%s.%s.png" % (r["cell"], r["qos_set"])), dpi=90)
        plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="+", help="cell names (see --list)")
    ap.add_argument("--list", action="store_true", help="print the cell names and exit")
    ap.add_argument("--qos-sets", nargs="+", default=QOS_SETS)
    ap.add_argument("--laps", type=int, default=2)
    ap.add_argument("--warp", type=float, default=10.0)
    ap.add_argument("--cap-warp", type=float, default=1.0,
                    help="time warp of the bandwidth-cap cells: at warp 1 the wall-clock part "
                         "of the DDS traffic (heartbeats, announcements) weighs as in the field")
    ap.add_argument("--backend", choices=["inprocess", "kernel"], default="inprocess",
                    help="degrade in-process (the transport decorator) or in the kernel "
                         "(a network namespace per host, nftables, htb; root)")
    ap.add_argument("--domain", type=int, default=100)
    ap.add_argument("--out", default=os.path.join(convoy_fleet.OUT_ROOT, "network"))
    a = ap.parse_args()
    matrix = cells(a.laps)
    if a.list:
        print("\n".join(matrix))
        return 0
    names = a.only or list(matrix)
    unknown = [n for n in names if n not in matrix]
    if unknown:
        print("network_sweep: unknown cell(s) %s (see --list)" % ", ".join(unknown),
              file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    refs = {}
    bench_cache = {}
    rows = []
    def sets_for(cell):
        return [qs for qs in a.qos_sets
                if a.only or cell["group"] in SET_GROUPS.get(qs, {cell["group"]})]
    total = sum(len(sets_for(matrix[n])) for n in names)
    done = 0
    for n in names:
        cell = matrix[n]
        key = (cell["agents"], cell["bench"].get("loss", 0.0), cell["bench"].get("latency_s", 0.0))
        if key not in bench_cache:
            bench_cache[key] = bench(a.laps, *key)
        refs[n] = {"ptic": bench_cache[key]["all"]["ptic"],
                   "collisions": bench_cache[key]["collisions"]}
        for qs in sets_for(cell):
            done += 1
            print("[%d/%d] %s, QoS %s ..." % (done, total, n, qs), end=" ", flush=True)
            warp = a.cap_warp if cell["group"] == "cap" else a.warp
            r = run_cell(cell, qs, a.out, a.domain, warp, a.backend)
            rows.append(r)
            print("failed: %s" % r["error"] if r.get("error") else
                  "PTIC(all) %.3f (bench %.3f), collisions %d, %s s" %
                  (r["ptic_all"], refs[n]["ptic"], r["collisions"], r["wall_s"]), flush=True)
            write_report(rows, refs, a.out)
    print("network_sweep: %s/report.md" % a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
