"""Independent reference for the suspension control feature: force actuators at the four corners,
velocity-feedback controllers (skyhook, groundhook, hybrid), full-state LQR, the quarter car's
invariant points and semi-active (variable damper) transients.

Independence: the full car's M, C, K, Ky, Cy come from tests/reference/fullcar_extended.py (SymPy
energies -> Lagrange, not the crate); the actuators' input matrix Bu and the corner / axle-end rows
used by the controllers are written here from the kinematics; the LQR gain is SciPy's
solve_continuous_are with the cross term; the steady states are dense complex solves of the whole
closed-loop system (no group split); the transients are SciPy's solve_ivp (DOP853, cut at the
road's kinks). Nothing here calls the crate or reads its output.

Conventions: q = [x1, x2, x3, lambda, gamma1, gamma2, gamma (, xs)]; wheels and actuators 1 FR,
2 FL, 3 RR, 4 RL; M q'' + C q' + K q = Ky y + Cy y' + Bu F with F_i > 0 pushing body corner i up
and axle end i down; y_r = a_r sin(w t + phi_r) is the phasor a_r e^{i phi_r}.

Writes tests/reference/control.txt, which the crate's native tests read.
Run: tests/reference/.venv/bin/python tests/reference/control.py
"""

import functools
import importlib.util
import pathlib
import time

import numpy as np
from scipy import integrate, linalg

HERE = pathlib.Path(__file__).parent
_spec = importlib.util.spec_from_file_location("fullcar_extended", HERE / "fullcar_extended.py")
fe = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fe)

CARS = {
    "paper": {},
    "seat": fe.SEAT,
    "offset": dict(e=0.1, kr1=20000.0, kr2=10000.0),
}
WEIGHTS = {
    "comfort": dict(heave=1.0, pitch=1.0, roll=1.0, travel=1e4, tyre=1e5, force=1e-7),
    "handling": dict(heave=0.2, pitch=0.5, roll=2.0, travel=4e4, tyre=1e6, force=1e-6),
}
FREQS = [0.3, 0.9, 1.8, 2.2, 3.1, 5.0, 8.0, 11.3, 15.0, 18.9, 25.0, 40.0]  # Hz
INPUTS = {
    "y1": ([0.01, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]),
    "mixed": ([0.01, 0.005, 0.008, 0.002], [0.0, 60.0, -90.0, 170.0]),  # m, degrees
}
BUMPS = [(0.05, 0.15, 0.1), (0.03, 0.15, 0.1), (0.05, 0.15, 0.45), (0.03, 0.15, 0.45)]  # h, T, d per wheel
SEMI = {
    "sa_sky_cont": dict(law="sky", mode="cont", gain=3000.0, cmin=300.0, cmax=5000.0),
    "sa_sky_onoff": dict(law="sky", mode="onoff", gain=0.0, cmin=300.0, cmax=5000.0),
    "sa_ground_cont": dict(law="ground", mode="cont", gain=1500.0, cmin=300.0, cmax=5000.0),
    "sa_ground_onoff": dict(law="ground", mode="onoff", gain=0.0, cmin=300.0, cmax=5000.0),
}
DT, DURATION = 0.005, 3.0
ODE = dict(method="DOP853", rtol=1e-10, atol=1e-12, max_step=2e-4)

fmt = lambda xs: " ".join(repr(float(v)) for v in xs)
cfmt = lambda zs: " ".join(f"{float(z.real)!r} {float(z.imag)!r}" for z in zs)


@functools.lru_cache(maxsize=None)
def symbolic(seat):
    """The SymPy derivation (a few seconds each), done once per layout."""
    return fe.equations(seat)


def numeric(values):
    """Numeric M, C, K, Ky, Cy for a parameter set, substituted as fullcar_extended.py does."""
    names, *mats = symbolic(values["ms"] > 0)
    subs = {fe.S[k]: v for k, v in values.items()}
    return names, [np.array(X.subs(subs).evalf(30).tolist(), dtype=float) for X in mats]


def rows(values, n):
    """Kinematic rows, written here from the formulas: body corners Z (z_i = Z_i q), axle ends U."""
    B, L1, L2, e = values["B"], values["L1"], values["L2"], values["e"]
    Z, U = np.zeros((4, n)), np.zeros((4, n))
    for i, (lever, arm) in enumerate([(L1, -(B + e)), (L1, B - e), (-L2, -(B + e)), (-L2, B - e)]):
        Z[i, 2], Z[i, 3], Z[i, 6] = 1.0, lever, arm
    U[0, 0], U[0, 4] = 1.0, -B
    U[1, 0], U[1, 4] = 1.0, B
    U[2, 1], U[2, 5] = 1.0, -B
    U[3, 1], U[3, 5] = 1.0, B
    return Z, U


