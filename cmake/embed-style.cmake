# Writes the figure style (IN, tools/figure-style.gp) as a C header (OUT)
# holding one string, capmob_figure_style.  Used by CMakeLists.txt at
# configure time and by tests/fuzz.sh as  cmake -DIN=... -DOUT=... -P this.
file(READ ${IN} CAPMOB_STYLE)
string(REPLACE "\\" "\\\\" CAPMOB_STYLE "${CAPMOB_STYLE}")
string(REPLACE "\"" "\\\"" CAPMOB_STYLE "${CAPMOB_STYLE}")
string(REPLACE "\n" "\\n\"\n\"" CAPMOB_STYLE "${CAPMOB_STYLE}")
file(WRITE ${OUT}.tmp
     "/* made from tools/figure-style.gp by cmake/embed-style.cmake: do not edit */\n"
     "static const char capmob_figure_style[] =\n\"${CAPMOB_STYLE}\";\n")
configure_file(${OUT}.tmp ${OUT} COPYONLY)
file(REMOVE ${OUT}.tmp)
