#!/usr/bin/env bash
# Installs, with apt-get, what capmob needs on Debian (12 or 13), only what is
# missing; needs root (or sudo).
#   tools/install-deps.sh [--build]   to build and run capmob: a C compiler, CMake,
#                                     FLINT/Arb, MPFR, MPC, GMP, inih, json-c, nettle
#   tools/install-deps.sh --test      the same and what the test suite adds: bc, GNU
#                                     parallel, python3-sympy (the tables regenerated),
#                                     pkgconf and g++ (the installed library's C and
#                                     C++ consumers), valgrind, and clang with its
#                                     libFuzzer runtime in the version the
#                                     distribution's clang package names
set -euo pipefail

mode=build
case "${1:-}" in
    ""|--build) mode=build ;;
    --test) mode=test ;;
    -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "install-deps: unknown option '$1' (--build, --test)" >&2; exit 2 ;;
esac

as_root() {
    if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}
installed() {
    dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

pkgs=(gcc make cmake libflint-dev libmpfr-dev libmpc-dev libgmp-dev libinih-dev libjson-c-dev nettle-dev help2man)
if [ $mode = test ]; then
    pkgs+=(bc parallel python3-sympy python3-numpy gnuplot-nox pkgconf g++ valgrind clang)
fi

missing=()
for p in "${pkgs[@]}"; do
    installed "$p" || missing+=("$p")
done
# Debian 12 ships Arb standalone (libflint-arb-dev, Arb 2.23 on FLINT 2.9);
# with FLINT 3 Arb is inside libflint-dev and that package does not exist.
need_arb=1
if installed libflint-arb-dev || [ -e /usr/include/flint/arb.h ]; then
    need_arb=0
fi
# libFuzzer: the runtime of the clang version the clang package depends on
# (clang-14 on Debian 12, clang-19 on Debian 13)
need_rt=0
if [ $mode = test ]; then
    rt=$(apt-cache depends clang 2>/dev/null | sed -n 's/^ *Depends: clang-\([0-9][0-9]*\)$/libclang-rt-\1-dev/p' | head -1)
    if [ -z "$rt" ] || ! installed "$rt"; then
        need_rt=1
    fi
fi

if [ ${#missing[@]} -eq 0 ] && [ $need_arb -eq 0 ] && [ $need_rt -eq 0 ]; then
    exit 0
fi
export DEBIAN_FRONTEND=noninteractive
as_root apt-get update -qq
if [ $need_arb -eq 1 ] && apt-cache show libflint-arb-dev >/dev/null 2>&1; then
    missing+=(libflint-arb-dev)
fi
if [ $need_rt -eq 1 ]; then
    rt=$(apt-cache depends clang 2>/dev/null | sed -n 's/^ *Depends: clang-\([0-9][0-9]*\)$/libclang-rt-\1-dev/p' | head -1)
    [ -n "$rt" ] && missing+=("$rt")
fi
if [ ${#missing[@]} -gt 0 ]; then
    echo "install-deps: installing ${missing[*]}" >&2
    as_root apt-get install -y -qq "${missing[@]}" >/dev/null
fi
