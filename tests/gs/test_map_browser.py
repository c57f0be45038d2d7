#!/usr/bin/python3
"""The browser map in headless Chromium (Selenium and ChromeDriver, Debian's packages), against
`convoy_gs serve` on a live five-vehicle DDS fleet (loopback, a domain of its own) and then on
the fleet log of that run replayed. What is checked is read from the page's DOM and compared
with the fleet log:

  - before the fleet starts the page says no fleet is heard;
  - every vehicle of the run is drawn, and the chain the page shows is the one the log's
    statuses give at the page's sim time;
  - halt pressed on the page stops every hull (below 0.1 m/s in the log within 5 sim s of the
    command) and every vehicle shows "halted"; resume is acknowledged;
  - a vehicle whose process is killed is shown silent (greyed, with the time since heard);
  - replayed, the slider moves the hulls and play runs the replay on.

Screenshots go to --out (map_live.png, map_replay.png). Without Chromium, ChromeDriver or
Selenium (scripts/install-deps --browser installs them) the test says which is missing and is
skipped (exit 77). Every process it starts is stopped at the end; it fails if any outlives it.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
import convoy_fleet  # noqa: E402

SKIP = 77
DOMAIN = 179
WARP = 10.0
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
FAILURES = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)


def browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    o = Options()
    o.binary_location = CHROMIUM
    profile = tempfile.mkdtemp(prefix="convoy_map_chromium_")
    # Headless, and nothing that reaches out of the machine.
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
              "--disable-background-networking", "--disable-component-update", "--disable-sync",
              "--disable-dev-shm-usage", "--window-size=1500,900",
              "--user-data-dir=" + profile):
        o.add_argument(a)
    d = webdriver.Chrome(service=Service(CHROMEDRIVER), options=o)
    d.set_page_load_timeout(30)
    return d, profile


def wait_for(fn, timeout_s, step_s=0.2):
    until = time.time() + timeout_s
    while True:
        v = fn()
        if v or time.time() > until:
            return v
        time.sleep(step_s)


def page(d):
    """What the page shows now: sim time, chain, hulls (name -> (x, y, silent)), table rows."""
    return d.execute_script("""
      const hulls = {};
      for (const g of document.querySelectorAll('#hull-layer g.hull')) {
        hulls[g.dataset.vehicle] = [Number(g.dataset.x), Number(g.dataset.y),
                                    g.classList.contains('silent')];
      }
      const rows = {};
      for (const tr of document.querySelectorAll('#vehicles tbody tr')) {
        rows[tr.dataset.vehicle] = {state: tr.querySelector('td.state').textContent,
                                    silent: tr.classList.contains('silent'),
                                    heard: tr.lastChild.textContent};
      }
      return {t: Number(document.getElementById('time').textContent),
              chain: document.getElementById('chain').textContent,
              notice: document.getElementById('notice').textContent,
              ptic: document.getElementById('ptic').textContent,
              hulls: hulls, rows: rows,
              result: document.getElementById('command-result').textContent,
              ready: document.body.dataset.ready === '1'};""")


def served_url(log_path, timeout_s=20):
    def find():
        try:
            m = re.search(r"convoy_gs serve: (http://\S+/)", open(log_path).read())
        except OSError:
            return None
        return m.group(1) if m else None
    return wait_for(find, timeout_s)


def log_chain_at(statuses, t_s):
    """The chain (leader, then followers by rank) from each vehicle's newest status at t_s."""
    newest = {}
    for v, recs in statuses.items():
        before = [r for r in recs if r["stamp_s"] <= t_s]
        if before:
            newest[v] = before[-1]
    members = [(r.get("rank", 0), v) for v, r in newest.items()
               if r.get("role") in ("leader", "follower")]
    return [v for _, v in sorted(members)]


def by_vehicle(records):
    out = {}
    for r in records:
        out.setdefault(r["vehicle"], []).append(r)
    for v in out:
        out[v].sort(key=lambda r: r["stamp_s"])
    return out


def open_map(d, fleet, key, *args):
    """Starts convoy_gs serve (process `key`) and loads its page; False if it never served."""
    fleet.start_gs(key, "serve", "--port", "0", *args)
    url = served_url(os.path.join(fleet.workdir, key + ".log"))
    check(url is not None, "convoy_gs serve %s prints the page's URL" % " ".join(args))
    if url is None:
        return False
    d.get(url)
    wait_for(lambda: page(d)["ready"], 20)
    return True


