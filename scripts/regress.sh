#!/usr/bin/env bash
# Regression checks: run the tool on every bundled fixture and `check` the result against
# its golden file. This is what a survey team's CI does with its own logs; copy it.
#
#   scripts/regress.sh [path/to/boresight]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/boresight}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail=0
run() { # name, tolerances..., -- , command args...
  local name=$1 golden=$2; shift 2
  local tol=()
  while [ "$1" != "--" ]; do tol+=("$1"); shift; done; shift
  if "$bin" "$@" -o "$out/$name.csv" 2>"$out/$name.log" && "$bin" check "$out/$name.csv" "$golden" "${tol[@]}"; then
    :
  else
    echo "regression FAILED: $name"; cat "$out/$name.log"; fail=1
  fi
}
# Published listings, within their printed rounding (fixtures/reference/SOURCES.md).
run well-9H fixtures/golden/well-9H.csv --tol-pos 1e-6 --tol-angle 1e-6 -- \
  trajectory fixtures/reference/wellpathpy_well-9H_full.csv --units ft --vs-azimuth 177.43
run iscwsa1 fixtures/golden/iscwsa1.csv --tol-pos 0.01 -- \
  trajectory fixtures/reference/iscwsa1_mwd_rev5_wellpath_cov.csv
run iscwsa2 fixtures/golden/iscwsa2.csv --tol-pos 0.04 -- \
  trajectory fixtures/reference/iscwsa2_mwd_rev5_wellpath_cov.csv --units ft
run iscwsa3 fixtures/golden/iscwsa3.csv --tol-pos 0.04 -- \
  trajectory fixtures/reference/iscwsa3_mwd_rev5_wellpath_cov.csv
run clearance fixtures/golden/clearance-reference.csv --tol-pos 0.05 -- \
  trajectory fixtures/reference/clearance_set_reference_well.csv
# Position uncertainty: the ISCWSA Rev 5.1 workbook #3 (A001Mc), every covariance within the
# ISCWSA conformance tolerance (5e-5 m² or 1e-4), NEV and HLA.
run iscwsa3-cov fixtures/reference/iscwsa3_mwd_rev5_wellpath_cov.csv --tol-pos 0.04 -- \
  trajectory fixtures/reference/iscwsa3_mwd_rev5_wellpath_cov.csv --error-model A001Mc \
  --ref-b-total 61000 --ref-dip -70 --declination 13
# Station readings of a tilted-fluxgate probe made by an independent implementation.
run solve-tilted fixtures/solve/truth.csv --tol-angle 1e-9 -- \
  solve fixtures/solve/stations.csv --calibration fixtures/solve/probe.toml --declination 3.5
# Multi-station analysis on readings of a probe in a magnetised drill string, made by an
# independent implementation: the truth within 0.05° above 5° inclination.
run msa fixtures/msa/truth.csv --tol-angle 0.05 --min-inc-azi 5 -- \
  solve fixtures/msa/stations.csv --calibration fixtures/solve/probe.toml --declination 3.5 \
  --ref-b-total 50000 --ref-dip 65 --msa
# The bundled demo logs of a tilted misaligned probe, in every format: against the truth
# they were simulated from (the acceptance tolerances of process: 0.5 m, 0.03°), and
# against the tool's own earlier output (regression: 1e-9).
for log in demo.csv demo_json.mcap demo_ros2.mcap; do
  name=${log%.*}
  truth=fixtures/logs/${name}.truth.csv
  for golden in "$truth" "fixtures/golden/${name}.csv"; do
    if [ "$golden" = "$truth" ]; then tol=(--tol-pos 0.5 --tol-angle 0.03); else tol=(--tol-pos 1e-9 --tol-angle 1e-9); fi
    run "process-$name" "$golden" "${tol[@]}" -- \
      process "fixtures/logs/$log" --calibration fixtures/solve/probe.toml --declination 3.5 \
      --ref-b-total 50000 --ref-dip 65
  done
done
# Continuous logs of a tool that moves, spins and shakes (docs/model.md#stations-while-moving): the Rust
# simulator's against its truth at the bins' centres (the acceptance bounds of continuous
# mode: 1.5 m, 0.3° of azimuth above 10°; the rest tighter in the tests, which also hold the
# independent Python log to its truth) and both against the tool's own earlier output (1e-9).
for log in demo_continuous.mcap continuous_py.csv; do
  name=${log%.*}
  goldens=("fixtures/golden/${name}.csv")
  [ "$name" = demo_continuous ] && goldens+=("fixtures/logs/${name}.truth.csv")
  for golden in "${goldens[@]}"; do
    case $golden in
      *truth*) tol=(--tol-pos 1.5 --tol-angle 0.3 --min-inc-azi 10) ;;
      *) tol=(--tol-pos 1e-9 --tol-angle 1e-9) ;;
    esac
    run "process-$name" "$golden" "${tol[@]}" -- \
      process "fixtures/logs/$log" --calibration fixtures/solve/probe.toml --declination 3.5 \
      --ref-b-total 50000 --ref-dip 65 --stations every:10
  done
done
# A survey program (docs/guide/wells.md): the demo well of three legs, a gyro station list
# and two probe logs, against the tool's own earlier output (regression: 1e-9).
run well-D-1 fixtures/golden/well-D-1.csv --tol-pos 1e-9 --tol-angle 1e-9 -- \
  well fixtures/well/D-1.toml
exit $fail
