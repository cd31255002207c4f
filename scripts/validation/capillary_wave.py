#!/usr/bin/python3
"""Reference solution of a small-amplitude standing capillary wave, a(t) cos(kx), on a flat interface
between two viscous fluids (lower: rho_l, mu_l; upper: rho_u, mu_u; rho_u = mu_u = 0 is a free
surface), released from rest with amplitude a0, for validating SPH runs.

Initial-value solution: A. Prosperetti, "Motion of two superposed viscous fluids", Phys. Fluids 24,
1217 (1981), closed form for equal kinematic viscosities nu_u = nu_l = nu, as restated by F. Denner,
"Frequency dispersion of small-amplitude capillary waves in viscous fluids", Phys. Rev. E 94, 023110
(2016):
  a(t)/a0 = 4(1-4b) nu^2 k^4 / (8(1-4b) nu^2 k^4 + w0^2) erfc(sqrt(nu k^2 t))
            + sum_i z_i/Z_i w0^2/(z_i^2 - nu k^2) exp((z_i^2 - nu k^2) t) erfc(z_i sqrt(t)),
z_i the roots of z^4 - 4b e z^3 + 2(1-6b) e^2 z^2 + 4(1-3b) e^3 z + (1-4b) e^4 + w0^2 = 0,
e = sqrt(nu k^2), Z_i = prod_{j!=i} (z_j - z_i), b = rho_l rho_u / (rho_l + rho_u)^2,
w0^2 = (sigma k^3 + g k (rho_l - rho_u)) / (rho_l + rho_u).
Its Laplace transform is a^(s)/a0 = (1 - w0^2 / P(z)) / s with z = -sqrt(s + nu k^2) and P the quartic
above: the normal modes (Lamb's / Denner's dispersion relation) are the roots with Re z < 0,
s = z^2 - nu k^2. `--self-test` checks a^(s) against the linearised Navier-Stokes interface problem
solved directly and a(t) against the inversion of a^(s) by residues plus the branch-cut integral.
With rho_u = 0 (b = 0) the upper fluid drops out, so the equal-viscosity restriction does not apply.
"""
import argparse
import sys

import numpy as np
from scipy.integrate import quad
from scipy.optimize import curve_fit
from scipy.special import erfc, erfcx


def wave_setup(wavelength, sigma, rho_l, mu_l, rho_u=0.0, mu_u=None, g=0.0):
    """k, nu, beta and w0^2 of the case; refuses what the closed form does not cover."""
    k = 2.0 * np.pi / wavelength
    nu = mu_l / rho_l
    if mu_u is None:  # default upper viscosity: the one giving equal kinematic viscosities
        mu_u = nu * rho_u
    if rho_u == 0.0 and mu_u != 0.0:
        raise ValueError("rho_upper = 0 is a free surface: mu_upper must be 0 too")
    if rho_u > 0.0 and abs(mu_u / rho_u - nu) > 1e-9 * nu:
        raise ValueError("the closed form needs mu_upper/rho_upper == mu_lower/rho_lower "
                         "(got %g and %g m^2/s)" % (mu_u / rho_u, nu))
    omega0_sq = (sigma * k**3 + g * k * (rho_l - rho_u)) / (rho_l + rho_u)
    if omega0_sq <= 0.0:
        raise ValueError("omega0^2 <= 0: the interface is unstable (Rayleigh-Taylor)")
    beta = rho_l * rho_u / (rho_l + rho_u) ** 2
    return dict(k=k, nu=nu, beta=beta, omega0_sq=omega0_sq)


def quartic_coefficients(k, nu, beta, omega0_sq):
    e = np.sqrt(nu * k * k)
    return np.array([1.0, -4 * beta * e, 2 * (1 - 6 * beta) * e**2, 4 * (1 - 3 * beta) * e**3,
                     (1 - 4 * beta) * e**4 + omega0_sq])


def quartic_roots(k, nu, beta, omega0_sq):
    """Roots z_i, found in z / sqrt(omega0) so that the coefficients are O(1) whatever the units."""
    scale = omega0_sq ** 0.25
    # z = scale * zeta; np.roots lists the coefficient of z^(4-i) at i, which becomes c_i / scale^i
    coefficients = quartic_coefficients(k, nu, beta, omega0_sq) / scale ** np.arange(5.0)
    return np.roots(coefficients) * scale


