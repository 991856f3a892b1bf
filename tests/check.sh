#!/usr/bin/env bash
# capmob check detects tampering that keeps the SHA-256 right (issue 15): a
# golden directory is copied, one thing is changed, the manifest's checksum
# is made to match, and check must fail naming it: two rows swapped, a row
# dropped (and the count fixed), an input changed, a double or its flag
# changed, a radius beyond the tolerance, a table taken out of the manifest,
# the scene text edited.  The untouched copy passes.
# Usage: check.sh PATH/TO/capmob SOURCE_DIR
set -u
capmob=$1 src=$2
pass=0 fail=0
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
py=python3
# reseal DIR TABLE: the manifest's SHA-256 (and row count) of TABLE made to match
reseal() {
    "$py" - "$1" "$2" <<'PY'
import hashlib, json, sys
d, t = sys.argv[1], sys.argv[2]
m = json.load(open(d + "/manifest.json"))
data = open(d + "/" + t, "rb").read()
for e in m["tables"]:
    if e["file"] == t:
        e["sha256"] = hashlib.sha256(data).hexdigest()
        e["rows"] = e["rows_in_scene"] = data.count(b"\n") - 1
json.dump(m, open(d + "/manifest.json", "w"), indent=2)
PY
}
export -f reseal 2>/dev/null
tamper() {   # tamper NAME WORD COMMAND...: the copy changed by COMMAND, check must fail saying WORD
    local name=$1 word=$2; shift 2
    rm -rf "$d/t"; cp -r "$src/reference_data/fig2" "$d/t"
    (cd "$d/t" && eval "$@")
    "$capmob" check "$d/t" --every 1000 >"$d/out" 2>&1
    local rc=$?
    if [ $rc -ne 0 ] && grep -q -- "$word" "$d/out"; then ok; else bad "$name: rc=$rc $(cat "$d/out")"; fi
}
rm -rf "$d/t"; cp -r "$src/reference_data/fig2" "$d/t"
"$capmob" check "$d/t" --every 1000 >"$d/out" 2>&1 && ok || bad "the untouched copy: $(cat "$d/out")"
tamper "rows swapped" "is not the scene's row" \
    "awk 'NR == 3 { x = \$0; next } NR == 4 { print; print x; next } { print }' self.csv >s && mv s self.csv && reseal . self.csv"
tamper "a row dropped" "rows; the manifest says" "sed -i 5d self.csv && reseal . self.csv"
tamper "an input changed" "is not the scene's row" "sed -i '3s/^1e-1,/1.5e-1,/' self.csv && reseal . self.csv"
tamper "a double changed" "the ball decides the double" \
    "awk -F, 'BEGIN { OFS = \",\" } NR == 4 { \$18 = \"-0.5\" } { print }' self.csv >s && mv s self.csv && reseal . self.csv"
tamper "a flag changed" "the ball decides the double" \
    "awk -F, 'BEGIN { OFS = \",\" } NR == 4 { \$20 = 0 } { print }' self.csv >s && mv s self.csv && reseal . self.csv"
tamper "a radius widened" "exceed the tolerance" \
    "awk -F, 'BEGIN { OFS = \",\" } NR == 4 { \$12 = \"1e-3\" } { print }' self.csv >s && mv s self.csv && reseal . self.csv"
tamper "a table taken out" "tables, the scene has" \
    "\"$py\" -c \"import json; m = json.load(open('manifest.json')); m['tables'].pop(); json.dump(m, open('manifest.json', 'w'))\""
tamper "the scene edited" "the scene text was edited" \
    "\"$py\" -c \"import json; m = json.load(open('manifest.json')); m['scene']['text'] = m['scene']['text'].replace('digits = 20', 'digits = 21'); json.dump(m, open('manifest.json', 'w'))\""
tamper "the tolerance loosened" "the tolerance is not the scene's" \
    "\"$py\" -c \"import json; m = json.load(open('manifest.json')); m['tolerance']['rel_tol'] = '1e-3'; json.dump(m, open('manifest.json', 'w'))\""
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
