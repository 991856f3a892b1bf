#!/usr/bin/env bash
# The tables as other tools read them (docs/table-format.md): every golden
# table of reference_data/ and fresh tables of sweep and run (fractions, pi,
# physical inputs, an estimating engine) through Python float(), numpy,
# C strtod and gnuplot (tests/table_readers.py).
# Usage: table-readers.sh PATH/TO/capmob PATH/TO/strtod-cells SOURCE_DIR
set -u
capmob=$1 checker=$2 src=$3
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
py=python3
for p in /usr/bin/python3 python3; do
    if "$p" -c "import numpy" 2>/dev/null; then py=$p; break; fi
done
"$capmob" sweep ur h=1/5 C=1/3 beta=1 EB=2/3 --list theta=0,pi/3,1/7,pi --digits 20 >"$d/ur.csv" || exit 1
"$capmob" sweep self b=1/10 h=1/5 --log beta=1e-8:1e4:7 --digits 20 --timing >"$d/self.csv" || exit 1
"$capmob" sweep self a=1e-6 b=1e-7 h=2e-7 eta=1e-3 kS=5e-6 kB=2e-19 --log f=1:1e6:4 --digits 20 >"$d/phys.csv" || exit 1
"$capmob" sweep self b=1/10 h=1/5 --log beta=1e-3:1e3:5 --engine double --digits 12 >"$d/double.csv" || exit 1
mkdir -p "$d/run"
cat >"$d/s.ini" <<'INI'
[scene]
quantities = self, pair, planar-self
digits = 20
[grid]
b = 1/3, 0.1
h_over_b = 2
beta = 1/7, 1e5
EB = 0, 2/3
INI
"$capmob" run "$d/s.ini" -o "$d/run/out" --no-progress || exit 1
"$capmob" run "$d/s.ini" -o "$d/run/double" --engine double --no-progress || exit 1
cat >"$d/p.ini" <<'INI'
[scene]
quantities = self, ur
digits = 20
[grid]
a = 1e-6
b = 1e-7
h = 2e-7
eta = 1e-3
kS = 5e-6
kB = 2e-19
theta = pi/4
f = 1, 1e3
INI
"$capmob" run "$d/p.ini" -o "$d/run/phys" --no-progress || exit 1
exec "$py" "$src/tests/table_readers.py" "$checker" "$src"/reference_data/*/*.csv \
    "$d"/run/out/*.csv "$d"/run/double/*.csv "$d"/run/phys/*.csv "$d/ur.csv" "$d/self.csv" "$d/phys.csv" "$d/double.csv"