def car(name, **changes):
    values = dict(fe.PAPER, **CARS[name], **changes)
    names, (M, C, K, Ky, Cy) = numeric(values)
    Z, U = rows(values, len(names))
    return dict(values=values, names=names, M=M, C=C, K=K, Ky=Ky, Cy=Cy, Z=Z, U=U, Bu=(Z - U).T)


def check_rows(c):
    """Our rows against the SymPy derivation: K's suspension springs alone = sum k (Z-U)^T (Z-U)."""
    springs = dict(k1=0.0, kr1=0.0, kr2=0.0, ks=0.0)
    _, (_, _, Ks, _, _) = numeric(dict(c["values"], **springs))
    k = c["values"]
    expect = sum(kk * np.outer(b, b) for kk, b in zip([k["k2"], k["k2"], k["k3"], k["k3"]], c["Bu"].T))
    assert np.allclose(Ks, expect, rtol=0, atol=1e-9 * np.abs(Ks).max()), "kinematic rows disagree"


def lqr(A, B, Cz, Dz, w, force):
    """Gain G (F = -G x) for J = int z^T W z + force |F|^2, z = Cz x + Dz F; and the relative residual."""
    W = np.diag(w)
    Q, N = Cz.T @ W @ Cz, Cz.T @ W @ Dz
    R = Dz.T @ W @ Dz + force * np.eye(B.shape[1])
    P = linalg.solve_continuous_are(A, B, Q, R, s=N)
    G = np.linalg.solve(R, B.T @ P + N.T)
    # A^T P + P A - (P B + N) R^-1 (B^T P + N^T) + Q = 0, relative to the size of its terms.
    terms = [A.T @ P, P @ A, (P @ B + N) @ G, Q]
    res = terms[0] + terms[1] - terms[2] + terms[3]
    rel = np.linalg.norm(res) / sum(np.linalg.norm(t) for t in terms)
    return G, rel, np.linalg.norm(res), np.linalg.norm(P)


def state_space(c):
    n = len(c["names"])
    Minv = np.linalg.inv(c["M"])
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ c["K"], -Minv @ c["C"]]])
    B = np.vstack([np.zeros((n, 4)), Minv @ c["Bu"]])
    return A, B


def full_lqr(c, wt):
    n = len(c["names"])
    A, B = state_space(c)
    acc = [n + 2, n + 3, n + 6]  # x3'', lambda'', gamma'' rows of x' = A x + B F
    zero = np.zeros((4, n))
    Cz = np.vstack([A[acc], np.hstack([c["Z"] - c["U"], zero]), np.hstack([c["U"], zero])])
    Dz = np.vstack([B[acc], np.zeros((8, 4))])
    w = [wt["heave"], wt["pitch"], wt["roll"]] + [wt["travel"]] * 4 + [wt["tyre"]] * 4
    G, rel, res, pn = lqr(A, B, Cz, Dz, w, wt["force"])
    poles = np.linalg.eigvals(A - B @ G)
    return G, sorted(poles, key=lambda p: (abs(p), p.imag)), rel, res, pn


def steady(M, C, K, Ky, Cy, Bu, Gq, Gv, w, Y):
    """Dense closed-loop solve with F = -Gq q - Gv q': returns the phasors X and Fhat."""
    H = K + Bu @ Gq - w ** 2 * M + 1j * w * (C + Bu @ Gv)
    X = np.linalg.solve(H, (Ky + 1j * w * Cy) @ Y)
    return X, -(Gq + 1j * w * Gv) @ X


def controllers(c, G):
    """Velocity-feedback gains Gv (F = -Gv q') from the corner / axle-end rows, and LQR's (Gq, Gv)."""
    n, Z, U = len(c["names"]), c["Z"], c["U"]
    zero = np.zeros((4, n))
    return {
        "passive": (zero, zero),
        "skyhook": (zero, 2000.0 * Z),                             # F = -g z'
        "groundhook": (zero, -1000.0 * U),                         # F = +g u'
        "hybrid": (zero, 0.4 * 2000.0 * Z - 0.6 * 2000.0 * U),     # alpha sky + (1 - alpha) ground
        "lqr": (G[:, :n], G[:, n:]),
    }


