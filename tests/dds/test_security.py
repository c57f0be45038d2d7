#!/usr/bin/python3
"""DDS-Security attack tests: a secured five-vehicle convoy (scripts/make-keystore, --secure)
on domains of its own, one lap at warp 20, attacked while it runs.

  start-up   an expired certificate, one signed by another CA, an enclave that is not in the
             keystore and a participant profile whose datagrams cannot carry the handshake
             are each refused at start-up with one line naming the file or profile and the
             reason, exit non-zero.
  outsider   a participant without a certificate hears no sim clock, cannot halt the fleet,
             and its malformed samples reach nobody (no receiver even counts them).
  permission a certificate without permission for ground commands (a vehicle's) cannot create
             the halt writer; a vehicle cannot write another hull's navigation; an observer
             certificate reads the fleet.
  forgery    a vehicle's certificate publishing points, reports, errors, bids and a waypoint
             task in another vehicle's name: every receiver drops and counts them as forged.
  replay     the fleet's datagrams recorded on the wire (loopback) from its start (discovery,
             handshakes, the task, the auction, data; up to 20 000) and sent twice again from
             outside mid-run stop no process and change nothing the floors see.
  floors     the secured convoy forms, has no collision, its PTIC(all) is within
             PTIC_TOLERANCE of convoy_bench, and no ground command reached the log.

Every process is stopped at the end and the test fails if any of its processes or /dev/shm
files outlive it.
"""

import argparse
import os
import shutil
import socket
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
import convoy_fleet  # noqa: E402
import rtps_wire  # noqa: E402
from test_convoy_dds import WARP, FAILURES, check, check_floors, wait_sim  # noqa: E402

MAKE_KEYSTORE = os.path.join(convoy_fleet.ROOT, "scripts", "make-keystore")


def run(argv, timeout=60):
    r = subprocess.run(argv, capture_output=True, text=True, timeout=timeout, cwd=convoy_fleet.ROOT)
    return r.returncode, r.stdout, r.stderr


def run_all(argvs, timeout=60):
    """Runs the commands at once (the convoy's lap is short); returns (code, out, err) each."""
    procs = [subprocess.Popen(a, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              cwd=convoy_fleet.ROOT) for a in argvs]
    results = []
    for p in procs:
        try:
            out, err = p.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            p.kill()
            out, err = p.communicate()
        results.append((p.returncode, out, err))
    return results


def one_line(result, want, what):
    code, _, err = result
    lines = [ln for ln in err.splitlines() if ln.strip()]
    check(code != 0 and len(lines) == 1 and want in lines[0],
          "%s: refused with one line (exit %d): %s" % (what, code, " | ".join(lines)[:300]))


def one_line_error(argv, want, what):
    one_line(run(argv), want, what)


def make_keystores(out):
    ks = os.path.join(out, "keystore")
    foreign = os.path.join(out, "foreign_keystore")
    for d in (ks, foreign):
        shutil.rmtree(d, ignore_errors=True)
    convoy_fleet.make_keystore(ks, extra=["observer:observer", "rogue:ground_station"])
    # Identities made now get this window: only the new enclave "expired".
    subprocess.run([MAKE_KEYSTORE, "--valid-from", "20200101000000Z", "--valid-until",
                    "20200102000000Z", "--enclave", "expired:ground_station", ks],
                   check=True, stdout=subprocess.DEVNULL)
    # "rogue": a certificate and key from another CA, beside this keystore's CAs.
    subprocess.run([MAKE_KEYSTORE, "--agents", "0", "--enclave", "rogue:ground_station", foreign],
                   check=True, stdout=subprocess.DEVNULL)
    for f in ("cert.pem", "key.pem"):
        shutil.copy(os.path.join(foreign, "enclaves", "rogue", f),
                    os.path.join(ks, "enclaves", "rogue", f))
    mode = os.stat(os.path.join(ks, "enclaves", "abe", "key.pem")).st_mode & 0o777
    check(mode == 0o600, "private keys are 0600 (abe's: %o)" % mode)
    return ks


def start_up(ks, domain):
    gs = [os.path.join(convoy_fleet.BIN, "convoy_gs"), "--domain", str(domain), "--secure", ks]
    one_line_error(gs + ["--identity", "expired", "status", "--once"],
                   "certificate expired on", "an expired certificate")
    one_line_error(gs + ["--identity", "rogue", "status", "--once"],
                   "not signed by the identity CA", "a certificate of another CA")
    one_line_error(gs + ["--participant-profile", "convoy_participant_udp", "status", "--once"],
                   "the DDS-Security handshake needs about",
                   "a profile whose datagrams cannot carry the handshake")
    one_line_error([os.path.join(convoy_fleet.BIN, "convoy_agent"), "--name", "abe", "--domain",
                    str(domain), "--secure", ks, "--identity", "nobody"],
                   "no enclave 'nobody'", "an enclave the keystore lacks")


