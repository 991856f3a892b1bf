#!/usr/bin/env bash
# capmob's commands under valgrind: no invalid reads or writes, no definite or
# indirect leaks (FLINT's caches are freed by flint_cleanup in every thread).
# Usage: valgrind.sh PATH/TO/capmob SOURCE_DIR
set -u
capmob=$1 src=$2
pass=0 fail=0
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
vg() {
    if valgrind -q --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite,indirect \
           "$capmob" "$@" >"$d/out" 2>"$d/err"; then pass=$((pass + 1))
    else rc=$?; if [ $rc -eq 9 ] || grep -q "==[0-9]*==" "$d/err"; then
            fail=$((fail + 1)); echo "FAIL: valgrind capmob $*"; head -40 "$d/err"
         else pass=$((pass + 1)); fi   # a refused input: a clean non-zero exit is fine
    fi
}
command -v valgrind >/dev/null || { echo "valgrind.sh: valgrind is not installed"; echo "0 passed, 1 failed"; exit 1; }
vg eval self b=1/10 h=1/5 beta=1 EB=1 --digits 20
vg eval ur h=1/5 beta=1 theta=pi/3 phase=pi/2
vg eval utheta h=1/5 alpha=inf theta=1/2
vg eval pair h=1/5 beta=1
vg eval planar-self b=1/10 h=1/5 beta=1 EB=1
vg eval self a=1e-6 b=1e-7 h=2e-7 eta=1e-3 kS=5e-6 f=10
vg eval self b=1 h=1/5 beta=1
vg eval self b=1/10 h=1/5 beta=nan
vg sweep self b=1/10 h=1/5 --list beta=1,2 --digits 10
vg peaks b=1/10 h=1/5 --digits 6
vg terms b=1/10 h=1/5 beta=1 --eps 1e-6
cat >"$d/s.ini" <<'INI'
[scene]
quantities = self, ur, utheta, pair
digits = 12
[grid]
b = 1/10
h = 1/5
beta = 1, 2
theta = 0, pi/2
INI
vg run "$d/s.ini" -o "$d/out1" --jobs 2 --no-progress
vg check "$d/out1"
"$capmob" sweep self b=1/10 h=1/5 --list beta=1,2 --digits 20 >"$d/ref.csv"
vg verify "$d/ref.csv" "$d/ref.csv"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
