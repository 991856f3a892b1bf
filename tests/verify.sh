#!/usr/bin/env bash
# capmob verify: an exact copy passes, a reordered copy passes, equal inputs
# written differently (0.1 vs 1/10) and hex doubles pass; a value perturbed by
# 1e-9 relative in one row fails, a missing row fails, an unmatched row fails,
# and bad files are refused.  Usage: verify.sh PATH/TO/capmob
set -u
capmob=$1
pass=0 fail=0
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
expect() {   # expect RC ARGS...: capmob verify exits with RC
    local want=$1; shift
    "$capmob" verify "$@" >"$dir/out" 2>&1
    local rc=$?
    [ $rc -eq "$want" ] && ok || { bad "verify $* -> rc=$rc, want $want"; cat "$dir/out"; }
}

"$capmob" sweep self b=1/10 h=1/5 C=1 EB=1 --log beta=1e-2:1e2:5 --digits 30 >"$dir/ref.csv" || bad "sweep"
# the candidate: the inputs and the correctly rounded doubles as re, im
awk -F, 'NR == 1 { print "b,h,C,EB,beta,re,im"; next } { print $1","$2","$3","$4","$5","$14","$15 }' \
    "$dir/ref.csv" >"$dir/copy.csv"
head -1 "$dir/ref.csv" | grep -q '^b,h,C,EB,beta,re,re_rad,im,im_rad,terms,seconds,prec,tail_bound,re_double,im_double,' \
    && ok || bad "layout of the sweep table changed: $(head -1 "$dir/ref.csv")"
expect 0 "$dir/ref.csv" "$dir/copy.csv"
expect 0 "$dir/ref.csv" "$dir/copy.csv" --max-ulps 0.5          # correctly rounded: within half an ulp
(head -1 "$dir/copy.csv"; tail -n +2 "$dir/copy.csv" | tac) >"$dir/reordered.csv"
expect 0 "$dir/ref.csv" "$dir/reordered.csv"
# a spreadsheet's export: a UTF-8 byte order mark and CRLF line ends (issue 15)
printf '\357\273\277' >"$dir/bom.csv"; sed 's/$/\r/' "$dir/copy.csv" >>"$dir/bom.csv"
expect 0 "$dir/ref.csv" "$dir/bom.csv"
sed 's|^1/10,1/5,|0.1,0.2,|' "$dir/copy.csv" >"$dir/decimal.csv"  # the same inputs, as decimals
expect 0 "$dir/ref.csv" "$dir/decimal.csv"
awk -F, 'NR == 1 { print; next } { printf "%s,%s,%s,%s,%s,%a,%a\n", $1, $2, $3, $4, $5, $6, $7 }' "$dir/copy.csv" \
    >"$dir/hex.csv" 2>/dev/null
if grep -q 0x "$dir/hex.csv"; then expect 0 "$dir/ref.csv" "$dir/hex.csv"; else ok; fi
# one value perturbed by 1e-9 relative
awk -F, 'NR == 3 { printf "%s,%s,%s,%s,%s,%.17g,%s\n", $1, $2, $3, $4, $5, $6 * (1 + 1e-9), $7; next } { print }' \
    "$dir/copy.csv" >"$dir/perturbed.csv"
expect 1 "$dir/ref.csv" "$dir/perturbed.csv"
grep -q "FAIL" "$dir/out" && grep -q "beta=" "$dir/out" && ok || bad "the failure names the row's inputs"
expect 0 "$dir/ref.csv" "$dir/perturbed.csv" --rel-tol 1e-8     # within a looser tolerance
head -n -1 "$dir/copy.csv" >"$dir/missing.csv"
expect 1 "$dir/ref.csv" "$dir/missing.csv"
(cat "$dir/copy.csv"; echo "1/10,1/5,1,1,7,0.1,0.1") >"$dir/extra.csv"
expect 1 "$dir/ref.csv" "$dir/extra.csv"
(cat "$dir/copy.csv"; tail -1 "$dir/copy.csv") >"$dir/dup.csv"
expect 1 "$dir/ref.csv" "$dir/dup.csv"
# bad usage and files
expect 2 "$dir/ref.csv"
expect 2 "$dir/ref.csv" "$dir/nonexistent.csv"
printf 'a,b\n1\n' >"$dir/ragged.csv"
expect 2 "$dir/ref.csv" "$dir/ragged.csv"
expect 2 "$dir/copy.csv" "$dir/copy.csv"                          # not a certified table
expect 2 "$dir/ref.csv" "$dir/copy.csv" --rel-tol -1
# nothing fools it (issue 14): a reference that is not certified (an estimating
# engine's table passed without a word), a reference cell that is not a number
# (a stale value from the row before was used), a column twice (the first was
# read), header-only files (PASS), a candidate cell that is text
sed '1!s/,1,direct$/,0,direct/' "$dir/ref.csv" >"$dir/uncert.csv"
expect 2 "$dir/uncert.csv" "$dir/copy.csv"
grep -q "not certified" "$dir/out" && ok || bad "uncertified reference: $(cat "$dir/out")"
expect 0 "$dir/uncert.csv" "$dir/copy.csv" --allow-uncertified
awk -F, 'BEGIN { OFS = "," } NR == 3 { $6 = "abc" } { print }' "$dir/ref.csv" >"$dir/refabc.csv"
expect 2 "$dir/refabc.csv" "$dir/copy.csv"
grep -q "row 3, column 're': 'abc'" "$dir/out" && ok || bad "reference cell named: $(cat "$dir/out")"
awk -F, 'NR == 1 { print $0 ",re"; next } { print $0 ",12345" }' "$dir/copy.csv" >"$dir/twore.csv"
expect 2 "$dir/ref.csv" "$dir/twore.csv"
grep -q "appears twice" "$dir/out" && ok || bad "a column twice: $(cat "$dir/out")"
head -1 "$dir/ref.csv" >"$dir/ref0.csv"; head -1 "$dir/copy.csv" >"$dir/copy0.csv"
expect 2 "$dir/ref0.csv" "$dir/copy0.csv"
awk -F, 'BEGIN { OFS = "," } NR == 2 { $6 = "abc" } { print }' "$dir/copy.csv" >"$dir/candabc.csv"
expect 2 "$dir/ref.csv" "$dir/candabc.csv"
awk -F, 'BEGIN { OFS = "," } NR == 2 { $6 = "nan" } { print }' "$dir/copy.csv" >"$dir/candnan.csv"
expect 1 "$dir/ref.csv" "$dir/candnan.csv"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
