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

# cols FILE NAME...: the named columns of a CSV, in that order (awk by header)
cols() {
    local f=$1; shift
    awk -F, -v want="$*" 'NR == 1 { n = split(want, w, " "); for (i = 1; i <= NF; i++) idx[$i] = i
                                    for (k = 1; k <= n; k++) if (!(w[k] in idx)) { print "no column " w[k] > "/dev/stderr"; exit 1 } }
                          { line = ""; for (k = 1; k <= n; k++) line = line (k > 1 ? "," : "") (NR == 1 ? w[k] : $(idx[w[k]])); print line }' "$f"
}

"$capmob" sweep self b=1/10 h=1/5 C=1 EB=1 --log beta=1e-2:1e2:5 --digits 30 >"$dir/ref.csv" || bad "sweep"
# the candidate: the inputs that vary or matter and the correctly rounded doubles as re, im
cols "$dir/ref.csv" b h C EB beta re_double im_double | sed '1s/re_double,im_double/re,im/' >"$dir/copy.csv"
head -1 "$dir/ref.csv" | grep -q '^b,h,C,beta,EB,betaB,alpha_re,alpha_im,alphaB_re,alphaB_im,re,re_rad,im,im_rad,terms,prec,tail_bound,re_double,im_double,re_double_ok,im_double_ok,certified,' \
    && ok || bad "layout of the sweep table changed: $(head -1 "$dir/ref.csv")"
expect 0 "$dir/ref.csv" "$dir/copy.csv"
expect 0 "$dir/ref.csv" "$dir/copy.csv" --max-ulps 0.5          # correctly rounded: within half an ulp
(head -1 "$dir/copy.csv"; tail -n +2 "$dir/copy.csv" | tac) >"$dir/reordered.csv"
expect 0 "$dir/ref.csv" "$dir/reordered.csv"
# a spreadsheet's export: a UTF-8 byte order mark and CRLF line ends (issue 15)
printf '\357\273\277' >"$dir/bom.csv"; sed 's/$/\r/' "$dir/copy.csv" >>"$dir/bom.csv"
expect 0 "$dir/ref.csv" "$dir/bom.csv"
sed 's|^1e-1,2e-1,|1/10,0.2,|' "$dir/copy.csv" >"$dir/decimal.csv"  # the same inputs, written otherwise
grep -q '^1/10,0.2,' "$dir/decimal.csv" && ok || bad "the decimal candidate: $(head -2 "$dir/decimal.csv")"
expect 0 "$dir/ref.csv" "$dir/decimal.csv"
awk -F, 'NR == 1 { print; next } { printf "%s,%s,%s,%s,%s,%a,%a\n", $1, $2, $3, $4, $5, $6, $7 }' "$dir/copy.csv" \
    >"$dir/hex.csv" 2>/dev/null
if grep -q 0x "$dir/hex.csv"; then expect 0 "$dir/ref.csv" "$dir/hex.csv"; else ok; fi
# one value perturbed by 1e-9 relative
awk -F, 'NR == 3 { printf "%s,%s,%s,%s,%s,%.17g,%s\n", $1, $2, $3, $4, $5, $6 * (1 + 1e-9), $7; next } { print }' \
    "$dir/copy.csv" >"$dir/perturbed.csv"
expect 1 "$dir/ref.csv" "$dir/perturbed.csv"
grep -q "FAIL" "$dir/out" && grep -q "^value: b=1e-1 h=2e-1 C=1e0 beta=1e-1 EB=1e0, re:" "$dir/out" && ok \
    || bad "the failure names the row's inputs: $(cat "$dir/out")"
grep -q "tolerance: rel 1e-12, abs 0" "$dir/out" && ok || bad "tolerances as decimals: $(cat "$dir/out")"
grep -q "^values: compared 10, passed 9, beyond the tolerance 1" "$dir/out" && grep -q "^rows: reference 5, candidate 5, compared 5" "$dir/out" \
    && ok || bad "values and rows counted apart: $(cat "$dir/out")"
expect 0 "$dir/ref.csv" "$dir/perturbed.csv" --rel-tol 1e-8     # within a looser tolerance
head -n -1 "$dir/copy.csv" >"$dir/missing.csv"
expect 1 "$dir/ref.csv" "$dir/missing.csv"
expect 0 "$dir/ref.csv" "$dir/missing.csv" --subset              # only the rows the candidate has
(cat "$dir/copy.csv"; echo "1/10,1/5,1,1,7,0.1,0.1") >"$dir/extra.csv"
expect 1 "$dir/ref.csv" "$dir/extra.csv"
expect 1 "$dir/ref.csv" "$dir/extra.csv" --subset               # an unmatched row fails a subset too
(cat "$dir/copy.csv"; tail -1 "$dir/copy.csv") >"$dir/dup.csv"
expect 1 "$dir/ref.csv" "$dir/dup.csv"
# numpy's %.17g and 10**k inputs (issue 14): unmatched exactly, with the hint; matched as doubles
awk -F, 'BEGIN { OFS = "," } NR == 1 { print; next } { $1 = "0.10000000000000001"; $2 = "0.20000000000000001"; print }' \
    "$dir/copy.csv" >"$dir/numpy.csv"
