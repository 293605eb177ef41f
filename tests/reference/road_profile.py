"""Independent reference for real roads: IRI, Welch spectra and coherent-track ride spectra.

Does not call the crate. Writes tests/reference/road_profile.txt, which the crate's native tests
read:

- iri_sine: the IRI of a sinusoidal profile A*sin(2*pi*x/L) from the golden car's closed-form
  frequency response (ASTM E1926's quarter car per unit sprung mass: k1 = 653, k2 = 63.3, c = 6,
  mu = 0.15 at 80 km/h): after the start-up, the rectified slope |zs' - zu'| is a rectified
  sinusoid of amplitude |H(w)| * S, w = 2*pi*V/L, H the transfer from the road to zs - zu and
  S = A*(2*pi/L)*sinc(0.25/L) the amplitude of the profile's slope after the 250 mm moving
  average; its mean is 2/pi of that. The crate averages over whole periods after the start-up.
- profile / iri_profile: a class-C-like profile from a seeded NumPy generator (a sum of 200
  cosines, log-spaced wavenumbers 0.011-2.83 cycles/m, amplitudes sqrt(2*Gd(n)*dn), Gd =
  256e-6*(n/0.1)^-2 m^3, phases uniform from numpy.random.default_rng(8608)), its samples written
  here at 0.05 m rounded to 1e-5 m, so both sides read the same numbers; and the IRI of each track
  by a plain simulation of the standard's equations: S = expm(A*dt), P = A^-1 (S - I) b, the
  slope input over k = nint(0.25/dx) samples, the car started on the slope of the first 11 m.
- welch / coherence: scipy.signal.welch and scipy.signal.coherence of those tracks (Hann,
  nperseg 256, half overlap, constant detrend, one-sided density) at a few bins.
- coherent_rms: ride RMS values on coherent tracks: the full car's matrices from its kinematics
  (ride_spectrum.py's), a dense 7x7 complex solve, the two tracks' 2x2 spectral matrix
  G*[[1, g], [g, 1]] with g(W) = (1 + (W*b^a/Wp)^w)^-p (Project Chrono's RandomSurfaceTerrain
  form, W = 2*pi*f/V rad/m, b = 2B), the rear wheels tau = (L1 + L2)/V later, and SciPy's quad.

Run: tests/reference/.venv/bin/python tests/reference/road_profile.py
"""

import math
import pathlib

import numpy as np
from scipy import integrate, linalg, signal

from ride_spectrum import BAND, CARS, N0, NAMES, PAPER, natural_frequencies, outputs

K1, K2, C, MU = 653.0, 63.3, 6.0, 0.15
V_IRI = 80.0 / 3.6


def golden_car():
    A = np.array([[0.0, 1.0, 0.0, 0.0],
                  [-K2, -C, K2, C],
                  [0.0, 0.0, 0.0, 1.0],
                  [K2 / MU, C / MU, -(K1 + K2) / MU, -C / MU]])
    b = np.array([0.0, 0.0, 0.0, K1 / MU])
    return A, b


def relative_transfer(w):
    """|(zs - zu)/y| of the golden car at w rad/s, from M z'' + C z' + K z = [0, k1] y."""
    M = np.diag([1.0, MU])
    Cm = np.array([[C, -C], [-C, C]])
    K = np.array([[K2, -K2], [-K2, K1 + K2]])
    z = np.linalg.solve(K - w * w * M + 1j * w * Cm, np.array([0.0, K1]))
    return abs(z[0] - z[1])


def iri_sine(wavelength, amplitude):
    slope = amplitude * 2 * math.pi / wavelength * np.sinc(0.25 / wavelength)
    return float(1000.0 * 2 / math.pi * relative_transfer(2 * math.pi * V_IRI / wavelength) * slope)


def iri_standard(z, dx):
    """The standard's simulation, step by step, m/km."""
    A, b = golden_car()
    S = linalg.expm(A * dx / V_IRI)
    P = np.linalg.solve(A, (S - np.eye(4)) @ b)
    k = max(1, math.floor(0.25 / dx + 0.5))
    lead = min(max(1, math.floor(11.0 / dx + 0.5)), len(z) - 1)
    s0 = (z[lead] - z[0]) / (lead * dx)
    state = np.array([s0, 0.0, s0, 0.0])
    total = 0.0
    slopes = (z[k:] - z[:-k]) / (k * dx)
    for s in slopes:
        state = S @ state + P * s
        total += abs(state[0] - state[2])
    return float(1000.0 * total / len(slopes))


def generated_profile(rng, count, dx, gd0=256e-6):
    lo, hi, lines = 0.011, 2.83, 200
    edges = lo * (hi / lo) ** (np.arange(lines + 1) / lines)
    n = np.sqrt(edges[:-1] * edges[1:])
    a = np.sqrt(2 * gd0 * (n / N0) ** -2.0 * np.diff(edges))
    phase = rng.uniform(0, 2 * math.pi, lines)
    x = np.arange(count) * dx
    return (a[:, None] * np.cos(2 * math.pi * n[:, None] * x[None, :] + phase[:, None])).sum(axis=0)


