#!/usr/bin/env bash
# Regenerates docs/figures/*.png, the paper's Figs. 2-8, from the certified
# golden tables in reference_data/ (and docs/peaks-table.csv for Fig. 3) with
# gnuplot.  gnuplot is optional for capmob: install it with
#   apt-get install gnuplot-nox
# Usage: tools/figures.sh [OUTDIR]      (default docs/figures)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$top/docs/figures}
ref=$top/reference_data
command -v gnuplot >/dev/null || { echo "figures.sh: gnuplot is not installed (apt-get install gnuplot-nox)" >&2; exit 2; }
mkdir -p "$out"

common='
set datafile separator ","
set terminal pngcairo size 900,560 font ",11"
set logscale x
set format x "10^{%L}"
set grid lc rgb "#dddddd"
set key outside right top
'
# gnuplot helpers: rows of a table whose string column c equals v
sel='sel(c, v, y) = (strcol(c) eq v) ? y : NaN'

gnuplot <<GP
$common
$sel
set output "$out/fig2.png"
set title "Fig. 2: shear-only membrane, h = 2b, C = 1 (dashed: Re, solid: Im)"
set xlabel "{/Symbol b}"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig2/self.csv"; p = "$ref/fig2/planar-self.csv"
hs(v) = system(sprintf("awk -F, '\$1==\"%s\" && \$5==\"inf\" {print \$6}' %s", v, f)) + 0
plot for [b in "1/10 1/100 1/1000"] f u "beta":(sel("b", b, column("re"))) w l dt 2 lw 2 t "Re, b = ".b, \
     for [b in "1/10 1/100 1/1000"] f u "beta":(sel("b", b, column("im"))) w l lw 2 t "Im, b = ".b, \
     p u "beta":(sel("b", "1/1000", column("re"))) w l lc rgb "gray" dt 2 lw 3 t "planar (Re)", \
     p u "beta":(sel("b", "1/1000", column("im"))) w l lc rgb "gray" lw 3 t "planar (Im)", \
     for [b in "1/10 1/100 1/1000"] hs(b) w l dt 3 lc rgb "black" notitle
GP

gnuplot <<GP
$common
set output "$out/fig3.png"
set logscale y; set format y "10^{%L}"
set title "Fig. 3: peak frequency of Im {/Symbol D}{/Symbol m}/{/Symbol m}_0 (shear, C = 1), rescaled by (b/h)^2"
set xlabel "b"; set ylabel "{/Symbol b}_{peak} (b/h)^2"
f = "$top/docs/peaks-table.csv"
plot for [r in "2 4 8"] f u (strcol("h_over_b") eq r ? column("h") / (r + 0) : NaN):(column("beta") / (r * r)) w lp pt 7 lw 2 t "h = ".r."b", \
     2 * x**2 w l dt 2 lc rgb "black" t "{/Symbol b}_{peak} = 2h^2, rescaled: 2b^2"
GP

gnuplot <<GP
$common
$sel
set output "$out/fig4.png"
set title "Fig. 4: bending-only membrane, h = 2b (dashed: Re, solid: Im)"
set xlabel "{/Symbol b}_B"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig4/self.csv"; p = "$ref/fig4/planar-self.csv"
bi(v) = system(sprintf("awk -F, '\$1==\"%s\" && \$4==\"inf\" {print \$5}' %s", v, f)) + 0
plot for [b in "1/10 1/100 1/1000"] f u "betaB":(sel("b", b, column("re"))) w l dt 2 lw 2 t "Re, b = ".b, \
     for [b in "1/10 1/100 1/1000"] f u "betaB":(sel("b", b, column("im"))) w l lw 2 t "Im, b = ".b, \
     p u "betaB":(sel("b", "1/1000", column("re"))) w l lc rgb "gray" dt 2 lw 3 t "planar (Re)", \
     p u "betaB":(sel("b", "1/1000", column("im"))) w l lc rgb "gray" lw 3 t "planar (Im)", \
     for [b in "1/10 1/100 1/1000"] bi(b) w l dt 3 lc rgb "black" notitle
GP

gnuplot <<GP
$common
$sel
set output "$out/fig5a.png"
set title "Fig. 5a: shear and bending, E_B = 1, h = 2b, C = 1"
set xlabel "{/Symbol b}"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig5a/self.csv"; p = "$ref/fig5a/planar-self.csv"
plot for [b in "1/10 1/100 1/1000"] f u "beta":(sel("b", b, column("re"))) w l dt 2 lw 2 t "Re, b = ".b, \
     for [b in "1/10 1/100 1/1000"] f u "beta":(sel("b", b, column("im"))) w l lw 2 t "Im, b = ".b, \
     p u "beta":(sel("b", "1/1000", column("re"))) w l lc rgb "gray" dt 2 lw 3 t "planar (Re)", \
     p u "beta":(sel("b", "1/1000", column("im"))) w l lc rgb "gray" lw 3 t "planar (Im)", \
     -0.41907914990958972 w l dt 3 lc rgb "black" t "hard sphere, b = 1/10"
