"""Independent reference for the model's extensions: anti-roll bars, the driver's seat and the
body's lateral offset.

Writes the car's energies with SymPy from its kinematics (not from the crate), takes Lagrange's
equations by differentiating them, and from those
- the natural frequencies of the paper's car and of cases (a) kr1 = 20000, kr2 = 10000 N*m/rad,
  (b) a seat ms = 80 kg, ks = 40000 N/m, cs = 800 N*s/m at ls = 0.3 m, bs = 0.35 m, (c) e = 0.1 m
  and (abc) all three, from SciPy's generalized symmetric eigen-solver on the numeric M and K;
- which coordinates couple (connected sets of the nonzero off-diagonal entries of M, C, K);
- the static tyre loads under gravity (K q0 = -g m), for the cases that are not symmetric;
- every coefficient of every equation of motion with all extensions, as polynomials in the
  parameters, for the crate's term-by-term comparison with its derivation.

Kinematics (project conventions): positive lambda raises the front, positive gamma the left; the
right wheels (y1, y3) at -B on the axles; the body's corners at -(B + e) (right) and B - e (left)
from G3; the seat's base at x3 + ls*lambda + bs*gamma.

Writes tests/reference/fullcar_extended.txt, which the crate's native tests read.
Run: tests/reference/.venv/bin/python tests/reference/fullcar_extended.py
"""

import pathlib

import numpy as np
import sympy as sp
from scipy import linalg

NAMES = ["m1", "m2", "m3", "I1", "I2", "I3", "I4", "k1", "k2", "k3", "c1", "c2", "c3", "L1", "L2", "B",
         "kr1", "kr2", "e", "ms", "ks", "cs", "ls", "bs"]
S = {n: sp.Symbol(n) for n in NAMES}
PAPER = dict(m1=100.0, m2=100.0, m3=1000.0, I1=20.0, I2=20.0, I3=500.0, I4=1000.0,
             k1=2.0e5, k2=0.5e5, k3=0.5e5, c1=100.0, c2=2000.0, c3=2000.0, L1=1.0, L2=2.5, B=0.75,
             kr1=0.0, kr2=0.0, e=0.0, ms=0.0, ks=0.0, cs=0.0, ls=0.0, bs=0.0)
SEAT = dict(ms=80.0, ks=40000.0, cs=800.0, ls=0.3, bs=0.35)
CASES = {
    "paper": {},
    "a": dict(kr1=20000.0, kr2=10000.0),
    "b": SEAT,
    "b0": dict(SEAT, bs=0.0),
    "c": dict(e=0.1),
    "abc": dict(kr1=20000.0, kr2=10000.0, e=0.1, **SEAT),
}
G = 9.80665


def equations(seat):
    """M, C, K, Ky, Cy (SymPy matrices) and the coordinate names, from T, V and D."""
    t = sp.Symbol("t")
    names = ["x1", "x2", "x3", "lambda", "gamma1", "gamma2", "gamma"] + (["xs"] if seat else [])
    q = [sp.Function(n)(t) for n in names]
    y = [sp.Function(f"y{r + 1}")(t) for r in range(4)]
    x1, x2, x3, lam, g1, g2, g = q[:7]
    m = S
    front, rear = m["L1"], -m["L2"]
    # Right (y1, y3) and left (y2, y4): axle ends at -+B from the axle's centre, the body's
    # corners at -(B + e) and B - e from G3.
    axle_arm = [-m["B"], m["B"], -m["B"], m["B"]]
    body_arm = [-(m["B"] + m["e"]), m["B"] - m["e"], -(m["B"] + m["e"]), m["B"] - m["e"]]
    axle_end = [x1 + axle_arm[0] * g1, x1 + axle_arm[1] * g1, x2 + axle_arm[2] * g2, x2 + axle_arm[3] * g2]
    corner = [x3 + front * lam + body_arm[0] * g, x3 + front * lam + body_arm[1] * g,
              x3 + rear * lam + body_arm[2] * g, x3 + rear * lam + body_arm[3] * g]
    suspension_k = [m["k2"], m["k2"], m["k3"], m["k3"]]
    suspension_c = [m["c2"], m["c2"], m["c3"], m["c3"]]
    d = lambda f: sp.diff(f, t)
    T = (m["m1"] * d(x1) ** 2 + m["m2"] * d(x2) ** 2 + m["m3"] * d(x3) ** 2 + m["I4"] * d(lam) ** 2
         + m["I1"] * d(g1) ** 2 + m["I2"] * d(g2) ** 2 + m["I3"] * d(g) ** 2) / 2
    V = sum(m["k1"] * (axle_end[r] - y[r]) ** 2 + suspension_k[r] * (corner[r] - axle_end[r]) ** 2 for r in range(4)) / 2
    V += (m["kr1"] * (g - g1) ** 2 + m["kr2"] * (g - g2) ** 2) / 2
    D = sum(m["c1"] * d(axle_end[r] - y[r]) ** 2 + suspension_c[r] * d(corner[r] - axle_end[r]) ** 2 for r in range(4)) / 2
    if seat:
        xs = q[7]
        base = x3 + m["ls"] * lam + m["bs"] * g
        T += m["ms"] * d(xs) ** 2 / 2
        V += m["ks"] * (xs - base) ** 2 / 2
        D += m["cs"] * d(xs - base) ** 2 / 2
    # Lagrange: d/dt dT/dq' - dT/dq + dD/dq' + dV/dq = 0, written as M q'' + C q' + K q - Ky y - Cy y' = 0.
    n = len(q)
    M, C, K = sp.zeros(n, n), sp.zeros(n, n), sp.zeros(n, n)
    Ky, Cy = sp.zeros(n, 4), sp.zeros(n, 4)
    # Placeholders for the derivatives, so that each coefficient is read off a polynomial.
    qs = [sp.Symbol(f"q{i}") for i in range(n)]
    vs = [sp.Symbol(f"v{i}") for i in range(n)]
    acc = [sp.Symbol(f"a{i}") for i in range(n)]
    ys = [sp.Symbol(f"y{r}") for r in range(4)]
    yd = [sp.Symbol(f"w{r}") for r in range(4)]
    for i in range(n):
        expr = d(sp.diff(T, d(q[i]))) - sp.diff(T, q[i]) + sp.diff(D, d(q[i])) + sp.diff(V, q[i])
        subs = {}
        for j in range(n):
            subs[d(d(q[j]))] = acc[j]
        for j in range(n):
            subs[d(q[j])] = vs[j]
        for r in range(4):
            subs[d(y[r])] = yd[r]
        expr = expr.subs(subs)
        expr = expr.subs({q[j]: qs[j] for j in range(n)}).subs({y[r]: ys[r] for r in range(4)})
        expr = sp.expand(expr)
        for j in range(n):
            M[i, j] = expr.coeff(acc[j])
            C[i, j] = expr.coeff(vs[j])
            K[i, j] = expr.coeff(qs[j])
        for r in range(4):
            Ky[i, r] = -expr.coeff(ys[r])
            Cy[i, r] = -expr.coeff(yd[r])
    return names, M, C, K, Ky, Cy


