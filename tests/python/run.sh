#!/usr/bin/env bash
# The Python package's tests: with pytest when it is installed, else unittest.
# Usage: run.sh TESTS_DIR   (PYTHONPATH, CAPMOB_LIB, CAPMOB_CLI set by ctest)
set -u
if python3 -c 'import pytest' >/dev/null 2>&1; then
    exec python3 -m pytest -q "$1"
fi
exec python3 -m unittest discover -s "$1" -v
