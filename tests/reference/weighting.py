"""Independent reference for the frequency weightings (crate/measures/weighting.rs) and the spectra
(crate/spectrum.rs). It does not call the crate.

The weightings are built from ISO 8041-1:2017's formulas and Table 3 parameters (band limits with
Q = 1/sqrt 2, acceleration-velocity transition, upward step). Their magnitudes come from SciPy's
`freqs` on the product polynomials. Their time responses come from partial fractions: each
section's poles by `np.roots`, each pole's residue N(p)/D'(p). Each pole's first-order mode then
responds to steps, ramps and sines in closed form, so a signal made of jumps, kinks and sines is
weighted exactly by superposing those responses. Long records use the exact one-step recurrence
of each mode for a piecewise-linear input (`lfilter`), with a closed-form kick inside the step
that holds each jump or kink. The script checks that recurrence against the superposition.

The transient cases (the paper's car, tests/reference/ride_spectrum.py's matrices from the
energies) put the car's 14 states and the weighting's modes into one linear system. It is
integrated exactly with `scipy.linalg.expm` between events, with the tyre damper's impulse
M^-1 Cy dy at each jump of the road. Writes tests/reference/weighting.txt.

Run: tests/reference/.venv/bin/python tests/reference/weighting.py
"""

import math
import pathlib
import sys

import numpy as np
from scipy import linalg, signal

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import ride_spectrum  # noqa: E402  (its matrices from the energies, not the crate's)

ORDER = ["Wk", "Wd", "Wf", "none"]
# ISO 8041-1:2017 Table 3; None where the standard writes infinity.
PARAMS = {
    "Wk": dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, q4=0.63, step=(2.37, 0.91, 3.35, 0.91)),
    "Wd": dict(f1=0.4, f2=100.0, f3=2.0, f4=2.0, q4=0.63, step=None),
    "Wf": dict(f1=0.08, f2=0.63, f3=None, f4=0.25, q4=0.86, step=(0.0625, 0.80, 0.10, 0.80)),
}
# Annex B's one-third-octave bands, as n in f = 10^(n/10) Hz.
BANDS = {"Wk": range(-10, 27), "Wd": range(-10, 27), "Wf": range(-17, 7)}


def sections(name):
    """(numerator, denominator) polynomials in s, highest power first."""
    p = PARAMS[name]
    w = lambda f: 2 * math.pi * f
    q = 1 / math.sqrt(2)
    w1, w2, w4 = w(p["f1"]), w(p["f2"]), w(p["f4"])
    out = [
        (np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / q, w1 * w1])),          # high-pass band limit
        (np.array([w2 * w2]), np.array([1.0, w2 / q, w2 * w2])),                # low-pass band limit
        (np.array([1 / w(p["f3"]), 1.0]) if p["f3"] else np.array([1.0]),       # transition
         np.array([1 / w4**2, 1 / (p["q4"] * w4), 1.0])),
    ]
    if p["step"]:
        f5, q5, f6, q6 = p["step"]
        out.append((np.array([1.0, w(f5) / q5, w(f5) ** 2]), np.array([1.0, w(f6) / q6, w(f6) ** 2])))
    return out


def magnitude(name, f):
    b, a = np.array([1.0]), np.array([1.0])
    for num, den in sections(name):
        b, a = np.polymul(b, num), np.polymul(a, den)
    _, h = signal.freqs(b, a, worN=2 * np.pi * np.atleast_1d(f))
    return np.abs(h)


def modes(name):
    """Poles and residues: H(s) = sum r_i / (s - p_i) (every weighting is strictly proper)."""
    secs = sections(name)
    poles, residues = [], []
    for j, (_, den) in enumerate(secs):
        for p in np.roots(den):
            num = np.prod([np.polyval(n, p) for n, _ in secs])
            dprime = np.polyval(np.polyder(den), p) * np.prod([np.polyval(d, p) for k, (_, d) in enumerate(secs) if k != j])
            poles.append(p)
            residues.append(num / dprime)
    poles, residues = np.array(poles), np.array(residues)
    for s in [0.3j, 5j, 40j, 1 + 2j]:
        h = np.prod([np.polyval(n, s) / np.polyval(d, s) for n, d in secs])
        assert abs(np.sum(residues / (s - poles)) - h) < 1e-12 * max(abs(h), 1e-3), (name, s)
    return poles, residues


