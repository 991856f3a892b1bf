#!/usr/bin/env bash
# An interrupted run leaves no table and no manifest (only, at most, a
# temporary file), and a rerun completes; two runs write the same bytes.
# Usage: kill.sh PATH/TO/capmob
set -u
capmob=$1
pass=0 fail=0
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
cat >"$d/s.ini" <<'INI'
[scene]
quantities = self
digits = 30
; the direct sum, which takes seconds here (the closed form would finish
; before the kill)
method = direct
[grid]
b = 1/5000, 1/10000
h_over_b = 2
beta = log 1e-4 1e2 12
INI
"$capmob" run "$d/s.ini" -o "$d/out" --jobs 2 --no-progress &
pid=$!
sleep 1
kill -9 $pid 2>/dev/null && ok || bad "the run finished before it could be killed: make the scene longer"
wait $pid 2>/dev/null
ls "$d/out"/*.csv "$d/out"/manifest.json >/dev/null 2>&1 && bad "a killed run left a table or a manifest: $(ls "$d/out")" || ok
export SOURCE_DATE_EPOCH=1700000000
"$capmob" run "$d/s.ini" -o "$d/out" --jobs 2 --no-progress && ok || bad "the rerun failed"
[ -f "$d/out/self.csv" ] && [ -f "$d/out/manifest.json" ] && ok || bad "the rerun wrote no table"
ls "$d/out" | grep -q '\.tmp$' && bad "temporary files left after a complete run" || ok
"$capmob" run "$d/s.ini" -o "$d/again" --jobs 1 --no-progress && cmp -s "$d/out/self.csv" "$d/again/self.csv" \
    && ok || bad "two runs (jobs 2 and 1) wrote different tables"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
