#!/usr/bin/env bash
# capmob installs and links the way Arb and GSL do: cmake --install into a
# fresh prefix, then the examples (C11 and C++17, -Wall -Werror) built and run
# against the installed tree both ways, with pkg-config and with
# find_package(capmob); the installed tool runs; the data files are there.
# Usage: install.sh BUILD_DIR SOURCE_DIR
set -u
build=$1 src=$2
pass=0 fail=0
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
prefix=$w/prefix

if cmake --install "$build" --prefix "$prefix" >"$w/install.log" 2>&1; then ok; else bad "cmake --install"; cat "$w/install.log"; fi
for f in include/capmob.h include/capmob_config.h bin/capmob share/capmob/scenes/fig2.ini \
         share/capmob/reference_data/fig2/self.csv share/capmob/docs/soundness.md; do
    [ -e "$prefix/$f" ] && ok || bad "not installed: $f"
done
ls "$prefix"/lib*/libcapmob.so >/dev/null 2>&1 && ls "$prefix"/lib*/libcapmob.a >/dev/null 2>&1 && ok \
    || bad "libcapmob.so and libcapmob.a not both installed"
pc=$(find "$prefix" -name capmob.pc | head -1)
cfg=$(find "$prefix" -name capmobConfig.cmake | head -1)
[ -n "$pc" ] && ok || bad "no capmob.pc"
[ -n "$cfg" ] && ok || bad "no capmobConfig.cmake"
libdir=$(dirname "$(ls "$prefix"/lib*/libcapmob.so | head -1)")
# a library built with ASan/UBSan (tests/sanitizers.sh) needs its consumers
# built with them too (the ASan runtime must come first)
san=
grep -q '^CAPMOB_SANITIZE:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null && san="-fsanitize=address,undefined"

# pkg-config: C11 and C++17, warnings as errors
if command -v pkg-config >/dev/null 2>&1 && [ -n "$pc" ]; then
    export PKG_CONFIG_PATH=$(dirname "$pc")
    flags=$(pkg-config --cflags --libs capmob)
    if cc -std=c11 -Wall -Werror $san "$src/examples/self.c" $flags -o "$w/self_c" 2>"$w/cc.log" \
        && LD_LIBRARY_PATH=$libdir "$w/self_c" >"$w/out" 2>&1 && grep -q "^ok" "$w/out"; then ok
    else bad "C example with pkg-config: $(cat "$w/cc.log" "$w/out" 2>/dev/null | head -20)"; fi
    if c++ -std=c++17 -Wall -Werror $san "$src/examples/self.cpp" $flags -o "$w/self_cpp" 2>"$w/cxx.log" \
        && LD_LIBRARY_PATH=$libdir "$w/self_cpp" >"$w/out" 2>&1 && grep -q "^ok" "$w/out"; then ok
    else bad "C++ example with pkg-config: $(cat "$w/cxx.log" "$w/out" 2>/dev/null | head -20)"; fi
else
    bad "pkg-config is not installed (tools/install-deps.sh --test installs pkgconf)"
fi

# find_package(capmob): the examples' own CMake project
if cmake -S "$src/examples" -B "$w/cmake" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_C_FLAGS="$san" \
        -DCMAKE_CXX_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="$san" >"$w/cm.log" 2>&1 \
    && cmake --build "$w/cmake" >"$w/cb.log" 2>&1; then
    ok
    for e in self self_cpp; do
        LD_LIBRARY_PATH=$libdir "$w/cmake/$e" >"$w/out" 2>&1 && grep -q "^ok" "$w/out" && ok \
            || bad "find_package example $e: $(cat "$w/out")"
    done
else
    bad "find_package(capmob): $(tail -20 "$w/cm.log" "$w/cb.log" 2>/dev/null)"
fi

# the Python package against the installed library (not with the sanitizers:
# an ASan library cannot be loaded into python3)
if [ -z "$san" ] && command -v python3 >/dev/null 2>&1; then
    CAPMOB_LIB=$libdir/libcapmob.so PYTHONPATH=$prefix/share/capmob/python python3 "$src/examples/self.py" \
        >"$w/out" 2>&1 && grep -q "^ok" "$w/out" && ok || bad "Python example against the installed tree: $(cat "$w/out")"
fi

# the installed tool
LD_LIBRARY_PATH=$libdir "$prefix/bin/capmob" eval self b=1/10 h=1/5 beta=1 --digits 10 >"$w/out" 2>&1 \
    && grep -q ",direct$" "$w/out" && ok || bad "installed capmob eval: $(cat "$w/out")"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