def amplitude(t, a0, k, nu, beta, omega0_sq):
    """Prosperetti's a(t) at times t >= 0 (array)."""
    t = np.asarray(t, dtype=float)
    if nu == 0.0:
        return a0 * np.cos(np.sqrt(omega0_sq) * t)
    nk2 = nu * k * k
    z = quartic_roots(k, nu, beta, omega0_sq)
    result = (4 * (1 - 4 * beta) * nk2**2 / (8 * (1 - 4 * beta) * nk2**2 + omega0_sq)
              * erfc(np.sqrt(nk2 * t))).astype(complex)
    for i, zi in enumerate(z):
        Zi = np.prod([zj - zi for j, zj in enumerate(z) if j != i])
        w = zi * np.sqrt(t)
        # exp(z^2 t) erfc(z sqrt t) = erfcx(w) overflows for Re w < 0; there use
        # erfc(w) = 2 - erfc(-w), which leaves 2 exp(s t) (bounded: Re s < 0) and erfcx(-w).
        if zi.real >= 0.0:
            term = erfcx(w) * np.exp(-nk2 * t)
        else:
            term = 2.0 * np.exp((zi * zi - nk2) * t) - erfcx(-w) * np.exp(-nk2 * t)
        result += zi / Zi * omega0_sq / (zi * zi - nk2) * term
    return a0 * result.real


def normal_mode(k, nu, beta, omega0_sq):
    """Least damped normal mode s = -decay + i omega (roots with Re z < 0, i.e. on the physical
    sheet Re sqrt(s + nu k^2) > 0); None if no mode survives (overdamped: the branch cut only)."""
    if nu == 0.0:
        return 1j * np.sqrt(omega0_sq)
    z = quartic_roots(k, nu, beta, omega0_sq)
    s = [zi * zi - nu * k * k for zi in z if zi.real < 0.0]
    return max(s, key=lambda si: (si.real, si.imag)) if s else None


def laplace_inverse(t, a0, k, nu, beta, omega0_sq):
    """Independent evaluation of a(t): residues of a^(s) at the normal modes plus the integral along
    the branch cut s = -(nu k^2 + y^2), where z = -/+ i y on either side."""
    nk2 = nu * k * k
    coefficients = quartic_coefficients(k, nu, beta, omega0_sq)
    z = quartic_roots(k, nu, beta, omega0_sq)
    dP = np.polyder(coefficients)
    value = 0.0
    for zi in z[z.real < 0.0]:  # Res e^{st} a^ = -(w0^2/s) e^{st} / (P'(z) dz/ds), dz/ds = 1/(2z)
        value += (-omega0_sq / (zi * zi - nk2) * 2 * zi / np.polyval(dP, zi)
                  * np.exp((zi * zi - nk2) * t)).real

    def cut(y):
        return (omega0_sq / (nk2 + y * y) * (1.0 / np.polyval(coefficients, 1j * y)).imag
                * np.exp(-(nk2 + y * y) * t) * y)
    y_max = np.sqrt(40.0 / t + 1e4 * nk2) if t > 0 else np.inf  # e^{-y^2 t} negligible beyond
    value += 2.0 / np.pi * quad(cut, 0.0, y_max, limit=400, epsabs=1e-13)[0]
    return a0 * value


def laplace_from_interface_problem(s, k, rho_l, mu_l, rho_u, mu_u, sigma, g=0.0):
    """a^(s)/a0 solved from the linearised Navier-Stokes equations: in each fluid a potential part
    e^{+-ky} and a vortical part e^{+-qy}, q^2 = k^2 + s/nu; continuity of velocity and shear stress,
    the normal-stress jump balancing sigma k^2 a (+ gravity), and s a^ - a0 = v(0)."""
    q_l = np.sqrt(k * k + s * rho_l / mu_l)
    q_u = np.sqrt(k * k + s * rho_u / mu_u) if rho_u > 0 else 1.0  # any value: rows stay regular
    M = np.array([  # unknowns: A_l, B_l, A_u, B_u, a^
        [-k, q_l, k, q_u, 0],
        [k, -k, k, k, 0],
        [-2 * mu_l * k * k, mu_l * (q_l**2 + k * k), -2 * mu_u * k * k, -mu_u * (q_u**2 + k * k), 0],
        [-rho_l * s - 2 * mu_l * k * k, 2 * mu_l * k * q_l, rho_u * s + 2 * mu_u * k * k,
         2 * mu_u * k * q_u, -(sigma * k * k + (rho_l - rho_u) * g)],
        [-k, k, 0, 0, s]], dtype=complex)
    return np.linalg.solve(M, np.array([0, 0, 0, 0, 1], dtype=complex))[4]