expect 1 "$dir/ref.csv" "$dir/numpy.csv"
grep -q "match-inputs double" "$dir/out" && ok || bad "the unmatched rows suggest --match-inputs double: $(cat "$dir/out")"
expect 0 "$dir/ref.csv" "$dir/numpy.csv" --match-inputs double
expect 2 "$dir/ref.csv" "$dir/numpy.csv" --match-inputs float
# a candidate without a column that tells rows apart is refused; constant ones may be left out
cols "$dir/ref.csv" beta re_double im_double | sed '1s/re_double,im_double/re,im/' >"$dir/short.csv"
expect 0 "$dir/ref.csv" "$dir/short.csv"
cols "$dir/ref.csv" b re_double im_double | sed '1s/re_double,im_double/re,im/' >"$dir/nobeta.csv"
expect 2 "$dir/ref.csv" "$dir/nobeta.csv"
grep -q "no column h, C, beta," "$dir/out" && grep -q "cannot be told apart" "$dir/out" && ok || bad "the missing column named: $(cat "$dir/out")"
# the report as JSON and JUnit XML, in a file (-o), the same verdict
expect 1 "$dir/ref.csv" "$dir/perturbed.csv" --format json -o "$dir/report.json"
python3 -c "import json,sys; d = json.load(open(sys.argv[1])); assert d['result'] == 'FAIL' and d['values']['beyond_tolerance'] == 1 \
and d['failures'][0]['inputs'].startswith('b=1e-1'), d" "$dir/report.json" && ok || bad "the JSON report"
expect 1 "$dir/ref.csv" "$dir/perturbed.csv" --format junit -o "$dir/report.xml"
python3 -c "import sys, xml.etree.ElementTree as E; s = E.parse(sys.argv[1]).getroot().find('testsuite'); \
assert s.get('tests') == '5' and s.get('failures') == '1' and len(s.findall('testcase/failure')) == 1" "$dir/report.xml" \
    && ok || bad "the JUnit report: $(cat "$dir/report.xml")"
[ ! -s "$dir/out" ] && ok || bad "-o leaves stdout empty: $(cat "$dir/out")"
expect 2 "$dir/ref.csv" "$dir/copy.csv" --format yaml
# --declined-ok: a decline needs an estimate that covers the error and is at most --declined-max |z|
awk -F, 'NR == 1 { print $0 ",re_err_est,im_err_est"; next } { print $0 ",1e-20,1e-20" }' "$dir/copy.csv" >"$dir/est.csv"
expect 0 "$dir/ref.csv" "$dir/est.csv" --declined-ok
awk -F, 'BEGIN { OFS = "," } NR == 1 { print; next } NR == 2 { $6 = 12345; $7 = -999; $8 = "1e300"; $9 = "1e300" } { print }' \
    "$dir/est.csv" >"$dir/shrug.csv"
expect 1 "$dir/ref.csv" "$dir/shrug.csv" --declined-ok
grep -q "above the decline limit" "$dir/out" && ok || bad "a decline with radius 1e300 refused: $(cat "$dir/out")"
awk -F, 'BEGIN { OFS = "," } NR == 1 { print; next } NR == 2 { $6 = sprintf("%.17g", $6 * (1 + 1e-8)); $8 = "1e-7" } { print }' \
    "$dir/est.csv" >"$dir/honest.csv"
expect 0 "$dir/ref.csv" "$dir/honest.csv" --declined-ok
awk -F, 'BEGIN { OFS = "," } NR == 1 { print; next } NR == 2 { $6 = sprintf("%.17g", $6 * (1 + 1e-8)); $8 = "2e-12" } { print }' \
    "$dir/est.csv" >"$dir/liar.csv"
expect 1 "$dir/ref.csv" "$dir/liar.csv" --declined-ok
# --estimates: an estimate below its value's error fails, even within the tolerance
awk -F, 'BEGIN { OFS = "," } NR == 1 { print; next } NR == 2 { $6 = sprintf("%.17g", $6 * (1 + 1e-14)) } { print }' \
    "$dir/est.csv" >"$dir/small.csv"
expect 0 "$dir/ref.csv" "$dir/small.csv"
expect 1 "$dir/ref.csv" "$dir/small.csv" --estimates
grep -q "is below the error" "$dir/out" && ok || bad "--estimates names the value: $(cat "$dir/out")"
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
awk -F, 'BEGIN { OFS = "," } NR > 1 { $22 = 0 } { print }' "$dir/ref.csv" >"$dir/uncert.csv"
expect 2 "$dir/uncert.csv" "$dir/copy.csv"
grep -q "not certified" "$dir/out" && ok || bad "uncertified reference: $(cat "$dir/out")"
expect 0 "$dir/uncert.csv" "$dir/copy.csv" --allow-uncertified
awk -F, 'BEGIN { OFS = "," } NR == 3 { $11 = "abc" } { print }' "$dir/ref.csv" >"$dir/refabc.csv"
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
