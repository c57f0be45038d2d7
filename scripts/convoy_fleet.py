"""Starts and stops the distributed convoy's processes on this machine (sim_server, one
convoy_agent per vehicle, convoy_gs) for scripts/demo, scripts/bench_dds and the DDS tests.

Every process runs in its own process group; stop() sends SIGINT, waits, then SIGKILLs what is
left, and removes the shared-memory segments that killed processes leave behind (fastdds shm
clean). Each fleet uses its own DDS domain (fleet = domain, vehicle bus = domain + 1).
"""

import os
import pty
import re
import select
import signal
import subprocess
import sys
import time

# ROOT holds missions/, qos/ and scripts/: the source tree, or PREFIX/share/convoy-dds of an
# installed tree (cmake --install), whose binaries are in PREFIX/bin.
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INSTALLED = os.path.basename(ROOT) == "convoy-dds" and os.path.isfile(
    os.path.join(ROOT, "..", "..", "bin", "convoy_gs"))
# The binaries of the build being tested (ctest sets CONVOY_BIN for build-asan/).
BIN = os.environ.get("CONVOY_BIN", os.path.normpath(os.path.join(ROOT, "..", "..", "bin"))
                     if INSTALLED else os.path.join(ROOT, "build", "bin"))
# Where results go by default: out/ of the source tree, or of the caller's directory for an
# installed tree (never inside the installed share/).
OUT_ROOT = os.path.join(os.getcwd() if INSTALLED else ROOT, "out")
DEFAULT_MISSION = os.path.join(ROOT, "missions", "stress_circuit.pbtxt")
STATS = re.compile(r"stats (.*)$")


def shm_files():
    try:
        return {f for f in os.listdir("/dev/shm") if f.startswith(("fastrtps_", "fast_datasharing", "sem.fastrtps_"))}
    except FileNotFoundError:
        return set()


def shm_in_use():
    """Names of /dev/shm files some live process has open or mapped."""
    used = set()
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open("/proc/%s/maps" % pid) as f:
                for line in f:
                    i = line.find("/dev/shm/")
                    if i >= 0:
                        used.add(line[i + 9:].split()[0])
            for fd in os.listdir("/proc/%s/fd" % pid):
                target = os.readlink("/proc/%s/fd/%s" % (pid, fd))
                if target.startswith("/dev/shm/"):
                    used.add(target[9:])
        except OSError:
            continue
    return used


def shm_clean(keep=frozenset()):
    """Removes Fast DDS segments no live process holds (what a SIGKILLed participant leaves;
    `fastdds shm clean` misses port and data-sharing files), except those in `keep`."""
    used = shm_in_use()
    for name in shm_files() - used - set(keep):
        try:
            os.unlink(os.path.join("/dev/shm", name))
        except OSError:
            pass


def leftovers(domain, shm_before):
    """What a test on `domain` left behind: its processes still running, and the /dev/shm
    files created since `shm_before` (shm_files() at its start) that no live process holds."""
    procs = subprocess.run(["pgrep", "-f", "--", "--domain %d( |$)" % domain],
                           capture_output=True, text=True).stdout.split()
    return procs, shm_files() - set(shm_before) - shm_in_use()


def check_clean(check, domain, shm_before):
    """Reports leftovers() through a test's check(ok, what)."""
    procs, shm = leftovers(domain, shm_before)
    check(not procs, "no process outlives the test")
    check(not shm, "no /dev/shm file left behind" + (": " + ", ".join(sorted(shm)) if shm else ""))


def print_collisions(report):
    """Prints a run report's collision events (who, when, how close) for a failing check."""
    for e in report.get("collision_events", []):
        print("collision: %s and %s at t = %.1f-%.1f s, %.2f m apart at closest"
              % (e["a"], e["b"], e["start_s"], e["end_s"], e["min_separation_m"] or 0.0))


