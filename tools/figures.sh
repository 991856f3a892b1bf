#!/usr/bin/env bash
# Regenerates docs/figures/*.png, the paper's Figs. 2-8 and the time domain, from the certified
# golden tables in reference_data/ (table format 1, docs/table-format.md) and
# docs/peaks-table.csv for Fig. 3, with gnuplot.  One colour per physical
# parameter (b, E_B, model, C), Re dashed and Im solid in that colour, and
# decimal labels.  gnuplot is optional for capmob: install it with
#   apt-get install gnuplot-nox
# Usage: tools/figures.sh [OUTDIR]      (default docs/figures)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$top/docs/figures}
ref=$top/reference_data
command -v gnuplot >/dev/null || { echo "figures.sh: gnuplot is not installed (apt-get install gnuplot-nox)" >&2; exit 2; }
mkdir -p "$out"

common="
load '$top/tools/figure-style.gp'
set datafile separator ','
set logscale x
set format x '10^{%L}'
set key below nobox noopaque spacing 1 height 0.5
"
# fig NAME: draws the gnuplot text on stdin as NAME.png and NAME.svg, in the
# figure style (tools/figure-style.md)
fig() {
    local name=$1 body ext term
    body=$(cat)
    for ext in png svg; do
        term=pngcairo; [ $ext = svg ] && term="svg dynamic"
        gnuplot <<<"set terminal $term size 900,620 font 'sans,11'
set output '$out/$name.$ext'
$common
$body"
    done
}
# gnuplot helpers: rows of a table whose column c is the string v (the
# tables write each input one way: 1e-1, 2e-1, ...), of finite alpha_re
sel='sel(c, v, y) = (strcol(c) eq v && strcol("alpha_re") ne "inf" && strcol("alphaB_re") ne "inf") ? y : NaN
selp(c, v, y) = (strcol(c) eq v) ? y : NaN'
# get FILE COLUMN KEY=VALUE...: the column of the first row whose keys have those values
get() {
    local f=$1 col=$2; shift 2
    awk -F, -v col="$col" -v conds="$*" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; n = split(conds, w, " "); next }
        { ok = 1; for (k = 1; k <= n; k++) { split(w[k], kv, "="); if ($c[kv[1]] != kv[2]) ok = 0 }
          if (ok) { print $c[col]; exit } }' "$f"
}
# decimal labels for the b values
lab() { case $1 in 1e-1) echo 0.1 ;; 1e-2) echo 0.01 ;; 1e-3) echo 0.001 ;; *) echo "$1" ;; esac; }

hs2() { get "$ref/fig2/self.csv" re b="$1" alpha_re=inf; }
fig fig2 <<GP
$sel
set title "Fig. 2: shear-only membrane, h = 2b, C = 1 (dashed: Re, solid: Im; dotted: hard sphere)"
set xlabel "{/Symbol b}"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig2/self.csv"; p = "$ref/fig2/planar-self.csv"
array B[3] = ["1e-1", "1e-2", "1e-3"]; array L[3] = ["0.1", "0.01", "0.001"]
array H[3] = [$(hs2 1e-1), $(hs2 1e-2), $(hs2 1e-3)]
plot for [i=1:3] f u "beta":(sel("b", B[i], column("re"))) w l dt 2 lw 2 lc i t "Re, b = ".L[i], \
     for [i=1:3] f u "beta":(sel("b", B[i], column("im"))) w l lw 2 lc i t "Im, b = ".L[i], \
     p u "beta":(selp("b", "1e-3", column("re"))) w l lc rgb "gray" dt 2 lw 3 t "planar, Re", \
     p u "beta":(selp("b", "1e-3", column("im"))) w l lc rgb "gray" lw 3 t "planar, Im", \
     for [i=1:3] H[i] w l dt 3 lw 2 lc i t "hard sphere, b = ".L[i]
GP

fig fig3 <<GP
set logscale y; set format y "10^{%L}"; set key inside top left vertical box opaque
set title "Fig. 3: peak frequency of Im {/Symbol D}{/Symbol m}/{/Symbol m}_0 (shear, C = 1), rescaled by (b/h)^2"
set xlabel "b"; set ylabel "{/Symbol b}_{peak} (b/h)^2"
f = "$top/docs/peaks-table.csv"
plot for [r in "2 4 8"] f u (strcol("h_over_b") eq r ? column("h") / (r + 0) : NaN):(column("beta") / (r * r)) w lp pt 7 lw 2 t "h = ".r."b", \
     2 * x**2 w l dt 3 lc rgb "black" t "{/Symbol b}_{peak} = 2h^2, rescaled: 2b^2"
