"""The kernel back-end of the network scenarios (root): every host in a network namespace of its
own, wired by a veth pair to one bridge in another namespace, with the scenario's cuts and
random losses as nftables rules and its caps as htb classes, switched on the sim clock.

  net = KernelNetwork(hosts, domain, warp)           namespaces, bridge, addresses
  fleet = convoy_fleet.Fleet(..., wrapper=net.wrapper, participant_profile="convoy_participant_udp",
                             network_scenario=net.process_scenario(scenario_file, workdir))
  net.follow(scenario_file, clock_argv)              a thread applying each phase on time
  ...
  net.counters(); net.close()

What the kernel cannot do here (no netem: delay, jitter, duplication; bursty loss needs state
per packet) stays with the in-process decorator: process_scenario() writes the same phases
with only those parts for the processes' --network-scenario, so the two back-ends share one
file and never apply the same condition twice.

Rules act on the fleet domain's UDP ports only (7400 + 250 * domain ... + 249): the vehicle
bus crosses the same bridge untouched. Losses and cuts are applied where packets arrive (nft
input, matching the sender's address), as the decorator does, so multicast discovery is cut
too; caps where they leave (htb on the host's veth, fleet packets classified by nft). The sim
server's address is never in a rule. Rates are scaled by the warp (a scenario's rates are per
sim second).
"""

import json
import os
import subprocess
import threading
import time

import convoy_fleet

SUBNET = "10.77.%d.%d"
MIN_BURST_BYTES = 3000


def run(argv, check=True, text_in=None):
    r = subprocess.run(argv, input=text_in, capture_output=True, text=True)
    if check and r.returncode != 0:
        raise RuntimeError("%s: %s" % (" ".join(argv), (r.stderr or r.stdout).strip()))
    return r.stdout