class Fleet:
    def __init__(self, workdir, domain, mission=DEFAULT_MISSION, warp=10.0, agents=None,
                 vehicles=None, qos=None, qos_set=None, participant_profile=None, policy=None,
                 wrapper=None, network_scenario=None, secure=None):
        self.workdir = workdir
        os.makedirs(workdir, exist_ok=True)
        self.domain = domain
        self.mission = mission
        self.warp = warp
        self.agents = agents
        self.policy = policy
        self.vehicles = vehicles or ["abe", "ben", "cal", "deb", "eve"]
        self.common = ["--domain", str(domain)]
        if qos:
            self.common += ["--qos", qos]
        if qos_set:
            self.common += ["--qos-set", qos_set]
        if participant_profile:
            self.common += ["--participant-profile", participant_profile]
        if network_scenario:  # in-process degradation of every process's fleet participant
            self.common += ["--network-scenario", network_scenario]
        if secure:  # DDS-Security from this keystore (scripts/make-keystore)
            self.common += ["--secure", secure]
        # A command prefix for every process (["ip", "netns", "exec", NAME]), or a function of
        # the process key ("sim_server", "agent_abe", "gs_log", "gs" for one-shot commands)
        # giving each its own (a network namespace per host).
        self.wrapper = wrapper if callable(wrapper) else list(wrapper or [])
        self.procs = {}
        self.shm_before = shm_files()  # other runs' segments: never touched

    # ---- processes ----
    def _start(self, key, argv, stdout=None):
        log = open(os.path.join(self.workdir, key + ".log"), "w")
        p = subprocess.Popen(self.wrapper_for(key) + argv, stdout=stdout or log, stderr=log,
                             cwd=ROOT, start_new_session=True)
        self.procs[key] = (p, log)
        return p

    def wrapper_for(self, key):
        return list(self.wrapper(key)) if callable(self.wrapper) else self.wrapper

    def mission_args(self):
        a = ["--mission", self.mission]
        if self.agents:
            a += ["--agents", str(self.agents)]
        return a

    def start_sim(self, duration_s=None, extra=(), key="sim_server"):
        """Starts a sim server (`key` names its log: a restarted one gets its own)."""
        argv = [os.path.join(BIN, "sim_server"), "--warp", str(self.warp), "--quiet"]
        if duration_s:
            argv += ["--duration-s", str(duration_s)]
        return self._start(key, argv + list(extra) + self.mission_args() + self.common)

    def start_agent(self, name, key=None):
        argv = [os.path.join(BIN, "convoy_agent"), "--name", name, "--verbose"]
        if self.policy:
            argv += ["--policy", self.policy]
        return self._start(key or "agent_" + name, argv + self.mission_args() + self.common)

    def gs_argv(self, *args):
        argv = [os.path.join(BIN, "convoy_gs")] + self.mission_args() + self.common
        if self.policy:
            argv += ["--policy", self.policy]
        return argv + list(args)

    def start_gs(self, key, *args, stdout=None):
        return self._start(key, self.gs_argv(*args), stdout=stdout)

    def gs(self, *args, timeout=60):
        """Runs one convoy_gs command to completion; returns (exit code, stdout)."""
        r = subprocess.run(self.wrapper_for("gs") + self.gs_argv(*args), capture_output=True,
                           text=True, timeout=timeout, cwd=ROOT)
        return r.returncode, r.stdout + r.stderr

    def sim_now(self):
        """The fleet's sim time as the ground station's status shows it; -1 if not heard."""
        code, text = self.gs("status", "--once", timeout=60)
        m = re.search(r"^sim t = ([\d.]+) s", text, re.M)
        return float(m.group(1)) if m else -1.0

    def kill(self, key, sig=signal.SIGKILL):
        p, _ = self.procs[key]
        if p.poll() is None:
            os.killpg(p.pid, sig)
        p.wait(timeout=20)

    def running(self):
        """Keys of the processes still running; the others with their exit codes."""
        alive = [k for k, (p, _) in self.procs.items() if p.poll() is None]
        gone = {k: p.returncode for k, (p, _) in self.procs.items() if p.returncode is not None}
        return alive, gone

    def wait(self, key, timeout):
        p, _ = self.procs[key]
        return p.wait(timeout=timeout)

    def stop(self):
        """SIGINT to everything still running, then SIGKILL after 10 s; cleans SHM."""
        for p, _ in self.procs.values():
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGINT)
                except ProcessLookupError:
                    pass
        deadline = time.time() + 10
        for p, _ in self.procs.values():
            try:
                p.wait(timeout=max(0.1, deadline - time.time()))
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        for _, log in self.procs.values():
            log.close()
        shm_clean(keep=self.shm_before)

    # ---- results ----
    def stats(self):
        """The 'stats key=value ...' line each process prints at exit, by process key."""
        out = {}
        for key in self.procs:
            try:
                text = open(os.path.join(self.workdir, key + ".log")).read()
            except OSError:
                continue
            for line in text.splitlines():
                m = STATS.search(line)
                if m:
                    out[key] = {k: float(v) for k, v in
                                (kv.split("=") for kv in m.group(1).split())}
        return out

    def log_text(self, key):
        return open(os.path.join(self.workdir, key + ".log")).read()