def superpose(name, times, knots=(), sine=None):
    """The weighting of sum_j (J_j + S_j (t - t_j)) H(t - t_j) [+ A sin(w t) H(t)] at `times`."""
    p, r = modes(name)
    x = np.zeros((len(times), len(p)), dtype=complex)
    for tj, jump, slope in knots:
        dt = times - tj
        on = dt >= 0
        z = np.outer(dt[on], p)
        g1 = np.expm1(z) / p
        g2 = (np.expm1(z) - z) / p**2
        x[on] += jump * g1 + slope * g2
    if sine:
        amp, w = sine
        t = times[:, None]
        e = np.exp(np.outer(times, p))
        x += amp * ((np.exp(1j * w * t) - e) / (1j * w - p) - (np.exp(-1j * w * t) - e) / (-1j * w - p)) / 2j
    return (x @ r).real


def recurrence(name, h, samples, breaks=()):
    """The weighting of the samples' linear interpolation plus, in the step holding each break
    (t, J, S), the break's own part less its interpolation: exact, mode by mode."""
    p, r = modes(name)
    u = np.asarray(samples, dtype=float)
    n = len(u)
    y = np.zeros(n)
    for pi, ri in zip(p, r):
        a = np.exp(pi * h)
        g1 = (a - 1 - pi * h) / (pi**2 * h)
        g0 = (a - 1) / pi - g1
        beta = g0 * u[:-1] + g1 * u[1:]
        for tb, jump, slope in breaks:
            if not (0 < tb <= (n - 1) * h):
                continue
            k = int(math.ceil(tb / h)) - 1
            while (k + 1) * h < tb:
                k += 1
            while k > 0 and k * h >= tb:
                k -= 1
            tau = (k + 1) * h - tb
            z = pi * tau
            step = np.expm1(z) / pi
            ramp = (np.expm1(z) - z) / pi**2
            beta[k] += jump * (step - g1) + slope * (ramp - tau * g1)
        x = signal.lfilter([1.0], [1.0, -a], beta)
        y[1:] += (ri * x).real
    return y


# ---- the test signals, defined as the crate's tests define them ------------------------------

STEPS = [(0.2345, 1.0), (0.61, -2.5), (1.0071, 1.5)]


def stepped(rate):
    t = np.arange(int(round(3.0 * rate)) + 1) / rate
    return t, 0.3 * np.sin(2 * np.pi * 2.0 * t) + sum(np.where(t >= at, v, 0.0) for at, v in STEPS)


def saw_tooth(rate, cycles, duration):
    """ISO 8041-1's saw-tooth (100 rad/s, 1 m/s^2 zero to peak, vertical falls): `cycles` cycles
    from 1 s and every 10 s (0: continuous from 1 s). Returns times, samples, breaks."""
    period = 2 * math.pi / 100
    slope = 2 / period
    starts = [1.0] if cycles == 0 else [1.0 + 10 * k for k in range(100) if 1.0 + 10 * k < duration]
    length = lambda s: math.inf if cycles == 0 else min(cycles * period, duration - s)
    n = int(round(duration * rate))
    t = np.arange(n) / rate
    v = np.zeros(n)
    for s in starts:
        inside = (t >= s) & (t < s + length(s))
        phase = np.mod((t[inside] - s) / period, 1.0)
        v[inside] = np.where(phase < 0.5, 2 * phase, 2 * (phase - 1))
    breaks = []
    for s in starts:
        end = s + length(s)
        breaks.append((s, 0.0, slope))
        fall = s + 0.5 * period
        while fall < min(end, duration):
            breaks.append((fall, -2.0, 0.0))
            fall += period
        if end < duration:
            breaks.append((end, 0.0, -slope))
    return t, v, breaks


def measures(y, h):
    rms = math.sqrt(np.mean(y**2))
    vdv = (np.sum(y**4) * h) ** 0.25
    window = int(round(1.0 / h))
    c = np.concatenate([[0.0], np.cumsum(y**2)])
    k = np.arange(1, len(y) + 1)
    running = np.sqrt((c[k] - c[np.maximum(k - window, 0)]) / window)
    return rms, vdv, running.max()


