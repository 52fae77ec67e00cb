#!/usr/bin/env bash
# teletwin quick start: install the Debian packages in deps/debian-packages.txt that are missing,
# build, then run either the default suite (`suite`) or the tests (`test`: the whole suite, then the
# sanitizer build's suites and the fuzz targets; CI runs this).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
mode="${1:-suite}"
build_dir="${TELETWIN_BUILD_DIR:-build}"
jobs="${TELETWIN_JOBS:-$(nproc)}"
# the Release suite runs one test more than there are cores: most of its time is waiting (real-time
# links, CLI start-ups), so a third test on 2 cores cuts CI's wall time by about a quarter; the
# sanitizer suites keep one per core (ASan's slowdown eats the real-time tests' margins)
test_jobs="${TELETWIN_TEST_JOBS:-$((jobs + 1))}"

mapfile -t wanted < <(grep -v '^\s*#' deps/debian-packages.txt | sed '/^\s*$/d')
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "quickstart: installing ${missing[*]}"
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y "${missing[@]}"
fi

# the test run leaves the benchmarks out (they are run by hand, never by ctest): CI's time goes to tests.
# Fresh builds compile in unity batches (TELETWIN_UNITY_BUILD): each heavy header once per batch.
bench=ON
[ "$mode" = test ] && bench=OFF
main_build() {
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DTELETWIN_BUILD_BENCH="$bench" -DTELETWIN_UNITY_BUILD=ON &&
    cmake --build "$build_dir" -j "$jobs"
}

# test mode: each step's status, wall and CPU seconds (the CPU time of the step's processes: what
# the step costs on a shared machine; CPU / cores is its idle wall time); every step runs, and any
# failed step fails the run
summary=()
failed=0
step() {
  local name="$1"
  shift
  echo "quickstart: == $name"
  local t0 c0 t1 c1 rc
  t0=$(date +%s.%N)
  c0=$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)
  rc=0
  "$@" || rc=$?
  t1=$(date +%s.%N)
  c1=$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)
  local verdict=ok
  [ $rc -ne 0 ] && verdict="FAILED (exit $rc)" && failed=1
  summary+=("$(awk -v n="$name" -v v="$verdict" -v w="$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" -v c="$(( (c1 - c0) / $(getconf CLK_TCK) ))" \
               'BEGIN { printf "%-40s %-18s %7.0f s wall %7d s CPU", n, v, w, c }')")
}

# the sanitizer build (clang, ASan + UBSan, -O1) serves both the `sanitize` test suites and the
# libFuzzer targets (docs/RELIABILITY.md "Sanitizers" and "Fuzzing")
san_dir="${TELETWIN_SANITIZE_BUILD_DIR:-build-sanitize}"
fuzz_seconds="${TELETWIN_FUZZ_SECONDS:-5}"
sanitize_build() {
  cmake -S . -B "$san_dir" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Sanitize \
        -DTELETWIN_SANITIZE=ON -DTELETWIN_FUZZ=ON -DTELETWIN_UNITY_BUILD=ON -DTELETWIN_BUILD_BENCH=OFF &&
    cmake --build "$san_dir" -j "$jobs" --target sanitize_suites fuzz_targets
}
# the real-time end-to-end runs of `teletwin serve` (ServeCli, MxtRsiServeCli) are left out under
# the sanitizers: their protocol code runs in-process in the same suites, and they time the
# 125 Hz-500 Hz links, which ASan's slowdown would make flaky
sanitize_tests() {
  ctest --test-dir "$san_dir" --output-on-failure -j "$jobs" -L sanitize -E '^(ServeCli|MxtRsiServeCli)\.' --no-tests=error
}

case "$mode" in
  suite) main_build && "$build_dir/teletwin" suite --out "${2:-results/suite}" ;;
  build) main_build ;;
  test)
    step "main build (Release)" main_build
    step "tests (ctest, all)" ctest --test-dir "$build_dir" --output-on-failure -j "$test_jobs" --no-tests=error
    step "sanitizer + fuzz build (clang)" sanitize_build
    step "tests under ASan+UBSan (-L sanitize)" sanitize_tests
    step "fuzz targets, ${fuzz_seconds} s each" scripts/fuzz.sh "$san_dir" "$fuzz_seconds"
    echo "quickstart: summary"
    for line in "${summary[@]}"; do echo "  $line"; done
    if [ $failed -ne 0 ]; then
      echo "quickstart: FAILED"
      exit 1
    fi
    echo "quickstart: all steps passed"
    ;;
  *) echo "usage: scripts/quickstart.sh [suite [OUT_DIR]|test|build]" >&2; exit 2 ;;
esac
