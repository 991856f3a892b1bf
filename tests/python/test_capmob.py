"""The Python package (python/capmob) against independent values: the
paper's hardSphere closed form, exact in rationals, for capmob.eval and for
assert_matches with a callable and with a CSV candidate; the refusals; the
mpmath interval when mpmath is installed; python3 -m capmob.  Run by ctest
with CAPMOB_LIB (the shared library), CAPMOB_CLI (the tool) and PYTHONPATH."""
import fractions
import os
import subprocess
import sys
import tempfile
import unittest

import capmob

F = fractions.Fraction
CLI = os.environ.get("CAPMOB_CLI", "capmob")


def hard_sphere(b, h):
    """hardSphere: alpha -> inf, -x^3 (15 - 7x^2 + x^4)/(4 (1 - x^2)) b/R, x = 1/R, R = 1 + h"""
    R = 1 + h
    x = 1 / R
    return -x ** 3 * (15 - 7 * x ** 2 + x ** 4) / (4 * (1 - x ** 2)) * b / R


class TestEval(unittest.TestCase):
    def test_hard_sphere_in_the_ball(self):
        r = capmob.eval("self", b="1/10", h="1/5", alpha="inf", digits=25)
        lo, hi = r.re_bounds
        truth = hard_sphere(F(1, 10), F(1, 5))
        self.assertTrue(lo <= truth <= hi, (r, float(truth)))
        self.assertTrue(r.certified)
        self.assertEqual(r.im_bounds, (0, 0))          # a real system: an exact zero
        self.assertLess(hi - lo, F(1, 10 ** 25))

    def test_inputs_are_exact(self):
        # 0.1 as a float means 1/10, as the string "0.1" and the Fraction do
        a = capmob.eval("self", b=0.1, h=0.2, beta=1, digits=15)
        b = capmob.eval("self", b=F(1, 10), h="1/5", beta="1", digits=15)
        self.assertEqual((a.re, a.im), (b.re, b.im))

    def test_refusals_name_the_key(self):
        with self.assertRaises(capmob.CapmobError) as e:
            capmob.eval("self", b="1/10", h="1/5", bta=1)
        self.assertEqual(e.exception.status, 2)
        self.assertIn("bta", str(e.exception))
        with self.assertRaises(capmob.CapmobError) as e:
            capmob.eval("self", b="1/2", h="1/5", beta=1)
        self.assertIn("'b'", str(e.exception))

    def test_mpmath_interval(self):
        try:
            import mpmath
        except ImportError:
            self.skipTest("mpmath is not installed")
        r = capmob.eval("self", b="1/10", h="1/5", alpha="inf", digits=25)
        iv = r.re_interval
        t = hard_sphere(F(1, 10), F(1, 5))
        old = mpmath.iv.prec
        mpmath.iv.prec = 200
        try:
            tv = mpmath.iv.mpf(t.numerator) / t.denominator
            self.assertTrue(iv.a <= tv.a and tv.b <= iv.b, (iv, tv))
        finally:
            mpmath.iv.prec = old


class TestAssertMatches(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.ref = os.path.join(cls.dir.name, "ref.csv")
        with open(cls.ref, "w") as f:
            subprocess.run([CLI, "sweep", "self", "b=1/10", "alpha=inf", "--list", "h=1/5,1/2,1,2",
                            "--digits", "25"], stdout=f, check=True)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    @staticmethod
    def good(b, h, **_):
        return float(hard_sphere(F(b), F(h)))

    def test_callable_passes_and_fails(self):
        capmob.assert_matches(self.ref, self.good, rel_tol=1e-14)
        with self.assertRaises(AssertionError) as e:
            capmob.assert_matches(self.ref, lambda **k: self.good(**k) * (1 + 1e-9), rel_tol=1e-12)
        self.assertIn("h=", str(e.exception))            # the failing rows' inputs
        self.assertIn("Mismatched values", str(e.exception))

    def test_csv_candidate_and_the_module(self):
        cand = os.path.join(self.dir.name, "cand.csv")
        bad = os.path.join(self.dir.name, "bad.csv")
        with open(cand, "w") as f, open(bad, "w") as g:
            f.write("h,b,alpha,re,im\n")                   # other column order, decimals
            g.write("h,b,alpha,re,im\n")
            for h in ("0.2", "0.5", "1", "2"):
                v = self.good("0.1", h)
                f.write("%s,0.1,inf,%.17g,0\n" % (h, v))
                g.write("%s,0.1,inf,%.17g,0\n" % (h, v * (1 + 1e-9)))
        capmob.assert_matches(self.ref, cand, rel_tol="1e-14", max_ulps=2)
        run = lambda c: subprocess.run([sys.executable, "-m", "capmob", "verify", self.ref, c],
                                       capture_output=True, text=True)
        self.assertEqual(run(cand).returncode, 0)
        p = run(bad)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertIn("FAIL", p.stdout)


class TestExample(unittest.TestCase):
    def test_example_runs(self):
        here = os.path.dirname(os.path.abspath(__file__))
        ex = os.path.join(here, "..", "..", "examples", "self.py")
        p = subprocess.run([sys.executable, ex], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("ok:", p.stdout)


if __name__ == "__main__":
    unittest.main()
