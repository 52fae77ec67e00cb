#!/usr/bin/env bash
# A compiler launcher that records each compile's CPU seconds (user + system), to see where the
# build's time goes (CPU time, not wall time: the machine may be shared):
#   TELETWIN_TU_TIMES=/tmp/tu.log cmake -S . -B build-prof -DCMAKE_CXX_COMPILER_LAUNCHER=$PWD/scripts/tu-time.sh
#   cmake --build build-prof -j2; sort -rn /tmp/tu.log | head
# Each line of the log: CPU seconds, peak RSS in KiB, the source file (or the output for a link).
set -u
log="${TELETWIN_TU_TIMES:-/tmp/teletwin-tu-times.log}"
what=""
prev=""
for a in "$@"; do
  case "$prev" in -c) what="$a" ;; esac
  case "$a" in *.cpp|*.cc|*.c) what="$a" ;; esac
  prev="$a"
done
[ -z "$what" ] && what="$*"
tmp="$(mktemp)"
/usr/bin/time -o "$tmp" -f '%U %S %M' "$@"
rc=$?
read -r u s m < "$tmp" || true
rm -f "$tmp"
awk -v u="$u" -v s="$s" -v m="$m" -v w="$what" 'BEGIN { printf "%.2f %s %s\n", u + s, m, w }' >> "$log"
exit $rc