def coherence_model(n, track_width, omega_p, p, a, w):
    return (1.0 + (2 * math.pi * n * track_width ** a / omega_p) ** w) ** -p


def coherent_psd(p, gd0, speed, f, model):
    g = gd0 * (f / (speed * N0)) ** -2.0 / speed
    O = outputs(p, f)
    lag = np.exp(-2j * math.pi * f * (p["L1"] + p["L2"]) / speed)
    right = O[:, 0] + O[:, 2] * lag
    left = O[:, 1] + O[:, 3] * lag
    gamma = coherence_model(f / speed, 2 * p["B"], *model)
    return g * (np.abs(right) ** 2 + np.abs(left) ** 2 + 2 * gamma * (right * np.conj(left)).real)


COHERENCE = {"presetC": (3.0, 1.3, 1.0, 2.0), "presetA": (8.5, 3.5, 1.0, 2.0),
             "presetE": (0.8, 0.5, 1.0, 2.0), "custom": (2.0, 1.0, 0.9, 1.8)}


def main():
    lines = ["# road_profile reference: tests/reference/road_profile.py (NumPy + SciPy)"]
    lines.append("# iri_sine WAVELENGTH AMPLITUDE SPACING LEAD_PERIODS MEASURED_PERIODS IRI_m_per_km")
    for wavelength in [1.0, 2.5, 5.0, 10.0, 20.0, 40.0]:
        spacing = wavelength / 4000
        # Start-up of at least 15 s at 80 km/h (the slowest root decays as e^-2.6t).
        lead = math.ceil(15 * V_IRI / wavelength)
        lines.append(f"iri_sine {wavelength!r} 0.001 {spacing!r} {lead} 20 {iri_sine(wavelength, 0.001)!r}")
    rng = np.random.default_rng(8608)
    dx, count = 0.05, 3001
    tracks = {}
    for name in ["left", "right"]:
        z = np.round(generated_profile(rng, count, dx), 5)
        tracks[name] = z
    # A right track partly made of the left one, so that the coherence is neither 0 nor 1.
    tracks["right"] = np.round(0.6 * tracks["left"] + 0.8 * tracks["right"], 5)
    lines.append(f"# profile NAME SPACING COUNT, then z lines of its samples (m)")
    for name, z in tracks.items():
        lines.append(f"profile {name} {dx!r} {count}")
        for i in range(0, count, 40):
            lines.append("z " + " ".join(f"{v:.5f}" for v in z[i:i + 40]))
        lines.append(f"iri_profile {name} {iri_standard(np.array([float(f'{v:.5f}') for v in z]), dx)!r}")
    z_left = np.array([float(f"{v:.5f}") for v in tracks["left"]])
    z_right = np.array([float(f"{v:.5f}") for v in tracks["right"]])
    f, pxx = signal.welch(z_left, fs=1 / dx, nperseg=256)
    _, cxy = signal.coherence(z_left, z_right, fs=1 / dx, nperseg=256)
    lines.append("# welch BIN FREQUENCY PSD (left, nperseg 256); coherence BIN VALUE")
    # Above 2.83 cycles/m the profile holds only its rounding to 1e-5 m: the PSD's bins there are
    # compared, the coherence (a ratio of two such values) only where the road has power.
    for k in [0, 1, 2, 5, 17, 30, 64, 127, 128]:
        lines.append(f"welch {k} {float(f[k])!r} {float(pxx[k])!r}")
        if k <= 30:
            lines.append(f"coherence {k} {float(cxy[k])!r}")
    lines.append("# coherent_rms CAR CLASS SPEED MODEL OMEGA_P P A W OUTPUT VALUE (band 0.5-50 Hz)")
    for car in ["paper", "soft"]:
        p = {**PAPER, **CARS[car]}
        peaks = sorted(fr for fr in natural_frequencies(p) if BAND[0] < fr < BAND[1])
        for speed in [10.0, 20.0, 30.0]:
            for model_name, model in COHERENCE.items():
                for k, out in enumerate(NAMES):
                    value, _ = integrate.quad(lambda fr: coherent_psd(p, 256e-6, speed, fr, model)[k], *BAND,
                                              points=peaks, limit=2000, epsabs=0.0, epsrel=1e-11)
                    params = " ".join(repr(v) for v in model)
                    lines.append(f"coherent_rms {car} C {speed!r} {model_name} {params} {out} {float(math.sqrt(value))!r}")
    path = pathlib.Path(__file__).with_suffix(".txt")
    path.write_text("\n".join(lines) + "\n")
    print(f"wrote {path} ({len(lines)} lines)")


if __name__ == "__main__":
    main()
