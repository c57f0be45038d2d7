#!/usr/bin/env bash
# The DDS executables from the outside, without a network: bad options, missions, QoS files
# and logs exit non-zero with one clear line; the console answers help and history; a log cut
# short or corrupted is reported, not trusted.
# Usage: dds_cli.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin="$1"
src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

expect_error() {  # expect_error PATTERN CMD...: non-zero exit, one stderr line matching
  local pattern="$1"; shift
  if "$@" > "$tmp/out" 2> "$tmp/err"; then fail "exit 0 for: $*"; fi
  local text
  text="$(sed 's/\x1b\[[0-9;]*m//g' "$tmp/err" | grep -v '^\S* \S* \[' || true)"  # Fast DDS log lines aside
  [ "$(printf '%s\n' "$text" | grep -c .)" -eq 1 ] || fail "not one line for: $* -> $text"
  printf '%s\n' "$text" | grep -q -- "$pattern" || fail "no '$pattern' for: $* -> $text"
}
m="$src/missions/stress_circuit.pbtxt"
expect_error "--name" "$bin/convoy_agent" --mission "$m"
expect_error "'zed' is not a vehicle" "$bin/convoy_agent" --name zed --mission "$m"
expect_error "missing.pbtxt: cannot open" "$bin/sim_server" --mission "$tmp/missing.pbtxt"
expect_error "--warp" "$bin/sim_server" --warp 0
expect_error "nope.xml" "$bin/convoy_agent" --name abe --mission "$m" --qos "$tmp/nope.xml"
printf '<dds><profiles><data_writer profile_name="x"><qos><reliability><kind>NEVER</kind>' > "$tmp/bad.xml"
printf '</reliability></qos></data_writer></profiles></dds>\n' >> "$tmp/bad.xml"
expect_error "not valid Fast DDS XML" "$bin/sim_server" --mission "$m" --qos "$tmp/bad.xml"
expect_error "no_such_profile" "$bin/sim_server" --mission "$m" --participant-profile no_such_profile
expect_error "no_such_set" "$bin/sim_server" --mission "$m" --qos-set no_such_set
expect_error "cannot open" "$bin/convoy_gs" report "$tmp/missing.log"
printf 'not a log at all' > "$tmp/junk.log"
expect_error "log:" "$bin/convoy_gs" report "$tmp/junk.log"
expect_error "fly" "$bin/convoy_gs" task fly
expect_error "expected .waypoint. or .convoy." "$bin/convoy_gs" task

expect_error "--ack-timeout-s" "$bin/convoy_gs" halt --ack-timeout-s 0
expect_error "CONVOY_DOMAIN\|--domain" env CONVOY_DOMAIN=7x "$bin/convoy_gs" status --once
expect_error "CONVOY_DOMAIN\|--domain" env CONVOY_DOMAIN=500 "$bin/sim_server" --mission "$m"
expect_error "--vehicle" "$bin/convoy_gs" return --vehicle

# Every command an operator has is listed with its options.
help="$("$bin/convoy_gs" --help)"
for c in "task" "status" "log" "report" "dump" "halt" "resume" "return" "console"; do
  grep -Eq "^  $c( |$)" <<<"$help" || fail "convoy_gs --help does not list '$c'"
done
for c in halt resume return; do
  h="$("$bin/convoy_gs" "$c" --help)"
  grep -q -- "--vehicle" <<<"$h" && grep -q -- "--ack-timeout-s" <<<"$h" \
    || fail "convoy_gs $c --help lacks --vehicle or --ack-timeout-s"
done

# Defaults found beside the executable, not in the current directory: from / the default
# mission and QoS file are the shipped ones.
for exe in convoy_agent convoy_gs sim_server convoy_bench; do
  (cd / && "$bin/$exe" --help) | grep -q -- "$src/missions/stress_circuit.pbtxt\|$(cd "$bin/../.." \
    && pwd)/missions/stress_circuit.pbtxt" || fail "$exe --help: default mission not absolute"
done
(cd / && "$bin/convoy_bench" --policy pd --laps 1 --json > "$tmp/from_root.json") \
  || fail "convoy_bench from / with the default mission failed"

# The console: help, history, an unknown command named, quit, without touching the network.
out="$(printf 'help\nhistory\nfly away\nquit\n' | "$bin/convoy_gs" console 2>&1)"
grep -q "return" <<<"$out" || fail "console help does not list the commands"
grep -q "1  help" <<<"$out" || fail "console history does not list what was typed"
grep -q "unknown command 'fly'" <<<"$out" || fail "console does not name an unknown command"
echo "dds_cli: ok"
