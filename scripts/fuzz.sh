#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang (build-fuzz/, ASan + UBSan) and runs each
# for SECONDS (default 60) from its seed corpus. Exits non-zero on a finding: a crash, a
# sanitizer report, an exception other than core::InputError, a leak, a hang (an input that
# takes more than 10 s) or memory above 2 GB. Findings are saved as build-fuzz/findings/<harness>-*.
#
#   scripts/fuzz.sh [SECONDS]              # every harness, one after the other
#   FUZZ_HARNESSES="csv" scripts/fuzz.sh 600
#
# Before fuzzing, each harness replays fuzz/regressions/<harness>/ (inputs that once failed).
# New corpus entries go to build-fuzz/corpus/<harness>/ (kept between runs), not to fuzz/corpus/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
harnesses=${FUZZ_HARNESSES:-"scenario override csv"}
build=${FUZZ_BUILD_DIR:-build-fuzz}

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (scripts/setup.sh installs it)" >&2
  exit 2
fi
mkdir -p "$build"
CXX=clang++ cmake -S . -B "$build" -DLEEWAY_BUILD_FUZZ=ON \
  -DLEEWAY_BUILD_TESTS=OFF -DLEEWAY_BUILD_BENCH=OFF >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log" >&2; exit 2; }
cmake --build "$build" --target fuzz -j"$(nproc)"

# Longest input per harness: scenarios and CSV files a few times the largest built-in one.
max_len() {
  case $1 in
    scenario) echo 8192 ;;
    override) echo 512 ;;
    csv) echo 32768 ;;
  esac
}
dict() {
  case $1 in
    scenario | override) echo fuzz/toml.dict ;;
    csv) echo fuzz/csv.dict ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
mkdir -p "$build/findings"
status=0
for h in $harnesses; do
  bin="$build/fuzz/fuzz_$h"
  if [ -d "fuzz/regressions/$h" ] && [ -n "$(ls -A "fuzz/regressions/$h")" ]; then
    echo "fuzz: $h: replaying fuzz/regressions/$h"
    if ! "$bin" -runs=1 -timeout=10 fuzz/regressions/"$h"/* >"$build/findings/$h-regressions.log" 2>&1; then
      echo "fuzz: $h: a regression input fails again (log: $build/findings/$h-regressions.log)" >&2
      tail -30 "$build/findings/$h-regressions.log" >&2
      status=1
      continue
    fi
  fi
  mkdir -p "$build/corpus/$h"
  log="$build/findings/$h.log"
  echo "fuzz: $h: ${seconds} s (log: $log)"
  if "$bin" "$build/corpus/$h" "fuzz/corpus/$h" -max_total_time="$seconds" -max_len="$(max_len "$h")" \
    -dict="$(dict "$h")" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$h-" >"$log" 2>&1; then
    grep -E '^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb)' "$log" | sed "s/^/fuzz: $h: /"
  else
    echo "fuzz: $h: FINDING (log: $log; input: $build/findings/$h-*)" >&2
    grep -E 'ERROR|SUMMARY|runtime error|leeway fuzz|Test unit written' "$log" | head -10 >&2
    status=1
  fi
done
exit $status