class Console:
    """convoy_gs console on a pseudo-terminal: send a line, read until the prompt returns. One
    long-lived ground station: its commands go out from a participant the fleet (and any other
    reader) has long discovered."""

    def __init__(self, argv, cwd=None):
        self.pid, self.fd = pty.fork()
        if self.pid == 0:
            if cwd:
                os.chdir(cwd)
            os.execv(argv[0], argv)
        self.out = ""
        self.read_until("gs> ", 60)

    def read_until(self, marker, timeout):
        end = time.time() + timeout
        start = len(self.out)
        while time.time() < end:
            r, _, _ = select.select([self.fd], [], [], 0.2)
            if r:
                try:
                    self.out += os.read(self.fd, 4096).decode(errors="replace")
                except OSError:
                    break
                if marker in self.out[start:]:
                    return self.out[start:]
        return self.out[start:]

    def run(self, line, timeout=60):
        os.write(self.fd, (line + "\n").encode())
        return self.read_until("gs> ", timeout)

    def close(self):
        try:
            os.write(self.fd, b"quit\n")
        except OSError:
            pass
        for _ in range(50):
            pid, _ = os.waitpid(self.pid, os.WNOHANG)
            if pid:
                return
            time.sleep(0.1)
        os.kill(self.pid, 9)
        os.waitpid(self.pid, 0)


def run_convoy(fleet, log_path, laps=None, start_vehicles=None, hold_s=1.0, task_at_s=1.0,
               sim_extra=()):
    """Starts the sim server, the agents and a logging ground station, posts the waypoint task
    once every started vehicle hears all the others (and not before sim second task_at_s), and
    returns once the task is taken (the logger runs on until the route is complete)."""
    # Agents and the logger first: they wait for the sim clock, so the run starts at t = 0
    # with everyone listening, as convoy_bench does.
    started = start_vehicles if start_vehicles is not None else fleet.vehicles
    for v in started:
        fleet.start_agent(v)
    fleet.start_gs("gs_log", "log", "--out", log_path, "--until-complete")
    time.sleep(hold_s)
    fleet.start_sim(extra=sim_extra)
    # Sim second 1 is the mission's, as convoy_bench; the wait for discovery may make it later.
    args = ["task", "waypoint", "--at-s", str(task_at_s), "--wait-vehicles", str(len(started))]
    if laps:
        args += ["--laps", str(laps)]
    code, text = fleet.gs(*args)
    if code != 0:
        raise RuntimeError("task waypoint failed: " + text.strip())
    return text.strip()


def domain_peers(domain, secure=None, wait_s=1.5):
    """The fleet participants heard on `domain` (convoy_gs peers): agent_*, sim_server_clock."""
    argv = [os.path.join(BIN, "convoy_gs"), "--domain", str(domain)]
    if secure:
        argv += ["--secure", secure]
    r = subprocess.run(argv + ["peers", "--wait-s", str(wait_s)], capture_output=True, text=True,
                       timeout=60, cwd=ROOT)
    return [n for n in r.stdout.split() if n.startswith("agent_") or n == "sim_server_clock"]


def make_keystore(keystore, mission=DEFAULT_MISSION, agents=None, extra=()):
    """Makes or completes the keystore for the fleet (scripts/make-keystore); returns it."""
    argv = [os.path.join(ROOT, "scripts", "make-keystore"), "--mission", mission]
    if agents:
        argv += ["--agents", str(agents)]
    for e in extra:
        argv += ["--enclave", e]
    subprocess.run(argv + [keystore], check=True, stdout=subprocess.DEVNULL)
    return keystore


def report_json(log_path):
    import json
    r = subprocess.run([os.path.join(BIN, "convoy_gs"), "report", log_path, "--json"],
                       capture_output=True, text=True, cwd=ROOT, timeout=120)
    if not r.stdout.strip():
        raise RuntimeError("report failed: " + r.stderr.strip())
    return json.loads(r.stdout)["runs"][0]


def dump_records(log_path, kind):
    """Records of one kind ('status', 'node_report', ...) from a fleet log, as dicts of the
    scalar fields (parsed from convoy_gs dump)."""
    r = subprocess.run([os.path.join(BIN, "convoy_gs"), "dump", log_path], capture_output=True,
                       text=True, cwd=ROOT, timeout=120)
    out = []
    pat = re.compile(r"(\w+): (\"[^\"]*\"|[-\w.+]+)")
    for line in r.stdout.splitlines():
        m = re.match(r"([\d.]+) received_sim_s: \S+ (\w+) \{(.*)\}$", line)
        if not m or m.group(2) != kind:
            continue
        rec = {"received_sim_s": float(m.group(1))}
        for k, v in pat.findall(m.group(3)):
            if v.startswith('"'):
                rec[k] = v.strip('"')
            elif re.fullmatch(r"(ROLE|ACTIVITY|COMMAND|POLICY)_[A-Z_]+", v):
                rec[k] = v.split("_", 1)[1].lower()  # typed enums: ROLE_LEADER -> leader
            elif v in ("true", "false"):
                rec[k] = v == "true"
            else:
                try:
                    rec[k] = float(v)
                except ValueError:
                    rec[k] = v
        out.append(rec)
    return out


if __name__ == "__main__":
    print("library module; see scripts/demo", file=sys.stderr)
    sys.exit(2)
