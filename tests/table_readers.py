"""Every table is read correctly by Python, numpy, C strtod and gnuplot
(docs/table-format.md): the golden tables of reference_data/ and the tables
given on the command line.  Fails on the tables of capmob 0.2.0 (fractions
such as 1/10 in the input columns, words in numeric columns).

Usage: python3 table_readers.py STRTOD_CHECKER TABLE.csv ... (a table's
manifest.json beside it gives the column types; without one, the types come
from capmob's column dictionary in the first manifest read)."""
import csv
import fractions
import json
import math
import os
import re
import shutil
import subprocess
import sys

F = fractions.Fraction
NUMBER = re.compile(r"^-?[0-9](\.[0-9]+)?e[+-]?[0-9]+$|^0$|^-?inf$|^nan$")
# what C strtod (and gnuplot, which reads data through it) takes as the
# start of a number: a text cell must not begin like one unless all of it is
STRTOD_PREFIX = re.compile(r"[ \t]*[+-]?(0[xX]([0-9a-fA-F]+\.?[0-9a-fA-F]*|\.[0-9a-fA-F]+)([pP][+-]?[0-9]+)?"
                           r"|([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?|[iI][nN][fF]([iI][nN][iI][tT][yY])?|[nN][aA][nN])")
fails = 0
types = {"seconds": "number"}   # sweep --timing only: no manifest lists it


def bad(msg):
    global fails
    fails += 1
    print("FAIL: " + msg)


def exact_value(s):
    """capmob's exact forms: a decimal or p/q, q*pi, pi, inf, nan"""
    if s in ("inf", "nan"):
        return float(s)
    if s.startswith("[") and s.endswith("]"):
        s = s[1:-1]                  # a fraction or multiple of pi, written as text
    if s.endswith("pi"):
        q = s[:-2].rstrip("*")
        return float(F(q) if q else 1) * math.pi, True
    return F(s)


def round17(q):
    """q correctly rounded to 17 significant digits, exactly (no tie: q is
    not a finite decimal)"""
    if q == 0:
        return q
    e = math.floor(math.log10(abs(q))) - 16
    for _ in range(3):
        m = abs(q) / F(10) ** e
        n = math.floor(m + F(1, 2))
        if n >= 10 ** 17:
            e += 1
        elif n < 10 ** 16:
            e -= 1
        else:
            return (1 if q > 0 else -1) * n * F(10) ** e
    raise ValueError(q)


def check(path, checker):
    d = os.path.dirname(path)
    man = os.path.join(d, "manifest.json")
    if os.path.exists(man):
        m = json.load(open(man))
        if "columns" not in m["tables"][0]:
            bad("%s: the manifest has no column dictionary" % man)
        for t in m["tables"]:
            for c in t.get("columns", []):
                types[c["name"]] = c["type"]
    rows = list(csv.reader(open(path, newline="")))
    head, body = rows[0], rows[1:]
    ninputs = head.index("re")
    numeric = [i for i, h in enumerate(head) if types.get(h, "text" if h.endswith("_exact") else None) in ("number", "integer")]
    unknown = [h for h in head if h not in types and not h.endswith("_exact")]
    if unknown:
        bad("%s: columns without a type in the dictionary: %s" % (path, unknown))
    # no cell of any column is read by strtod or gnuplot as its leading
    # digits: 2/3 would be 2, 1/kg would be 1 (a text cell is text throughout)
    for r in body:
        for i, c in enumerate(r):
            m = STRTOD_PREFIX.match(c)
            if m and m.end() != len(c):
                bad("%s: column %s: strtod and gnuplot read %r as the number %r" % (path, head[i], c, c[:m.end()]))
                return
    # Python float() and int()
    for r in body:
        for i in numeric:
            try:
                v = float(r[i])
                if types[head[i]] == "integer":
                    int(r[i])
            except ValueError:
                bad("%s: column %s: float(%r) fails" % (path, head[i], r[i]))
                return
    # one notation in the input columns; the exact companions agree with the numbers
    for i in range(ninputs):
        for r in body:
            if not NUMBER.match(r[i]):
                bad("%s: input column %s holds %r, not capmob's one notation" % (path, head[i], r[i]))
                return
        if head[i] + "_exact" in head:
            j = head.index(head[i] + "_exact")
            for r in body:
                e = exact_value(r[j])
                if isinstance(e, tuple):
                    ok = abs(float(r[i]) - e[0]) <= 4e-16 * abs(e[0])
                elif isinstance(e, float):
                    ok = r[i] == r[j]
                else:
                    ok = F(r[i]) == e or F(r[i]) == round17(e)
                if not ok:
                    bad("%s: %s = %s does not round %s_exact = %s" % (path, head[i], r[i], head[i], r[j]))
                    return
    # numpy: every numeric column a float or integer column
    try:
        import numpy as np
        a = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
        for i in numeric:
            if a.dtype[head[i]].kind not in "fi":
                bad("%s: numpy reads column %s as %s" % (path, head[i], a.dtype[head[i]]))
        x = np.loadtxt(path, delimiter=",", skiprows=1, usecols=numeric, ndmin=2)
        if x.shape != (len(body), len(numeric)):
            bad("%s: numpy.loadtxt shape %s" % (path, x.shape))
    except ImportError:
        print("numpy not installed: skipped for %s" % path)
    # C strtod consumes every numeric cell
    p = subprocess.run([checker, path] + [str(i) for i in numeric], capture_output=True, text=True)
    if p.returncode != 0:
        bad("%s: strtod: %s" % (path, p.stdout + p.stderr))
    # gnuplot: the min and max of the first input column, by name
    if shutil.which("gnuplot"):
        col = head[0]
        vals = [float(r[0]) for r in body]
        script = ('set datafile separator ","; stats "%s" using "%s" nooutput; print sprintf("%%.17g %%.17g", STATS_min, STATS_max)'
                  % (path, col))
        g = subprocess.run(["gnuplot", "-e", script], capture_output=True, text=True)
        got = (g.stdout + g.stderr).split()
        try:
            lo, hi = float(got[-2]), float(got[-1])
        except (IndexError, ValueError):
            bad("%s: gnuplot: %s" % (path, g.stdout + g.stderr))
        else:
            if abs(lo - min(vals)) > 1e-12 * abs(min(vals)) or abs(hi - max(vals)) > 1e-12 * abs(max(vals)):
                bad("%s: gnuplot reads %s in [%g, %g], the table holds [%g, %g]" % (path, col, lo, hi, min(vals), max(vals)))
    else:
        print("gnuplot not installed: skipped for %s" % path)


def main():
    checker, paths = sys.argv[1], sys.argv[2:]
    for p in paths:
        check(p, checker)
    print("%d tables, %d failed" % (len(paths), fails))
    return 1 if fails else 0


sys.exit(main())
