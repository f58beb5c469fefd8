#!/usr/bin/env bash
# fuzz/run.sh BUILD_DIR [SECONDS] [JOBS]: runs every fuzzer built in BUILD_DIR/fuzz for
# SECONDS each (default 60), JOBS at a time (default 2), starting from its committed seed
# corpus and regressions, with its dictionary fuzz/<name>/<name>.dict and the extra
# libFuzzer flags of fuzz/<name>/libfuzzer.flags (one line) if there are such files.
# Fails on any crash, sanitizer report, leak, timeout (10 s per input) or out-of-memory
# (2 GB). Prints the executions per target; a finding is left in
# BUILD_DIR/fuzz/work/<target>/ as crash-*, leak-*, timeout-* or oom-*.
set -uo pipefail
build=${1:?usage: fuzz/run.sh BUILD_DIR [SECONDS] [JOBS]}
build=$(cd "$build" && pwd) || exit 2
seconds=${2:-60}
jobs=${3:-2}
src=$(cd "$(dirname "$0")" && pwd)
shopt -s nullglob
targets=()
for f in "$build"/fuzz/fuzz_*; do [ -f "$f" ] && [ -x "$f" ] && targets+=("$f"); done
if [ ${#targets[@]} -eq 0 ]; then
  echo "fuzz/run.sh: no fuzzers in $build/fuzz (configure with -DHULK_BUILD_FUZZERS=ON)" >&2
  exit 2
fi

run_one() {
  local bin=$1 name dir work
  name=$(basename "$bin")
  dir="$src/${name#fuzz_}"
  work="$build/fuzz/work/$name"
  rm -rf "$work" && mkdir -p "$work/corpus"
  local seeds=() extra=()
  for d in "$dir/corpus" "$dir/regressions"; do [ -d "$d" ] && seeds+=("$d"); done
  [ -f "$dir/${name#fuzz_}.dict" ] && extra+=("-dict=$dir/${name#fuzz_}.dict")
  if [ -f "$dir/libfuzzer.flags" ]; then
    read -r -a flags < "$dir/libfuzzer.flags"
    extra+=("${flags[@]}")
  fi
  (cd "$work" && "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 "${extra[@]}" corpus "${seeds[@]}" > log.txt 2>&1)
  local rc=$?
  local execs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log.txt" | tail -1)
  if [ $rc -ne 0 ]; then
    echo "$name: FAILED (exit $rc) after ${execs:-?} executions; log and input in $work"
    tail -40 "$work/log.txt"
    return 1
  fi
  echo "$name: ok, ${execs:-?} executions in ${seconds} s, corpus $(ls "$work/corpus" | wc -l) files"
}

status=0
pids=()
rm -rf "$build/fuzz/work" && mkdir -p "$build/fuzz/work"
for bin in "${targets[@]}"; do
  run_one "$bin" > "$build/fuzz/work/$(basename "$bin").summary" 2>&1 &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
cat "$build"/fuzz/work/*.summary
exit $status
