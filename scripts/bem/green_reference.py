#!/usr/bin/env python3
"""Reference values of the free-surface Green function's wave-part integrals, by scipy quadrature.

    F(A, B)   = PV int_0^inf e^{tB} J0(tA) / (t - 1) dt            (B < 0)
    F_A(A, B) = -PV int_0^inf t e^{tB} J1(tA) / (t - 1) dt

computed straight from these definitions (scipy.integrate.quad with the Cauchy weight around
t = 1, then the tail), independently of the theta-integral and table that
src/physics/bem/greenFunction.ts uses. On B = 0, F is the closed form -(pi/2)(H0(A) + Y0(A)) and
F_A = -(pi/2)(2/pi - H1(A) - Y1(A)).

Usage: python3 scripts/bem/green_reference.py   (writes tests/reference/bem/green_function.json)
"""
import json
import os

import numpy as np
from scipy import integrate, special

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def pv(f, B):
    # exponential decay e^{tB}: integrate to where it is below 1e-17
    T = max(4.0, 40.0 / abs(B))
    a, _ = integrate.quad(f, 0.0, 2.0, weight="cauchy", wvar=1.0, limit=800, epsabs=1e-14, epsrel=1e-13)
    pieces = np.linspace(2.0, T, int(np.ceil((T - 2.0) / 2.0)) + 1)
    b = 0.0
    for lo, hi in zip(pieces[:-1], pieces[1:]):
        v, _ = integrate.quad(lambda t: f(t) / (t - 1.0), lo, hi, limit=200, epsabs=1e-15, epsrel=1e-13)
        b += v
    return a + b


def F(A, B):
    if B == 0.0:
        return -0.5 * np.pi * (special.struve(0, A) + special.y0(A))
    return pv(lambda t: np.exp(t * B) * special.j0(t * A), B)


def FA(A, B):
    if B == 0.0:
        return -0.5 * np.pi * (2.0 / np.pi - special.struve(1, A) - special.y1(A))
    return pv(lambda t: -t * np.exp(t * B) * special.j1(t * A), B)


def main():
    points = []
    for A in [0.0, 0.003, 0.05, 0.3, 1.0, 2.5, 6.0, 12.0, 20.0, 25.5, 27.0, 40.0]:
        for B in [0.0, -0.002, -0.04, -0.25, -1.0, -3.0, -8.0, -18.0, -25.0, -30.0, -60.0]:
            if A == 0.0 and B == 0.0:
                continue
            if B == 0.0 and A == 0.0:
                continue
            f = F(A, B)
            fa = FA(A, B) if A > 0 else 0.0
            points.append({"A": A, "B": B, "F": f, "F_A": fa})
    out = {
        "source": "scripts/bem/green_reference.py (scipy %s quad of the defining integrals)" % __import__("scipy").__version__,
        "definition": "F = PV int_0^inf e^{tB} J0(tA)/(t-1) dt, F_A = dF/dA",
        "points": points,
    }
    path = os.path.join(ROOT, "tests", "reference", "bem", "green_function.json")
    with open(path, "w") as fh:
        json.dump(out, fh, indent=1)
    print("wrote", path, len(points), "points")


if __name__ == "__main__":
    main()
