#!/usr/bin/env python3
"""Independent reference for the eq. (6) ground PSD, written as a user of SciPy would.

The same physics as the engine, from /work/shared/MODEL-NOTES.md (Bencat 1993 after Hunt 1991),
but nothing taken from the engine's code:

* road roughness (eq. 7): S_yy(beta) = S_y0 |beta/gamma0|^-n, two-sided per rad/m;
* quarter car (Fig. 2): the 2x2 harmonic system solved with complex numbers,
  H(omega) = -omega^2 (X1 + mu X2) / Y;
* acceleration field S_zz(beta) = |H(v beta)|^2 S_yy(beta) (item 3);
* axle masses (eq. 9): S_mm(kappa) = (m1^2 + sigma^2)/(2 pi u0) sinc^2(kappa w0/2);
* load (item 5): S_pp(gamma, omega) = S_mm(omega/v)/v S_zz(gamma + omega/v);
* closed-form transform (item 7): |G|^2 = |C|^2 exp(2a Im kappa)/(pi^2 |kappa|^2),
  kappa = sqrt(k*^2 - gamma^2) with Im kappa <= 0, k* = (omega/v_R)(1 - i omega D/2),
  C = -i omega K^2/(2 rho v_R^3);
* eq. (6): S_ww = (2 pi)^2 int |G|^2 S_pp dgamma by scipy.integrate.quad on [-Gamma, Gamma],
  Gamma = k + 120/(2a) (where exp(-2a sqrt(gamma^2 - k^2)) < e^-120), with the breakpoints of
  item 8: gamma = +-Re k*, the vehicle resonances (+-Omega_d - omega)/v (damped modes from the
  eigenvalues of the 4x4 state matrix) and the roughness point -omega/v;
* output: one-sided acceleration PSD per Hz, G(f) = 4 pi omega^4 S_ww(omega).

Run: python3 crates/engine/benches/scipy_reference.py [points]
(needs numpy and scipy, e.g. `pip install numpy scipy`; not used by the build or CI).
It prints the six reference values of MODEL-NOTES with their relative differences, then the
time per frequency over `points` (default 64) log-spaced frequencies from 0.5 to 100 Hz at
a = 18 m, as `scipy time per frequency: <seconds> s`.
"""
import cmath
import math
import sys
import time

import numpy as np
from scipy.integrate import quad

# The paper's parameters (MODEL-NOTES: chain items 1-6).
S_Y0, GAMMA0, N_EXP = 0.318e-6, 1.0, 2.0
MU, OMEGA1, XI1, XI2 = 0.15, 13.4, 0.086, 0.024
OMEGA2 = 3.0 * OMEGA1
M1, SIGMA_M1, U0, V, W0 = 8000.0, 2000.0, 50.0, 30.0, 0.2
V_R, RHO, K_CONST, DAMPING = 180.38, 1982.0, 0.191, 0.00146
REL_TOL = 1e-6  # the engine's default tolerance

REFERENCE = [  # (a m, f Hz, one-sided acceleration PSD (m/s^2)^2/Hz), MODEL-NOTES
    (18.0, 2.0, 3.975666e-10),
    (18.0, 5.0, 6.104384e-11),
    (18.0, 8.5, 2.103836e-09),
    (118.0, 2.0, 1.455164e-10),
    (118.0, 5.0, 1.247944e-11),
    (118.0, 8.5, 1.097150e-10),
]


def road_psd(beta):
    return S_Y0 * abs(beta / GAMMA0) ** (-N_EXP)


def vehicle_gain_sq(omega):
    """|H_zy(omega)|^2 from the equations of motion divided by m1 (Fig. 2)."""
    a = OMEGA1 ** 2 + 2j * XI1 * OMEGA1 * omega
    b = MU * (OMEGA2 ** 2 + 2j * XI2 * OMEGA2 * omega)
    mat = np.array([[a - omega ** 2, -a], [-a, a + b - MU * omega ** 2]])
    x1, x2 = np.linalg.solve(mat, np.array([0.0, b]))
    return abs(-omega ** 2 * (x1 + MU * x2)) ** 2