def live_part(d, fleet, out, log_path):
    if not open_map(d, fleet, "gs_serve", "--allow-commands", "--ack-timeout-s", "10"):
        return
    check("no fleet heard yet" in page(d)["notice"],
          "before the fleet starts the page says no fleet is heard: %r" % page(d)["notice"])

    convoy_fleet.run_convoy(fleet, log_path)
    vehicles = set(fleet.vehicles)

    def formed():
        p = page(d)
        followers = [r for v, r in p["rows"].items() if v != p["chain"].split(" > ")[0]]
        return (p if set(p["hulls"]) == vehicles and len(p["chain"].split(" > ")) == 5 and
                all(r["state"] == "convoying" for r in followers) else None)
    p = wait_for(formed, 240 / WARP * 4)
    check(p is not None, "the page shows all five convoying: %s" % (p or page(d))["chain"])
    if p is None:
        return
    check(set(p["hulls"]) == vehicles,
          "every vehicle of the run is drawn: %s" % sorted(p["hulls"]))
    shown_t, shown_chain = p["t"], p["chain"]
    d.save_screenshot(os.path.join(out, "map_live.png"))

    d.find_element("id", "halt").click()
    acked = wait_for(lambda: "acknowledged by" in page(d)["result"] and page(d)["result"], 30)
    check(bool(acked) and "NOT" not in acked, "halt from the page is acknowledged: %r" % acked)
    m = re.search(r"at t = ([\d.]+) s", acked or "")
    halt_t = float(m.group(1)) if m else None
    halted = wait_for(lambda: all(r["state"] == "halted" for r in page(d)["rows"].values()), 10)
    check(bool(halted), "every vehicle shows halted on the page")
    time.sleep(8.0 / WARP + 1.0)  # past halt + 5 sim s, and the log's flush
    d.find_element("id", "resume").click()
    resumed = wait_for(lambda: "resume" in page(d)["result"] and
                       "acknowledged by" in page(d)["result"] and page(d)["result"], 30)
    check(bool(resumed) and "NOT" not in resumed, "resume from the page is acknowledged")

    tail = p["chain"].split(" > ")[-1]
    fleet.kill("agent_" + tail)
    silent = wait_for(lambda: page(d)["rows"].get(tail, {}).get("silent") and
                      page(d)["hulls"].get(tail, [0, 0, False])[2], 20)
    row = page(d)["rows"].get(tail, {})
    check(bool(silent) and row.get("heard", "").startswith("silent"),
          "a killed vehicle (%s) is shown silent, greyed: %r" % (tail, row.get("heard")))
    d.save_screenshot(os.path.join(out, "map_live_silent.png"))
    time.sleep(1.0)
    fleet.stop()

    statuses = by_vehicle(convoy_fleet.dump_records(log_path, "status"))
    reports = by_vehicle(convoy_fleet.dump_records(log_path, "node_report"))
    logged = log_chain_at(statuses, shown_t)
    check(" > ".join(logged) == shown_chain,
          "the page's chain at t = %.1f s is the log's: %s / %s"
          % (shown_t, shown_chain, " > ".join(logged)))
    if halt_t is not None:
        slow = {v: max([r.get("speed_mps", 0.0) for r in recs
                        if halt_t + 5.0 <= r["stamp_s"] <= halt_t + 6.0] or [float("nan")])
                for v, recs in reports.items()}
        check(all(s < 0.1 for s in slow.values()),
              "halt from the page stopped every hull within 5 sim s (log): %s"
              % {v: round(s, 2) for v, s in slow.items()})


def replay_part(d, fleet, out, log_path):
    if not open_map(d, fleet, "gs_replay", "--log", log_path):
        return
    check(d.find_element("id", "replay").is_displayed(), "the replay controls are shown")

    def slide(fraction):
        d.execute_script("""const s = document.getElementById('slider');
          s.value = Math.floor(Number(s.max) * arguments[0]);
          s.dispatchEvent(new Event('input'));""", fraction)
        return page(d)
    early, late = slide(0.45), slide(0.7)
    moved = [v for v in early["hulls"] if v in late["hulls"] and
             abs(early["hulls"][v][0] - late["hulls"][v][0]) +
             abs(early["hulls"][v][1] - late["hulls"][v][1]) > 5.0]
    check(late["t"] > early["t"] and len(moved) == 5,
          "the slider moves every hull (t %.1f -> %.1f s, moved: %s)"
          % (early["t"], late["t"], sorted(moved)))
    d.save_screenshot(os.path.join(out, "map_replay.png"))
    slide(0.3)
    before = page(d)["t"]
    d.find_element("id", "play").click()
    played = wait_for(lambda: page(d)["t"] > before + 5.0, 10)
    check(bool(played), "play runs the replay on (t %.1f -> %.1f s)" % (before, page(d)["t"]))
    d.find_element("id", "play").click()
    fleet.stop()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    missing = [what for what, ok in (
        ("chromium (%s)" % CHROMIUM, os.access(CHROMIUM, os.X_OK)),
        ("chromium-driver (%s)" % CHROMEDRIVER, os.access(CHROMEDRIVER, os.X_OK)),
        ("python3-selenium", _has_selenium())) if not ok]
    if missing:
        print("SKIP: the browser test needs %s (scripts/install-deps --browser installs them)"
              % ", ".join(missing))
        return SKIP
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    fleet = convoy_fleet.Fleet(os.path.join(a.out, "processes"), DOMAIN, warp=WARP)
    log_path = os.path.join(a.out, "fleet.log")
    d, profile = browser()
    try:
        live_part(d, fleet, a.out, log_path)
        if os.path.exists(log_path):
            replay_part(d, fleet, a.out, log_path)
    finally:
        d.quit()
        fleet.stop()
        shutil.rmtree(profile, ignore_errors=True)
    convoy_fleet.check_clean(check, DOMAIN, fleet.shm_before)
    leftover = subprocess.run(["pgrep", "-f", "convoy_map_chromium_"], capture_output=True,
                              text=True).stdout.split()
    check(not leftover, "no browser process outlives the test")
    print("%d failure(s)" % len(FAILURES))
    return 1 if FAILURES else 0


def _has_selenium():
    try:
        import selenium  # noqa: F401
        return True
    except ImportError:
        return False


if __name__ == "__main__":
    sys.exit(main())
