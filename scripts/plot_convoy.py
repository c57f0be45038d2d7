#!/usr/bin/python3
"""Plots a convoy_bench --out directory in the spirit of the paper's Fig. 7 and Fig. 8.

fig7_trajectories.png: every vehicle's track over the circuit, one panel per policy.
fig8_<policy>.png: range error per follower over time with the +-4 m band and in-range
indicators, and the all-in-range indicator underneath.
Usage: plot_convoy.py DIR
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

POLICIES = [("baseline", "a) ConvoyBaseline"), ("pd", "b) ConvoyPD"),
            ("pd_psc", "c) ConvoyPD w/ PSC")]


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fig7(out, present):
    fig, axes = plt.subplots(1, len(present), figsize=(6 * len(present), 5.5), squeeze=False)
    for ax, (policy, label) in zip(axes[0], present):
        tracks = defaultdict(lambda: ([], [], 0))
        for row in read_rows(out / f"tracks_{policy}.csv"):
            xs, ys, _ = tracks[row["vehicle"]]
            xs.append(float(row["x_m"]))
            ys.append(float(row["y_m"]))
            tracks[row["vehicle"]] = (xs, ys, int(row["k"]))
        for name, (xs, ys, k) in sorted(tracks.items(), key=lambda kv: kv[1][2]):
            role = "leader" if k == 0 else (f"k={k}" if k > 0 else "unplaced")
            ax.plot(xs, ys, linewidth=1.0, label=f"{name} ({role})")
            ax.plot(xs[0], ys[0], "o", markersize=3, color=ax.lines[-1].get_color())
        ax.set_title(label)
        ax.set_xlabel("x (m, east)")
        ax.set_ylabel("y (m, north)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(out / "fig7_trajectories.png", dpi=110)
    plt.close(fig)


def fig8(out, policy, label):
    series = defaultdict(lambda: ([], [], []))
    names = {}
    all_t, all_in = [], []
    for row in read_rows(out / f"range_error_{policy}.csv"):
        k = int(row["k"])
        t, re, inr = series[k]
        t.append(float(row["t_s"]))
        re.append(float(row["range_error_m"]))
        inr.append(int(row["in_range"]))
        names[k] = row["vehicle"]
        if k == 1:
            all_t.append(float(row["t_s"]))
            all_in.append(int(row["all_in_range"]))
    ks = sorted(series)
    if not ks:
        return
    fig, axes = plt.subplots(len(ks) + 1, 1, figsize=(10, 1.8 * (len(ks) + 1)), sharex=True)
    for ax, k in zip(axes, ks):
        t, re, inr = series[k]
        ax.axhspan(-4, 4, color="tab:green", alpha=0.15, linewidth=0)
        ax.plot(t, re, linewidth=0.8, color="tab:blue")
        ax.scatter([ti for ti, i in zip(t, inr) if i], [-9.5] * sum(inr), s=1,
                   color="tab:green")
        ax.set_ylim(-10, 20)
        ax.set_ylabel(f"k={k} {names[k]}\nr_e (m)", fontsize=8)
        ax.grid(True, linewidth=0.3)
    ax = axes[-1]
    ax.fill_between(all_t, 0, all_in, step="post", color="tab:red", alpha=0.6)
    ax.set_ylim(0, 1.2)
    ax.set_yticks([0, 1])
    ax.set_ylabel("all in\nrange", fontsize=8)
    ax.set_xlabel("time (s)")
    axes[0].set_title(f"{label}: range error along the trail (green band: +-4 m)")
    fig.tight_layout()
    fig.savefig(out / f"fig8_{policy}.png", dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print("usage: plot_convoy.py DIR", file=sys.stderr)
        return 2
    out = Path(sys.argv[1])
    present = [(p, l) for p, l in POLICIES if (out / f"tracks_{p}.csv").exists()]
    if not present:
        print(f"plot_convoy.py: no tracks_*.csv in {out}", file=sys.stderr)
        return 1
    fig7(out, present)
    for policy, label in present:
        if (out / f"range_error_{policy}.csv").exists():
            fig8(out, policy, label)
    return 0


if __name__ == "__main__":
    sys.exit(main())
