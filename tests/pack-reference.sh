#!/usr/bin/env bash
# tools/pack-reference.sh is reproducible: two packs give the same bytes, the
# README beside the archive states that SHA-256, and the archive holds every
# golden table.  Usage: pack-reference.sh SOURCE_DIR
set -u
src=$1
pass=0 fail=0
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
a=$("$src/tools/pack-reference.sh" "$w/a") && b=$("$src/tools/pack-reference.sh" "$w/b") || { echo "FAIL: pack"; echo "0 passed, 1 failed"; exit 1; }
sa=${a##* } sb=${b##* }
[ "$sa" = "$sb" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: two packs differ: $sa $sb"; }
grep -q "SHA-256 $sa" "$w"/a/*.README && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: the README does not state $sa"; }
n_in=$(tar -tzf "$w"/a/*.tar.gz | grep -c '/reference_data/.*\.csv$')
n_src=$(find "$src/reference_data" -name '*.csv' | wc -l)
[ "$n_in" -eq "$n_src" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: $n_in tables packed of $n_src"; }
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
