#!/usr/bin/env bash
# Installs, with apt-get, what capmob needs to build and test on Debian:
# a C compiler, CMake, FLINT/Arb, MPFR, MPC, GMP, inih, json-c, nettle, and for
# the tests bc, GNU parallel, python3-sympy (the tables regenerated), valgrind
# and clang-14 with its runtime (libFuzzer).
# Does nothing when everything is already there.  Needs root (or sudo).
set -euo pipefail

pkgs=(gcc make cmake libflint-dev libmpfr-dev libmpc-dev libgmp-dev libinih-dev libjson-c-dev nettle-dev bc parallel python3-sympy
      valgrind clang-14 libclang-rt-14-dev)

as_root() {
    if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Debian 12 ships Arb standalone (libflint-arb-dev, Arb 2.23 on FLINT 2.9);
# with FLINT 3 Arb is inside libflint-dev and that package does not exist.
need_arb=1
if dpkg-query -W -f='${Status}' libflint-arb-dev 2>/dev/null | grep -q "install ok installed"; then
    need_arb=0
elif [ -e /usr/include/flint/arb.h ]; then
    need_arb=0
fi

if [ ${#missing[@]} -eq 0 ] && [ $need_arb -eq 0 ]; then
    exit 0
fi
export DEBIAN_FRONTEND=noninteractive
as_root apt-get update -qq
if [ $need_arb -eq 1 ] && apt-cache show libflint-arb-dev >/dev/null 2>&1; then
    missing+=(libflint-arb-dev)
fi
echo "install-deps: installing ${missing[*]}" >&2
as_root apt-get install -y -qq "${missing[@]}" >/dev/null
