#!/usr/bin/env bash
# capmob run and merge: tables and manifest; identical bytes for --jobs 1 and
# 3; shards run under GNU parallel and merged give the unsharded bytes; merge
# refuses incomplete or foreign shards; bad scenes are refused with file, line
# and key, and leave no output.  Usage: run.sh PATH/TO/capmob
set -u
capmob=$1
pass=0 fail=0
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
export SOURCE_DATE_EPOCH=1700000000

cat >"$d/s.ini" <<'INI'
; a small scene: two quantities, two grids
[scene]
quantities = self, pair, ur, utheta
digits = 20
[grid]
b = 1/10, 1/50
h_over_b = 2
C = 1
beta = log 1e-2 1e2 4
theta = lin 0 pi 3
[grid bending]
b = 1/10
h = 1/5
EB = 1
beta = 1
theta = pi/2
model = bending
INI

"$capmob" run "$d/s.ini" -o "$d/j1" --jobs 1 --no-progress 2>"$d/err" && ok || bad "run --jobs 1: $(cat "$d/err")"
"$capmob" run "$d/s.ini" -o "$d/j3" --jobs 3 --no-progress 2>"$d/err" && ok || bad "run --jobs 3: $(cat "$d/err")"
for t in self pair ur utheta; do
    cmp -s "$d/j1/$t.csv" "$d/j3/$t.csv" && ok || bad "$t.csv differs between --jobs 1 and 3"
    [ "$(sha256sum <"$d/j1/$t.csv" | cut -c1-64)" = "$(grep -A4 "\"file\":\"$t.csv\"" "$d/j1/manifest.json" | grep sha256 | sed 's/.*"sha256":"\([0-9a-f]*\)".*/\1/')" ] \
        && ok || bad "$t.csv: the manifest's SHA-256 is not the file's"
done
# the same options in every spelling (issue 18): --output=DIR, -j N, -q
"$capmob" run "$d/s.ini" --output="$d/spell" -j 3 -q 2>"$d/err" && diff -r "$d/j1" "$d/spell" >/dev/null \
    && ok || bad "run --output=DIR -j 3 -q: $(cat "$d/err")"
"$capmob" check "$d/spell" -j 2 --every=5 >/dev/null 2>"$d/err" && ok || bad "check -j 2 --every=5: $(cat "$d/err")"
"$capmob" run "$d/s.ini" -o "$d/x" --jbos 2 2>"$d/err" && bad "--jbos accepted" || ok
"$capmob" evl self 2>"$d/err"; grep -q "did you mean 'eval'" "$d/err" && ok || bad "a mistyped command: $(cat "$d/err")"
"$capmob" -V | grep -q "^capmob [0-9]" && ok || bad "-V"
# reproducible (docs/table-format.md): with SOURCE_DATE_EPOCH two runs, in two
# directories, with other threads, are byte-identical directories; --timing
# adds timing.json and nothing else
diff -r "$d/j1" "$d/j3" >/dev/null && ok || bad "the runs with --jobs 1 and 3 differ: $(diff -r "$d/j1" "$d/j3" | head -5)"
"$capmob" run "$d/s.ini" -o "$d/t1" --jobs 2 --timing --no-progress 2>"$d/err" && ok || bad "run --timing: $(cat "$d/err")"
[ -f "$d/t1/timing.json" ] && [ ! -f "$d/j1/timing.json" ] && grep -q '"seconds"' "$d/t1/timing.json" \
    && ok || bad "timing.json only with --timing"
diff -r -x timing.json "$d/j1" "$d/t1" >/dev/null && ok || bad "--timing changed more than timing.json"
grep -q '"seconds"' "$d/j1/manifest.json" && bad "the manifest holds the wall time" || ok
grep -q '"format_version":1' "$d/j1/manifest.json" && grep -q '"engine":"arb"' "$d/j1/manifest.json" \
    && grep -q '"certified":true' "$d/j1/manifest.json" && grep -q '"rel_tol":"1e-20"' "$d/j1/manifest.json" \
    && grep -q '"columns":' "$d/j1/manifest.json" && grep -q '"DIR"' "$d/j1/manifest.json" \
    && ok || bad "manifest v1 fields: $(head -40 "$d/j1/manifest.json")"
"$capmob" run "$d/s.ini" -o "$d/e1" --engine double --no-progress 2>"$d/err" && grep -q '"certified":false' "$d/e1/manifest.json" \
    && grep -q '"engine":"double"' "$d/e1/manifest.json" && head -1 "$d/e1/self.csv" | grep -q ',re_err_est,' \
    && ok || bad "an estimating engine's run says so: $(cat "$d/err")"
