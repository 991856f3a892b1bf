#!/usr/bin/env bash
# The CSV reader and verify at scale (issue 15): a synthetic certified
# reference of N rows (default 10^6) and a candidate with the same values,
# through capmob verify; prints the wall time and the peak memory (from
# /usr/bin/time when installed).  A benchmark, not a test.
# Usage: bench/csv-verify.sh [PATH/TO/capmob] [N]
set -eu
capmob=${1:-build/capmob}
n=${2:-1000000}
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
awk -v n="$n" 'BEGIN { print "b,re,re_rad,im,im_rad,certified";
                      for (i = 1; i <= n; i++) printf "%de-6,%.17g,1e-25,%.17g,1e-25,1\n", i, 1 / (i + 1), -1 / (i + 2) }' >"$d/ref.csv"
awk -F, 'NR == 1 { print "b,re,im"; next } { print $1 "," $2 "," $4 }' "$d/ref.csv" >"$d/cand.csv"
echo "rows: $n; reference $(du -h "$d/ref.csv" | cut -f1), candidate $(du -h "$d/cand.csv" | cut -f1)"
if [ -x /usr/bin/time ]; then
    /usr/bin/time -f "verify: %e s wall, %M KB peak memory" "$capmob" verify "$d/ref.csv" "$d/cand.csv" --rel-tol 1e-15 | tail -1
else
    start=$(date +%s.%N)
    "$capmob" verify "$d/ref.csv" "$d/cand.csv" --rel-tol 1e-15 | tail -1
    echo "verify: $(echo "$(date +%s.%N) - $start" | bc) s wall"
fi
