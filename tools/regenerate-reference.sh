#!/usr/bin/env bash
# Regenerates the golden tables reference_data/NAME/ from scenes/NAME.ini with
# this build (after a scene or a method changed); then run the test
# 'reference-data', which checks them on their own terms (checksums, a sample
# recomputed by Arb and by the MPFR engine).
# Usage: tools/regenerate-reference.sh [PATH/TO/capmob] [NAME ...]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
capmob=${1:-$top/build/capmob}
shift || true
names=("$@")
# reproducible bytes (docs/table-format.md): the date of the last commit
export SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-$(git -C "$top" log -1 --format=%ct 2>/dev/null || echo 0)}
if [ ${#names[@]} -eq 0 ]; then
    for f in "$top"/scenes/*.ini; do names+=("$(basename "$f" .ini)"); done
fi
for n in "${names[@]}"; do
    rm -rf "$top/reference_data/$n.new"
    "$capmob" run "$top/scenes/$n.ini" -o "$top/reference_data/$n.new" --jobs 2 --no-progress
    rm -rf "$top/reference_data/$n"
    mv "$top/reference_data/$n.new" "$top/reference_data/$n"
    echo "regenerate-reference: reference_data/$n"
done