ls "$d/j1" | grep -q '\.tmp$' && bad "a temporary file was left" || ok
# rows: self has 2 b x 4 beta (theta unused) + 1 = 9; pair drops b but h = 2b differs: 9; utheta 2x4x3 + 1 = 25
[ "$(($(wc -l <"$d/j1/self.csv") - 1))" -eq 9 ] && ok || bad "self rows: $(wc -l <"$d/j1/self.csv")"
[ "$(($(wc -l <"$d/j1/utheta.csv") - 1))" -eq 25 ] && ok || bad "utheta rows: $(wc -l <"$d/j1/utheta.csv")"
head -1 "$d/j1/self.csv" | grep -q '^b,h,C,beta,EB,betaB,alpha_re,alpha_im,alphaB_re,alphaB_im,re,re_rad,im,im_rad,' && ok || bad "self columns: $(head -1 "$d/j1/self.csv")"
grep -q '"text":' "$d/j1/manifest.json" && grep -q '"git_revision"' "$d/j1/manifest.json" \
    && grep -q '"mpfr"' "$d/j1/manifest.json" && grep -q '"date":"2023-11-14T22:13:20Z"' "$d/j1/manifest.json" \
    && ok || bad "manifest fields"
# model = bending: the row equals eval with alphaB = -6iB EB h^3/beta = -12i (1/5)^3/2 = -0.048i and no alpha
ref=$("$capmob" eval self b=1/10 h=1/5 alphaB=0,-0.048 --digits 20 | tail -1 | cut -d, -f1,3)
row=$(grep ',bending,' "$d/j1/self.csv" | cut -d, -f11,13)
[ -n "$row" ] && [ "$ref" = "$row" ] && ok || bad "model = bending row '$row' vs eval '$ref'"

# shards under GNU parallel, then merge
if command -v parallel >/dev/null; then
    parallel --will-cite "$capmob" run "$d/s.ini" --shard {}/3 -o "$d/shard{}" --no-progress ::: 1 2 3 && ok || bad "parallel shards"
    "$capmob" merge "$d/shard1" "$d/shard3" "$d/shard2" -o "$d/merged" && ok || bad "merge"
    for t in self pair ur utheta; do
        cmp -s "$d/j1/$t.csv" "$d/merged/$t.csv" && ok || bad "merged $t.csv differs from the unsharded run"
    done
    diff <(grep -v '"seconds"' "$d/j1/manifest.json") <(grep -v '"seconds"' "$d/merged/manifest.json") >/dev/null \
        && ok || bad "merged manifest differs from the unsharded one: $(diff "$d/j1/manifest.json" "$d/merged/manifest.json")"
    "$capmob" merge "$d/shard1" "$d/shard2" -o "$d/m2" 2>"$d/err" && bad "merge with a missing shard" || ok
    grep -q "shard" "$d/err" && ok || bad "merge names the problem: $(cat "$d/err")"
    "$capmob" merge "$d/shard1" "$d/j1" "$d/shard3" -o "$d/m3" 2>/dev/null && bad "merge with an unsharded dir" || ok
    echo "tampered" >>"$d/shard2/self.csv"
    "$capmob" merge "$d/shard1" "$d/shard2" "$d/shard3" -o "$d/m4" 2>"$d/err" && bad "merge of a tampered shard" || ok
    grep -q "SHA-256" "$d/err" && ok || bad "merge reports the checksum: $(cat "$d/err")"
    # a shard whose manifest names a file outside its directory (with a
    # matching checksum) is refused, and nothing is written there (issue 15)
    for k in 1 2 3; do cp -r "$d/shard$k" "$d/evil$k"; done
    mkdir -p "$d/evil_out/deep"
    cp "$d/evil1/self.csv" "$d/evil_out/stolen.csv"
    sed -i 's|"file":"self.csv"|"file":"../evil_out/stolen.csv"|' "$d/evil1/manifest.json"
    "$capmob" merge "$d/evil1" "$d/evil2" "$d/evil3" -o "$d/evil_out/deep/m" 2>"$d/err" \
        && bad "merge followed a manifest's '../' file name" || ok
    grep -q "QUANTITY.csv" "$d/err" && [ ! -e "$d/evil_out/deep/m/stolen.csv" ] && ok \
        || bad "merge's refusal of '../': $(cat "$d/err")"
    "$capmob" check "$d/evil1" 2>"$d/err" >/dev/null && bad "check followed a manifest's '../' file name" || ok
    "$capmob" merge "$d/shard1" "$d/shard1" "$d/shard3" -o "$d/m5" 2>"$d/err" && bad "merge of a shard given twice" || ok
    grep -q "both shard 1" "$d/err" && ok || bad "merge names the doubled shard: $(cat "$d/err")"