def quarter():
    """The front quarter car: [xs, xu], actuator between the masses, tyre spring only."""
    p = fe.PAPER
    ms, mu = p["m3"] * p["L2"] / (2 * (p["L1"] + p["L2"])), p["m1"] / 2
    ks, cs, kt = p["k2"], p["c2"], p["k1"]
    M = np.diag([ms, mu])
    C = np.array([[cs, -cs], [-cs, cs]])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    Ky, Cy, Bu = np.array([[0.0], [kt]]), np.zeros((2, 1)), np.array([[1.0], [-1.0]])
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Minv @ K, -Minv @ C]])
    B = np.vstack([np.zeros((2, 1)), Minv @ Bu])
    Cz = np.vstack([A[2], [1.0, -1.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]])  # xs'', travel, tyre
    Dz = np.vstack([B[2], [0.0], [0.0]])
    G, rel, _, _ = lqr(A, B, Cz, Dz, [1.0, 1e4, 1e5], 1e-7)
    assert np.all(np.linalg.eigvals(A - B @ G).real < 0) and rel < 1e-10
    z = np.zeros((1, 2))
    ctl = {"passive": (z, z), "skyhook": (z, np.array([[2000.0, 0.0]])),
           "groundhook": (z, np.array([[0.0, -1000.0]])), "lqr": (G[:, :2], G[:, 2:])}
    return dict(ms=ms, mu=mu, kt=kt, mats=(M, C, K, Ky, Cy, Bu), ctl=ctl, G=G)


def road(t, at):
    """Heights and rates of the half-sine bumps; `at` picks the piece (a segment's midpoint, so the
    formula is the one valid on the whole segment), the closed interval d <= at <= d + T."""
    y, yd = np.zeros(4), np.zeros(4)
    for r, (h, T, d) in enumerate(BUMPS):
        if d <= at <= d + T:
            y[r] = h * np.sin(np.pi * (t - d) / T)
            yd[r] = h * np.pi / T * np.cos(np.pi * (t - d) / T)
    return y, yd


def damper_forces(c, v, case):
    """Variable dampers' forces on the body corners, F_i = -c_i v_rel_i, from the law."""
    zd, ud = c["Z"] @ v, c["U"] @ v
    vr = zd - ud
    if case is None:  # passive: the car's own dampers, for the report only
        cc = np.array([c["values"][k] for k in ("c2", "c2", "c3", "c3")])
        return -cc * vr
    lo, hi = case["cmin"], case["cmax"]
    drive = zd if case["law"] == "sky" else -ud  # the velocity the ideal damper would act on
    on = drive * vr > 0                          # the ideal force has the sign a damper can give
    if case["mode"] == "onoff":
        cc = np.where(on, hi, lo)
    else:
        ratio = np.divide(case["gain"] * drive, vr, out=np.zeros(4), where=on)
        cc = np.where(on, np.clip(ratio, lo, hi), lo)
    return -cc * vr


def transient(case):
    """Bump response; returns output rows [t, x3, lambda, gamma, x3'', F1..F4]."""
    # Semi-active: the suspension dampers are replaced (c2 = c3 = 0 in C) by the variable ones.
    c = car("paper") if case is None else car("paper", c2=0.0, c3=0.0)
    n = len(c["names"])
    Minv = np.linalg.inv(c["M"])

    def accel(t, q, v, at):
        y, yd = road(t, at)
        F = np.zeros(4) if case is None else damper_forces(c, v, case)
        return Minv @ (c["Ky"] @ y + c["Cy"] @ yd + c["Bu"] @ F - c["C"] @ v - c["K"] @ q)

    def rhs(t, x, at):
        return np.concatenate([x[n:], accel(t, x[:n], x[n:], at)])

    # Output times k / 200 (the correctly rounded 5 ms multiples); the kinks are output times, so
    # each is snapped to its grid value and every segment starts and ends on the grid.
    per_s = round(1 / DT)
    grid = [k / per_s for k in range(round(DURATION * per_s) + 1)]
    kinks = sorted({d for _, _, d in BUMPS} | {d + T for _, T, d in BUMPS})
    edges = [0.0] + [grid[round(k * per_s)] for k in kinks] + [DURATION]
    assert all(abs(e - k) < 1e-12 for e, k in zip(edges[1:], kinks)), "kinks must be output times"
    x0, out = np.zeros(2 * n), []
    for t0, t1 in zip(edges[:-1], edges[1:]):
        ts = [g for g in grid if t0 <= g <= t1]
        sol = integrate.solve_ivp(rhs, (t0, t1), x0, t_eval=ts, args=(0.5 * (t0 + t1),), **ODE)
        assert sol.success, sol.message
        for t, x in zip(sol.t, sol.y.T):
            if out and out[-1][0] == t:
                continue  # a kink: already written as the previous segment's end
            q, v = x[:n], x[n:]
            a = accel(t, q, v, t)
            out.append([t, q[2], q[3], q[6], a[2], *damper_forces(c, v, case)])
        x0 = sol.y[:, -1]
    return np.array(out)


