#!/usr/bin/env bash
# Runs one fuzz target on the stable toolchain (`cargo fuzz run -s none`, no sanitizer) until
# it has run at least MIN seconds and its coverage (libFuzzer's `cov:`, edges) has not grown for
# FLAT seconds, or MAX seconds have passed, or it found a crash. Writes the fuzzer's output to
# fuzz/logs/TARGET.log and one summary line (executions, time, coverage, features, corpus, the
# last coverage growth) to fuzz/logs/TARGET.summary and stdout.
#
#   fuzz/plateau.sh TARGET [MIN=600] [FLAT=300] [MAX=3600]
set -euo pipefail
target=$1
min=${2:-600}
flat=${3:-300}
max=${4:-3600}
cd "$(dirname "$0")"
mkdir -p logs "corpus/$target"
log=logs/$target.log
# Builds first, so that the clock starts with the fuzzer.
cargo fuzz build -s none "$target" >/dev/null 2>&1
cargo fuzz run -s none "$target" -- -max_total_time="$max" -print_final_stats=1 >"$log" 2>&1 &
runner=$!
start=$(date +%s)
last_cov=0
last_growth=0
while kill -0 "$runner" 2>/dev/null; do
    sleep 5
    elapsed=$(($(date +%s) - start))
    cov=$(grep -ao 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}')
    if [ -n "$cov" ] && [ "$cov" -gt "$last_cov" ]; then
        last_cov=$cov
        last_growth=$elapsed
    fi
    if [ "$elapsed" -ge "$min" ] && [ $((elapsed - last_growth)) -ge "$flat" ]; then
        # libFuzzer prints its final statistics on SIGINT.
        pkill -INT -f "release/$target -" || true
        break
    fi
done
rc=0
wait "$runner" || rc=$?
elapsed=$(($(date +%s) - start))
execs=$(grep -ao 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1)
ft=$(grep -ao 'ft: [0-9]*' "$log" | tail -1 | awk '{print $2}')
corp=$(grep -ao 'corp: [0-9]*/[0-9]*[a-zA-Z]*' "$log" | tail -1 | awk '{print $2}')
crash=$(grep -a 'Test unit written to' "$log" | grep -ao 'artifacts/[^ ]*' || true)
summary="execs ${execs:-?} time ${elapsed}s cov $last_cov ft ${ft:-?} corp ${corp:-?} last cov growth at ${last_growth}s ($((elapsed - last_growth))s flat)"
if [ -n "$crash" ]; then
    summary="$summary CRASH $crash"
fi
echo "$summary" | tee "logs/$target.summary"
if [ -n "$crash" ]; then
    exit 1
fi
exit 0