else
    bad "GNU parallel is not installed (tools/install-deps.sh --test installs it)"
fi

# bad scenes: a message with file:line and the key, non-zero exit, no output
refuse_scene() {   # refuse_scene WORD LINE-CONTENT...
    local word=$1; shift
    printf '%s\n' "$@" >"$d/bad.ini"
    rm -rf "$d/badout"
    "$capmob" run "$d/bad.ini" -o "$d/badout" --no-progress >"$d/out" 2>"$d/err"
    local rc=$?
    if [ $rc -ne 0 ] && grep -q -- "$word" "$d/err" && grep -q "bad.ini" "$d/err" && [ ! -e "$d/badout" ]; then ok
    else bad "scene $* -> rc=$rc: $(cat "$d/err")"; fi
}
hdr='[scene]'
refuse_scene "bad.ini:3: unknown key 'bogus'" "$hdr" "quantities = self" "bogus = 1"
refuse_scene "bad.ini:5: key 'beta': an empty value" "$hdr" "quantities = self" "[grid]" "b = 1/10" "beta = 1,,2"
refuse_scene "bad.ini:5: key 'beta': the range" "$hdr" "quantities = self" "[grid]" "b = 1/10" "beta = lin 2 1 5" "h = 1/5"
refuse_scene "bad.ini:5: key 'beta': COUNT" "$hdr" "quantities = self" "[grid]" "b = 1/10" "beta = log 1 10 0"
refuse_scene "bad.ini:5: key 'beta': a log range" "$hdr" "quantities = self" "[grid]" "b = 1/10" "beta = log 0 10 3"
refuse_scene "bad.ini:4: key 'b'" "$hdr" "quantities = self" "[grid]" "b = 1/2" "h = 1/5" "beta = 1"
refuse_scene "bad.ini:6: key 'beta'" "$hdr" "quantities = self" "[grid]" "b = 1/10" "h = 1/5" "beta = -1"
refuse_scene "bad.ini:2: key 'quantities': unknown quantity 'selff'" "$hdr" "quantities = selff"
refuse_scene "missing key 'quantities'" "[grid]" "b = 1"
refuse_scene "no \[grid\]" "$hdr" "quantities = self"
refuse_scene "bad.ini:2: unknown section \[grids\]" "[grids]" "b = 1"
refuse_scene "bad.ini:1: section header without its closing ']'" "[scene" "quantities = self" "[grid]" "b = 1/10"
refuse_scene "bad.ini:3: section header without its closing ']'" "$hdr" "quantities = self" "  [grid b = 1/10"
refuse_scene "bad.ini:5: key 'b' is given twice" "$hdr" "quantities = self" "[grid]" "b = 1/10" "b = 1/20"
refuse_scene "bad.ini:6: key 'quantities' is given twice" "$hdr" "quantities = self" "[grid]" "quantities = self" "b = 1/10" "quantities = pair"
refuse_scene "bad.ini:3: key 'digits'" "$hdr" "quantities = self" "digits = many"
refuse_scene "bad.ini:4: not of the form" "$hdr" "quantities = self" "[grid]" "this line has no equals sign"
refuse_scene "'theta'" "$hdr" "quantities = ur" "[grid]" "h = 1/5" "beta = 1"
# one [scene], each of its keys once (the last had silently won; issue 15)
refuse_scene "bad.ini:3: key 'quantities' is given twice in \[scene\]" "$hdr" "quantities = self" "quantities = pair" "[grid]" "b = 1/10" "h = 1/5" "beta = 1"
refuse_scene "bad.ini:4: key 'digits' is given twice in \[scene\]" "$hdr" "quantities = self" "digits = 20" "digits = 3" "[grid]" "b = 1/10" "h = 1/5" "beta = 1"
refuse_scene "bad.ini:7: \[scene\] comes again" "$hdr" "quantities = self" "[grid]" "b = 1/10" "h = 1/5" "[scene]" "digits = 3" "beta = 1"
# nothing cut silently (issue 15): a line past inih's buffer (its tail had
# become a live "C = 1000"), a value past 127 characters (computed as 0.1),
# a range whose values would be cut (rows 100 times too large)
long=$(printf '%0210d' 0)
refuse_scene "bad.ini:3: the line has 220 characters" "$hdr" "quantities = self" ";$long C = 1000" "[grid]" "b = 1/10" "h = 1/5" "beta = 1"
refuse_scene "bad.ini:4: key 'b': a value of more than 127" "$hdr" "quantities = self" "[grid]" "b = 0.1$(printf '%0150d' 0)1" "h = 1/5" "beta = 1"
refuse_scene "bad.ini:5: key 'h': the range" "$hdr" "quantities = self" "[grid]" "b = 1/10" \
    "h = lin 1/3 1234567890123456789012345678901234567890123456789012345678901234567890/123456789012345678901234567890123456789012345678901234567 7" "beta = 1"
