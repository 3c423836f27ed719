#!/usr/bin/env bash
# The demo well of three legs (fixtures/well/D-1.toml): a gyro station list of the top hole
# to 600 m, and two runs of the bundled probe (fixtures/solve/probe.toml) simulated along
# the same plan, each overlapping the leg above (run 1 from 450 m, run 2 from 1050 m); the
# tool's own output of the well is the golden file (scripts/regress.sh).
#
#   scripts/make_well_fixture.sh [path/to/boresight]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/boresight}
dir=fixtures/well
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$dir"
# The plan: vertical to 300 m, build 3°/30 m to 45° on 60°, hold to 1800 m; a row every 10 m.
python3 - "$work" "$dir" <<'PY'
import sys
work, fixtures = sys.argv[1], sys.argv[2]
rows = [(m, 0.0 if m <= 300 else min(45.0, (m - 300) / 30 * 3), 60.0) for m in range(0, 1801, 10)]
def write(path, keep):
    with open(path, "w") as f:
        f.write("md,inc,azi\n")
        f.writelines(f"{m},{i},{a}\n" for m, i, a in rows if keep(m))
write(f"{work}/run1.plan.csv", lambda m: 450 <= m <= 1200)
write(f"{work}/run2.plan.csv", lambda m: 1050 <= m <= 1800)
write(f"{fixtures}/gyro_top.csv", lambda m: m <= 600 and m % 30 == 0)
PY
common=(--calibration fixtures/solve/probe.toml --declination 3.5 --b-total 50000 --dip 65
        --rate 10 --stop-seconds 10 --speed 3 --format ros2)
"$bin" simulate "${common[@]}" --plan "$work/run1.plan.csv" --seed 11 -o "$dir/run1.mcap"
"$bin" simulate "${common[@]}" --plan "$work/run2.plan.csv" --seed 12 -o "$dir/run2.mcap"
"$bin" well "$dir/D-1.toml" -o fixtures/golden/well-D-1.csv