def zero_crossing_omega(t, a):
    """2 pi / period from the mean spacing of linearly interpolated zero crossings."""
    i = np.nonzero(np.sign(a[:-1]) * np.sign(a[1:]) < 0)[0]
    crossings = t[i] - a[i] * (t[i + 1] - t[i]) / (a[i + 1] - a[i])
    return np.pi / np.mean(np.diff(crossings)) if len(crossings) > 2 else None


def fit_damped_cosine(t, a, omega_guess, decay_guess):
    """(omega, decay) of the best fit A e^{-decay t} cos(omega t + phase); reusable on SPH series."""
    def model(t, A, decay, omega, phase):
        return A * np.exp(-decay * t) * np.cos(omega * t + phase)
    p, _ = curve_fit(model, t, a, p0=[a[0], decay_guess, omega_guess, 0.0], maxfev=20000)
    return p[2], p[1]


def analyse(case, a0, t_end, samples=4001):
    """a(t) on [0, t_end] and the numbers a test compares."""
    k, nu, omega0_sq = case["k"], case["nu"], case["omega0_sq"]
    t = np.linspace(0.0, t_end, samples)
    a = amplitude(t, a0, **case)
    s = normal_mode(**case)
    guess = (s.imag, -s.real) if s is not None and s.imag > 0 else (np.sqrt(omega0_sq), 2 * nu * k * k)
    omega_zc = zero_crossing_omega(t, a)
    omega_fit, decay_fit = fit_damped_cosine(t, a, *guess) if omega_zc else (None, None)
    return dict(t=t, a=a, omega0=np.sqrt(omega0_sq), decay_weak=2 * nu * k * k, mode=s,
                omega_zc=omega_zc, omega_fit=omega_fit, decay_fit=decay_fit)


