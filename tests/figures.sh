#!/usr/bin/env bash
# The paper's figures from the golden tables (tools/figures.sh): nine PNG
# files (checked by their magic bytes), each with its curves (gnuplot warns
# of a column or a selection that matches nothing, which fails here: the
# script once read the tables of format 0 and drew empty axes).
# Usage: figures.sh SOURCE_DIR
set -u
src=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
command -v gnuplot >/dev/null || { echo "FAIL: gnuplot is not installed (tools/install-deps.sh --test installs it)"; exit 1; }
pass=0 fail=0
"$src/tools/figures.sh" "$d" >"$d/log" 2>&1 || { echo "FAIL: figures.sh: $(cat "$d/log")"; exit 1; }
if grep -qi "warning\|error\|no valid points\|all points" "$d/log"; then
    fail=$((fail + 1)); echo "FAIL: gnuplot said: $(cat "$d/log")"
else pass=$((pass + 1)); fi
for f in fig2 fig3 fig4 fig5a fig5b fig6a fig6b fig7 fig8; do
    if [ "$(head -c 8 "$d/$f.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] && [ "$(wc -c <"$d/$f.png")" -gt 20000 ]; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1)); echo "FAIL: $f.png is not a drawn PNG ($(wc -c <"$d/$f.png" 2>/dev/null) bytes)"
    fi
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
