"""Independent reference for the suspension control feature: force actuators at the four corners,
velocity-feedback controllers (skyhook, groundhook, hybrid), full-state LQR, the quarter car's
invariant points and semi-active (variable damper) transients.

Independence: the full car's M, C, K, Ky, Cy come from tests/reference/fullcar_extended.py (SymPy
energies -> Lagrange, not the crate); the actuators' input matrix Bu and the corner / axle-end rows
used by the controllers are written here from the kinematics; the LQR gain is SciPy's
solve_continuous_are with the cross term; the steady states are dense complex solves of the whole
closed-loop system (no group split); the transients are SciPy's solve_ivp (DOP853, cut at the
road's kinks; on-off dampers as Filippov's solution, with events, see transient). Nothing here
calls the crate or reads its output.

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
    for i, (axle, arm) in enumerate([(0, -B), (0, B), (1, -B), (1, B)]):  # x1/gamma1, x2/gamma2
        U[i, axle], U[i, 4 + axle] = 1.0, arm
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


def full_lqr(c, wt):
    n, Minv = len(c["names"]), np.linalg.inv(c["M"])
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ c["K"], -Minv @ c["C"]]])
    B = np.vstack([np.zeros((n, 4)), Minv @ c["Bu"]])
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


def damper_forces(c, v, case, sides=None):
    """Variable dampers' forces on the body corners, F_i = -c_i v_rel_i, from the law. `sides`
    (+-1, 0 = unknown) is the side of drive_i = 0 an event-driven run knows the motion is on."""
    zd, ud = c["Z"] @ v, c["U"] @ v
    vr = zd - ud
    if case is None:  # passive: the car's own dampers, for the report only
        return -np.array([c["values"][k] for k in ("c2", "c2", "c3", "c3")]) * vr
    lo, hi = case["cmin"], case["cmax"]
    drive = zd if case["law"] == "sky" else -ud  # the velocity the ideal damper would act on
    side = np.sign(drive) if sides is None else np.where(sides != 0, sides, np.sign(drive))
    on = side * vr > 0                           # the ideal force has the sign a damper can give
    if case["mode"] == "onoff":
        cc = np.where(on, hi, lo)
    else:
        ratio = np.divide(case["gain"] * drive, vr, out=np.zeros(4), where=on)
        cc = np.where(on, np.clip(ratio, lo, hi), lo)
    return -cc * vr


def event(fn, direction):
    fn.terminal, fn.direction = True, direction
    return fn


def transient(case):
    """Bump response; returns output rows [t, x3, lambda, gamma, x3'', F1..F4].

    The continuous laws' force is continuous in the state, so solve_ivp takes them as they are.
    An on-off law's force jumps where drive_i (z_i' skyhook, -u_i' groundhook) crosses zero, and
    there the motion can slide along drive_i = 0 (both sides' fields point at it), which no
    step-size control gets past. So on-off runs are Filippov's solution, integrated piecewise:
    an event at each crossing (each piece knows the side it is on); where the crossing is
    attractive from both sides corner i slides with the force that keeps drive_i' = 0, until that
    force's coefficient -F_i/v_rel_i reaches cMin or cMax (an event), where it leaves."""
    # Semi-active: the suspension dampers are replaced (c2 = c3 = 0 in C) by the variable ones.
    c = car("paper") if case is None else car("paper", c2=0.0, c3=0.0)
    n = len(c["names"])
    Minv = np.linalg.inv(c["M"])
    MB, onoff = Minv @ c["Bu"], case is not None and case["mode"] == "onoff"
    D = None if case is None else (c["Z"] if case["law"] == "sky" else -c["U"])  # drive = D q'

    def forces(t, x, at, sides=None, slide=(), override=None):
        """Forces and q'': sliding corners' forces solve D_S q'' = 0; override = (i, c_i)."""
        q, v = x[:n], x[n:]
        y, yd = road(t, at)
        free = Minv @ (c["Ky"] @ y + c["Cy"] @ yd - c["C"] @ v - c["K"] @ q)
        F = damper_forces(c, v, case, sides)
        if case is None:
            return F, free  # the passive dampers are in C
        if override:
            F[override[0]] = -override[1] * ((c["Z"] - c["U"]) @ v)[override[0]]
        if slide:
            S = sorted(slide)
            F[S] = 0.0
            F[S] = np.linalg.solve(D[S] @ MB[:, S], -D[S] @ (free + MB @ F))
        return F, free + MB @ F

    def rhs(t, x, at, sides, slide):
        return np.concatenate([x[n:], forces(t, x, at, sides, slide)[1]])

    def coefficient(t, x, at, sides, slide, i):
        return -forces(t, x, at, sides, slide)[0][i] / ((c["Z"][i] - c["U"][i]) @ x[n:])

    # Output times k / 200 (the correctly rounded 5 ms multiples); the kinks are output times, so
    # each is snapped to its grid value and every segment starts and ends on the grid.
    per_s = round(1 / DT)
    grid = [k / per_s for k in range(round(DURATION * per_s) + 1)]
    kinks = sorted({d for _, _, d in BUMPS} | {d + T for _, T, d in BUMPS})
    edges = [0.0] + [grid[round(k * per_s)] for k in kinks] + [DURATION]
    assert all(abs(e - k) < 1e-12 for e, k in zip(edges[1:], kinks)), "kinks must be output times"
    on_grid, x, out, slid = set(grid), np.zeros(2 * n), [], []
    sides, slide = np.zeros(4), set()
    lo, hi = (case["cmin"], case["cmax"]) if onoff else (0.0, 0.0)
    for t0, t1 in zip(edges[:-1], edges[1:]):
        at, t = 0.5 * (t0 + t1), t0
        while t < t1:
            events, kinds, short = [], [], False
            if onoff:
                for i in sorted(slide):  # a kink in the road can end a slide at once
                    ci = coefficient(t, x, at, sides, slide, i)
                    if not lo < ci < hi:
                        slide.discard(i)
                        sides[i] = np.sign(((c["Z"][i] - c["U"][i]) @ x[n:])) * (1 if ci >= hi else -1)
                drive = D @ x[n:]
                for i in range(4):
                    if i in slide:
                        for kind, level, direction in (("lo", lo, -1), ("hi", hi, 1)):
                            f = lambda t, x, at, sd, sl, i=i, level=level: coefficient(t, x, at, sd, sl, i) - level
                            events.append(event(f, direction)); kinds.append((kind, i))
                        continue
                    if sides[i] == 0:
                        sides[i] = np.sign(drive[i])
                    if sides[i] == 0:  # still at rest: no side yet, so take a short piece
                        short = True
                        continue
                    f = lambda t, x, at, sd, sl, i=i: D[i] @ x[n:]
                    events.append(event(f, -sides[i])); kinds.append(("cross", i))
            moving = x.any() or any(r.any() for r in road(at, at))
            tend = min(t1, t + 1e-5) if short and moving else t1
            ts = sorted({g for g in grid if t <= g <= tend} | {tend})
            sol = integrate.solve_ivp(rhs, (t, tend), x, t_eval=ts, events=events or None,
                                      args=(at, sides.copy(), frozenset(slide)), **ODE)
            assert sol.success, sol.message
            for tt, xx in zip(sol.t, np.reshape(sol.y, (2 * n, -1)).T):
                if tt in on_grid and not (out and out[-1][0] == tt):
                    F, a = forces(tt, xx, tt, sides, slide)
                    out.append([tt, xx[2], xx[3], xx[6], a[2], *F])
                    slid.append(set(slide))
            if sol.status != 1:
                t, x = tend, sol.y[:, -1]
                continue
            k = min((te[0], k) for k, te in enumerate(sol.t_events) if len(te))[1]
            t, x = sol.t_events[k][0], sol.y_events[k][0]
            kind, i = kinds[k]
            sv = np.sign((c["Z"][i] - c["U"][i]) @ x[n:])
            if kind == "cross":
                # drive_i' with the damper hard and soft: attractive from both sides -> slide.
                g_on, g_off = (D[i] @ forces(t, x, at, sides, slide, (i, cc))[1] for cc in (hi, lo))
                if sv * g_on < 0 < sv * g_off:
                    slide.add(i)
                else:
                    sides[i] = -sides[i]
            else:  # leaves the slide into the side whose coefficient it reached
                slide.discard(i)
                sides[i] = sv if kind == "hi" else -sv
    return np.array(out), sum(len(s) for s in slid)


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
            lines.append(f"# lqr {name} {wname}: |Riccati residual|_F {res:.3e}, |P|_F {pn:.3e}, relative"
                         f" {rel:.3e}; poles' real parts {min(p.real for p in poles):.4g} .. {max(p.real for p in poles):.4g}")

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
        rows_, sliding = transient(case)
        if case and case["mode"] == "onoff":
            lines.append(f"# semi {cname}: {sliding} of {4 * len(rows_)} corner samples on a sliding"
                         " (Filippov) arc, with a force between the cMin and cMax levels")
        for r in rows_:
            lines.append(f"semi {cname} {fmt(r)}")
        peak = (np.abs(rows_[:, 1]).max(), np.abs(rows_[:, 4]).max(), np.abs(rows_[:, 5:]).max())
        lines.append(f"semi {cname} peak {fmt(peak)}")

    out = pathlib.Path(__file__).with_suffix(".txt")
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out} ({len(lines)} lines) in {time.time() - start:.1f} s")


if __name__ == "__main__":
    main()
