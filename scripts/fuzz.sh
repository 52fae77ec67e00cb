#!/usr/bin/env bash
# Runs each libFuzzer target of a build folder for a bounded time on its committed seed corpus
# (fuzz/corpus/<name>/, read only: new inputs go to a scratch folder), two at a time, and prints
# one line per target: runs, executions per second, coverage reached and the verdict. Any crash,
# hang (-timeout), leak or sanitizer report fails the run; its input is kept under
# BUILD/fuzz-artifacts/ (add it to the corpus and to tests/bad_input once fixed).
#   scripts/fuzz.sh BUILD_DIR SECONDS_PER_TARGET [TARGET...]
# The seed is fixed (-seed=1), so a run repeats exactly what CI did.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:?usage: scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]}"
seconds="${2:?usage: scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]}"
shift 2
targets=("$@")
if [ "${#targets[@]}" -eq 0 ]; then
  for d in "$here"/fuzz/corpus/*/; do targets+=("fuzz_$(basename "$d")"); done
fi
jobs="${TELETWIN_FUZZ_JOBS:-2}"
art="$build/fuzz-artifacts"
mkdir -p "$art"

run_one() {
  local t="$1" name="${1#fuzz_}" bin="$build/fuzz/$1"
  local log="$art/$t.log" scratch
  if [ ! -x "$bin" ]; then echo "$t: FAILED (not built: $bin)" > "$art/$t.summary"; return; fi
  scratch="$(mktemp -d)"
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS="suppressions=$here/tests/sanitizers/lsan.supp:print_suppressions=0" \
    "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -seed=1 -print_final_stats=1 \
    -artifact_prefix="$art/$t-" "$scratch" "$here/fuzz/corpus/$name" > "$log" 2>&1
  local rc=$?
  rm -rf "$scratch"
  local runs eps cov
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  if [ $rc -eq 0 ]; then
    printf '%-16s ok      %9s runs %7s/s  cov %s\n' "$t" "${runs:-?}" "${eps:-?}" "${cov:-?}" > "$art/$t.summary"
  else
    printf '%-16s FAILED  exit %s, see %s\n' "$t" "$rc" "$log" > "$art/$t.summary"
  fi
}
export -f run_one
export build seconds here art
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'
status=0
for t in "${targets[@]}"; do
  cat "$art/$t.summary"
  grep -q FAILED "$art/$t.summary" && status=1
done
exit $status
