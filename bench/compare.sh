#!/usr/bin/env bash
# Side by side in one run: capmob's certified self-mobility (median compute time,
# start-up excluded) against a plain mpmath loop over the same series with the
# same number of terms at 35 digits (bench/mpmath_self.py; needs python3 with
# mpmath: Debian package python3-mpmath).  b = 1/10, h = 2b, beta = 1, C = 1.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
capmob=${1:-$here/../build/capmob}
# the first table: case,b,h,beta,EB,digits,method,terms,prec,median_seconds,runs
line=$("$capmob" bench | awk -F, '$2=="1/10" && $5=="0" && $6=="30" && $7=="auto"')
terms=$(echo "$line" | cut -d, -f8)
t_arb=$(echo "$line" | cut -d, -f10)
read -r _ t_mp < <(python3 "$here/mpmath_self.py" 1/10 1 "$terms" 7 | awk '{print $1, $NF}')
echo "engine,terms,median_seconds"
echo "capmob arb (30 digits, certified),$terms,$t_arb"
echo "mpmath loop (35 digits, no bound),$terms,$t_mp"
python3 -c "print('speed-up: %.0fx' % ($t_mp / $t_arb))"