def main():
    start = time.time()
    lines = ["# Written by tests/reference/control.py (fullcar_extended's SymPy matrices -> SciPy CARE,"
             " dense complex solves, solve_ivp DOP853); do not edit."]
    cars = {name: car(name) for name in CARS}
    for c in cars.values():
        check_rows(c)

    # 1. LQR gains, closed-loop poles and the Riccati residual.
    gains = {}
    for name, c in cars.items():
        for wname, wt in WEIGHTS.items():
            G, poles, rel, res, pn = full_lqr(c, wt)
            assert all(p.real < 0 for p in poles), (name, wname)
            gains[name, wname] = G
            lines.append(f"lqr {name} {wname} gain " + fmt(G.ravel()))
            lines.append(f"lqr {name} {wname} poles " + cfmt(poles))
            lines.append(f"lqr {name} {wname} P_residual {float(rel)!r}")
            lines.append(f"# lqr {name} {wname}: |Riccati residual|_F = {res:.3e}, |P|_F = {pn:.3e},"
                         f" relative {rel:.3e}; poles' real parts in [{min(p.real for p in poles):.4g},"
                         f" {max(p.real for p in poles):.4g}]")

    # 2. Closed-loop frequency responses.
    for name, c in cars.items():
        n = len(c["names"])
        mats = [c[k] for k in ("M", "C", "K", "Ky", "Cy", "Bu")]
        # Sanity: all four wheels raised alike lift the passive car rigidly at w = 0.
        X, _ = steady(*mats, np.zeros((4, n)), np.zeros((4, n)), 0.0, np.ones(4))
        rigid = np.array([1, 1, 1, 0, 0, 0, 0] + [1] * (n - 7), dtype=float)
        assert np.allclose(X, rigid, atol=1e-12), (name, X)
        for cid, (Gq, Gv) in controllers(c, gains[name, "comfort"]).items():
            for iname, (amp, deg) in INPUTS.items():
                Y = np.array(amp) * np.exp(1j * np.deg2rad(deg))
                for f in FREQS:
                    X, F = steady(*mats, Gq, Gv, 2 * np.pi * f, Y)
                    lines.append(f"frf {name} {cid} {iname} {f!r} {cfmt(X)} {cfmt(F)}")

    # 3. The quarter car: LQR gain, invariant points, FRFs.
    qc = quarter()
    ms, mu, kt = qc["ms"], qc["mu"], qc["kt"]
    lines.append("quarter paper lqr gain " + fmt(qc["G"].ravel()))
    w1, w2 = np.sqrt(kt / mu), np.sqrt(kt / (ms + mu))
    closed = (kt / ms, (ms + mu) / ms)
    for cid, (Gq, Gv) in qc["ctl"].items():
        X1, _ = steady(*qc["mats"], Gq, Gv, w1, np.ones(1))
        X2, _ = steady(*qc["mats"], Gq, Gv, w2, np.ones(1))
        inv = (w1 ** 2 * abs(X1[0]), abs(X2[0] - X2[1]))
        assert np.allclose(inv, closed, rtol=1e-12, atol=0), (cid, inv, closed)
        lines.append(f"quarter paper {cid} invariant {fmt(inv)}")
    lines.append(f"quarter paper closedform {fmt(closed)}")
    for cid, (Gq, Gv) in qc["ctl"].items():
        for f in FREQS:
            X, F = steady(*qc["mats"], Gq, Gv, 2 * np.pi * f, np.array([0.01 + 0j]))
            lines.append(f"quarterfrf paper {cid} {f!r} {cfmt(X)} {cfmt(F)}")

    # 4. Semi-active transients over the bumps, and the passive car for comparison.
    for cname, case in list(SEMI.items()) + [("passive", None)]:
        rows_ = transient(case)
        for r in rows_:
            lines.append(f"semi {cname} {fmt(r)}")
        peak = (np.abs(rows_[:, 1]).max(), np.abs(rows_[:, 4]).max(), np.abs(rows_[:, 5:]).max())
        lines.append(f"semi {cname} peak {fmt(peak)}")

    out = pathlib.Path(__file__).with_suffix(".txt")
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out} ({len(lines)} lines) in {time.time() - start:.1f} s")


if __name__ == "__main__":
    main()
