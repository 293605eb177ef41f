"""The same full recompute in SciPy, for comparison with the wasm module (a benchmark, not a test).

Workload: the natural modes (scipy.linalg.eigh on each group), a 1000-point frequency response
from 0.1 to 30 Hz (one batched numpy complex solve per group), and a 10 s transient at 1 ms
(scipy.signal.lsim on the state-space model, first-order hold). The matrices are written from the
paper's eqs. (10)-(17) with this project's default damping. Prints the median in ms; with
BENCH_JSON set, also writes it there.
"""
import json
import os
import time

import numpy as np
import scipy.linalg
import scipy.signal

m1, m2, m3, I1, I2, I3, I4 = 100.0, 100.0, 1000.0, 20.0, 20.0, 500.0, 1000.0
k1, k2, k3, c1, c2, c3 = 2e5, 5e4, 5e4, 100.0, 2000.0, 2000.0
L1, L2, B = 1.0, 2.5, 0.75


def group1(k1, k2, k3):
    # eq. (12); with c for k, eq. (11)
    return np.array([
        [2 * (k1 + k2), 0, -2 * k2, -2 * k2 * L1],
        [0, 2 * (k1 + k3), -2 * k3, 2 * k3 * L2],
        [-2 * k2, -2 * k3, 2 * (k2 + k3), 2 * (k2 * L1 - k3 * L2)],
        [-2 * k2 * L1, 2 * k3 * L2, 2 * (k2 * L1 - k3 * L2), 2 * (k2 * L1**2 + k3 * L2**2)],
    ])


def group2(k1, k2, k3):
    # eq. (17); with c for k, eq. (16)
    return B * B * np.array([
        [2 * (k1 + k2), 0, -2 * k2],
        [0, 2 * (k1 + k3), -2 * k3],
        [-2 * k2, -2 * k3, 2 * (k2 + k3)],
    ])


groups = [
    # M, C, K, input stiffness Ky and damping Cy (rows of the group, columns y1..y4)
    (np.diag([m1, m2, m3, I4]), group1(c1, c2, c3), group1(k1, k2, k3),
     np.array([[k1, k1, 0, 0], [0, 0, k1, k1], [0, 0, 0, 0], [0, 0, 0, 0]]),
     np.array([[c1, c1, 0, 0], [0, 0, c1, c1], [0, 0, 0, 0], [0, 0, 0, 0]])),
    (np.diag([I1, I2, I3]), group2(c1, c2, c3), group2(k1, k2, k3),
     np.array([[-k1 * B, k1 * B, 0, 0], [0, 0, -k1 * B, k1 * B], [0, 0, 0, 0]]),
     np.array([[-c1 * B, c1 * B, 0, 0], [0, 0, -c1 * B, c1 * B], [0, 0, 0, 0]])),
]
frequencies = np.linspace(0.1, 30.0, 1000)
y = np.array([0.01, 0, 0, 0], dtype=complex)
t = np.arange(0, 10.0 + 5e-4, 1e-3)
pulse = np.where(t < 0.05, 0.1, 0.0)
u = np.zeros((t.size, 4))
u[:, 0] = pulse
systems = []
for M, C, K, Ky, Cy in groups:
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    # The same velocity-free form as the wasm module: v = q' - M^-1 Cy y.
    Bm = np.vstack([Minv @ Cy, Minv @ Ky - Minv @ C @ Minv @ Cy])
    Cm = np.hstack([np.eye(n), np.zeros((n, n))])
    systems.append(scipy.signal.StateSpace(A, Bm, Cm, np.zeros((n, 4))))


def workload():
    for M, C, K, Ky, Cy in groups:
        scipy.linalg.eigh(K, M)
        w = 2 * np.pi * frequencies
        Z = K[None] - (w**2)[:, None, None] * M[None] + 1j * w[:, None, None] * C[None]
        F = (Ky[None] + 1j * w[:, None, None] * Cy[None]) @ y
        np.linalg.solve(Z, F[..., None])
    for s in systems:
        scipy.signal.lsim(s, u, t, interp=True)


def ride_map_workload(n=40, grid=400):
    """The design map's work in NumPy: for each of n × n cars (k2 and c2 varied), the transfer of
    both tracks on a 400-point log grid (one batched 7x7 solve), the PSDs of the Wk-weighted body
    acceleration, the four suspension travels and tyre loads, and their integrals (trapezoid)."""
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "reference"))
    from ride_spectrum import PAPER, matrices, wk
    f = np.geomspace(0.5, 50.0, grid)
    w = 2 * np.pi * f
    weight = np.array([wk(x) for x in f]) ** 2
    speed, gd0 = 20.0, 256e-6
    g = gd0 * (f / (speed * 0.1)) ** -2.0 / speed
    out = []
    for k2 in np.linspace(15000, 120000, n):
        for c2 in np.linspace(300, 6000, n):
            p = {**PAPER, "k2": k2, "c2": c2}
            M, C, K, Ky, Cy, axle, corner = matrices(p)
            lag = np.exp(-1j * w * (p["L1"] + p["L2"]) / speed)
            U = np.zeros((grid, 4, 2), dtype=complex)
            U[:, 0, 0] = 1
            U[:, 2, 0] = lag
            U[:, 1, 1] = 1
            U[:, 3, 1] = lag
            Z = K[None] - (w**2)[:, None, None] * M[None] + 1j * w[:, None, None] * C[None]
            F = (Ky[None] + 1j * w[:, None, None] * Cy[None]) @ U
            Q = np.linalg.solve(Z, F)  # grid x 7 x 2
            acc = np.abs(-(w**2)[:, None] * Q[:, 2, :]) ** 2
            travel = np.abs(np.einsum("rk,fkt->frt", corner - axle, Q)) ** 2
            tyre = np.abs((p["k1"] + 1j * w * p["c1"])[:, None, None] * (U - np.einsum("rk,fkt->frt", axle, Q))) ** 2
            aw = np.sqrt(np.trapezoid(g * weight * acc.sum(axis=1), f))
            out.append((aw, np.sqrt(np.trapezoid(g[:, None] * travel.sum(axis=2), f, axis=0)).max(),
                        np.sqrt(np.trapezoid(g[:, None] * tyre.sum(axis=2), f, axis=0)).max()))
    return out


def main():
    workload()
    times = []
    for _ in range(30):
        start = time.perf_counter()
        workload()
        times.append((time.perf_counter() - start) * 1e3)
    median = float(np.median(times))
    print(f"SciPy {scipy.__version__}, numpy {np.__version__}: full recompute median {median:.3f} ms")
    ride_map_workload(4)
    map_times = []
    for _ in range(3):
        start = time.perf_counter()
        ride_map_workload()
        map_times.append((time.perf_counter() - start) * 1e3)
    map_median = float(np.median(map_times))
    print(f"NumPy design map, 40 x 40 cars on 400 frequencies: median {map_median:.1f} ms")
    if os.environ.get("BENCH_JSON"):
        with open(os.environ["BENCH_JSON"], "w") as f:
            json.dump({"full": median, "rideMap": map_median}, f)


if __name__ == "__main__":
    main()