def load_scenario(path):
    """The scenario resolved by the project's own loader (file:line errors)."""
    r = subprocess.run([os.path.join(convoy_fleet.BIN, "network_scenario"), path],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise ValueError(r.stderr.strip())
    return json.loads(r.stdout)


def phase_active(p, t_s):
    if t_s < p["at_s"]:
        return False
    if p["every_s"] <= 0:
        return p["for_s"] <= 0 or t_s < p["at_s"] + p["for_s"]
    k = int((t_s - p["at_s"]) // p["every_s"])
    begin = p["at_s"] + k * p["every_s"]
    if p["until_s"] > 0 and begin >= p["until_s"]:
        return False
    return p["for_s"] <= 0 or t_s < begin + p["for_s"]


def boundaries(p, after_s, horizon_s):
    """Sim times in (after_s, horizon_s] where phase p switches on or off."""
    out = []
    if p["every_s"] <= 0:
        for t in (p["at_s"], p["at_s"] + p["for_s"] if p["for_s"] > 0 else None):
            if t is not None and after_s < t <= horizon_s:
                out.append(t)
        return out
    k = max(0, int((after_s - p["at_s"]) // p["every_s"]))
    while True:
        begin = p["at_s"] + k * p["every_s"]
        if begin > horizon_s or (p["until_s"] > 0 and begin >= p["until_s"]):
            break
        for t in (begin, begin + p["for_s"]):
            if after_s < t <= horizon_s:
                out.append(t)
        k += 1
    return out


def in_set(hosts, h):
    return h != "sim_server" and (not hosts or h in hosts)


def covers(rule, sender, receiver):
    if sender == receiver:
        return False
    if in_set(rule["from"], sender) and in_set(rule["to"], receiver):
        return True
    return rule["both_ways"] and in_set(rule["from"], receiver) and in_set(rule["to"], sender)


class KernelNetwork:
    def __init__(self, hosts, domain, warp, tag=None):
        self.hosts = list(hosts)
        self.domain = domain
        self.warp = warp
        self.tag = tag or "cnv%d" % os.getpid()
        self.bridge_ns = self.tag + "_br"
        self.ns = {h: "%s_%s" % (self.tag, h) for h in self.hosts}
        self.addr = {h: SUBNET % (domain % 250, i + 1) for i, h in enumerate(self.hosts)}
        self.fleet_ports = "%d-%d" % (7400 + 250 * domain, 7400 + 250 * domain + 249)
        self.bus_ports = "%d-%d" % (7400 + 250 * (domain + 1), 7400 + 250 * (domain + 1) + 249)
        self.applied = {}
        self.totals = {h: {} for h in self.hosts}  # counters of tables already replaced
        self.switches = 0
        self._stop = threading.Event()
        self._thread = None
        self._clock = None
        self.error = None
        try:
            self._build()
        except Exception:
            self.close()
            raise

    # ---- topology ----
    def _build(self):
        run(["ip", "netns", "add", self.bridge_ns])
        run(["ip", "-n", self.bridge_ns, "link", "set", "lo", "up"])
        run(["ip", "-n", self.bridge_ns, "link", "add", "br0", "type", "bridge",
             "mcast_snooping", "0"])
        run(["ip", "-n", self.bridge_ns, "link", "set", "br0", "up"])
        for i, h in enumerate(self.hosts):
            ns = self.ns[h]
            run(["ip", "netns", "add", ns])
            run(["ip", "-n", ns, "link", "set", "lo", "up"])
            port = "h%d" % i
            run(["ip", "-n", self.bridge_ns, "link", "add", port, "type", "veth", "peer", "name",
                 "eth0", "netns", ns])
            run(["ip", "-n", self.bridge_ns, "link", "set", port, "master", "br0", "up"])
            run(["ip", "-n", ns, "addr", "add", self.addr[h] + "/24", "dev", "eth0"])
            run(["ip", "-n", ns, "link", "set", "eth0", "up"])
            run(["ip", "-n", ns, "route", "add", "224.0.0.0/4", "dev", "eth0"])
            # Fleet packets leave through an htb class of their own (caps), the rest through
            # an unlimited one; nft marks them by port.
            run(["ip", "netns", "exec", ns, "tc", "qdisc", "add", "dev", "eth0", "root",
                 "handle", "1:", "htb", "default", "20"])
            run(["ip", "netns", "exec", ns, "tc", "class", "add", "dev", "eth0", "parent", "1:",
                 "classid", "1:20", "htb", "rate", "10gbit"])
            run(["ip", "netns", "exec", ns, "tc", "class", "add", "dev", "eth0", "parent", "1:",
                 "classid", "1:10", "htb", "rate", "10gbit"])
            self._apply_host(h, [], [])

    def wrapper(self, key):
        """The namespace a Fleet process runs in, by its key."""
        if key == "sim_server":
            return ["ip", "netns", "exec", self.ns["sim_server"]]
        if key.startswith("agent_"):
            return ["ip", "netns", "exec", self.ns[key[6:]]]
        return ["ip", "netns", "exec", self.ns["ground_station"]]

    def close(self):
        self._stop.set()
        if self._clock is not None and self._clock.poll() is None:
            self._clock.terminate()
            try:
                self._clock.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._clock.kill()
        if self._thread is not None:
            self._thread.join(timeout=10)
        for ns in list(self.ns.values()) + [self.bridge_ns]:
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)

    # ---- rules ----
    def _apply_host(self, h, drops, caps):
        """drops: (senders, probability or None for a cut); caps: (kbit_per_s, bucket, queue_ms)."""
        ns = self.ns[h]
        for name, (pk, by) in self._read(h).items():  # the table is replaced: keep its counts
            prev = self.totals[h].get(name, (0, 0))
            self.totals[h][name] = (prev[0] + pk, prev[1] + by)
        lines = ["table inet convoy {",
                 " chain in {", "  type filter hook input priority 0; policy accept;"]
        for senders, p in drops:
            if not senders:
                continue
            src = "ip saddr { %s }" % ", ".join(self.addr[s] for s in senders)
            if p is None:
                lines.append('  udp dport %s %s counter drop comment "cut"'
                             % (self.fleet_ports, src))
            else:
                lines.append('  udp dport %s %s numgen random mod 1000000 < %d counter drop '
                             'comment "lost"' % (self.fleet_ports, src, round(p * 1e6)))
        lines += ['  udp dport %s counter comment "fleet_in"' % self.fleet_ports,
                  '  udp dport %s counter comment "bus_in"' % self.bus_ports, " }",
                  " chain out {", "  type filter hook output priority 0; policy accept;",
                  '  udp dport %s meta priority set 1:10 counter comment "fleet_out"'
                  % self.fleet_ports, " }", "}"]
        run(["ip", "netns", "exec", ns, "nft", "-f", "-"],
            text_in="table inet convoy\ndelete table inet convoy\n" + "\n".join(lines) + "\n")
        if caps:
            kbit = min(c[0] for c in caps) * self.warp
            burst = max(MIN_BURST_BYTES, max(c[1] for c in caps))
            queue_bytes = max(burst, int(min(c[0] * 1000 / 8 * c[2] / 1000 for c in caps)))
            rate = "%dbit" % max(8, round(kbit * 1000))
        else:
            rate, burst, queue_bytes = "10gbit", MIN_BURST_BYTES, 1 << 20
        run(["ip", "netns", "exec", ns, "tc", "class", "change", "dev", "eth0", "parent", "1:",
             "classid", "1:10", "htb", "rate", rate, "ceil", rate, "burst", str(burst)])
        run(["ip", "netns", "exec", ns, "tc", "qdisc", "replace", "dev", "eth0", "parent",
             "1:10", "handle", "10:", "bfifo", "limit", str(queue_bytes)])

    def apply(self, scenario, t_s):
        """Puts every host's rules for the phases active at sim time t_s in place."""
        rules = [r for p in scenario["phases"] if phase_active(p, t_s) for r in p["links"]]
        for h in self.hosts:
            if h == "sim_server":
                continue
            drops, caps = [], []
            for r in rules:
                senders = [s for s in self.hosts if s != "sim_server" and covers(r, s, h)]
                if r["cut"]:
                    drops.append((senders, None))
                elif r["loss"]:
                    drops.append((senders, r["loss"]))
                if r["cap"] and in_set(r["from"], h):
                    c = r["cap"]
                    share = max(1, len(r["from"])) if c["shared"] else 1
                    caps.append((c["kbit_per_s"] / share, c["bucket_bytes"], c["queue_ms"]))
            key = json.dumps([drops, caps])
            if self.applied.get(h) != key:
                self._apply_host(h, drops, caps)
                self.applied[h] = key
        self.switches += 1

    # ---- the schedule ----
    def follow(self, scenario_path, clock_argv):
        """Applies the phases at t = 0 now, then on the sim clock printed by clock_argv
        (convoy_gs clock, run in the ground station's namespace) until close()."""
        scenario = load_scenario(scenario_path)
        self.apply(scenario, 0.0)
        self._clock = subprocess.Popen(self.wrapper("gs") + clock_argv, stdout=subprocess.PIPE,
                                       stderr=subprocess.DEVNULL, text=True,
                                       start_new_session=True)
        state = {"sim": None, "warp": self.warp, "wall": 0.0}

        def read_clock():
            for line in self._clock.stdout:
                parts = line.split()
                if len(parts) == 2:
                    state.update(sim=float(parts[0]), warp=float(parts[1]), wall=time.time())

        threading.Thread(target=read_clock, daemon=True).start()

        def loop():
            last = 0.0
            try:
                while not self._stop.is_set():
                    if state["sim"] is None:
                        time.sleep(0.05)
                        continue
                    now = state["sim"] + (time.time() - state["wall"]) * state["warp"]
                    nxt = min((b for p in scenario["phases"] for b in boundaries(p, last, now + 60)),
                              default=None)
                    if nxt is not None and nxt <= now:
                        self.apply(scenario, nxt + 1e-6)
                        last = nxt
                        continue
                    wait = 0.2 if nxt is None else min(0.2, (nxt - now) / state["warp"])
                    self._stop.wait(max(0.001, wait))
            except Exception as e:  # reported by the caller
                self.error = str(e)

        self._thread = threading.Thread(target=loop, daemon=True)
        self._thread.start()

    def process_scenario(self, scenario_path, workdir):
        """The scenario's in-process part (delay, jitter, duplication, bursty loss) as a file for
        the processes' --network-scenario, or None if there is none."""
        s = load_scenario(scenario_path)
        out = ['name: "%s (in-process part)"' % s["name"], 'description: "kernel back-end"',
               "seed: %d" % s["seed"]]
        any_rule = False
        for p in s["phases"]:
            links = []
            for r in p["links"]:
                parts = []
                if r["delay_ms"]:
                    parts.append("delay_ms: %r jitter_ms: %r" % (r["delay_ms"], r["jitter_ms"]))
                    if r["reorder"]:
                        parts.append("reorder: true")
                if r["duplicate"]:
                    parts.append("duplicate: %r" % r["duplicate"])
                if r["bursty_loss"]:
                    b = r["bursty_loss"]
                    parts.append("bursty_loss { p_good_to_bad: %r p_bad_to_good: %r loss_good: %r "
                                 "loss_bad: %r }" % (b["p_good_to_bad"], b["p_bad_to_good"],
                                                    b["loss_good"], b["loss_bad"]))
                if not parts:
                    continue
                hosts = " ".join('from: "%s"' % h for h in r["from"]) + " " + \
                    " ".join('to: "%s"' % h for h in r["to"])
                if r["both_ways"]:
                    hosts += " both_ways: true"
                links.append("  link { %s %s }" % (hosts, " ".join(parts)))
            if links:
                any_rule = True
                out.append("phase { at_s: %r for_s: %r every_s: %r until_s: %r\n%s\n}"
                           % (p["at_s"], p["for_s"], p["every_s"], p["until_s"],
                              "\n".join(links)))
        if not any_rule:
            return None
        path = os.path.join(workdir, "in_process.pbtxt")
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")
        return path

    def _read(self, h):
        text = run(["ip", "netns", "exec", self.ns[h], "nft", "list", "table", "inet", "convoy"],
                   check=False)
        c = {}
        for line in text.splitlines():
            if "comment" in line and "packets" in line:
                name = line.split('comment "')[1].split('"')[0]
                words = line.split()
                pk = int(words[words.index("packets") + 1])
                by = int(words[words.index("bytes") + 1])
                prev = c.get(name, (0, 0))
                c[name] = (prev[0] + pk, prev[1] + by)
        return c

    def counters(self):
        """Per host, (packets, bytes) by rule: "fleet_in", "fleet_out" (IP bytes of the fleet
        domain received and sent), "cut" and "lost" (dropped on arrival), "bus_in" (the vehicle
        bus, never dropped)."""
        out = {}
        for h in self.hosts:
            c = dict(self.totals[h])
            for name, (pk, by) in self._read(h).items():
                prev = c.get(name, (0, 0))
                c[name] = (prev[0] + pk, prev[1] + by)
            out[h] = c
        return out
