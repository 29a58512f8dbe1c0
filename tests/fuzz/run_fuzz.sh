#!/usr/bin/env bash
# Runs every libFuzzer harness of tests/fuzz for FUZZ_SECONDS (default 60) each, one after the other, from a
# corpus seeded with the shipped files, and prints per harness the executions per second, the coverage (cov:
# edges, ft: features), the corpus size and the verdict. Exits non-zero if any harness found something: a crash,
# an uncaught exception, an ASan/UBSan report, a leak, an input slower than 10 s (-timeout=10), too much memory.
# Usage: tests/fuzz/run_fuzz.sh [build-dir]   (the build dir holds the harnesses; make fuzz builds them)
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build-fuzz}" && pwd)
seconds=${FUZZ_SECONDS:-60}
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
failed=()

# fuzz NAME DICT SEED... : one harness; its corpus (build/fuzz-corpus/NAME) keeps what earlier runs found.
fuzz() {
  local name=$1 dict=$2
  shift 2
  local corpus=$build/fuzz-corpus/$name log=$build/fuzz-logs/$name.log
  mkdir -p "$corpus" "$build/fuzz-logs" "$build/fuzz-artifacts"
  cp "$@" "$corpus"/
  local args=(-max_total_time="$seconds" -timeout=10 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$name-")
  [ -n "$dict" ] && args+=(-dict="$dict")
  "$build/tests/fuzz/$name" "${args[@]}" "$corpus" >"$log" 2>&1
  local rc=$?
  local done_line exec_s
  done_line=$(grep -E '^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE|INITED)' "$log" | tail -1)
  exec_s=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$')
  printf '%-20s exec/s %-7s %s  corpus files %s  %s\n' "$name" "${exec_s:-?}" \
    "$(grep -oE 'cov: [0-9]+ ft: [0-9]+' <<<"$done_line")" "$(find "$corpus" -type f | wc -l)" \
    "$([ $rc -eq 0 ] && echo ok || echo "FINDING (exit $rc, log $log)")"
  if [ $rc -ne 0 ]; then
    grep -E 'ERROR: |runtime error|SUMMARY|Test unit written|uncaught|terminate' "$log" | head -20
    failed+=("$name")
  fi
}

seeds=$root/tests/fuzz/seeds
fuzz fuzz_gearbox_spec "$root/tests/fuzz/gearbox_json.dict" "$root/models/erad2450/erad2450.json"
fuzz fuzz_gearbox_model "$root/tests/fuzz/gearbox_json.dict" "$root/models/erad2450/erad2450.json"
fuzz fuzz_measured_map "$root/tests/fuzz/csv.dict" "$root/models/erad2450/measured_loss_40C.csv"
fuzz fuzz_drive_cycle "$root/tests/fuzz/csv.dict" "$root"/models/cycles/*.csv
fuzz fuzz_bench_run "$root/tests/fuzz/csv.dict" "$seeds"/bench_run/*.csv
fuzz fuzz_name_value "" "$seeds"/name_value/*
fuzz fuzz_applied_effects "$root/tests/fuzz/gearbox_json.dict" "$root/models/erad2450/erad2450.json" "$seeds"/applied_effects/*

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (reproduce: build-fuzz/tests/fuzz/<harness> <artifact>)"
  exit 1
fi
echo "fuzz: no findings (${seconds} s per harness)"
