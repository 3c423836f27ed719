#!/usr/bin/env bash
# Every command on every bundled fixture, in every output format, into one folder: the
# files, and each run's stderr and exit status. Run it with two builds and compare the
# folders (`diff -r`) to show that a change altered no output:
#
#   scripts/snapshot_outputs.sh path/to/old/boresight /tmp/snap && mv /tmp/snap /tmp/before
#   scripts/snapshot_outputs.sh target/release/boresight /tmp/snap
#   diff -r /tmp/before /tmp/snap
#
# (outputs name the folder they were written to, so both builds write to the same path)
set -uo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "$1")
out=$2
rm -rf "$out"
mkdir -p "$out"
n=0
# name, command args... : the files the command writes go into $out/name.*
snap() {
  local name=$1
  shift
  "$bin" "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  echo $? >"$out/$name.status"
  n=$((n + 1))
}
probe=fixtures/solve/probe.toml
field=(--ref-b-total 50000 --ref-dip 65)
for log in demo.csv demo_json.mcap demo_ros2.mcap demo_continuous.mcap continuous_py.csv; do
  name=${log%.*}
  mode=()
  case $name in *continuous*) mode=(--stations every:10) ;; esac
  snap "inspect-$name" inspect "fixtures/logs/$log"
  snap "inspect-json-$name" inspect "fixtures/logs/$log" --json
  for ext in csv json parquet xml las; do
    snap "process-$name-$ext" process "fixtures/logs/$log" --calibration $probe \
      --declination 3.5 "${field[@]}" "${mode[@]}" -o "$out/process-$name.$ext"
  done
  snap "process-ideal-$name" process "fixtures/logs/$log" "${mode[@]}" -o "$out/process-ideal-$name.csv"
  snap "process-model-$name" process "fixtures/logs/$log" --calibration $probe \
    --declination 3.5 "${field[@]}" "${mode[@]}" --error-model A001Mc \
    --error-sources "$out/process-model-$name.sources.csv" \
    --stations-out "$out/process-model-$name.stations.csv" -o "$out/process-model-$name.parquet"
  snap "process-model-xml-$name" process "fixtures/logs/$log" --calibration $probe \
    --declination 3.5 "${field[@]}" "${mode[@]}" --error-model A001Mc -o "$out/process-model-$name.xml"
  snap "process-msa-$name" process "fixtures/logs/$log" --calibration $probe \
    --declination 3.5 "${field[@]}" "${mode[@]}" --msa -o "$out/process-msa-$name.csv"
  snap "process-site-$name" process "fixtures/logs/$log" --calibration $probe \
    --site 60.1,2.5,0 --date 2026-03-01 "${mode[@]}" --units ft --vs-azimuth 45 \
    --tie-in 0,0,0,10,1,2 -o "$out/process-site-$name.parquet"
done
snap process-several process fixtures/logs/demo.csv fixtures/logs/demo_json.mcap \
  --calibration $probe --declination 3.5 --format json -o "$out/several" \
  --plot "$out/several.svg"
snap process-dip process fixtures/logs/demo.csv --ref-dip 200 -o "$out/process-dip.csv"
snap solve solve fixtures/solve/stations.csv --calibration $probe --declination 3.5 -o "$out/solve.csv"
snap solve-msa solve fixtures/msa/stations.csv --calibration $probe --declination 3.5 \
  "${field[@]}" --msa -o "$out/solve-msa.json"
for f in fixtures/reference/*.csv fixtures/clearance/*_well.csv; do
  name=$(basename "${f%.csv}")
  units=()
  case $name in wellpathpy* | iscwsa2*) units=(--units ft) ;; esac
  for ext in csv json parquet xml las; do
    snap "trajectory-$name-$ext" trajectory "$f" "${units[@]}" -o "$out/trajectory-$name.$ext"
  done
  snap "trajectory-model-$name" trajectory "$f" "${units[@]}" --error-model A001Mc \
    --ref-b-total 50000 --ref-dip 65 --declination 3 \
    --error-sources "$out/trajectory-model-$name.sources.csv" -o "$out/trajectory-model-$name.csv"
  snap "trajectory-step-$name" trajectory "$f" "${units[@]}" --error-model MWD+SRGM \
    --ref-b-total 50000 --ref-dip 65 --declination 3 --step 100 -o "$out/trajectory-step-$name.csv"
  snap "trajectory-at-$name" trajectory "$f" "${units[@]}" --at 100,250.5,1000 --method \
    balanced-tangential --vs-azimuth 30 -o "$out/trajectory-at-$name.csv"
  snap "trajectory-witsml-$name" trajectory "$out/trajectory-$name.xml" "${units[@]}" \
    -o "$out/trajectory-witsml-$name.csv"
  snap "trajectory-parquet-$name" trajectory "$out/trajectory-$name.parquet" \
    -o "$out/trajectory-parquet-$name.csv"
done
snap trajectory-rev4 trajectory fixtures/clearance/reference_well.csv --error-model \
  iscwsa-mwd-rev4 --ref-b-total 50000 --ref-dip 65 --declination 3 -o "$out/trajectory-rev4.csv"
snap trajectory-nofield trajectory fixtures/clearance/reference_well.csv --error-model A001Mc \
  -o "$out/trajectory-nofield.csv"
snap check-pass check "$out/process-demo.csv" fixtures/golden/demo.csv
snap check-fail check "$out/process-ideal-demo.csv" fixtures/golden/demo.csv
snap check-cov check "$out/trajectory-model-iscwsa3_mwd_rev5_wellpath_cov.csv" \
  fixtures/reference/iscwsa3_mwd_rev5_wellpath_cov.csv --tol-pos 0.04
offsets=()
for f in fixtures/clearance/offset_*_well.csv; do offsets+=(--offset "$f"); done
for ext in csv json parquet; do
  snap "clearance-$ext" clearance fixtures/clearance/reference_well.csv "${offsets[@]}" \
    --error-model iscwsa-mwd-rev4 --first-station-allowance on --ref-b-total 50000 \
    --ref-dip 65 --declination 3 --min-sf 1.5 -o "$out/clearance.$ext"
done
snap clearance-plot clearance fixtures/clearance/reference_well.csv "${offsets[@]}" \
  --error-model A001Mc --ref-b-total 50000 --ref-dip 65 --declination 3 --ref-hole 8.5 \
  --offset-hole 12.25 --units ft --plot "$out/clearance.svg" -o "$out/clearance-ft.csv"
snap plot plot "$out/process-model-demo.parquet" "$out/trajectory-wellpathpy_well-9H_full.csv" \
  -o "$out/plot.svg"
snap plot-clearance plot "$out/trajectory-reference_well.csv" --clearance "$out/clearance.csv" \
  -o "$out/plot-clearance.svg"
snap simulate simulate --calibration $probe --declination 3.5 --format ros2 -o "$out/sim.mcap"
snap simulate-plan simulate --plan fixtures/logs/demo_continuous.plan.csv --calibration $probe \
  --interference 300,-35,20 --format json -o "$out/sim-bha.mcap"
snap simulate-stand simulate --stand 24 --calibration $probe -o "$out/stand.csv"
snap calibrate calibrate "$out/stand.csv" "${field[@]}" -o "$out/calibrated.toml"
snap process-calibrated process "$out/sim.mcap" --calibration "$out/calibrated.toml" \
  --declination 3.5 -o "$out/process-calibrated.csv"
echo "snapshot: $n runs in $out"
