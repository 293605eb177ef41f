"""Independent reference for the spectral ride measures (rideSpectrum).

Builds the full car's matrices from its kinematics and energies (not from the crate), forms the
steady-state transfer from each wheel's road height with a dense 7x7 complex solve (no group
split), applies ISO 8608's road PSD with the wheelbase delay on each track, and integrates each
output's PSD with SciPy's adaptive quad. Writes tests/reference/ride_spectrum.txt, which the
crate's native test reads.

Run: tests/reference/.venv/bin/python tests/reference/ride_spectrum.py
"""

import math
import pathlib

import numpy as np
from scipy import integrate

PAPER = dict(m1=100.0, m2=100.0, m3=1000.0, I1=20.0, I2=20.0, I3=500.0, I4=1000.0,
             k1=2.0e5, k2=0.5e5, k3=0.5e5, c1=100.0, c2=2000.0, c3=2000.0, L1=1.0, L2=2.5, B=0.75)
CARS = {
    "paper": {},
    "soft": dict(k2=25000.0, k3=25000.0, c2=1500.0, c3=1500.0),
    "laden": dict(m3=1300.0, I3=650.0, I4=1300.0, k2=60000.0, c3=3000.0),
}
CLASSES = {"B": 64e-6, "D": 1024e-6}  # ISO 8608 geometric means of Gd(n0), m^3
SPEEDS = [10.0, 20.0, 30.0]            # m/s
BAND = (0.5, 50.0)                     # Hz
N0 = 0.1                               # cycles/m


def matrices(p):
    """M, C, K, Ky, Cy from the energies: V = sum k/2 (upper - lower)^2 over the elements."""
    B, L1, L2 = p["B"], p["L1"], p["L2"]
    # q = [x1, x2, x3, lambda, gamma1, gamma2, gamma]; wheels y1 FR, y2 FL, y3 RR, y4 RL.
    # Right side is "-B" (positive roll raises the left), positive pitch raises the front.
    axle = np.array([
        [1, 0, 0, 0, -B, 0, 0],
        [1, 0, 0, 0, +B, 0, 0],
        [0, 1, 0, 0, 0, -B, 0],
        [0, 1, 0, 0, 0, +B, 0],
    ], dtype=float)
    corner = np.array([
        [0, 0, 1, +L1, 0, 0, -B],
        [0, 0, 1, +L1, 0, 0, +B],
        [0, 0, 1, -L2, 0, 0, -B],
        [0, 0, 1, -L2, 0, 0, +B],
    ], dtype=float)
    M = np.diag([p["m1"], p["m2"], p["m3"], p["I4"], p["I1"], p["I2"], p["I3"]])
    K = np.zeros((7, 7)); C = np.zeros((7, 7)); Ky = np.zeros((7, 4)); Cy = np.zeros((7, 4))
    for r in range(4):
        ks, cs = (p["k2"], p["c2"]) if r < 2 else (p["k3"], p["c3"])
        a = axle[r]; d = corner[r] - axle[r]
        K += p["k1"] * np.outer(a, a) + ks * np.outer(d, d)
        C += p["c1"] * np.outer(a, a) + cs * np.outer(d, d)
        Ky[:, r] += p["k1"] * a
        Cy[:, r] += p["c1"] * a
    return M, C, K, Ky, Cy, axle, corner


def wk(f):
    """|Wk(f)| of ISO 2631-1 (band limits 0.4 and 100 Hz, Q = 1/sqrt 2; f3 = f4 = 12.5 Hz,
    Q4 = 0.63; f5 = 2.37 Hz, Q5 = 0.91; f6 = 3.35 Hz, Q6 = 0.91)."""
    s = 2j * math.pi * f
    w = lambda x: 2 * math.pi * x
    q = 1 / math.sqrt(2)
    hh = s**2 / (s**2 + w(0.4) * s / q + w(0.4) ** 2)
    hl = w(100) ** 2 / (s**2 + w(100) * s / q + w(100) ** 2)
    ht = (1 + s / w(12.5)) / (1 + s / (0.63 * w(12.5)) + s**2 / w(12.5) ** 2)
    hs = (s**2 + w(2.37) * s / 0.91 + w(2.37) ** 2) / (s**2 + w(3.35) * s / 0.91 + w(3.35) ** 2)
    return abs(hh * hl * ht * hs)


def outputs(p, f):
    """Rows: 7 coordinates, body acceleration, weighted, 4 travels, 4 tyre loads; columns: wheels."""
    M, C, K, Ky, Cy, axle, corner = matrices(p)
    w = 2 * math.pi * f
    H = np.linalg.solve(K - w * w * M + 1j * w * C, Ky + 1j * w * Cy)  # 7x4
    acc = -w * w * H[2]
    travel = (corner - axle) @ H
    tyre = (p["k1"] + 1j * w * p["c1"]) * (np.eye(4) - axle @ H)
    return np.vstack([H, acc, acc * wk(f), travel, tyre])


def psd(p, gd0, speed, f):
    g = gd0 * (f / (speed * N0)) ** -2.0 / speed
    O = outputs(p, f)
    lag = np.exp(-2j * math.pi * f * (p["L1"] + p["L2"]) / speed)
    right = O[:, 0] + O[:, 2] * lag
    left = O[:, 1] + O[:, 3] * lag
    return g * (np.abs(right) ** 2 + np.abs(left) ** 2)


def natural_frequencies(p):
    M, C, K, *_ = matrices(p)
    return np.sqrt(np.linalg.eigvals(np.linalg.solve(M, K)).real) / (2 * math.pi)


NAMES = ["x1", "x2", "x3", "lambda", "gamma1", "gamma2", "gamma", "bodyAcceleration",
         "weightedBodyAcceleration", "suspensionTravel.y1", "suspensionTravel.y2",
         "suspensionTravel.y3", "suspensionTravel.y4", "tyreLoad.y1", "tyreLoad.y2",
         "tyreLoad.y3", "tyreLoad.y4"]


def main():
    # The weighting against ISO 2631-1 Table 3 (1 Hz 0.482, 8 Hz 1.036, 16 Hz 0.768).
    for f, table in [(1, 0.482), (8, 1.036), (16, 0.768)]:
        assert abs(wk(f) / table - 1) < 0.01, (f, wk(f))
    lines = ["# rideSpectrum reference: tests/reference/ride_spectrum.py (NumPy + SciPy quad), band 0.5-50 Hz, w = 2, independent tracks",
             "# car NAME [param=value ...] (changes from the paper's car with c1 = 100, c2 = c3 = 2000)"]
    for name, change in CARS.items():
        lines.append("car " + name + "".join(f" {k}={v!r}" for k, v in change.items()))
    lines.append("# rms CAR CLASS SPEED OUTPUT VALUE")
    for car, change in CARS.items():
        p = {**PAPER, **change}
        peaks = sorted(f for f in natural_frequencies(p) if BAND[0] < f < BAND[1])
        for cls, gd0 in CLASSES.items():
            for v in SPEEDS:
                for k, out in enumerate(NAMES):
                    value, _ = integrate.quad(lambda f: psd(p, gd0, v, f)[k], *BAND, points=peaks,
                                              limit=2000, epsabs=0.0, epsrel=1e-11)
                    lines.append(f"rms {car} {cls} {v!r} {out} {math.sqrt(value)!r}")
    path = pathlib.Path(__file__).with_suffix(".txt")
    path.write_text("\n".join(lines) + "\n")
    print(f"wrote {path} ({len(lines)} lines)")


if __name__ == "__main__":
    main()
