#!/usr/bin/env python3
"""A plain mpmath loop over the self-mobility series, for comparison with
capmob's certified engine (bench/compare.sh).  Same per-mode 2x2 system
(docs/definitions.md), same regrouped general term, no error bound: it sums N terms at
35 digits, N given (capmob's own N at 30 digits, so both do the same work).

usage: mpmath_self.py B BETA N [REPEATS]   (h = 2B, C = 1, shear only)
prints: value, median seconds per evaluation
"""
import sys, time
from statistics import median
import mpmath as mp

def self_mobility(b, beta, N, C=1):
    h = 2 * b
    x = 1 / (1 + h)
    al = -4j * (2 / (1 + C)) * h / beta
    ab = 0
    s = mp.mpc(0)
    xn = mp.mpf(1)
    for n in range(1, N + 1):
        xn *= x
        nu = n * (n + 1)
        m1, p3 = 2 * n - 1, 2 * n + 3
        # rows over (u, v, x^n, x^{n+2}), as in docs/definitions.md
        X = [-1 / mp.mpf(m1), 1, -1 / mp.mpf(m1), 1 / mp.mpf(p3)]
        Y = [mp.mpf(n - 2) / m1, -n, -mp.mpf(n + 1) / m1, mp.mpf(n + 3) / p3]
        Z = [-mp.mpf(n) / m1, n + 2, mp.mpf(n - 1) / m1, -mp.mpf(n + 1) / p3]
        L1 = [-(2 * n + 1), (2 * n + 1) * p3, 0, 0]
        L2 = [(2 * n + 1) * (n + 3), -(2 * n + 1) * (n + 1) * p3, 0, 0]
        e1 = [L1[k] + al * ((1 + 2 * C) * nu * X[k] + (1 - (1 + C) * nu) * Y[k])
              - ab * nu * (2 - nu) * X[k] for k in range(4)]
        e2 = [L2[k] - al * (1 + 2 * C) * nu * Z[k] - ab * (n - 1) * (n + 2) * nu**2 * X[k]
              for k in range(4)]
        c1 = -(e1[2] * xn + e1[3] * xn * x * x)
        c2 = -(e2[2] * xn + e2[3] * xn * x * x)
        det = e1[0] * e2[1] - e1[1] * e2[0]
        u = (c1 * e2[1] - e1[1] * c2) / det
        v = (e1[0] * c2 - c1 * e2[0]) / det
        s += nu * (u * xn / m1 - v * xn * x * x)
    return 3 * b / 4 * s

def main():
    mp.mp.dps = 35
    b = mp.mpf(1) / int(sys.argv[1]) if "/" not in sys.argv[1] else mp.mpf(1) / int(sys.argv[1].split("/")[1])
    beta = mp.mpf(sys.argv[2])
    N = int(sys.argv[3])
    reps = int(sys.argv[4]) if len(sys.argv) > 4 else 7
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        z = self_mobility(b, beta, N)
        times.append(time.perf_counter() - t0)
    print(mp.nstr(z, 30), "%.3e" % median(times))

if __name__ == "__main__":
    main()
