#!/usr/bin/env bash
# The docker-compose five-agent run, on podman + podman-compose (no Docker engine here):
# builds the image offline from a local debian:bookworm-slim (made with debootstrap when
# missing, and kept for the next run), runs docker/docker-compose.yml unchanged, and asserts
# from the ground station's report: the convoy formed, all five vehicles reported,
# PTIC(all) > 0, no collision. Removes the containers, network and images it made.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
export CONTAINERS_CONF="$root/docker/containers.conf"
compose_file="$root/docker/docker-compose.yml"
project="convoytest"
out="$root/out/compose"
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
  podman image prune -f >/dev/null 2>&1 || true  # the build stage's dangling layers
}
trap cleanup EXIT

rm -rf "$out"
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
echo "test_compose: image built in $((built - started)) s; running the compose file" >&2
podman-compose -p "$project" -f "$compose_file" up -d >"$out/up.log" 2>&1 ||
  { cat "$out/up.log" >&2; exit 1; }
gs="${project}_ground_station_1"
code=$(timeout 900 podman wait "$gs") || { echo "test_compose: the run did not end" >&2; exit 1; }
for c in $(podman ps -a --filter "label=io.podman.compose.project=$project" --format '{{.Names}}'); do
  podman logs "$c" >"$out/$c.log" 2>&1 || true
done
ended=$(date +%s)
echo "test_compose: run took $((ended - built)) s; ground station exit status $code" >&2

/usr/bin/python3 - "$out/report.json" "$code" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["runs"][0]
fails = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        fails.append(what)
check(sys.argv[2] == "0", "ground station exit status 0 (convoy formed)")
check(r["convoy_formed"], "the convoy formed by auction: " + " > ".join(r["chain"]))
check(sorted(r["chain"]) == ["abe", "ben", "cal", "deb", "eve"], "all five vehicles reported")
check(r["all"]["ptic"] > 0, "PTIC(all) = %.3f > 0" % r["all"]["ptic"])
check(r["collisions"] == 0, "no collision (min separation %.2f m)" % r["min_separation_m"])
print("metrics: PTIC(all) %.3f, I_s %.3f, I_t %.3f" % (r["all"]["ptic"], r["all"]["I_s"],
                                                      r["all"]["I_t"]))
sys.exit(1 if fails else 0)
PY
echo "test_compose: $(( $(date +%s) - started )) s wall in all" >&2
