#!/usr/bin/env bash
# The generated src/series/tables.c is what tools/derive_series.py writes:
# regenerate it with sympy and compare the bytes (all but the line that
# records the sympy version, since sympy 1.11 and 1.14 write the same tables).
# A generator edited without regenerating fails here (its SHA-256 is in the
# file).  Skipped (exit 77) when no python3 with sympy is installed
# (tools/install-deps.sh --test installs python3-sympy).
# Usage: regenerate-tables.sh SOURCE_DIR
set -u
src=$1
py=
for c in python3 /usr/bin/python3; do
    if command -v "$c" >/dev/null 2>&1 && "$c" -c 'import sympy' >/dev/null 2>&1; then py=$c; break; fi
done
if [ -z "$py" ]; then
    echo "regenerate-tables: no python3 with sympy: skipped"
    exit 77
fi
out=$(mktemp)
trap 'rm -f "$out"' EXIT
if ! "$py" "$src/tools/derive_series.py" >"$out"; then
    echo "FAIL: tools/derive_series.py failed"; echo "0 passed, 1 failed"; exit 1
fi
if diff <(grep -v '^   sympy ' "$out") <(grep -v '^   sympy ' "$src/src/series/tables.c") >/dev/null; then
    echo "src/series/tables.c is what the generator writes ($("$py" -c 'import sympy; print("sympy", sympy.__version__)'))"
    echo "1 passed, 0 failed"
else
    echo "FAIL: src/series/tables.c differs from what tools/derive_series.py writes:"
    diff <(grep -v '^   sympy ' "$out") <(grep -v '^   sympy ' "$src/src/series/tables.c") | head -20
    echo "regenerate: python3 tools/derive_series.py > src/series/tables.c"
    echo "0 passed, 1 failed"
    exit 1
fi
