# capmob's figure style: loaded by tools/figures.sh and built into the
# capmob tool (report, planar-study) by CMakeLists.txt, so every figure
# shares it.  The rules are in tools/figure-style.md.
#
# Colours, one per value of the physical parameter a figure varies (b, E_B,
# model, C) or per engine: the Okabe-Ito palette, readable by colour-blind
# readers and in grey print.  Line style says the part: Re dashed (dt 2), Im
# solid (dt 1).  References (hard sphere, limits, slopes) are black or grey,
# dotted (dt 3).
set linetype 1 lc rgb "#0072B2" lw 2 pt 7 ps 0.8
set linetype 2 lc rgb "#D55E00" lw 2 pt 5 ps 0.8
set linetype 3 lc rgb "#009E73" lw 2 pt 9 ps 0.9
set linetype 4 lc rgb "#CC79A7" lw 2 pt 11 ps 0.9
set linetype 5 lc rgb "#E69F00" lw 2 pt 13 ps 0.9
set linetype 6 lc rgb "#56B4E9" lw 2 pt 6 ps 0.8
set linetype 7 lc rgb "#000000" lw 2 pt 4 ps 0.8
set linetype 8 lc rgb "#999999" lw 2 pt 8 ps 0.8
set linetype cycle 8
set grid lc rgb "#dddddd" lw 1
# legends inside the frame, on an opaque box so no line shows through
set key inside top right opaque box lc rgb "#bbbbbb" samplen 3 spacing 1.1
