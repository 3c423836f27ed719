#!/usr/bin/env bash
# Runs every fuzz target for a bounded time and prints what each reached.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#
# Needs the nightly toolchain and cargo-fuzz (`cargo install cargo-fuzz --locked`).
# Each target starts from its committed seeds (fuzz/seeds/TARGET) and the corpus it grew
# before (fuzz/corpus/TARGET, not committed). A crash, a timeout (10 s on one input) or an
# allocation over 512 MB on inputs of at most 64 KB fails the run; libFuzzer leaves the
# input in fuzz/artifacts/TARGET/. Keep it as a regression test in fuzz/regressions/TARGET/
# (the tests of crates/pipeline and crates/formats run every file there).
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs=${1:-60}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(mcap_log csv_log cdr calibration survey golden readings witsml error_model las field well_file)
fi
cargo +nightly fuzz build
# The targets run from the binaries just built, so that editing the crates meanwhile
# cannot rebuild them halfway through.
bin=${FUZZ_BIN:-target/x86_64-unknown-linux-gnu/release}
status=0
printf '%-12s %10s %10s %8s %8s %8s\n' target execs exec/s cov ft corpus
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t" "artifacts/$t"
  log=$(mktemp)
  if ! "$bin/$t" -artifact_prefix="artifacts/$t/" "corpus/$t" "seeds/$t" \
      -max_total_time="$secs" -max_len=65536 -timeout=10 \
      -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1 >"$log" 2>&1; then
    echo "fuzz target $t FAILED:"
    grep -E "panicked|ERROR|SUMMARY|Test unit written|thread '|^error" "$log" | head -20 || true
    status=1
  fi
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)
  execs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}' || true)
  speed=$(grep -E '^stat::average_exec_per_sec' "$log" | awk '{print $2}' || true)
  cov=$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<<"$done_line")
  ft=$(sed -nE 's/.*ft: ([0-9]+).*/\1/p' <<<"$done_line")
  corp=$(sed -nE 's/.*corp: ([0-9]+).*/\1/p' <<<"$done_line")
  printf '%-12s %10s %10s %8s %8s %8s\n' "$t" "${execs:--}" "${speed:--}" "${cov:--}" "${ft:--}" "${corp:--}"
  rm -f "$log"
done
exit $status
