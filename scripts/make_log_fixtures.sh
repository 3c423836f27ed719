#!/usr/bin/env bash
# The bundled demo logs: one well, a tilted misaligned probe (fixtures/solve/probe.toml),
# declination 3.5°, in each log format, with the truth beside each and the tool's own
# output as a golden file for regression checks (scripts/regress.sh).
#
#   scripts/make_log_fixtures.sh [path/to/boresight]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/boresight}
probe=fixtures/solve/probe.toml
mkdir -p fixtures/logs fixtures/golden
common=(--calibration "$probe" --declination 3.5 --b-total 50000 --dip 65 --rate 20 --stop-seconds 10 --speed 2 --seed 7)
"$bin" simulate "${common[@]}" -o fixtures/logs/demo.csv
"$bin" simulate "${common[@]}" --format json -o fixtures/logs/demo_json.mcap
"$bin" simulate "${common[@]}" --format ros2 -o fixtures/logs/demo_ros2.mcap
for log in demo.csv demo_json.mcap demo_ros2.mcap; do
  "$bin" process "fixtures/logs/$log" --calibration "$probe" --declination 3.5 \
    --ref-b-total 50000 --ref-dip 65 -o "fixtures/golden/${log%.*}.csv"
done
