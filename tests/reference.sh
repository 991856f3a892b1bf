#!/usr/bin/env bash
# The golden tables in reference_data/ on their own terms: each directory's
# manifest keeps the text of its scene, which must be the shipped
# scenes/NAME.ini byte for byte (regenerate after changing a scene); every
# table's SHA-256 matches the manifest; and a sample of rows (every 7th),
# recomputed by this build, overlaps the stored balls (capmob check); every
# 13th row recomputed by the direct sum (the other method) overlaps them too;
# and every 11th row recomputed by the MPFR engine lies within them.
# Each scene is run again by this build and must give the same bytes.
# Usage: reference.sh PATH/TO/capmob SOURCE_DIR
set -u
capmob=$1 src=$2
pass=0 fail=0
log=$(mktemp)
trap 'rm -rf "$log" "$log.run"' EXIT
for dir in "$src"/reference_data/*/; do
    name=$(basename "$dir")
    scene="$src/scenes/$name.ini"
    if [ ! -f "$scene" ]; then
        fail=$((fail + 1)); echo "FAIL: $dir has no scene scenes/$name.ini"; continue
    fi
    want=$(sha256sum <"$scene" | cut -c1-64)
    have=$(grep -A3 '"scene"' "$dir/manifest.json" | grep '"sha256"' | sed 's/.*"sha256":"\([0-9a-f]*\)".*/\1/')
    if [ "$want" = "$have" ]; then pass=$((pass + 1)); else
        fail=$((fail + 1)); echo "FAIL: reference_data/$name was made from another version of scenes/$name.ini: regenerate it"; fi
    # this build writes the same bytes: a change of src/ that moves a result
    # must regenerate the tables (tools/regenerate-reference.sh), and one
    # that does not is proved not to here (manifests: all but the date, the
    # git revision and the library versions: the tables are the same bytes
    # on FLINT 2.9 and FLINT 3)
    rm -rf "$log.run"
    if "$capmob" run "$scene" -o "$log.run" --jobs 2 --no-progress >/dev/null 2>&1; then
        same=1
        for t in "$dir"/*.csv; do cmp -s "$t" "$log.run/$(basename "$t")" || { same=0; echo "FAIL: reference_data/$name/$(basename "$t"): this build writes other bytes: regenerate"; }; done
        python3 -c 'import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
for m in (a, b):
    for k in ("date", "git_revision", "libraries"):
        m.pop(k, None)
sys.exit(a != b)' "$dir/manifest.json" "$log.run/manifest.json" \
            || { same=0; echo "FAIL: reference_data/$name/manifest.json: this build writes another manifest: regenerate"; }
        if [ $same -eq 1 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); fi
    else
        fail=$((fail + 1)); echo "FAIL: capmob run scenes/$name.ini"
    fi
    rm -rf "$log.run"
    if "$capmob" check "$dir" --every 7 --jobs 2 >"$log" 2>&1; then pass=$((pass + 1)); else
        fail=$((fail + 1)); echo "FAIL: capmob check $dir"; cat "$log"; fi
    # the other Arb method: rows made by the closed form (docs/fraction-sum.md)
    # recomputed by the direct sum with its tail bound, every 13th row
    if "$capmob" check "$dir" --every 13 --jobs 2 --method direct >"$log" 2>&1; then pass=$((pass + 1)); else
        fail=$((fail + 1)); echo "FAIL: capmob check $dir --method direct"; cat "$log"; fi
    # the second opinion: the MPFR engine (no Arb) on every 11th row; the
    # time domain has none (its second opinions are tests/t-time.c's: the
    # frequency-domain modes, Talbot inversions, two tolerances)
    if grep -Eq '^quantities *=.*self-(kernel|step|msd)' "$scene"; then :
    elif "$capmob" check "$dir" --every 11 --jobs 2 --engine mpfr >"$log" 2>&1; then pass=$((pass + 1)); else
        fail=$((fail + 1)); echo "FAIL: capmob check $dir --engine mpfr"; cat "$log"; fi
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
