#!/usr/bin/env python3
"""Measures how far splinekit's GCV choice of lambda agrees with SciPy 1.10's
make_smoothing_spline(lam=None) as n grows, and why (issue 15: "agreement to 1e-10" held only
up to n ~ 200). Not a test: a measurement whose table is docs/smoothing.md's "GCV agreement
with SciPy". Run: python3 tests/reference/measure_gcv_agreement.py [c++ compiler]

Per case (the reference generator's data: x over [0, 10], sin + noise, seeds 1..4):
  lam_s, gcv_s    SciPy's chosen lambda and its GCV value there (captured from its
                  minimize_scalar call, as generate_smoothing.py does)
  lam_o           ours (gcv_search::scipy: SciPy's bounded Brent replayed)
  dgcv_same       |our GCV at lam_s - gcv_s| / gcv_s: the two codes' GCV at the same lambda
                  (their rounding; ours agrees with 40-digit values, generate_smoothing.py)
  dgcv_min        (our GCV at lam_o - our GCV at lam_s) / gcv_s: <= 0 when ours is no worse
  dspline         max |s(lam_o) - s(lam_s)| / max|y| at the data: what the lambda gap costs
"""
import os
import subprocess
import sys
import tempfile

import numpy as np
import scipy.interpolate._bsplines as bsplines
from scipy.interpolate import make_smoothing_spline

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

captured = {}
_minimize_scalar = bsplines.minimize_scalar


def _capture(*args, **kwargs):
    res = _minimize_scalar(*args, **kwargs)
    captured["lam"], captured["gcv"], captured["nfev"] = res.x, res.fun, res.nfev
    return res


bsplines.minimize_scalar = _capture


def main():
    cxx = sys.argv[1] if len(sys.argv) > 1 else "c++"
    exe = os.path.join(tempfile.mkdtemp(), "gcv_agreement")
    subprocess.run([cxx, "-std=c++20", "-O2", "-I", os.path.join(ROOT, "include"),
                    os.path.join(HERE, "gcv_agreement_driver.cpp"), "-o", exe], check=True)
    print("| n | seed | SciPy λ | our λ | \\|Δλ\\|/λ | evaluations (SciPy, ours) | GCV at SciPy's λ: "
          "\\|ours − SciPy's\\|/GCV | our GCV − ours at SciPy's λ | max\\|Δs\\|/max\\|y\\| |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in (50, 100, 200, 400, 1000, 3000, 10000):
        for seed in (1, 2, 3, 4):
            rng = np.random.default_rng(seed)
            x = np.cumsum(rng.uniform(0.1, 1.5, n))
            x = (x - x[0]) / (x[-1] - x[0]) * 10
            y = np.sin(0.3 * np.pi * x) + 0.3 * rng.normal(size=n)
            captured.clear()
            make_smoothing_spline(x, y)
            text = "%d\n%s\n%s\n%r\n" % (n, " ".join(repr(float(v)) for v in x),
                                         " ".join(repr(float(v)) for v in y), captured["lam"])
            out = subprocess.run([exe], input=text, capture_output=True, text=True,
                                 check=True).stdout.split()
            lam_o, gcv_o, gcv_at, dspline, evals = (float(out[0]), float(out[1]), float(out[2]),
                                                    float(out[3]), int(out[4]))
            lam_s, gcv_s = captured["lam"], captured["gcv"]
            print("| %d | %d | %.10g | %.10g | %.1e | %d, %d | %.1e | %.1e | %.1e |" % (
                n, seed, lam_s, lam_o, abs(lam_o - lam_s) / lam_s, captured["nfev"], evals - 1,
                abs(gcv_at - gcv_s) / gcv_s, (gcv_o - gcv_at) / gcv_s, dspline))


if __name__ == "__main__":
    main()