GP

gnuplot <<GP
$common
$sel
set output "$out/fig5b.png"
set title "Fig. 5b: b = 1/10, h = 2b, C = 1, several E_B"
set xlabel "{/Symbol b}"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig5b/self.csv"
plot for [e in "0 1/100 1/10 1 10 100"] f u "beta":(sel("EB", e, column("re"))) w l dt 2 lw 2 t "Re, E_B = ".e, \
     for [e in "0 1/100 1/10 1 10 100"] f u "beta":(sel("EB", e, column("im"))) w l lw 2 t "Im, E_B = ".e, \
     -0.41907914990958972 w l dt 3 lc rgb "black" t "hard sphere", \
     -0.29735096843504298 w l dt 3 lc rgb "gray" t "{/Symbol a}_B = {/Symbol \245}, bending only"
GP

gnuplot <<GP
$common
$sel
set output "$out/fig6a.png"
set title "Fig. 6a: b = 1/10, h = 2b, C = 1, E_B = 2/3 (BIM symbols not available)"
set xlabel "{/Symbol b}"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig6a/self.csv"
plot for [m in "shear bending both"] f u "beta":(sel("model", m, column("re"))) w l dt 2 lw 2 t "Re, ".m, \
     for [m in "shear bending both"] f u "beta":(sel("model", m, column("im"))) w l lw 2 t "Im, ".m, \
     -0.41907914990958972 w l dt 3 lc rgb "black" t "hard sphere", \
     -0.29735096843504298 w l dt 3 lc rgb "gray" t "bending limit (exact)"
GP

gnuplot <<GP
$common
$sel
set output "$out/fig6b.png"
set title "Fig. 6b: both rigidities, b = 1/10, h = 2b, E_B = 2/3 (BIM symbols not available)"
set xlabel "{/Symbol h}{/Symbol w}/{/Symbol k}_S = {/Symbol b}/(6Bh)"; set ylabel "{/Symbol D}{/Symbol m}/{/Symbol m}_0"
f = "$ref/fig6b/self.csv"
B(c) = 2.0 / (1 + c)
plot for [c in "1 100"] f u (sel("C", c, column("beta") / (6 * B(c + 0) * 0.2))):"re" w l dt 2 lw 2 t "Re, C = ".c, \
     for [c in "1 100"] f u (sel("C", c, column("beta") / (6 * B(c + 0) * 0.2))):"im" w l lw 2 t "Im, C = ".c
GP

gnuplot <<GP
$common
$sel
set output "$out/fig7.png"
set title "Fig. 7: pair mobility, h = 1/5, C = 1, E_B = 2/3 (BIM symbols not available)"
set xlabel "{/Symbol b}"; set ylabel "6{/Symbol p}{/Symbol h}a {/Symbol m}^{12}"
f = "$ref/fig7/pair.csv"
xi = 1 / 1.2
plot for [m in "shear bending both"] f u "beta":(sel("model", m, column("re"))) w l dt 2 lw 2 t "Re, ".m, \
     for [m in "shear bending both"] f u "beta":(sel("model", m, column("im"))) w l lw 2 t "Im, ".m, \
     1.5 * xi - xi**3 / 2 w l dt 3 lc rgb "black" t "hard sphere", \
     1.5 * xi - 0.3 * xi**3 w l dt 1 lc rgb "gray" t "drop"
GP

# Fig. 8: theta is stored exactly (k/36*pi); a numeric copy for plotting
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for q in ur utheta; do
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; print "beta,theta,u_t"; next }
             { t = $c["theta"]; v = 0
               if (t != "0") { split(t, a, "*"); split(a[1], r, "/"); v = (r[2] ? r[1] / r[2] : r[1]) * 3.141592653589793 }
               print $c["beta"] "," v "," $c["u_t"] }' "$ref/fig8/$q.csv" >"$tmp/$q.csv"
done
gnuplot <<GP
$common
$sel
unset logscale x; set format x "%g"
set output "$out/fig8.png"
set multiplot layout 1,2 title "Fig. 8: displacement at {/Symbol w}_0 t = {/Symbol p}/2, h = 1/5, C = 1, E_B = 2/3 (BIM symbols not available)"
set xlabel "{/Symbol q}"; set key inside top right
set xrange [0:pi]
set ylabel "u_r {/Symbol k}_S/K"
plot for [b in "1 4 16"] "$tmp/ur.csv" u (sel("beta", b, column("theta"))):"u_t" w l lw 2 t "{/Symbol b} = ".b
set ylabel "u_{/Symbol q} {/Symbol k}_S/K"
plot for [b in "1 4 16"] "$tmp/utheta.csv" u (sel("beta", b, column("theta"))):"u_t" w l lw 2 t "{/Symbol b} = ".b
unset multiplot
GP
echo "figures.sh: wrote $(ls "$out"/*.png | wc -l) figures to $out"
