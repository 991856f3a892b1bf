#!/usr/bin/env bash
# A run directory is all or nothing (issue 15, docs/security.md): a target
# that exists and is not empty is refused (an old run's tables had stayed
# beside the new ones) unless --force, which replaces it whole; a full file
# system leaves no directory (it had left self.csv without a manifest); a
# link planted where a temporary file would go is not followed; two runs
# into one directory do not mix; paths past 1100 characters work (names had
# been cut); merge is all or nothing too.
# Usage: outdir.sh PATH/TO/capmob
set -u
capmob=$1
pass=0 fail=0
d=$(mktemp -d)
trap 'umount "$d/full" 2>/dev/null; rm -rf "$d"' EXIT
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
export SOURCE_DATE_EPOCH=1700000000
printf '[scene]\nquantities = self, pair\ndigits = 12\n[grid]\nb = 0.1\nh = 0.2\nbeta = 1, 2\n' >"$d/a.ini"
printf '[scene]\nquantities = self\ndigits = 12\n[grid]\nb = 0.1\nh = 0.3\nbeta = 1, 3\n' >"$d/b.ini"

"$capmob" run "$d/a.ini" -o "$d/out" --no-progress 2>"$d/err" && ok || bad "run: $(cat "$d/err")"
cp -r "$d/out" "$d/out.before"
"$capmob" run "$d/b.ini" -o "$d/out" --no-progress 2>"$d/err" && bad "a run into a non-empty directory" \
    || { grep -q "not empty" "$d/err" && diff -r "$d/out" "$d/out.before" >/dev/null && ok || bad "refusal: $(cat "$d/err")"; }
"$capmob" run "$d/b.ini" -o "$d/out" --force --no-progress 2>"$d/err" && ok || bad "--force: $(cat "$d/err")"
[ ! -e "$d/out/pair.csv" ] && [ -f "$d/out/self.csv" ] && grep -q '"b.ini"' "$d/out/manifest.json" \
    && ok || bad "--force left the old run's tables beside the new: $(ls "$d/out")"
ls -a "$d" | grep -q 'capmob-' && bad "a staging directory was left: $(ls -a "$d")" || ok
mkdir "$d/empty"
"$capmob" run "$d/a.ini" -o "$d/empty" --no-progress 2>"$d/err" && [ -f "$d/empty/manifest.json" ] && ok \
    || bad "an empty directory is taken: $(cat "$d/err")"
# a planted link: the old run's directory holds DIR/self.csv.tmp -> victim
echo "precious" >"$d/victim"
mkdir "$d/planted"; ln -s "$d/victim" "$d/planted/self.csv.tmp"; ln -s "$d/victim" "$d/planted/manifest.json.tmp"
"$capmob" run "$d/a.ini" -o "$d/planted" --no-progress 2>/dev/null && bad "a non-empty directory (planted links) accepted" || ok
"$capmob" run "$d/a.ini" -o "$d/planted" --force --no-progress 2>"$d/err" && ok || bad "--force over planted links: $(cat "$d/err")"
[ "$(cat "$d/victim")" = "precious" ] && ok || bad "the planted link was followed: $(cat "$d/victim")"
[ -f "$d/planted/self.csv" ] && [ ! -L "$d/planted/self.csv.tmp" ] && ok || bad "the run under --force: $(ls -la "$d/planted")"
# a long path (over 1100 characters: names had been cut, 'check' passed)
long="$d/$(printf 'a%.0s' {1..200})/$(printf 'b%.0s' {1..200})/$(printf 'c%.0s' {1..200})/$(printf 'd%.0s' {1..200})/$(printf 'e%.0s' {1..200})/$(printf 'f%.0s' {1..100})"
"$capmob" run "$d/a.ini" -o "$long" --no-progress 2>"$d/err" && [ -f "$long/self.csv" ] && [ -f "$long/manifest.json" ] \
    && "$capmob" check "$long" >/dev/null && ok || bad "a path of ${#long} characters: $(cat "$d/err")"
# two runs into one directory at once: one wins whole, the other writes nothing
"$capmob" run "$d/a.ini" -o "$d/race" --no-progress 2>"$d/e1" & p1=$!
"$capmob" run "$d/b.ini" -o "$d/race" --no-progress 2>"$d/e2" & p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
if [ $r1 -eq 0 ] && [ $r2 -eq 0 ]; then bad "both runs into one directory succeeded"
elif [ $r1 -ne 0 ] && [ $r2 -ne 0 ]; then bad "neither run succeeded: $(cat "$d/e1" "$d/e2")"
else
    want=$([ $r1 -eq 0 ] && echo a.ini || echo b.ini)
    n=$(ls "$d/race" | wc -l)
    grep -q "\"$want\"" "$d/race/manifest.json" && [ "$n" -eq $([ "$want" = a.ini ] && echo 3 || echo 2) ] \
        && ok || bad "the race mixed two runs: $(ls "$d/race")"
fi
# a full file system: nothing at all is left (self.csv had stayed without a manifest)
mkdir -p "$d/full"
if mount -t tmpfs -o size=64k tmpfs "$d/full" 2>/dev/null; then
    "$capmob" run "$d/a.ini" -o "$d/full/fig" --no-progress 2>/dev/null
    printf '[scene]\nquantities = self\ndigits = 30\n[grid]\nb = 0.1\nh = 0.2\nbeta = log 1e-3 1e3 400\n' >"$d/big.ini"
    head -c 40000 /dev/zero >"$d/full/filler"
    "$capmob" run "$d/big.ini" -o "$d/full/big" --no-progress 2>"$d/err" && bad "a run onto a full file system succeeded" \
        || { [ ! -e "$d/full/big" ] && ! ls -a "$d/full" | grep -q capmob- && ok || bad "a full file system left: $(ls -a "$d/full" "$d/full/big" 2>&1)"; }
    umount "$d/full"
else
    echo "SKIP: the full file system (mount -t tmpfs needs root)"
fi
# merge: a non-empty output is refused, a failed merge leaves nothing
"$capmob" run "$d/a.ini" -o "$d/s1" --shard 1/2 --no-progress 2>/dev/null
"$capmob" run "$d/a.ini" -o "$d/s2" --shard 2/2 --no-progress 2>/dev/null
"$capmob" merge "$d/s1" "$d/s2" -o "$d/out" 2>"$d/err" && bad "merge into a non-empty directory" || ok
"$capmob" merge "$d/s1" -o "$d/m1" 2>/dev/null && bad "merge of one shard of two" || { [ ! -e "$d/m1" ] && ok || bad "a failed merge left $(ls "$d/m1")"; }
"$capmob" merge "$d/s1" "$d/s2" -o "$d/m2" 2>"$d/err" && diff -r "$d/m2" "$d/empty" >/dev/null && ok \
    || bad "merge: $(cat "$d/err"; diff -r "$d/m2" "$d/empty" | head -3)"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
