#!/usr/bin/env bash
# Builds capmob against FLINT 3 (Arb inside libflint) and runs the test suite
# (all but the hardening label), beside the main build on Debian 12's Arb 2.23
# on FLINT 2.9.  FLINT 3 comes from Debian 13's packages (libflint-dev,
# libflint19), fetched with apt-get download through a private apt state
# directory whose source is this machine's own Debian archive with only the
# suite changed (trixie), and unpacked into a prefix: nothing is installed on
# the system.  .ci/run calls it after the main suite.
# Usage: tools/ci-flint3.sh [WORK_DIR]   (default: a temporary directory,
# removed at the end).  WORK_DIR must lie outside the checkout: CMake refuses
# to export a dependency's include directory from inside the source tree.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -ge 1 ]; then
    work=$(realpath -m "$1")                  # checked before anything is made
else
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi
case "$work/" in
    "$top"/*) echo "ci-flint3: the work directory $work is inside the checkout $top; give one outside it" >&2; exit 2 ;;
esac
mkdir -p "$work"
suite=${CAPMOB_FLINT3_SUITE:-trixie}
apt_dir=$work/apt
prefix=$work/prefix
mkdir -p "$apt_dir/state/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/debs" "$prefix"
touch "$apt_dir/state/status"

# the machine's Debian archive: the first deb.debian.org-style URI of its
# sources (deb822 or one-line form), else Debian's default mirror
uri=$(grep -hE '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '{print $2}' | grep -v security | head -1 || true)
if [ -z "$uri" ]; then
    uri=$(grep -hE '^deb ' /etc/apt/sources.list 2>/dev/null | awk '{for (i = 2; i <= NF; i++) if ($i ~ /^http/) {print $i; exit}}' | grep -v security | head -1 || true)
fi
uri=${uri:-http://deb.debian.org/debian}
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
echo "deb [signed-by=$keyring] $uri $suite main" >"$apt_dir/sources.list"

opts=(-o "Dir::State=$apt_dir/state" -o "Dir::State::status=$apt_dir/state/status"
      -o "Dir::Cache=$apt_dir/cache" -o "Dir::Etc::SourceList=$apt_dir/sources.list"
      -o "Dir::Etc::SourceParts=/dev/null" -o "APT::Sandbox::User=root")
if ! ls "$apt_dir/debs"/libflint-dev_*.deb "$apt_dir/debs"/libflint19_*.deb >/dev/null 2>&1; then
    echo "ci-flint3: fetching libflint-dev, libflint19 from $uri $suite" >&2
    apt-get -qq "${opts[@]}" update
    (cd "$apt_dir/debs" && apt-get -qq "${opts[@]}" download libflint-dev libflint19)
fi
for deb in "$apt_dir/debs"/*.deb; do
    dpkg-deb -x "$deb" "$prefix"
done
version=$(sed -n 's/^Version: *//p' "$prefix"/usr/lib/*/pkgconfig/flint.pc 2>/dev/null | head -1)
echo "ci-flint3: FLINT ${version:-3} in $prefix" >&2

cmake -S "$top" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix/usr" >"$work/cmake.log" \
    || { cat "$work/cmake.log"; exit 1; }
grep -q "using FLINT 3" "$work/cmake.log" || { echo "ci-flint3: CMake did not pick FLINT 3"; cat "$work/cmake.log"; exit 1; }
cmake --build "$work/build" -j2 >"$work/build.log" 2>&1 || { tail -40 "$work/build.log"; exit 1; }
# the honesty sample of the double engine (the same code on both shapes; only
# its Arb references differ) at a tenth of its 10^4 points here
ctest --test-dir "$work/build" --output-on-failure -j2 -LE hardening -E '^t-double-honest$'
CAPMOB_TEST_MULTIPLIER=0.1 ctest --test-dir "$work/build" --output-on-failure -R '^t-double-honest$'