def coupled_sets(names, matrices):
    """Connected sets of coordinates joined by any nonzero off-diagonal entry."""
    n = len(names)
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            i = parent[i]
        return i

    for mat in matrices:
        for i in range(n):
            for j in range(n):
                if i != j and mat[i][j] != 0.0:
                    a, b = find(i), find(j)
                    if a != b:
                        parent[max(a, b)] = min(a, b)
    sets = {}
    for i in range(n):
        sets.setdefault(find(i), []).append(names[i])
    return [sets[k] for k in sorted(sets)]


def poly_text(expr):
    """An expanded polynomial as 'coefficient:symbol^power,symbol^power;…', in a fixed order."""
    expr = sp.expand(expr)
    if expr == 0:
        return "0"
    parts = []
    for term in sp.Add.make_args(expr):
        coefficient, factors = term.as_coeff_Mul()
        powers = factors.as_powers_dict() if factors != 1 else {}
        symbols = ",".join(f"{s}^{int(p)}" for s, p in sorted(powers.items(), key=lambda kv: NAMES.index(str(kv[0]))))
        parts.append(f"{float(coefficient)!r}:{symbols}")
    return ";".join(sorted(parts))


def main():
    lines = ["# Written by tests/reference/fullcar_extended.py (SymPy energies -> Lagrange -> SciPy eigh); do not edit."]
    systems = {False: equations(False), True: equations(True)}
    for case, changes in CASES.items():
        values = dict(PAPER, **changes)
        seat = values["ms"] > 0
        names, M, C, K, _, _ = systems[seat]
        subs = {S[k]: v for k, v in values.items()}
        num = lambda X: np.array(X.subs(subs).evalf(30).tolist(), dtype=float)
        Mn, Cn, Kn = num(M), num(C), num(K)
        w2 = linalg.eigh(Kn, Mn, eigvals_only=True)
        hz = np.sqrt(w2) / (2 * np.pi)
        lines.append(f"frequencies {case} " + " ".join(repr(float(f)) for f in sorted(hz)))
        lines.append(f"groups {case} " + "|".join(",".join(s) for s in coupled_sets(names, [Mn, Cn, Kn])))
        weight = np.array([-G * Mn[i, i] if names[i] in ("x1", "x2", "x3", "xs") else 0.0 for i in range(len(names))])
        q0 = np.linalg.solve(Kn, weight)
        ends = [q0[0] - values["B"] * q0[4], q0[0] + values["B"] * q0[4], q0[1] - values["B"] * q0[5], q0[1] + values["B"] * q0[5]]
        lines.append(f"static {case} " + " ".join(repr(float(-values["k1"] * u)) for u in ends))
    names, M, C, K, Ky, Cy = systems[True]
    for key, mat in [("M", M), ("C", C), ("K", K), ("Ky", Ky), ("Cy", Cy)]:
        for i in range(mat.rows):
            for j in range(mat.cols):
                lines.append(f"term {key} {i} {j} {poly_text(mat[i, j])}")
    out = pathlib.Path(__file__).with_suffix(".txt")
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
