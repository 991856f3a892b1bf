#!/usr/bin/env bash
# The whole test suite again, in a build with AddressSanitizer and
# UndefinedBehaviorSanitizer (any report is fatal, leaks included).
# Usage: sanitizers.sh SOURCE_DIR
set -eu
src=$1
b=$(mktemp -d)
trap 'rm -rf "$b"' EXIT
cmake -S "$src" -B "$b" -DCAPMOB_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug >"$b/cmake.log" 2>&1 || { cat "$b/cmake.log"; exit 1; }
cmake --build "$b" -j2 >"$b/build.log" 2>&1 || { tail -30 "$b/build.log"; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# everything but the hardening tests themselves (no recursion)
ctest --test-dir "$b" -j2 --output-on-failure -LE hardening
