#!/usr/bin/env bash
# Builds and runs lrodom's whole test suite from scratch on a Debian 12 machine:
#   1. an optimised build, every test;
#   2. an AddressSanitizer + UndefinedBehaviorSanitizer build, every test;
#   3. a ThreadSanitizer build of the lock-free ring's and the input merger's tests;
#   4. every libFuzzer target (clang), each for LRODOM_FUZZ_SECONDS (default 20) seconds.
# Warnings are errors throughout. Ends with "summary: N passed, N failed, N skipped".
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"

# Every DDS program the tests start runs on loopback only (DESIGN.md). The DDS tests set this
# themselves, each with a Discovery Tag of its own; this covers any program they start besides.
export CYCLONEDDS_URI="file://$root/config/cyclonedds.xml"
export LRODOM_DDS_TAG="lrodom-tests-$$"

jobs=$(nproc)
fuzz_seconds=${LRODOM_FUZZ_SECONDS:-20}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
passed=0 failed=0 skipped=0
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT

stage() { printf '\n=== %s ===\n' "$*"; }

configure() {  # name, cmake args...
  local name=$1; shift
  cmake -S "$root" -B "$root/build/$name" -G Ninja -DLRODOM_WERROR=ON "${launcher[@]}" "$@" >/dev/null
}

# Runs ctest in build/<name> with extra args and adds its counts to the totals. A stage that
# fails is counted and the next stages still run; the script's exit status reports it.
run_ctest() {
  local name=$1; shift
  local log="$logs/$name.log" status=0
  (cd "$root/build/$name" && ctest --output-on-failure --no-tests=error -j"$jobs" --timeout 600 \
     "$@") 2>&1 | tee "$log" || status=$?
  local total fails skips
  total=$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$log" | tail -1)
  fails=$(sed -n 's/.* \([0-9]*\) tests failed out of.*/\1/p' "$log" | tail -1)
  skips=$(grep -c '(Skipped)' "$log" || true)
  if [[ -z "$total" || -z "$fails" ]]; then  # ctest itself failed: no tests, bad arguments
    failed=$((failed + 1))
    return 0
  fi
  [[ $status -ne 0 && $fails -eq 0 ]] && fails=1
  passed=$((passed + total - fails - skips)) failed=$((failed + fails)) skipped=$((skipped + skips))
}

stage "optimised build"
configure release -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$root/build/release" -j"$jobs"
run_ctest release

stage "AddressSanitizer + UndefinedBehaviorSanitizer build"
configure asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLRODOM_SANITIZE=address,undefined \
  -DLRODOM_BENCH=OFF
cmake --build "$root/build/asan" -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 run_ctest asan

stage "ThreadSanitizer build of the SPSC ring and the input merger"
configure tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLRODOM_SANITIZE=thread -DLRODOM_BENCH=OFF
cmake --build "$root/build/tsan" -j"$jobs" --target test_core_common test_core_input_merger
TSAN_OPTIONS=halt_on_error=1 run_ctest tsan -R 'SpscRing|InputMerger|StreamWatermark'

stage "fuzz targets, ${fuzz_seconds} s each"
CC=clang CXX=clang++ configure fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLRODOM_FUZZ=ON
cmake --build "$root/build/fuzz" -j"$jobs"
fuzzers=0
for target in "$root"/build/fuzz/test/fuzz/fuzz_*; do
  [[ -x "$target" && -f "$target" ]] || continue
  fuzzers=$((fuzzers + 1))
  name=$(basename "$target")
  corpus="$root/build/fuzz/corpus/$name"
  mkdir -p "$corpus"
  seeds="$root/test/fuzz/corpus/$name"
  [[ -d "$seeds" ]] && cp -r "$seeds/." "$corpus/"
  # -timeout: one input running longer than 10 s is a hang, reported as a failure.
  if (cd "$root/build/fuzz" && "$target" -max_total_time="$fuzz_seconds" -timeout=10 \
        -print_final_stats=1 \
        -artifact_prefix="$root/build/fuzz/$name-" "$corpus" >"$logs/$name.log" 2>&1); then
    echo "$name: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$logs/$name.log" |
                   grep -o '[0-9]*$') inputs, no crash"
    passed=$((passed + 1))
  else
    echo "$name: FAILED"; tail -40 "$logs/$name.log"
    failed=$((failed + 1))
  fi
done

if [[ $fuzzers -eq 0 ]]; then
  echo "no fuzz target was built"; failed=$((failed + 1))
fi

echo
echo "summary: $passed passed, $failed failed, $skipped skipped"
[[ $failed -eq 0 ]]
