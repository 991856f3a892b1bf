"""assert_matches: another implementation against a certified capmob table,
as numpy.testing.assert_allclose would do it, but with the reference's balls:
the error of a candidate value c against the exact value is at most
|c - mid| + rad, computed exactly in Fractions, and it must be within
max(abs_tol, rel_tol |z|), |z| the reference's modulus from below, and
within max_ulps of c's double when given (docs/verify.md)."""
import csv
import fractions
import math

F = fractions.Fraction


def _exact(s):
    """an input cell as an exact number when it is one, else the text ("inf", "pi/2")"""
    try:
        return F(s)
    except (ValueError, ZeroDivisionError):
        return s.strip()


def _read(path):
    with open(path, newline="", encoding="utf-8-sig") as f:   # a spreadsheet's BOM
        rows = list(csv.reader(f))
    if len(rows) < 2:
        raise ValueError("%s: no rows" % path)
    head = [h.strip() for h in rows[0]]
    if len(set(head)) != len(head):
        raise ValueError("%s: a column appears twice" % path)
    return head, rows[1:]


def _key(values):
    return tuple(_exact(v) for v in values)


def _ref_inputs(head, rows, cand_head=None):
    """the reference's input columns (those before re, and model) that the
    candidate has (all when cand_head is None), and for each row the exact
    form of each (its COL_exact cell when the table has one): docs/table-format.md"""
    nin = head.index("re")
    names = [h for h in head[:nin] if cand_head is None or h in cand_head]
    if "model" in head and cand_head is not None and "model" in cand_head:
        names.append("model")
    src = [head.index(n + "_exact") if n + "_exact" in head else head.index(n) for n in names]
    return names, [[r[i] for i in src] for r in rows]


def _number(v):
    """a candidate value as an exact Fraction (a float exactly, a string as written)"""
    if isinstance(v, str):
        return F(v) if v.strip().lower() not in ("nan", "inf", "-inf", "+inf") else float(v)
    f = float(v)
    return F(f) if math.isfinite(f) else f


def _parts(v):
    if isinstance(v, complex):
        return v.real, v.imag
    if isinstance(v, (tuple, list)):
        return v[0], v[1]
    return v, 0.0


def _fmt_inputs(names, values):
    return " ".join("%s=%s" % (n, v) for n, v in zip(names, values))


def assert_matches(reference_csv, candidate, rel_tol=1e-12, abs_tol=0, max_ulps=None):
    """Raise AssertionError, listing the worst rows with their inputs, unless
    every value of the candidate is within the tolerance of the certified
    reference.

    candidate: the path of a CSV with the reference's input columns and
    columns re, im; or a callable taking the inputs as keyword arguments
    (strings, exactly as the reference writes them) and returning a complex,
    a (re, im) pair, or a real number.  rel_tol and abs_tol may be floats
    (taken exactly) or strings ("1e-12")."""
    head, rows = _read(reference_csv)
    if "re" not in head:
        raise ValueError("%s: not a capmob table (no column re)" % reference_csv)
    col = {h: i for i, h in enumerate(head)}
    for need in ("re_rad", "im", "im_rad"):
        if need not in col:
            raise ValueError("%s: not a certified capmob table (no column %s)" % (reference_csv, need))
    if "certified" in col and any(r[col["certified"]] != "1" for r in rows):
        raise ValueError("%s: not certified (an estimating engine's table)" % reference_csv)
    rt, at = F(rel_tol), F(abs_tol)

    if callable(candidate):
        names, exact = _ref_inputs(head, rows)
        nin = head.index("re")
        shown = [[r[i] for i in range(nin)] for r in rows]
        values = {}
        for r, e in zip(rows, exact):
            kw = dict(zip(head[:nin], r[:nin]))
            if "model" in col:
                kw["model"] = r[col["model"]]
            values[_key(e)] = _parts(candidate(**kw))
        missing = []
    else:
        ch, crows = _read(candidate)
        for n in ("re", "im"):
            if n not in ch:
                raise ValueError("%s: no column %s" % (candidate, n))
        names, exact = _ref_inputs(head, rows, ch)
        if not names:
            raise ValueError("%s: none of the reference's input columns" % candidate)
        keys = [_key(e) for e in exact]
        if len(set(keys)) != len(keys):
            raise ValueError("%s: lacks an input column that tells the reference's rows apart" % candidate)
        idx = [ch.index(n) for n in names]
        values = {_key([c[i] for i in idx]): (c[ch.index("re")], c[ch.index("im")]) for c in crows}
        missing = [r for r, e in zip(rows, exact) if _key(e) not in values]
        shown = [[r[head.index(n)] for n in names] for r in rows]
    by_row = {id(r): s for r, s in zip(rows, shown)}
    keys_of = {id(r): _key(e) for r, e in zip(rows, exact)}
    shown_names = head[:head.index("re")] if callable(candidate) else names

    failures = []                              # (relative error, text)
    for r in rows:
        k = keys_of[id(r)]
        if k not in values:
            continue
        mids = [F(r[col["re"]]), F(r[col["im"]])]
        rads = [F(r[col["re_rad"]]), F(r[col["im_rad"]])]
        # |z| from below, squared, exactly
        zl2 = sum(max(F(0), abs(m) - d) ** 2 for m, d in zip(mids, rads))
        for part, v, m, d in zip(("re", "im"), values[k], mids, rads):
            c = _number(v)
            if isinstance(c, float):           # nan or inf
                failures.append((math.inf, "%s: %s = %r is not finite" % (_fmt_inputs(shown_names, by_row[id(r)]), part, v)))
                continue
            up = abs(c - m) + d                # >= |c - exact|
            ok = up <= at or up * up <= rt * rt * zl2
            ulp = math.ulp(float(c)) if float(c) != 0 else math.ulp(0.0)
            if max_ulps is not None and up > F(max_ulps) * F(ulp):
                ok = False
            if not ok:
                rel = float(up) / math.sqrt(float(zl2)) if zl2 > 0 else math.inf
                failures.append((rel, "%s: %s = %.17g, reference %s +/- %s, error <= %.3g relative, %.3g ulps"
                                 % (_fmt_inputs(shown_names, by_row[id(r)]), part, float(c), r[col[part]],
                                    r[col[part + "_rad"]], rel, float(up) / ulp)))
    if failures or missing:
        failures.sort(key=lambda t: -t[0])
        lines = ["Not equal to the certified reference %s within rel_tol=%s, abs_tol=%s%s"
                 % (reference_csv, rel_tol, abs_tol, "" if max_ulps is None else ", max_ulps=%s" % max_ulps),
                 "Mismatched values: %d of %d" % (len(failures), 2 * (len(rows) - len(missing)))]
        lines += ["  " + t for _, t in failures[:10]]
        if missing:
            lines.append("Reference rows with no candidate row: %d, first %s"
                         % (len(missing), _fmt_inputs(shown_names, by_row[id(missing[0])])))
        raise AssertionError("\n".join(lines))
