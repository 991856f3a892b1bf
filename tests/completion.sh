#!/usr/bin/env bash
# The bash completion (tools/completion/capmob.bash) completes commands,
# quantities, keys and option values; the man page made by help2man is
# there and names the commands (issue 18).
# Usage: completion.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
bash -n "$src/tools/completion/capmob.bash" && ok || bad "the completion script does not parse"
# shellcheck source=/dev/null
source "$src/tools/completion/capmob.bash"
want() {   # want WORD LINE...: completing the last word of LINE offers WORD
    local w=$1; shift
    COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMPREPLY=()
    _capmob 2>/dev/null
    printf '%s\n' "${COMPREPLY[@]}" | grep -qx -- "$w" && ok || bad "'$*' does not offer '$w' (${COMPREPLY[*]})"
}
want eval capmob ev
want self capmob eval se
want beta= capmob eval self b=0.1 be
want --engine capmob eval self b=0.1 --eng
want double capmob sweep self --engine do
want --keep-going capmob sweep self --keep
want junit capmob verify a.csv b.csv --format ju
want --force capmob run s.ini --fo
want --betaB capmob planar-study --betaB
want bending capmob planar-study --model be
want self-msd capmob eval self-m
want tau= capmob eval self-step b=0.1 ta
want --near-plane capmob bench --ne
if [ -f "$build/capmob.1" ]; then
    grep -q '^\.TH CAPMOB' "$build/capmob.1" && grep -q 'verify' "$build/capmob.1" && ok || bad "the man page: $(head -5 "$build/capmob.1")"
else
    bad "no man page in $build (help2man: tools/install-deps.sh --build installs it)"
fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