# ---- the transient cases -----------------------------------------------------------------------

def transient(case, h=1e-3, duration=1.5):
    """The paper's car with its Wk-weighted body acceleration at G3 as one linear system."""
    M, C, K, Ky, Cy, _, _ = ride_spectrum.matrices(ride_spectrum.PAPER)
    n = 7
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ C]])
    By = np.vstack([np.zeros((n, 4)), Mi @ Ky])
    Bu = np.vstack([np.zeros((n, 4)), Mi @ Cy])
    # Body acceleration at G3: row x3 of q'' = M^-1 (Ky y + Cy u - C q' - K q) (Cy's x3 row is 0).
    ca = np.concatenate([-(Mi @ K)[2], -(Mi @ C)[2]])
    assert np.allclose((Mi @ Cy)[2], 0)
    p, r = modes("Wk")
    m = len(p)
    At = np.zeros((2 * n + m, 2 * n + m), dtype=complex)
    At[:2 * n, :2 * n] = A
    At[2 * n:, :2 * n] = np.outer(np.ones(m), ca)
    At[2 * n:, 2 * n:] = np.diag(p)
    Bt = np.zeros((2 * n + m, 8), dtype=complex)
    Bt[:2 * n, :4], Bt[:2 * n, 4:] = By, Bu
    Bt[2 * n:, :4] = np.outer(np.ones(m), (Mi @ Ky)[2])
    X = np.zeros(2 * n + m, dtype=complex)
    events = []  # (time, dy (4), input after: y (4), u (4))
    if case == "impulse":      # the paper's: road velocity 500 m/s through c1 for 1 ms at t = 0
        events = [(0.0, np.zeros(4), np.zeros(4), np.array([500.0, 0, 0, 0])), (1e-3, np.zeros(4), np.zeros(4), np.zeros(4))]
    elif case == "pulse":      # y1 = 0.1 m from 0.0123 s for 0.0375 s, both edges off the grid
        up = np.array([0.1, 0, 0, 0])
        events = [(0.0123, up, up, np.zeros(4)), (0.0123 + 0.0375, -up, np.zeros(4), np.zeros(4))]
    elif case == "initial":    # released from x3 = 0.01 m, lambda = 0.002 rad, at rest, no road
        X[2], X[3] = 0.01, 0.002
    yv, uv = np.zeros(4), np.zeros(4)
    count = int(round(duration / h)) + 1
    out = np.zeros(count)

    def advance(X, tau, yv, uv):
        if tau <= 0:
            return X
        E = np.zeros((2 * n + m + 1, 2 * n + m + 1), dtype=complex)
        E[:-1, :-1] = At * tau
        E[:-1, -1] = Bt @ np.concatenate([yv, uv]) * tau
        return (linalg.expm(E) @ np.concatenate([X, [1.0]]))[:-1]

    t = 0.0
    pending = sorted(events, key=lambda e: e[0])
    for k in range(count):
        target = k * h
        while pending and pending[0][0] <= target:
            te, dy, ynew, unew = pending.pop(0)
            X = advance(X, te - t, yv, uv)
            t = te
            X[n:2 * n] += Mi @ Cy @ dy  # the tyre damper's impulse of a road jump
            yv, uv = ynew, unew
        X = advance(X, target - t, yv, uv)
        t = target
        out[k] = (r @ X[2 * n:]).real
    return out


