#!/usr/bin/env bash
# convoy_bench from the outside: --json is one object and byte-identical between runs apart
# from wall_seconds; bad options and bad missions exit non-zero with one clear line.
# Usage: convoy_bench_cli.sh BENCH_BINARY SOURCE_DIR
set -euo pipefail
bench="$1"
src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

args=(--mission "$src/missions/stress_circuit.pbtxt" --policy pd_psc --laps 1 --loss 0.1 --json)
"$bench" "${args[@]}" > "$tmp/a.json"
"$bench" "${args[@]}" > "$tmp/b.json"
[ "$(wc -l < "$tmp/a.json")" -eq 1 ] || fail "--json printed more than one line"
strip() { sed -E 's/"wall_seconds":[0-9.eE+-]+//g' "$1"; }
[ "$(strip "$tmp/a.json")" = "$(strip "$tmp/b.json")" ] || fail "same seed, different JSON"
grep -q '"convoy_formed":true' "$tmp/a.json" || fail "convoy did not form"
/usr/bin/python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["runs"][0]; assert 0 <= r["all"]["ptic"] <= 1' "$tmp/a.json" \
  || fail "JSON does not parse or ptic out of [0, 1]"

# --out: the CSV time series and plots, every vehicle's decisions among them (one row per
# vehicle and sample, as in the tracks).
"$bench" --mission "$src/missions/stress_circuit.pbtxt" --policy pd --laps 1 --json \
  --out "$tmp/out_dir" > /dev/null 2> "$tmp/out_err" || fail "--out run failed: $(cat "$tmp/out_err")"
dec="$tmp/out_dir/decisions_pd.csv"
[ -s "$dec" ] || fail "no decisions_pd.csv"
head -1 "$dec" | grep -q '^t_s,vehicle,role,activity,halted,target,rank,follow_valid,queue_length,' \
  || fail "decisions header: $(head -1 "$dec")"
tracks_rows=$(($(wc -l < "$tmp/out_dir/tracks_pd.csv") - 1))
dec_rows=$(($(wc -l < "$dec") - 1))
[ "$dec_rows" -eq "$tracks_rows" ] || fail "decisions rows $dec_rows, tracks rows $tracks_rows"
grep -q ',cal,leader,leading,0,' "$dec" || fail "no leader row in decisions"
grep -q ',follower,convoying,0,cal,1,1,' "$dec" || fail "no convoying follower of cal in decisions"
grep -q ',follower,joining,0,' "$dec" || fail "no joining follower in decisions"

# --command: ground commands at sim times, to all or one vehicle; the run lasts the mission.
"$bench" --mission "$src/missions/stress_circuit.pbtxt" --policy pd --laps 1 --json \
  --command halt@100:eve --command resume@130:eve --out "$tmp/cmd_dir" > /dev/null \
  2> "$tmp/cmd_err" || fail "--command run failed: $(cat "$tmp/cmd_err")"
grep -q '^110.00,eve,follower,[a-z]*,1,' "$tmp/cmd_dir/decisions_pd.csv" || fail "eve not halted at 110 s"
grep -q '^110.00,cal,leader,leading,0,' "$tmp/cmd_dir/decisions_pd.csv" || fail "cal halted at 110 s"
grep -q '^140.00,eve,follower,[a-z]*,0,' "$tmp/cmd_dir/decisions_pd.csv" || fail "eve still halted at 140 s"

# --peaks-from: each follower's max |r_e| and string ratio from a sim time on, as two text
# lines and in the JSON (here after a halt of the whole fleet on the straight-leg mission).
"$bench" --mission "$src/missions/straight_leg.pbtxt" --policy pd_psc --command halt@400 \
  --command resume@405 --peaks-from 400 > "$tmp/peaks.txt" 2> "$tmp/peaks_err" \
  || fail "--peaks-from run failed: $(cat "$tmp/peaks_err")"
grep -Eq '^from 400.0 s on: max \|r_e\| \(m\)( +[0-9.]+){4}$' "$tmp/peaks.txt" \
  || fail "no peaks line: $(grep -A1 '^from' "$tmp/peaks.txt")"
grep -Eq '^string stability ratio +1.00( [0-9.]+){3}   worst [0-9.]+ at k = [1-4]$' "$tmp/peaks.txt" \
  || fail "no ratio line: $(grep -A1 '^from' "$tmp/peaks.txt")"
"$bench" --mission "$src/missions/straight_leg.pbtxt" --policy pd_psc --command halt@400 \
  --command resume@405 --peaks-from 400 --json > "$tmp/peaks.json"
/usr/bin/python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["runs"][0]["peaks_from"]; assert p["from_s"] == 400.0 and len(p["max_abs_range_error_m"]) == 4 and p["string_stability_ratio"][0] == 1.0 and p["max_abs_range_error_m"][0] > 0' "$tmp/peaks.json" \
  || fail "peaks_from not in the JSON"

# --scenario: a network scenario on the in-memory bus; the rejoin after each heal is printed
# and in the JSON.
"$bench" --mission "$src/missions/stress_circuit.pbtxt" --policy pd_psc --laps 1 \
  --scenario "$src/missions/network/partition_follower.pbtxt" > "$tmp/part.txt" \
  2> "$tmp/part_err" || fail "--scenario run failed: $(cat "$tmp/part_err")"
grep -q '^heal at 230.0 s: convoy back in range [0-9.]* s later$' "$tmp/part.txt" \
  || fail "no rejoin line: $(grep heal "$tmp/part.txt")"
"$bench" --mission "$src/missions/stress_circuit.pbtxt" --policy pd_psc --laps 1 --json \
  --scenario "$src/missions/network/partition_follower.pbtxt" > "$tmp/part.json"
/usr/bin/python3 -c 'import json,sys; j=json.load(open(sys.argv[1]))["runs"][0]["rejoins"]; assert len(j) == 1 and j[0]["heal_s"] == 230.0' "$tmp/part.json" \
  || fail "rejoins not in the JSON"

expect_error() {  # expect_error PATTERN ARGS...: non-zero exit, one stderr line matching
  local pattern="$1"; shift
  if "$bench" "$@" > "$tmp/out" 2> "$tmp/err"; then fail "exit 0 for: $*"; fi
  [ "$(wc -l < "$tmp/err")" -eq 1 ] || fail "not one line for: $* -> $(cat "$tmp/err")"
  grep -q -- "$pattern" "$tmp/err" || fail "no '$pattern' for: $* -> $(cat "$tmp/err")"
}
expect_error "--policy" --policy fastest
expect_error '--command = "stop@3": unknown command "stop"' --command stop@3
expect_error '--command = "halt@x": time "x"' --command halt@x
expect_error '--command = "halt@3:a b": vehicle' --command "halt@3:a b"
expect_error "--loss" --loss 2
expect_error "--peaks-from" --peaks-from=-1
expect_error "missing.pbtxt: cannot open" --mission "$tmp/missing.pbtxt"
printf 'vehicle { name: "a" }\nvehicle { name: "b" x_m: 5 }\ncircuit_points: "0,0:10,0"\nlaps: 0\n' > "$tmp/bad.pbtxt"
expect_error "bad.pbtxt:4: laps = 0" --mission "$tmp/bad.pbtxt"
printf 'name: "x"\nphase { at_s: -1 }\n' > "$tmp/bad_net.pbtxt"
expect_error "bad_net.pbtxt:2" --scenario "$tmp/bad_net.pbtxt"
expect_error "--waypoints" --mission "$src/missions/stress_circuit.pbtxt" --waypoints "1,2:x,3"
echo "convoy_bench CLI: ok"