GP

bi4() { get "$ref/fig4/self.csv" re b="$1" alphaB_re=inf; }
fig fig4 <<GP
$sel
set title "Fig. 4: bending-only membrane, h = 2b (dashed: Re, solid: Im; dotted: {/Symbol a}_B = {/Symbol \245})"
set xlabel "{/Symbol b}_B"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig4/self.csv"; p = "$ref/fig4/planar-self.csv"
array B[3] = ["1e-1", "1e-2", "1e-3"]; array L[3] = ["0.1", "0.01", "0.001"]
array H[3] = [$(bi4 1e-1), $(bi4 1e-2), $(bi4 1e-3)]
plot for [i=1:3] f u "betaB":(sel("b", B[i], column("re"))) w l dt 2 lw 2 lc i t "Re, b = ".L[i], \
     for [i=1:3] f u "betaB":(sel("b", B[i], column("im"))) w l lw 2 lc i t "Im, b = ".L[i], \
     p u "betaB":(selp("b", "1e-3", column("re"))) w l lc rgb "gray" dt 2 lw 3 t "planar, Re", \
     p u "betaB":(selp("b", "1e-3", column("im"))) w l lc rgb "gray" lw 3 t "planar, Im", \
     for [i=1:3] H[i] w l dt 3 lw 2 lc i t "{/Symbol a}_B = {/Symbol \245}, b = ".L[i]
GP

fig fig5a <<GP
$sel
set title "Fig. 5a: shear and bending, E_B = 1, h = 2b, C = 1 (dashed: Re, solid: Im)"
set xlabel "{/Symbol b}"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig5a/self.csv"; p = "$ref/fig5a/planar-self.csv"
array B[3] = ["1e-1", "1e-2", "1e-3"]; array L[3] = ["0.1", "0.01", "0.001"]
plot for [i=1:3] f u "beta":(sel("b", B[i], column("re"))) w l dt 2 lw 2 lc i t "Re, b = ".L[i], \
     for [i=1:3] f u "beta":(sel("b", B[i], column("im"))) w l lw 2 lc i t "Im, b = ".L[i], \
     p u "beta":(selp("b", "1e-3", column("re"))) w l lc rgb "gray" dt 2 lw 3 t "planar, Re", \
     p u "beta":(selp("b", "1e-3", column("im"))) w l lc rgb "gray" lw 3 t "planar, Im", \
     -0.41907914990958972 w l dt 3 lc rgb "black" t "hard sphere, b = 0.1"
GP

fig fig5b <<GP
$sel
set title "Fig. 5b: b = 0.1, h = 2b, C = 1, several E_B (dashed: Re, solid: Im)"
set xlabel "{/Symbol b}"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig5b/self.csv"
array E[6] = ["0", "1e-2", "1e-1", "1e0", "1e1", "1e2"]; array L[6] = ["0", "0.01", "0.1", "1", "10", "100"]
plot for [i=1:6] f u "beta":(sel("EB", E[i], column("re"))) w l dt 2 lw 2 lc i t "Re, E_B = ".L[i], \
     for [i=1:6] f u "beta":(sel("EB", E[i], column("im"))) w l lw 2 lc i t "Im, E_B = ".L[i], \
     -0.41907914990958972 w l dt 3 lc rgb "black" t "hard sphere", \
     -0.29735096843504298 w l dt 3 lc rgb "gray" t "{/Symbol a}_B = {/Symbol \245}, bending only"
GP

fig fig6a <<GP
$sel
set title "Fig. 6a: b = 0.1, h = 2b, C = 1, E_B = 2/3 (dashed: Re, solid: Im; BIM symbols not available)"
set xlabel "{/Symbol b}"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig6a/self.csv"
array M[3] = ["shear", "bending", "both"]
plot for [i=1:3] f u "beta":(sel("model", M[i], column("re"))) w l dt 2 lw 2 lc i t "Re, ".M[i], \
     for [i=1:3] f u "beta":(sel("model", M[i], column("im"))) w l lw 2 lc i t "Im, ".M[i], \
     -0.41907914990958972 w l dt 3 lc rgb "black" t "hard sphere", \
     -0.29735096843504298 w l dt 3 lc rgb "gray" t "bending limit (exact)"