def self_test():
    water = dict(wavelength=1e-3, sigma=0.0728, rho_l=1000.0, mu_l=1e-3)
    checks = []
    case = wave_setup(**water)
    period = 2 * np.pi / np.sqrt(case["omega0_sq"])
    a0_err = max(abs(amplitude([0.0], 1.0, **wave_setup(**dict(water, **extra)))[0] - 1.0)
                 for extra in [{}, dict(rho_u=1.2, mu_u=1.2e-6), dict(mu_l=0.5)])
    checks.append(("(a) a(0) = a0 (free surface, air-like, overdamped)", a0_err, 1e-6))
    r = analyse(wave_setup(**dict(water, mu_l=1e-9)), 1.0, 5 * period)
    checks.append(("(b) nu -> 1e-12 m^2/s: |omega_fit / omega0 - 1|",
                   abs(r["omega_fit"] / r["omega0"] - 1), 1e-3))
    r = analyse(wave_setup(**dict(water, mu_l=1e-5)), 1.0, 20 * period)
    checks.append(("(c) nu = 1e-8 m^2/s: |decay_fit / (2 nu k^2) - 1|",
                   abs(r["decay_fit"] / r["decay_weak"] - 1), 0.03))
    worst = 0.0
    for extra in [{}, dict(rho_u=500.0, mu_l=0.01), dict(mu_l=2.0)]:
        c = wave_setup(**dict(water, **extra))
        for t in np.linspace(0.05, 8, 9) * period:
            worst = max(worst, abs(amplitude([t], 1.0, **c)[0] - laplace_inverse(t, 1.0, **c)))
    checks.append(("(d) |a(t) - residues + branch cut| / a0, 3 cases x 9 times", worst, 1e-6))
    worst = 0.0
    for extra in [{}, dict(rho_u=1.2, mu_u=1.2e-6, g=9.81), dict(rho_u=500.0, mu_l=0.05, mu_u=0.025)]:
        p = {**water, "rho_u": 0.0, "mu_u": 0.0, "g": 0.0, **extra}
        c = wave_setup(**p)
        for s in [300.0, 2e3 + 5e3j, -5.0 + 4e3j, 1e3 + 1e5j]:
            z = -np.sqrt(s + c["nu"] * c["k"] ** 2)
            closed = (1 - c["omega0_sq"] / np.polyval(quartic_coefficients(**c), z)) / s
            direct = laplace_from_interface_problem(s, c["k"], p["rho_l"], p["mu_l"], p["rho_u"],
                                                    p["mu_u"], p["sigma"], p["g"])
            worst = max(worst, abs(closed / direct - 1))
    checks.append(("(e) |a^(s) closed / a^(s) Navier-Stokes - 1|, 3 cases x 4 s", worst, 1e-9))
    for name, value, tol in checks:
        print("%-4s %-62s %.3e (tol %.0e)" % ("ok" if value <= tol else "FAIL", name, value, tol))
    return all(value <= tol for _, value, tol in checks)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--wavelength", type=float, default=1e-3, help="m (default 1 mm)")
    ap.add_argument("--sigma", type=float, default=0.0728, help="N/m (default water)")
    ap.add_argument("--rho-lower", type=float, default=1000.0)
    ap.add_argument("--mu-lower", type=float, default=1e-3)
    ap.add_argument("--rho-upper", type=float, default=0.0, help="0: free surface (default)")
    ap.add_argument("--mu-upper", type=float, default=None, help="default: equal kinematic viscosity")
    ap.add_argument("--gravity", type=float, default=0.0, help="m/s^2, pointing down (default 0)")
    ap.add_argument("--amplitude", type=float, default=None, help="a0 (default 1%% of the wavelength)")
    ap.add_argument("--t-end", type=float, default=None, help="s (default 10 inviscid periods)")
    ap.add_argument("--samples", type=int, default=4001)
    ap.add_argument("--csv", help="write t, a(t) here")
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        sys.exit(0 if self_test() else 1)
    try:
        case = wave_setup(args.wavelength, args.sigma, args.rho_lower, args.mu_lower,
                          args.rho_upper, args.mu_upper, args.gravity)
    except ValueError as error:
        sys.exit("capillary_wave.py: %s" % error)
    a0 = args.amplitude if args.amplitude is not None else 0.01 * args.wavelength
    t_end = args.t_end or 10 * 2 * np.pi / np.sqrt(case["omega0_sq"])
    r = analyse(case, a0, t_end, args.samples)
    line = "%-44s omega %10.3f rad/s  period %.6e s  decay %s"

    def rate(x):
        return "%9.4f 1/s" % x
    print("k = %.6g 1/m, nu = %.4g m^2/s, beta = %.4g, a0 = %.4g m, t_end = %.4g s"
          % (case["k"], case["nu"], case["beta"], a0, t_end))
    print(line % ("inviscid omega0 / weak-viscosity 2 nu k^2", r["omega0"], 2 * np.pi / r["omega0"],
                  rate(r["decay_weak"])))
    if r["mode"] is not None and r["mode"].imag > 0:
        print(line % ("normal mode (dispersion-relation root)", r["mode"].imag, 2 * np.pi / r["mode"].imag,
                      rate(-r["mode"].real)))
    else:
        print("normal mode: none oscillates (overdamped), least damped s = %s" % r["mode"])
    if r["omega_fit"] is not None:
        print(line % ("initial value a(t), damped-cosine fit", r["omega_fit"], 2 * np.pi / r["omega_fit"],
                      rate(r["decay_fit"])))
        print("%-44s omega %10.3f rad/s  period %.6e s"
              % ("initial value a(t), zero crossings", r["omega_zc"], 2 * np.pi / r["omega_zc"]))
    if args.csv:
        np.savetxt(args.csv, np.column_stack([r["t"], r["a"]]), delimiter=",", header="t,a", comments="")
        print("wrote", args.csv)


if __name__ == "__main__":
    main()
