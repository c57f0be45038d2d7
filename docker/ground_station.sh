#!/bin/sh
# The ground station service: logs the fleet, posts the mission's waypoint task, waits for the
# route to be complete, then writes the report (Table I, JSON, CSV, plots) to /out. Its exit
# status is the report's: 0 when the convoy formed, 3 when it did not, 1 on an error.
set -u
out=${CONVOY_OUT:-/out}
mission=${CONVOY_MISSION:-/usr/local/share/convoy-dds/missions/stress_circuit.pbtxt}
mkdir -p "$out"
convoy_gs --mission "$mission" log --out "$out/fleet.log" --until-complete &
log_pid=$!
# Containers discover each other by multicast on the bridge, which takes a moment after the
# clock starts: the task waits until every vehicle of the mission hears all the others (a
# vehicle that misses the best bid leads a worse convoy), and at least for sim second
# CONVOY_TASK_AT_S. The hulls hold still until then.
convoy_gs --mission "$mission" task waypoint --at-s "${CONVOY_TASK_AT_S:-1}" \
  ${CONVOY_LAPS:+--laps "$CONVOY_LAPS"} || true
wait "$log_pid"
convoy_gs report "$out/fleet.log" --json > "$out/report.json"
convoy_gs report "$out/fleet.log" --out "$out"