# keys no quantity of the grid reads are refused, not ignored (theta = 5 for
# self was never checked); model = bending with only beta (a table of exact
# zeros marked certified); a scene that is not UTF-8 (invalid JSON in the
# manifest) (issue 15)
refuse_scene "bad.ini:7: key 'theta' is not used by the quantities of \[grid\] (self)" "$hdr" "quantities = self" "[grid]" "b = 1/10" "h = 1/5" "beta = 1" "theta = 5"
refuse_scene "bad.ini:4: key 'b' is not used by the quantities of \[grid\] (pair)" "$hdr" "quantities = pair" "[grid]" "b = 5" "h = 1/5" "beta = 1"
refuse_scene "bad.ini:7: key 'theta': the polar angle" "$hdr" "quantities = self, ur" "[grid]" "b = 1/10" "h = 1/5" "beta = 1" "theta = 5"
refuse_scene "bad.ini:7: key 'model': 'bending' leaves no membrane" "$hdr" "quantities = self" "[grid]" "b = 1/10" "h = 1/5" "beta = 1" "model = bending"
refuse_scene "bad.ini:3: not UTF-8" "$hdr" "quantities = self" "$(printf 'figure = \377\376')" "[grid]" "b = 1/10" "h = 1/5" "beta = 1"
# ur and utheta summed together (one series for both) refuse a direct sum
# predictably past max_terms at once, as eval does
refuse_scene "the direct sum needs about" "$hdr" "quantities = ur, utheta" "method = direct" "[grid]" "h = 2e-8" "beta = 1" "theta = 1"
# a grid past the row limit is refused at once, with the count (1e9 points
# had planned until memory ran out, then crashed)
refuse_scene "makes the 'self' table 1000000000 rows, more than the limit 200000" "$hdr" "quantities = self" "[grid]" "b = 1/10" "h = 1/5" "beta = log 1e-3 1e3 100000" "C = lin 0 10 10000"
printf '[scene]\nquantities = self\n\0\001binary' >"$d/bin.ini"
"$capmob" run "$d/bin.ini" -o "$d/binout" 2>"$d/err" && bad "binary scene accepted" \
    || { grep -q "not a text file" "$d/err" && [ ! -e "$d/binout" ] && ok || bad "binary scene: $(cat "$d/err")"; }
"$capmob" run "$d/nonexistent.ini" -o "$d/x" 2>/dev/null && bad "missing scene accepted" || ok
"$capmob" run "$d/s.ini" -o "$d/x" --jobs 0 2>/dev/null && bad "--jobs 0 accepted" || ok
"$capmob" run "$d/s.ini" -o "$d/x" --shard 4/3 2>/dev/null && bad "--shard 4/3 accepted" || ok
# an empty output directory is an error (it wrote /self.csv, /manifest.json)
"$capmob" run "$d/s.ini" -o "" 2>"$d/err" && bad "-o '' accepted" || { grep -q "empty" "$d/err" && ok || bad "-o '': $(cat "$d/err")"; }
# a directory or a FIFO as the scene: said as such, not "over 1 MiB"
"$capmob" run "$d" -o "$d/x" 2>"$d/err" && bad "a directory accepted as a scene" \
    || { grep -q "a directory" "$d/err" && ok || bad "directory as scene: $(cat "$d/err")"; }
mkfifo "$d/fifo.ini"
"$capmob" run "$d/fifo.ini" -o "$d/x" 2>"$d/err" && bad "a FIFO accepted as a scene" \
    || { grep -q "not a regular file" "$d/err" && ok || bad "FIFO as scene: $(cat "$d/err")"; }

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
