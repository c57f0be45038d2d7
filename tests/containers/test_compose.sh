#!/usr/bin/env bash
# The docker-compose five-agent run, on podman + podman-compose (no Docker engine here):
# builds the image offline from a local debian:bookworm-slim (made with debootstrap when
# missing, and kept for the next run), runs docker/docker-compose.yml unchanged, and asserts
# from the ground station's report: the convoy formed, all five vehicles reported, PTIC(all)
# within 0.10 of convoy_bench on the same mission, no collision; then the same secured with
# DDS-Security (docker-compose.secure.yml). Removes the containers, network, keystore and
# images it made.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
export CONTAINERS_CONF="$root/docker/containers.conf"
compose_file="$root/docker/docker-compose.yml"
project="convoytest"
out="$root/out/compose_test"
started=$(date +%s)

need=()
for tool in podman podman-compose runc debootstrap; do
  command -v "$tool" >/dev/null || need+=("$tool")
done
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "test_compose: missing ${need[*]}; run as root or install them" >&2
    exit 1
  fi
  echo "test_compose: installing podman podman-compose runc debootstrap" >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    podman podman-compose runc debootstrap >/dev/null
fi

if ! podman image exists debian:bookworm-slim; then
  echo "test_compose: making the debian:bookworm-slim base with debootstrap" >&2
  rootfs="$(mktemp -d)"
  debootstrap --variant=minbase bookworm "$rootfs" http://deb.debian.org/debian >/dev/null
  tar -C "$rootfs" -c . | podman import - debian:bookworm-slim >/dev/null
  rm -rf "$rootfs"
fi

cleanup() {
  podman-compose -p "$project" -f "$compose_file" down >/dev/null 2>&1 || true
  podman network rm -f "${project}_fleet" >/dev/null 2>&1 || true  # podman-compose 1.0 keeps it
  podman rmi -f localhost/convoy-dds:latest >/dev/null 2>&1 || true
  rm -rf "$root/out/compose-keystore"
  podman image prune -f >/dev/null 2>&1 || true  # the build stage's dangling layers
}
trap cleanup EXIT

rm -rf "$out" "$root/out/compose-keystore"
mkdir -p "$out"
echo "test_compose: building the image" >&2
# podman-compose 1.0 exits 0 when a build step fails: check that the image is there.
if ! podman-compose -p "$project" -f "$compose_file" build >"$out/build.log" 2>&1 ||
   ! podman image exists localhost/convoy-dds:latest; then
  tail -30 "$out/build.log" >&2
  echo "test_compose: image build failed" >&2
  exit 1
fi
built=$(date +%s)
echo "test_compose: image built in $((built - started)) s" >&2

# The same mission in one process, for the PTIC(all) the compose runs are held to.
bench_ptic=$("$root/build/bin/convoy_bench" --policy pd_psc --json |
  /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["runs"][0]["all"]["ptic"])')
echo "test_compose: convoy_bench PTIC(all) $bench_ptic" >&2

# run_compose NAME COMPOSE_FILE...: runs the convoy, keeps every container's log in out/NAME/,
# asserts from the ground station's report, and takes the containers down.
failed=0
run_compose() {
  local name="$1"; shift
  local files=()
  for f in "$@"; do files+=(-f "$f"); done
  local dir="$root/out/compose"
  local t0; t0=$(date +%s)
  rm -rf "$dir"
  mkdir -p "$dir"
  podman-compose -p "$project" "${files[@]}" up -d >"$out/up_$name.log" 2>&1 ||
    { cat "$out/up_$name.log" >&2; failed=1; return 1; }
  local gs="${project}_ground_station_1" code
  code=$(timeout 900 podman wait "$gs") || { echo "test_compose: $name: the run did not end" >&2; code=timeout; }
  mkdir -p "$out/$name"
  for c in $(podman ps -a --filter "label=io.podman.compose.project=$project" --format '{{.Names}}'); do
    podman logs "$c" >"$out/$name/$c.log" 2>&1 || true
  done
  podman-compose -p "$project" "${files[@]}" down >/dev/null 2>&1 || true
  podman network rm -f "${project}_fleet" >/dev/null 2>&1 || true
  cp "$dir"/report.json "$out/$name/" 2>/dev/null || true
  echo "test_compose: $name: run took $(( $(date +%s) - t0 )) s; ground station exit status $code" >&2
  /usr/bin/python3 - "$out/$name/report.json" "$code" "$bench_ptic" "$name" <<'PY' || failed=1
import json, sys
TOLERANCE = 0.10  # |PTIC(all) in containers - convoy_bench's|, two laps over UDP at warp 10
fails = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + sys.argv[4] + ": " + what)
    if not ok:
        fails.append(what)
try:
    r = json.load(open(sys.argv[1]))["runs"][0]
except (OSError, ValueError, KeyError, IndexError) as e:
    check(False, "a report from the ground station (%s)" % e)
    sys.exit(1)
bench = float(sys.argv[3])
check(sys.argv[2] == "0", "ground station exit status 0 (convoy formed)")
check(r["convoy_formed"], "the convoy formed by auction: " + " > ".join(r["chain"]))
check(sorted(r["chain"]) == ["abe", "ben", "cal", "deb", "eve"], "all five vehicles reported")
check(abs(r["all"]["ptic"] - bench) <= TOLERANCE,
      "PTIC(all) %.3f within %.2f of convoy_bench's %.3f" % (r["all"]["ptic"], TOLERANCE, bench))
check(r["collisions"] == 0, "no collision (min separation %.2f m)" % r["min_separation_m"])
print("%s: PTIC(all) %.3f, I_s %.3f, I_t %.3f" % (sys.argv[4], r["all"]["ptic"], r["all"]["I_s"],
                                                r["all"]["I_t"]))
sys.exit(1 if fails else 0)
PY
}

run_compose plain "$compose_file"
# The secured variant: docker-compose.secure.yml over the plain file, with a keystore made for
# the run. Fast DDS 2.9.1 can wedge a DDS-Security handshake for good while both participants
# live (SECURITY.md, "Containers"); an agent that hears nobody starts afresh after 20 s, but a
# wedged pair of which neither is deaf is not healed, so a failed secured run is run once more
# and both outcomes are printed.
"$root/scripts/make-keystore" "$root/out/compose-keystore" >/dev/null
saved=$failed
run_compose secure "$compose_file" "$root/docker/docker-compose.secure.yml" || true
if [ "$failed" -ne "$saved" ]; then
  echo "test_compose: secure: failed once; running it again" >&2
  failed=$saved
  run_compose secure_again "$compose_file" "$root/docker/docker-compose.secure.yml" || true
fi
echo "test_compose: $(( $(date +%s) - started )) s wall in all" >&2
exit $failed