def main():
    lines = ["# Frequency weighting reference: tests/reference/weighting.py (SciPy; does not call the crate)"]
    # The standard's reference factors (ISO 8041-1 Table 3), as a check of the formulas here.
    for name, f, factor in [("Wk", 100 / (2 * math.pi), 0.7718), ("Wd", 100 / (2 * math.pi), 0.1261), ("Wf", 2.5 / (2 * math.pi), 0.3888)]:
        assert abs(magnitude(name, f)[0] - factor) < 0.5e-4, (name, magnitude(name, f))
    lines.append("# table NAME n |W(10^(n/10) Hz)|: the exact magnitudes at Annex B's one-third-octave frequencies")
    for name, bands in BANDS.items():
        for nb in bands:
            lines.append(f"table {name} {nb} {float(magnitude(name, 10 ** (nb / 10))[0])!r}")

    # Welch: SciPy's own, for crate/spectrum.rs.
    rate, count, segment = 100.0, 1000, 256
    t = np.arange(count) / rate
    x = np.sin(2 * np.pi * 3.3 * t) + 0.5 * np.cos(2 * np.pi * 12.1 * t + 0.3) + 0.1 * t
    f, pxx = signal.welch(x, fs=rate, window="hann", nperseg=segment, noverlap=segment // 2, detrend="constant", scaling="density")
    lines.append(f"welch-signal {rate!r} {count} {segment}")
    lines.append("welch-frequency " + " ".join(repr(float(v)) for v in f))
    lines.append("welch-psd " + " ".join(repr(float(v)) for v in pxx))

    # A stepped signal: its samples' linear interpolation weighted exactly (superposition of a
    # ramp per sample), and the signal itself (the sine and its vertical steps) weighted exactly.
    lines.append("# stepped-record-spec RATE WEIGHTING-INDEX; stepped-record RATE NAME values; stepped-analog RATE NAME values")
    for rate, name in [(50, "Wk"), (200, "Wk"), (200, "Wd"), (50, "Wf")]:
        lines.append(f"stepped-record-spec {rate} {ORDER.index(name)}")
        t, u = stepped(rate)
        h = 1 / rate
        slopes = np.diff(u) / h
        knots = [(0.0, u[0], slopes[0])] + [(t[k], 0.0, slopes[k] - slopes[k - 1]) for k in range(1, len(u) - 1)]
        record = superpose(name, t, knots)
        analog = superpose(name, t, [(at, v, 0.0) for at, v in STEPS], sine=(0.3, 2 * np.pi * 2.0))
        lines.append(f"stepped-record {rate} {name} " + " ".join(f"{v:.12e}" for v in record))
        lines.append(f"stepped-analog {rate} {name} " + " ".join(f"{v:.12e}" for v in analog))

    # The saw-tooth: a 4-cycle burst (and the continuous signal) over 2.5 s, weighted exactly.
    lines.append("# sawtooth-analog-spec RATE CYCLES; sawtooth-analog RATE CYCLES values (Wk, 2 s)")
    for rate, cycles in [(200, 4), (1000, 4), (500, 0)]:
        t, v, breaks = saw_tooth(rate, cycles, 2.0)
        exact = superpose("Wk", t, breaks)
        # The recurrence used for the long records below, checked against the superposition.
        fast = recurrence("Wk", 1 / rate, v, breaks)
        assert np.max(np.abs(fast - exact)) < 1e-9 * np.max(np.abs(exact)), np.max(np.abs(fast - exact))
        lines.append(f"sawtooth-analog-spec {rate} {cycles}")
        lines.append(f"sawtooth-analog {rate} {cycles} " + " ".join(f"{w:.12e}" for w in exact))

    # ISO 8041-1's burst test, 60 s, the analog weighting sampled at 10 kHz.
    lines.append("# burst CYCLES RMS VDV MTVV (0 cycles: continuous), Wk, 60 s, analog output sampled at 10 kHz")
    rate = 10_000.0
    for cycles in [1, 2, 4, 8, 16, 0]:
        t, v, breaks = saw_tooth(rate, cycles, 60.0)
        y = recurrence("Wk", 1 / rate, v, breaks)
        rms, vdv, mtvv = measures(y, 1 / rate)
        print(f"burst {cycles:2d} cycles: RMS {rms:.4f} VDV {vdv:.4f} MTVV {mtvv:.4f}")
        lines.append(f"burst {cycles} {float(rms)!r} {float(vdv)!r} {float(mtvv)!r}")

    lines.append("# transient CASE values: the paper's car, Wk-weighted body acceleration at t = k ms, 0 to 1.5 s")
    for case in ["impulse", "pulse", "initial"]:
        lines.append(f"transient-{case} " + " ".join(f"{w:.12e}" for w in transient(case)))

    path = pathlib.Path(__file__).with_suffix(".txt")
    path.write_text("\n".join(lines) + "\n")
    print(f"wrote {path} ({len(lines)} lines, {path.stat().st_size} bytes)")


if __name__ == "__main__":
    main()