def damped_modes():
    """Damped frequencies Im(s) of the under-damped poles of the quarter car."""
    k1, k2 = OMEGA1 ** 2, MU * OMEGA2 ** 2
    c1, c2 = 2 * XI1 * OMEGA1, 2 * MU * XI2 * OMEGA2
    m = np.diag([1.0, MU])
    c = np.array([[c1, -c1], [-c1, c1 + c2]])
    k = np.array([[k1, -k1], [-k1, k1 + k2]])
    minv = np.linalg.inv(m)
    state = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv @ k, -minv @ c]])
    s = np.linalg.eigvals(state)
    return sorted(x.imag for x in s if x.imag > 0)


def mass_psd(kappa):
    x = 0.5 * kappa * W0
    sinc = 1.0 if x == 0 else math.sin(x) / x
    return (M1 ** 2 + SIGMA_M1 ** 2) / (2 * math.pi * U0) * sinc ** 2


def ground_displacement_psd(a, omega, modes):
    """Two-sided S_ww(a, omega), m^2/(rad/s), eq. (6) by scipy.integrate.quad."""
    k_star = (omega / V_R) * (1 - 0.5j * omega * DAMPING)
    c_sq = (omega * K_CONST ** 2 / (2 * RHO * V_R ** 3)) ** 2
    s_mm = mass_psd(omega / V)

    def integrand(gamma):
        kappa = cmath.sqrt(k_star ** 2 - gamma ** 2)
        if kappa.imag > 0:
            kappa = -kappa
        g_sq = c_sq * math.exp(2 * a * kappa.imag) / (math.pi ** 2 * abs(kappa) ** 2)
        beta = gamma + omega / V
        if beta == 0.0:
            return 0.0
        s_pp = s_mm / V * vehicle_gain_sq(V * beta) * road_psd(beta)
        return (2 * math.pi) ** 2 * g_sq * s_pp

    k = omega / V_R
    big_gamma = k + 120.0 / (2 * a)
    breaks = [k_star.real, -k_star.real, -omega / V]
    for wd in modes:
        breaks += [(wd - omega) / V, (-wd - omega) / V]
    points = sorted(b for b in breaks if -big_gamma < b < big_gamma)
    value, _ = quad(integrand, -big_gamma, big_gamma, points=points,
                    epsabs=0.0, epsrel=REL_TOL, limit=1000)
    return value


def one_sided_acceleration(a, f_hz, modes):
    omega = 2 * math.pi * f_hz
    return 4 * math.pi * omega ** 4 * ground_displacement_psd(a, omega, modes)


def main():
    points = int(sys.argv[1]) if len(sys.argv) > 1 else 64
    modes = damped_modes()
    print("damped modes: %s Hz" % ", ".join("%.4f" % (w / (2 * math.pi)) for w in modes))
    worst = 0.0
    for a, f, want in REFERENCE:
        got = one_sided_acceleration(a, f, modes)
        rel = abs(got / want - 1)
        worst = max(worst, rel)
        print("a = %5.1f m, f = %4.1f Hz: %.7e (m/s^2)^2/Hz, MODEL-NOTES %.6e, rel %.1e"
              % (a, f, got, want, rel))
    print("worst relative difference from MODEL-NOTES: %.1e" % worst)
    grid = np.geomspace(0.5, 100.0, points)
    start = time.perf_counter()
    for f in grid:
        one_sided_acceleration(18.0, f, modes)
    per = (time.perf_counter() - start) / points
    print("scipy time per frequency: %.6e s (%d frequencies 0.5-100 Hz, a = 18 m, epsrel %g)"
          % (per, points, REL_TOL))


if __name__ == "__main__":
    main()
