#!/usr/bin/env bash
# Installs the built tree into a temporary prefix, builds a consumer project with
# find_package(teletwin) against it, and runs it on an installed model.
set -euo pipefail
build_dir="$1"; src_dir="$2"; work="$3"; flags="${4:-}"   # flags: the build's sanitizer flags, if any
# cxx: the build's C++ compiler; the consumer uses the same one, since Eigen's allocation scheme in
# inline code depends on the compiler's macros (gcc defines __SANITIZE_ADDRESS__, clang 14 does not)
cxx="${5:-}"
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/teletwin"
test -f "$work/prefix/lib/cmake/teletwin/teletwinConfig.cmake"
cmake -S "$src_dir/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
      ${cxx:+-DCMAKE_CXX_COMPILER="$cxx"} -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >/dev/null
cmake --build "$work/consumer" -j2 >/dev/null
model=$(ls "$work"/prefix/share/teletwin/models/robots/*.xml | head -n 1)
out=$("$work/consumer/consumer" "$model")
echo "$out"
echo "$out" | grep -q "joints"
echo "$out" | grep -q "robot drivers"
# the installed CLI finds its installed data
"$work/prefix/bin/teletwin" list | grep -q "robots:"
echo "install ok"
