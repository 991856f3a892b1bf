"""capmob from Python: the certified dmu/mu0 at Fig. 2's setting (b = 1/10,
h = 2b, C = 1, beta = 1) and a check of one's own implementation against it.
Run: CAPMOB_LIB=/path/to/libcapmob.so PYTHONPATH=/path/to/capmob/python python3 self.py"""
import capmob

r = capmob.eval("self", b="1/10", h="1/5", C=1, beta=1, digits=30)
print("dmu/mu0 =", r.re, "+/-", r.re_rad, "+ i (", r.im, "+/-", r.im_rad, ")")
# the double engine as "another implementation", checked against the certified value
d = capmob.eval("self", b="1/10", h="1/5", C=1, beta=1, engine="double")
lo, hi = r.re_bounds
ok = abs(float(d.re) - float((lo + hi) / 2)) <= 1e-12 * abs(float(lo))
print("ok: the double engine agrees" if ok else "MISMATCH")
raise SystemExit(0 if ok else 1)