GP

fig fig6b <<GP
$sel
set title "Fig. 6b: both rigidities, b = 0.1, h = 2b, E_B = 2/3 (dashed: Re, solid: Im)"
set xlabel "{/Symbol h}{/Symbol w}/{/Symbol k}_S = {/Symbol b}/(6Bh)"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig6b/self.csv"
B(c) = 2.0 / (1 + c)
array C[2] = ["1e0", "1e2"]; array CV[2] = [1, 100]
plot for [i=1:2] f u (sel("C", C[i], column("beta") / (6 * B(CV[i]) * 0.2))):"re" w l dt 2 lw 2 lc i t sprintf("Re, C = %g", CV[i]), \
     for [i=1:2] f u (sel("C", C[i], column("beta") / (6 * B(CV[i]) * 0.2))):"im" w l lw 2 lc i t sprintf("Im, C = %g", CV[i])
GP

fig fig7 <<GP
set title "Fig. 7: pair mobility, h = 0.2, C = 1, E_B = 2/3 (dashed: Re, solid: Im; BIM symbols not available)"
set xlabel "{/Symbol b}"; set ylabel "6{/Symbol p}{/Symbol h}a {/Symbol m}^{12}"
f = "$ref/fig7/pair.csv"
selm(m, y) = (strcol("model") eq m) ? y : NaN
xi = 1 / 1.2
array M[3] = ["shear", "bending", "both"]
plot for [i=1:3] f u "beta":(selm(M[i], column("re"))) w l dt 2 lw 2 lc i t "Re, ".M[i], \
     for [i=1:3] f u "beta":(selm(M[i], column("im"))) w l lw 2 lc i t "Im, ".M[i], \
     1.5 * xi - xi**3 / 2 w l dt 3 lc rgb "black" t "hard sphere", \
     1.5 * xi - 0.3 * xi**3 w l dt 3 lc rgb "gray" t "drop"
GP

fig fig8 <<GP
$sel
unset logscale x; set format x "%g"
set multiplot layout 1,2 title "Fig. 8: displacement at {/Symbol w}_0 t = {/Symbol p}/2, h = 0.2, C = 1, E_B = 2/3 (BIM symbols not available)"
set xlabel "{/Symbol q}"; set key inside top right vertical box opaque
set xrange [0:pi]
array BE[3] = ["1e0", "4e0", "1.6e1"]; array L[3] = ["1", "4", "16"]
set ylabel "u_r {/Symbol k}_S/K"
plot for [i=1:3] "$ref/fig8/ur.csv" u (sel("beta", BE[i], column("theta"))):"u_t" w l lw 2 lc i t "{/Symbol b} = ".L[i]
set ylabel "u_{/Symbol q} {/Symbol k}_S/K"; set key inside bottom right
plot for [i=1:3] "$ref/fig8/utheta.csv" u (sel("beta", BE[i], column("theta"))):"u_t" w l lw 2 lc i t "{/Symbol b} = ".L[i]
unset multiplot
GP
fig time <<GP
selm(m, y) = (strcol("model") eq m) ? y : NaN
set multiplot layout 1,2 title "In time: b = 0.1, h = 2b, C = 1, E_B = 2/3 ({/Symbol t} = t/T, T = 6B{/Symbol h}h/{/Symbol k}_S)"
set xlabel "{/Symbol t}"; set key inside bottom left vertical box opaque
array M[3] = ["shear", "bending", "both"]
set ylabel "MSD / (2 D_0 t)"; set yrange [0.42:1.01]
plot for [i=1:3] "$ref/time/self-msd.csv" u "tau":(selm(M[i], column("re"))) w l lw 2 lc i t M[i], \
     1 - 0.41907914990958972 w l dt 3 lc rgb "black" t "1 + {/Symbol D}{/Symbol m}(0), shear and both", \
     1 - 0.29735096843504298 w l dt 3 lc rgb "gray" t "1 + {/Symbol D}{/Symbol m}(0), bending"
set ylabel "d log MSD / d log {/Symbol t}"; set key inside bottom left; set yrange [0.86:1.005]
plot for [i=1:3] "$ref/time/self-msd-exponent.csv" u "tau":(selm(M[i], column("re"))) w l lw 2 lc i t M[i], \
     1 w l dt 3 lc rgb "black" t "free diffusion"
unset multiplot
GP
echo "figures.sh: wrote the 10 figures to $out, as PNG and SVG"
