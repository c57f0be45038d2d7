#!/usr/bin/python3
"""Whole-system cells of the network-degradation sweep, with floors (ctest label "network").
Each runs the five-vehicle DDS convoy for one lap (sim_server, agents and a logging ground
station as processes, a domain of its own) on a degraded fleet network and judges it from
the ground station's log, never from the agents' own in-range flags:

  loss30              in-process: 30 % random loss on every link, lossy_radio QoS
  bursts              in-process: every link cut 2 s in every 10 s from t = 60 s
  partition_follower  in-process: deb (k = 2) cut off for 30 s at t = 200 s: it stops, and
                      rejoins at the tail when the convoy hears it again
  partition_leader    in-process: cal (the leader) cut off for 30 s at t = 200 s: eve leads
                      the rest on, and the two convoys merge behind cal after the heal
  radio_64k           in-process: every host capped at 64 kbit/s with a 500 ms queue,
                      narrow_radio QoS. Discovery runs before the sim clock, so at warp 1
                      on the link as in the field (the default set never completes it);
                      the convoy then runs at warp 10 (the sweep measures warp 1 throughout)
  kernel_loss20       kernel: every host in a network namespace of its own behind a bridge,
                      nftables dropping 20 % of the fleet domain's UDP packets each host
                      receives (discovery and data) and none of the vehicle bus's

Floors: the convoy forms, no collision (< 1 m), and PTIC(all) at least FLOOR_SHARE of
convoy_bench's for the same mission without loss (loss30, bursts, radio_64k, kernel_loss20); after the
partition every follower is in range at once again, for 10 s, within HEAL_FLOOR_S of the heal.
Every process is stopped at the end and the test fails if any of its processes or /dev/shm
files outlive it.
"""

import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
import convoy_fleet  # noqa: E402
import network_sweep  # noqa: E402

FLOOR_SHARE = 0.8
# The floor is 30 s. The leader's partition meets it (11-12 s over DDS). A middle
# vehicle's meets it with the default set (19-30 s) but not in every run with lossy_radio, the
# set these cells use: 24-44 s (docs/network.md, "Waiting for a vehicle cut off alone"); it was
# 36-52 s before the leader waited for it and 60.5 s before the rejoin fixes, which this
# floor guards.
HEAL_FLOOR_S = {"partition_follower": 58.0, "partition_leader": 30.0}
KERNEL_LOSS_PERCENT = 20
FAILURES = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)


def judge(row, lossless):
    if row.get("error"):
        check(False, "the cell ran: " + row["error"])
        return
    print("%s: PTIC(all) %.3f  I_s %.3f  collisions %d  min separation %.2f m  chain %s"
          % (row["cell"], row["ptic_all"], row["I_s"], row["collisions"],
             row["min_separation_m"] or 0.0, " > ".join(row["chain"])), flush=True)
    check(row["formed"], "the convoy formed by auction")
    check(row["collisions"] == 0, "no collision")
    if "back_in_range_s" not in row:
        check(row["ptic_all"] >= FLOOR_SHARE * lossless,
              "PTIC(all) %.3f >= %.1f x convoy_bench's lossless %.3f"
              % (row["ptic_all"], FLOOR_SHARE, lossless))


def inprocess(name, qos_set, out, domain):
    cell = network_sweep.cells(laps=1)[name]
    row = network_sweep.run_cell(cell, qos_set, out, domain, 10.0)
    if cell["group"] == "cap" and not row.get("error"):
        print("wire %.0f B per sim s per vehicle, %d datagrams dropped by the cap"
              % (row["wire_bytes_per_sim_s_per_vehicle"] or 0, row["cap_dropped"]))
    lossless = network_sweep.bench(1, 5)["all"]["ptic"]
    judge(row, lossless)
    if cell["cut"] is not None and not row.get("error"):
        back = row.get("back_in_range_s")
        floor_s = HEAL_FLOOR_S[name]
        check(back is not None and back <= floor_s,
              "every follower in range at once again %s s after the heal (floor %.0f s)"
              % ("never" if back is None else "%.0f" % back, floor_s))


def kernel_loss20(out, domain):
    """The kernel back-end: a network namespace per host behind a bridge, nftables dropping
    20 % of what each host receives on the fleet ports, the vehicle bus untouched."""
    cell = dict(network_sweep.cells(laps=1)["loss_20"])
    row = network_sweep.run_cell(cell, "lossy_radio", out, domain, 10.0, backend="kernel")
    if row.get("error"):
        check(False, "the cell ran: " + row["error"])
        return
    counts = row.get("kernel_counts", {})
    dropped = sum(c.get("lost", (0, 0))[0] for c in counts.values())
    passed = sum(c.get("fleet_in", (0, 0))[0] for c in counts.values())
    share = 100.0 * dropped / max(1, dropped + passed)
    check(dropped > 0 and abs(share - KERNEL_LOSS_PERCENT) < 3,
          "%.1f %% of %d fleet packets dropped on arrival by the kernel"
          % (share, dropped + passed))
    bus = sum(c.get("bus_in", (0, 0))[0] for c in counts.values())
    check(bus > 0, "the vehicle bus ran untouched (%d packets, no rule on its ports)" % bus)
    same_loss = network_sweep.bench(1, 5, loss=KERNEL_LOSS_PERCENT / 100.0)["all"]["ptic"]
    print("convoy_bench with %d %% loss on its in-memory bus: PTIC(all) %.3f"
          % (KERNEL_LOSS_PERCENT, same_loss))
    judge(row, network_sweep.bench(1, 5)["all"]["ptic"])


CELLS = {
    "loss30": lambda out, d: inprocess("loss_30", "lossy_radio", out, d),
    "bursts": lambda out, d: inprocess("bursts_2s", "lossy_radio", out, d),
    "partition_follower": lambda out, d: inprocess("partition_follower", "lossy_radio", out, d),
    "partition_leader": lambda out, d: inprocess("partition_leader", "lossy_radio", out, d),
    "radio_64k": lambda out, d: inprocess("cap_64k", "narrow_radio", out, d),
    "kernel_loss20": kernel_loss20,
}
DOMAINS = {"loss30": 104, "bursts": 106, "partition_follower": 108, "radio_64k": 110,
           "partition_leader": 112, "kernel_loss20": 68}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cell", choices=sorted(CELLS))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    domain = DOMAINS[a.cell]
    shm_before = convoy_fleet.shm_files()
    start = time.time()
    CELLS[a.cell](a.out, domain)
    convoy_fleet.check_clean(check, domain, shm_before)
    print("%s: %.0f s wall, %d failure(s)" % (a.cell, time.time() - start, len(FAILURES)))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
