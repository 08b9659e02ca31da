# SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
"""The JKR normal contact law, a numpy twin of aggjkr_jkr_law.h.

delta/delta0 = 3 x^2 - 2 x^(1/2),  F_E/Fc = 4 x^3 - 4 x^(3/2),  x = a/a0.
Vectorised over delta; same closed form as the C++ header.
"""
import numpy as np

BREAK_RATIO = (9.0 / 16.0) ** (1.0 / 3.0)   # |delta_c| / delta0
X_BREAK = 6.0 ** (-2.0 / 3.0)               # a/a0 at the break point
_X_TOUCH = (2.0 / 3.0) ** (2.0 / 3.0)


def reduced_modulus(E1, nu1, E2=None, nu2=None):
    """1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 (second body defaults to the first)."""
    E2 = E1 if E2 is None else E2
    nu2 = nu1 if nu2 is None else nu2
    return 1.0 / ((1.0 - nu1 ** 2) / E1 + (1.0 - nu2 ** 2) / E2)


def reduced_radius(r1, r2=np.inf):
    """r1 r2 / (r1 + r2); a wall is r2 = inf."""
    return r1 if np.isinf(r2) else r1 * r2 / (r1 + r2)


class Contact:
    """Constants of one contact type: a0, delta0, Fc, delta_c, damping."""

    def __init__(self, Rstar, Estar, gamma, damping=0.0):
        self.a0 = np.cbrt(9.0 * np.pi * gamma * Rstar ** 2 / Estar)
        self.delta0 = self.a0 ** 2 / (3.0 * Rstar)
        self.Fc = 3.0 * np.pi * gamma * Rstar
        self.delta_c = -BREAK_RATIO * self.delta0
        self.damping = damping

    @classmethod
    def pair(cls, r, E, nu, gamma, damping=0.0):
        return cls(reduced_radius(r, r), reduced_modulus(E, nu), gamma, damping)

    @classmethod
    def wall(cls, r, E, nu, gamma, damping=0.0):
        return cls(r, reduced_modulus(E, nu), gamma, damping)

    def contact_radius(self, delta):
        return self.a0 * contact_radius_ratio(np.asarray(delta) / self.delta0)

    def force(self, delta):
        """Elastic force F_E(delta) along the stable branch (delta >= delta_c)."""
        return self.Fc * force_ratio(contact_radius_ratio(np.asarray(delta) / self.delta0))

    def energy(self, delta):
        """U(delta) = integral of F_E from touch; U(delta0) = -0.5005 Fc delta0."""
        return self.Fc * self.delta0 * energy_ratio(
            contact_radius_ratio(np.asarray(delta) / self.delta0))

    @property
    def break_work(self):
        """Work to break a contact quasi-statically from delta0: 1.2734 Fc delta0."""
        return self.Fc * self.delta0 * (energy_ratio(X_BREAK) - energy_ratio(1.0))


def delta_ratio(x):
    x = np.asarray(x, dtype=float)
    return 3.0 * x * x - 2.0 * np.sqrt(x)


def contact_radius_ratio(s):
    """x = a/a0 on the stable branch for s = delta/delta0 >= -(9/16)^(1/3).

    Ferrari's resolvent m^3 + (s/3) m - 1/18 = 0 by Cardano, written without
    cancellation, then y = (u + sqrt(4/(3u) - u^2))/2 with u = sqrt(2m), x = y^2.
    """
    s = np.asarray(s, dtype=float)
    disc = np.maximum(1.0 / 1296.0 + s ** 3 / 729.0, 0.0)
    A = np.cbrt(1.0 / 36.0 + np.sqrt(disc))
    AB = -s / 9.0
    m = (1.0 / 18.0) / (A * A - AB + AB * AB / (A * A))
    u = np.sqrt(2.0 * m)
    w = np.maximum(4.0 / (3.0 * u) - u * u, 0.0)
    y = 0.5 * (u + np.sqrt(w))
    return y * y


def force_ratio(x):
    x = np.asarray(x, dtype=float)
    x32 = x * np.sqrt(x)
    return 4.0 * x32 * (x32 - 1.0)


def _G(x):
    return 4.8 * x ** 5 - 8.0 * x ** 3.5 + 2.0 * x ** 2


def energy_ratio(x):
    x = np.asarray(x, dtype=float)
    return _G(x) - _G(_X_TOUCH)


def stiffness_ratio(x):
    x = np.asarray(x, dtype=float)
    return (12.0 * x * x - 6.0 * np.sqrt(x)) / (6.0 * x - 1.0 / np.sqrt(x))


# the paper's ice: the Python side of AggJKR::ICE (aggjkr_material.h) and of
# potentials/ice.aggjkr, which tests/python/test_tools.py checks against both;
# density and radius are the grains' (set in data files, not in the material)
ICE = dict(E=7.0e9, nu=0.25, gamma=0.1, damping=0.7168, roll_crit=8.0e-10, density=1000.0,
           radius=1.0e-7)
