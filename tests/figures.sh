#!/usr/bin/env bash
# Every figure capmob draws, in the format asked, in the figure style:
# - tools/figures.sh: the paper's nine figures and the time domain's from the golden tables, each as
#   PNG and SVG (checked by their magic bytes), each with its curves (gnuplot
#   warns of a column or a selection that matches nothing, which fails here:
#   the script once read the tables of format 0 and drew empty axes);
# - report --plot and planar-study --plot: PNG, SVG and PDF by the extension,
#   or a refusal (exit 2, nothing written, nothing computed) for an unknown
#   extension, a directory, a missing directory and a name gnuplot cannot take;
# - the style (tools/figure-style.gp): its first colour, Okabe-Ito blue
#   #0072B2, is in the SVG of figures.sh and of the tool (built in by CMake).
# Usage: figures.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 capmob=$2/capmob
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
command -v gnuplot >/dev/null || { echo "FAIL: gnuplot is not installed (tools/install-deps.sh --test installs it)"; exit 1; }
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
# magic FILE: png, svg, pdf or unknown, from the first bytes
magic() {
    case "$(head -c 8 "$1" 2>/dev/null | od -An -tx1 | tr -d ' \n')" in
        89504e470d0a1a0a) echo png ;;
        255044462d*) echo pdf ;;
        *) if head -c 300 "$1" 2>/dev/null | grep -q "<svg"; then echo svg; else echo unknown; fi ;;
    esac
}
blue='rgb(  0, 114, 178)'

"$src/tools/figures.sh" "$d" >"$d/log" 2>&1 || { echo "FAIL: figures.sh: $(cat "$d/log")"; exit 1; }
grep -qi "warning\|error\|no valid points\|all points" "$d/log" && bad "gnuplot said: $(cat "$d/log")" || ok
for f in fig2 fig3 fig4 fig5a fig5b fig6a fig6b fig7 fig8 time; do
    [ "$(magic "$d/$f.png")" = png ] && [ "$(wc -c <"$d/$f.png")" -gt 20000 ] && ok \
        || bad "$f.png is not a drawn PNG ($(wc -c <"$d/$f.png" 2>/dev/null) bytes)"
    [ "$(magic "$d/$f.svg")" = svg ] && grep -q "$blue" "$d/$f.svg" && ok \
        || bad "$f.svg is not an SVG in the figure style"
done

# the tool's plots: each format by its extension
for ext in png svg pdf; do
    "$capmob" report --quick --plot "$d/report.$ext" >"$d/out" 2>"$d/err" && [ "$(magic "$d/report.$ext")" = $ext ] && ok \
        || bad "report --plot report.$ext: $(magic "$d/report.$ext"), $(cat "$d/err")"
    "$capmob" planar-study --b-min 1e-2 --digits 6 --beta 1 --betaB 2,3 --plot "$d/study.$ext" >"$d/out" 2>"$d/err" \
        && [ "$(magic "$d/study.$ext")" = $ext ] && ok \
        || bad "planar-study --plot study.$ext: $(magic "$d/study.$ext"), $(cat "$d/err")"
done
grep -q "$blue" "$d/report.svg" && grep -q "$blue" "$d/study.svg" && ok || bad "the tool's SVG plots are not in the figure style"
# planar-study --time: the time domain's approach to the plane, drawn too
"$capmob" planar-study --time 0.5,2 --b-min 1e-2 --digits 8 --plot "$d/time.svg" >"$d/out" 2>"$d/err" \
    && [ "$(magic "$d/time.svg")" = svg ] && [ "$(wc -l <"$d/out")" -eq 13 ] \
    && [ "$(grep -c '^bending,' "$d/out")" -eq 4 ] && grep -q "both, " "$d/time.svg" && ok \
    || bad "planar-study --time --plot time.svg: $(magic "$d/time.svg"), $(cat "$d/out" "$d/err")"
grep -q "bending, .*= 3" "$d/study.svg" && ! grep -q "= 10'" "$d/study.svg" && ok || bad "planar-study --betaB 2,3 is not what it drew"

# refusals before any computing: exit 2, no CSV row, no file
mkdir "$d/adir"
for p in "$d/x.jpg" "$d/adir" "$d/none/x.png" "$d/it's.png"; do
    for cmd in report planar-study; do
        "$capmob" $cmd --plot "$p" >"$d/out" 2>"$d/err"
        r=$?
        [ $r -eq 2 ] && [ ! -s "$d/out" ] && grep -q "option '--plot'" "$d/err" && ok \
            || bad "$cmd --plot '$p': exit $r, $(wc -l <"$d/out") lines out, $(cat "$d/err")"
    done
done
[ ! -e "$d/x.jpg" ] && [ ! -e "$d/it's.png" ] && ok || bad "a refused plot left a file"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
