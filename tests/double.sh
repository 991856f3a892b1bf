#!/usr/bin/env bash
# The double engine against every golden table (reference_data/), stiff cases
# and the planar-limit rows (b = 1e-6, 1e-8) included: worst error at most
# 1e-13 relative to |z|, measured with capmob verify, no value declined, and
# every estimate covering its value's actual error (--estimates); the tables
# are read, not values copied into this test.
# Usage: double.sh PATH/TO/capmob SOURCE_DIR
set -u
capmob=$1 src=$2
pass=0 fail=0
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
for dir in "$src"/reference_data/*/; do
    name=$(basename "$dir")
    # the time domain has the arb engine only (docs/time-domain.md)
    grep -Eq '^quantities *=.*self-(kernel|step|msd)' "$src/scenes/$name.ini" && continue
    if ! "$capmob" run "$src/scenes/$name.ini" -o "$d/$name" --engine double --no-progress --jobs 2 2>"$d/err"; then
        fail=$((fail + 1)); echo "FAIL: run $name --engine double: $(cat "$d/err")"; continue
    fi
    for t in "$dir"/*.csv; do
        q=$(basename "$t")
        # every value within 1e-13; --declined-ok so that a value the engine
        # would refuse is reported as such (and checked to be honest), and
        # then the count of declined values must be 0 as well
        # --estimates: every value's estimate covers its actual error (issue 14)
        if "$capmob" verify "$t" "$d/$name/$q" --rel-tol 1e-13 --declined-ok --estimates >"$d/out" 2>&1 \
            && grep -q "^values: .*, declined 0$" "$d/out"; then
            pass=$((pass + 1)); echo "$name/$q: $(grep '^column' "$d/out" | sed 's/ at .*//' | tr '\n' ';') $(grep "^values" "$d/out")"
        else
            fail=$((fail + 1)); echo "FAIL: $name/$q"; head -20 "$d/out"
        fi
    done
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
