"""capmob from Python: certified values through ctypes on the shared library.

    import capmob
    r = capmob.eval("self", b="1/10", h="1/5", beta=1, digits=30)
    r.re, r.re_rad          # exact decimal strings: [re - re_rad, re + re_rad] holds the value
    r.re_interval           # an mpmath interval (when mpmath is installed)
    capmob.assert_matches("reference.csv", my_function, rel_tol=1e-12)   # for pytest

Inputs are exact: a string ("0.1", "1/10", "pi/2") or an int, Fraction or
Decimal is the number it writes; a float is taken as the shortest decimal that
reads back as it (repr), so 0.1 means 1/10.  The library is found through
$CAPMOB_LIB, then the system's search path (libcapmob.so), so install capmob
first (cmake --install) or point CAPMOB_LIB at build/libcapmob.so.
"""
import csv
import ctypes
import ctypes.util
import decimal
import fractions
import math
import os

__all__ = ["eval", "Result", "CapmobError", "assert_matches", "library"]

_lib = None


class CapmobError(Exception):
    """An evaluation that gave no value: .status is capmob's status (2 bad
    input, 1 tolerance not met, ...) and the message says why."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status


def library():
    """The loaded libcapmob (ctypes.CDLL), loaded on first use."""
    global _lib
    if _lib is not None:
        return _lib
    tried = []
    for name in (os.environ.get("CAPMOB_LIB"), ctypes.util.find_library("capmob"), "libcapmob.so"):
        if not name:
            continue
        try:
            lib = ctypes.CDLL(name)
            break
        except OSError as e:
            tried.append("%s (%s)" % (name, e))
    else:
        raise OSError("libcapmob not found; set CAPMOB_LIB to its path. Tried: " + "; ".join(tried))
    pp = ctypes.POINTER(ctypes.c_void_p)
    lib.capmob_eval_text.argtypes = [pp, pp, pp, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p]
    lib.capmob_eval_text.restype = ctypes.c_int
    lib.capmob_free.argtypes = [ctypes.c_void_p]
    lib.capmob_free.restype = None
    _lib = lib
    return lib


def _text(v):
    """an input as the exact text capmob reads"""
    if isinstance(v, bool):
        raise TypeError("a boolean is not a number")
    if isinstance(v, str):
        return v
    if isinstance(v, int):
        return str(v)
    if isinstance(v, fractions.Fraction):
        return "%d/%d" % (v.numerator, v.denominator)
    if isinstance(v, decimal.Decimal):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            return "inf" if v > 0 else repr(v)
        return repr(v)
    if isinstance(v, complex):
        return "%s,%s" % (_text(v.real), _text(v.imag))
    if isinstance(v, (tuple, list)) and len(v) == 2:
        return "%s,%s" % (_text(v[0]), _text(v[1]))
    raise TypeError("cannot give %r to capmob: use a string, int, Fraction, Decimal or float" % (v,))


class Result:
    """One evaluated point: every column of capmob eval as a string
    (.columns), and re, re_rad, im, im_rad, certified, method as attributes."""

    def __init__(self, header, row):
        self.columns = dict(zip(header.split(","), row.split(",")))
        c = self.columns
        self.re, self.re_rad, self.im, self.im_rad = c["re"], c["re_rad"], c["im"], c["im_rad"]
        self.certified = c.get("certified") == "1"
        self.method = c.get("method")

    def _bounds(self, mid, rad):
        m, r = fractions.Fraction(mid), fractions.Fraction(rad)
        return m - r, m + r

    @property
    def re_bounds(self):
        """exact (lower, upper) Fractions of the real part"""
        return self._bounds(self.re, self.re_rad)

    @property
    def im_bounds(self):
        return self._bounds(self.im, self.im_rad)

    def _iv(self, lo, hi):
        import mpmath                          # optional
        old = mpmath.iv.prec
        mpmath.iv.prec = max(53, 4 * len(self.re) + 16)
        try:
            # each end an outward-rounded interval of the exact fraction; their hull
            a = mpmath.iv.mpf(lo.numerator) / lo.denominator
            b = mpmath.iv.mpf(hi.numerator) / hi.denominator
            return mpmath.iv.mpf([a.a, b.b])
        finally:
            mpmath.iv.prec = old

    @property
    def re_interval(self):
        """the real part as an mpmath interval (outward rounded), when mpmath is installed"""
        return self._iv(*self.re_bounds)

    @property
    def im_interval(self):
        return self._iv(*self.im_bounds)

    def __repr__(self):
        return "Result(re=%s +/- %s, im=%s +/- %s, certified=%s)" % (
            self.re, self.re_rad, self.im, self.im_rad, self.certified)


def eval(quantity, digits=None, rel_tol=None, abs_tol=None, engine=None, method=None, max_terms=None, **keys):
    """capmob eval QUANTITY key=value ...: a Result, or CapmobError.

    quantity: "self", "pair", "ur", "utheta" or "planar-self"; keys: b, h, C,
    beta, EB, betaB, alpha, alphaB, theta, phase, or the physical ones (a, eta,
    kS, kB, omega, f), as in capmob eval."""
    opts = []
    for name, v in (("--digits", digits), ("--rel-tol", rel_tol), ("--abs-tol", abs_tol),
                    ("--engine", engine), ("--method", method), ("--max-terms", max_terms)):
        if v is not None:
            opts += [name, _text(v)]
    kv = " ".join("%s=%s" % (k, _text(v)) for k, v in keys.items())
    lib = library()
    h, r, e = ctypes.c_void_p(), ctypes.c_void_p(), ctypes.c_void_p()
    status = lib.capmob_eval_text(ctypes.byref(h), ctypes.byref(r), ctypes.byref(e),
                                  quantity.encode(), kv.encode(), " ".join(opts).encode())
    try:
        if status != 0:
            raise CapmobError(status, ctypes.string_at(e).decode() if e.value else "status %d" % status)
        return Result(ctypes.string_at(h).decode(), ctypes.string_at(r).decode())
    finally:
        for p in (h, r, e):
            if p.value:
                lib.capmob_free(p)


from capmob.verify import assert_matches  # noqa: E402
