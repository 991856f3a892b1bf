#!/usr/bin/env bash
# Builds the libFuzzer targets (scene parser, eval argument parser) with clang
# and runs each for a short, bounded time (FUZZ_SECONDS, default 15), seeded
# with the shipped scenes and typical arguments.  A longer campaign:
#   FUZZ_SECONDS=3600 tests/fuzz.sh SRC
# Usage: fuzz.sh SOURCE_DIR
set -eu
src=$1
secs=${FUZZ_SECONDS:-15}
cc=$(command -v clang || command -v clang-14 || true)
if [ -z "$cc" ]; then
    echo "fuzz.sh: clang is not installed (tools/install-deps.sh --test installs clang)"; echo "0 passed, 1 failed"; exit 1
fi
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
# capmob_config.h, as CMake writes it from include/capmob_config.h.in
ver=$(sed -n 's/^project(capmob VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
flint3=0
[ -e /usr/include/flint/arb.h ] && flint3=1
sed -e "s/@PROJECT_VERSION_MAJOR@/${ver%%.*}/" -e "s/@PROJECT_VERSION_MINOR@/$(echo "$ver" | cut -d. -f2)/" \
    -e "s/@PROJECT_VERSION_PATCH@/${ver##*.}/" -e "s/@PROJECT_VERSION@/$ver/" -e "s/@CAPMOB_FLINT3@/$flint3/" \
    "$src/include/capmob_config.h.in" >"$w/capmob_config.h"
# style.h (the figure style), as CMake writes it
cmake -DIN="$src/tools/figure-style.gp" -DOUT="$w/style.h" -P "$src/cmake/embed-style.cmake"
inc="-I$src/include -I$w -I$src/src -I/usr/include/flint"
# quadmath.h (the double engine) lives in GCC's own include directory: after clang's
gccinc=$(gcc -print-file-name=include 2>/dev/null || true)
[ -n "$gccinc" ] && inc="$inc -idirafter $gccinc"
gcclib=$(dirname "$(gcc -print-file-name=libquadmath.so 2>/dev/null)" 2>/dev/null || true)
# the library and the io module (the targets call the scene and argument parsers)
libsrc=$(ls "$src"/src/{core,modes,series,planar,time,eval,mpfr,double,text,io}/*.c)
libs="-lflint-arb -lflint -lmpc -lmpfr -lgmp -linih -ljson-c -lnettle -lpthread -lquadmath -lm"
[ -e /usr/include/flint/arb.h ] && libs="-lflint -lmpc -lmpfr -lgmp -linih -ljson-c -lnettle -lpthread -lquadmath -lm"
pass=0 fail=0
for t in scene args; do
    if ! "$cc" -g -O1 -fsanitize=fuzzer,address,undefined $inc "$src/tests/fuzz/fuzz_$t.c" $libsrc ${gcclib:+-L$gcclib} $libs \
            -o "$w/fuzz_$t" 2>"$w/build.log"; then
        cat "$w/build.log"; fail=$((fail + 1)); continue
    fi
    mkdir -p "$w/corpus_$t"
    if [ $t = scene ]; then cp "$src"/scenes/*.ini "$w/corpus_$t/"; else
        i=0
        for a in "self b=1/10 h=1/5 beta=1" "ur h=1/5 beta=1 EB=1 theta=pi/2 phase=pi/2" "pair h=1/5 alpha=1,-2" \
                 "self a=1e-6 b=1e-7 h=2e-7 eta=1e-3 kS=5e-6 f=10 --digits 20" "planar-self b=0.1 h=0.2 betaB=3"; do
            echo "$a" >"$w/corpus_$t/seed$i"; i=$((i + 1))
        done
    fi
    if "$w/fuzz_$t" -max_total_time="$secs" -max_len=2048 -timeout=10 "$w/corpus_$t" >"$w/run_$t.log" 2>&1; then
        pass=$((pass + 1)); grep -E "^#[0-9]+.*DONE|Done [0-9]+ runs" "$w/run_$t.log" | tail -1
    else
        fail=$((fail + 1)); tail -40 "$w/run_$t.log"
    fi
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