def attacks(fleet, ks, domain):
    """Every attack at once, while the lap runs."""
    bin_ = convoy_fleet.BIN
    plain_gs = [os.path.join(bin_, "convoy_gs"), "--domain", str(domain)]
    secure_gs = plain_gs + ["--secure", ks]
    forge, observer, halt_writer, nav_writer, plain_status, plain_halt, plain_inject = run_all([
        [os.path.join(bin_, "inject_faults"), "--domain", str(domain), "--secure", ks,
         "--identity", "ben", "--forge-as", "abe", "--recipient", "cal", "--rounds", "3",
         "--wait-readers", str(len(fleet.vehicles) + 1)],
        secure_gs + ["--identity", "observer", "status", "--once"],
        secure_gs + ["--identity", "abe", "halt"],
        [os.path.join(bin_, "inject_faults"), "--domain", str(domain), "--secure", ks,
         "--identity", "ben", "--vehicle", "abe", "--rounds", "1"],
        plain_gs + ["status", "--once"],
        plain_gs + ["halt"],
        [os.path.join(bin_, "inject_faults"), "--domain", str(domain), "--vehicle", "abe",
         "--recipient", "deb", "--rounds", "3"]])
    check(forge[0] == 0, "ben's certificate published in abe's name: " +
          (forge[1] + forge[2]).strip()[-200:])
    check(observer[0] == 0 and "sim t = " in observer[1],
          "an observer certificate reads the fleet's status (exit %d)" % observer[0])
    one_line(halt_writer, "not permitted to write convoy/ground_command",
             "a vehicle certificate creating a halt writer")
    one_line(nav_writer, "not permitted to write vehicle/abe/navigation",
             "ben's certificate writing abe's navigation")
    err = plain_status[2].strip().splitlines()
    check(plain_status[0] != 0 and "no sim clock" in plain_status[2],
          "without a certificate the fleet is not discovered (status: exit %d, %s)"
          % (plain_status[0], err[-1] if err else "-"))
    check(plain_halt[0] != 0, "without a certificate a halt goes nowhere (exit %d)" % plain_halt[0])
    check(plain_inject[0] == 0, "an outsider injected malformed samples: " + plain_inject[1].strip())


def replay(packets, times=2):
    """Sends the recorded datagrams again, from a socket of no participant; returns how many
    went out."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton("127.0.0.1"))
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
    sent = 0
    for _ in range(times):
        for _, dst, port, payload in packets:
            try:
                sock.sendto(payload, (dst, port))
                sent += 1
            except OSError:
                pass
            if sent % 200 == 0:
                time.sleep(0.01)  # a burst the receive buffers take
    sock.close()
    return sent


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--domain", type=int, default=70)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    shm_before = convoy_fleet.shm_files()
    start = time.time()

    ks = make_keystores(a.out)
    start_up(ks, a.domain)

    # The default profile runs every process over UDP on loopback: an eavesdropper on lo
    # records all of it. (With convoy_participant_udp_secure, datagrams of at most 8 kB, two of
    # the five vehicles never authenticated each other in two runs of two: SECURITY.md.)
    fleet = convoy_fleet.Fleet(os.path.join(a.out, "processes"), a.domain, warp=WARP, secure=ks)
    log_path = os.path.join(a.out, "fleet.log")
    try:
        recorder = rtps_wire.Recorder((a.domain, a.domain + 1))
    except PermissionError:  # a raw socket on lo needs root (CI and scripts/test run as root)
        print("SKIP replay: recording the loopback traffic needs root", flush=True)
        recorder = None
    if recorder:
        recorder.start()
    replayed = 0
    try:
        print(convoy_fleet.run_convoy(fleet, log_path, laps=1), flush=True)
        wait_sim(fleet, 60.0)
        if recorder:
            recorder.stop()  # discovery, the handshakes and a minute of what follows
        attacks(fleet, ks, a.domain)
        if recorder:
            replayed = replay(recorder.packets)
            print("replayed %d recorded datagrams" % replayed, flush=True)
        wait_sim(fleet, 150.0)
        alive_after_replay, gone = fleet.running()
        fleet.wait("gs_log", timeout=600 / WARP * 20)
    finally:
        if recorder and recorder.is_alive():
            recorder.stop()
        fleet.stop()
    ports = {p for _, _, p, _ in recorder.packets} if recorder else {7410}
    check(not recorder or len(recorder.packets) >= 1000 and any((p - 7400) % 250 >= 10 for p in ports),
          "an eavesdropper recorded %d datagrams (%d bytes) to %d ports: discovery, handshakes, "
          "data" % (len(recorder.packets), sum(len(d) for _, _, _, d in recorder.packets),
                    len(ports)))
    stopped = {k: c for k, c in gone.items() if k != "gs_log" or c != 0}  # the lap may be over
    check(not stopped, "the replay of %d datagrams stopped no process (exited: %s)"
          % (replayed, stopped))

    check_floors(log_path, "secured run")
    commands = convoy_fleet.dump_records(log_path, "ground_command")
    check(not commands, "no ground command reached the fleet (%d logged)" % len(commands))
    stats = fleet.stats()
    for v in fleet.vehicles:
        s = stats.get("agent_" + v, {})
        check(s.get("rejected", -1) == 0 and s.get("rejected_nav", -1) == 0,
              "%s received none of the outsider's malformed samples (rejected %d, nav %d)"
              % (v, s.get("rejected", -1), s.get("rejected_nav", -1)))
        check(s.get("forged", 0) >= 5, "%s dropped and counted %d forged samples"
              % (v, s.get("forged", 0)))
    check(stats.get("gs_log", {}).get("forged", 0) >= 5,
          "the ground station dropped and counted %d forged samples"
          % stats.get("gs_log", {}).get("forged", 0))

    convoy_fleet.check_clean(check, a.domain, shm_before)
    print("security: %.0f s wall, %d failure(s)" % (time.time() - start, len(FAILURES)))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
