/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS: JKR normal contact law of the
   hierarchical-granular-pile model (Arakawa, Furuichi & Nishiura).

   Stateless, header-only, no LAMMPS dependency: the pair style, the wall
   fix, the computes and the unit tests all call these functions, so the
   physics lives in exactly one place.

   Notation (doc/model.rst sections 1-2; JKR 1971, Wada et al. 2007):
     delta  compression length (2r - d for a pair, r - d_wall for a wall)
     x      a / a0, the reduced contact radius
     s      delta / delta0, the reduced compression
     delta/delta0 = 3 x^2 - 2 x^(1/2)
     F_E/Fc       = 4 x^3 - 4 x^(3/2)      (positive = repulsive)
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_JKR_LAW_H
#define LMP_AGGJKR_JKR_LAW_H

#include <cmath>
#include <cstdint>
#include <cstring>

namespace AggJKR {

// (9/16)^(1/3): |delta_c| / delta0, where the contact breaks (the tangent
// point of delta(a), Wada et al. 2007); not the force-controlled pull-off.
constexpr double BREAK_RATIO = 0.8254818122236567;
// x = a/a0 at the break point, 6^(-2/3): lower end of the stable branch
constexpr double X_BREAK = 0.30285343213869;
// G(x) at touch (s = 0, x = (2/3)^(2/3)); G is the antiderivative below
constexpr double G_TOUCH = -0.698864371789039;
constexpr double JKR_PI = 3.14159265358979323846;

/* Effective modulus of two elastic bodies: 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2.
   A wall of the same material as the grain uses (E, nu) twice. */
inline double reduced_modulus(double E1, double nu1, double E2, double nu2)
{
  return 1.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
}

/* Effective radius: r1 r2 / (r1 + r2); a flat wall is r2 -> infinity. */
inline double reduced_radius(double r1, double r2) { return r1 * r2 / (r1 + r2); }

/* Everything the force loop needs for one contact type, derived once. */
struct Contact {
  double a0;         // equilibrium contact radius
  double delta0;     // equilibrium compression (F_E = 0)
  double delta0_inv; // 1 / delta0, for the force loop
  double Fc;         // pull-off force 3 pi gamma R*
  double delta_c;    // break compression, negative: -BREAK_RATIO delta0
  double damping;    // C_D: F_D = C_D a d(delta)/dt
};

inline Contact make_contact(double Rstar, double Estar, double gamma, double damping)
{
  Contact c;
  c.a0 = std::cbrt(9.0 * JKR_PI * gamma * Rstar * Rstar / Estar);
  c.delta0 = c.a0 * c.a0 / (3.0 * Rstar);
  c.delta0_inv = 1.0 / c.delta0;
  c.Fc = 3.0 * JKR_PI * gamma * Rstar;
  c.delta_c = -BREAK_RATIO * c.delta0;
  c.damping = damping;
  return c;
}

/* Reduced compression for a reduced contact radius (the defining relation). */
inline double delta_ratio(double x) { return 3.0 * x * x - 2.0 * std::sqrt(x); }

/* max(v, 0) without a branch, so loops over contacts vectorise */
inline double clamp_positive(double v) { return 0.5 * (v + std::fabs(v)); }

/* 1 / cbrt(q) for q > 0 (normal, not huge): a float bit-level estimate
   (error under 4% with this constant) refined by two third-order steps
   t <- t (1 + e/3 + 2e^2/9), e = 1 - q t^3 (the series of (1 - e)^(-1/3)),
   and one Newton step: errors 4e-2 -> 3e-4 -> 1e-10 -> 3e-16 (1 ulp) over
   q in [1/36, 1e12]. Only multiplications and additions: compilers
   vectorise it where std::cbrt stays scalar, and it costs no division. */
inline double inverse_cube_root(double q)
{
  const float qf = (float) q;
  int32_t bits;
  std::memcpy(&bits, &qf, sizeof(bits));
  bits = 1419967116 - (int32_t) ((double) bits * (1.0 / 3.0));
  float tf;
  std::memcpy(&tf, &bits, sizeof(tf));
  double t = tf;
  double e = 1.0 - q * t * t * t;
  t *= 1.0 + e * (1.0 / 3.0 + e * (2.0 / 9.0));
  e = 1.0 - q * t * t * t;
  t *= 1.0 + e * (1.0 / 3.0 + e * (2.0 / 9.0));
  e = 1.0 - q * t * t * t;
  return t * (1.0 + e * (1.0 / 3.0));
}

/* sqrt(a/a0) on the stable branch (a/a0 >= 6^(-2/3)) for s = delta/delta0
   >= -BREAK_RATIO. Closed form: y = sqrt(a/a0) solves 3y^4 - 2y - s = 0.
   Ferrari's resolvent m^3 + (s/3) m - 1/18 = 0 has one real root m > 0
   whenever s >= -(9/16)^(1/3) (its discriminant 1/1296 + s^3/729 vanishes
   exactly at the break point). Cardano gives m = A + B with
   A = cbrt(1/36 + sqrt(disc)) and AB = -s/9; we use
   m = (1/18) / D, D = A^2 - AB + B^2, which has no cancellation for large
   s. Then u = sqrt(2m) = 1 / (3 sqrt(D)) and y = (u + sqrt(4/(3u) - u^2))/2
   (the larger root), with 4/(3u) = 4 sqrt(D). No iteration on the contact
   equation, no branches, one division, (1/3)/sqrt(D) (1/A is the inverse
   cube root);
   sqrt arguments are clamped at 0 against round-off at the break point.
   Accuracy in a/a0: 2e-15 relative for s > -0.5; near the break, where
   d(a)/d(delta) is infinite, 1e-12, which is a change of delta below 1e-20
   delta0. */
inline double contact_radius_root(double s)
{
  // t = s/9 by a multiplication: s^3/729 = t^3 and AB = -t. Written as
  // divisions by 729 and 9 they were two of the force loop's four
  // divisions per contact, its slowest instructions (doc/performance.md)
  const double t = s * (1.0 / 9.0);
  const double disc = 1.0 / 1296.0 + t * t * t;
  const double q = 1.0 / 36.0 + std::sqrt(clamp_positive(disc));
  const double A_inv = inverse_cube_root(q);
  const double A = q * A_inv * A_inv;
  const double AB = -t;
  const double B = AB * A_inv;
  const double D = A * A - AB + B * B;
  const double sqrt_D = std::sqrt(D);
  const double u = (1.0 / 3.0) / sqrt_D;
  const double w = 4.0 * sqrt_D - u * u;
  return 0.5 * (u + std::sqrt(clamp_positive(w)));
}

/* The largest s = delta/delta0 that contact_radius_root() takes: its float
   estimate of 1/cbrt(q), q ~ (s/9)^1.5, overflows near s = 4e26, and up
   to 1e25 the root solves 3y^4 - 2y = s to 5e-16 (tests/unit). */
constexpr double MAX_REDUCED_COMPRESSION = 1.0e25;

/* x = a/a0 on the stable branch for s = delta/delta0 >= -BREAK_RATIO. */
inline double contact_radius_ratio(double s)
{
  const double y = contact_radius_root(s);
  return y * y;
}

/* F_E / Fc at y = sqrt(a/a0): 4 x^3 - 4 x^(3/2). */
inline double force_ratio_of_root(double y)
{
  const double y3 = y * y * y;
  return 4.0 * y3 * (y3 - 1.0);
}

/* F_E / Fc at reduced contact radius x. */
inline double force_ratio(double x) { return force_ratio_of_root(std::sqrt(x)); }

/* Work done on the contact from touch (s = 0, where the contact forms) to
   x, in units of Fc delta0: U = integral of F_E d(delta) along the branch.
   Antiderivative G(x) = 24/5 x^5 - 8 x^(7/2) + 2 x^2, so U = G(x) - G(touch).
   U(delta0) = -0.5005 Fc delta0; U(delta_c) = +0.7728 Fc delta0 is what a
   contact releases when it breaks. */
inline double energy_ratio(double x)
{
  const double x2 = x * x;
  const double x72 = x2 * x * std::sqrt(x);
  return 4.8 * x2 * x2 * x - 8.0 * x72 + 2.0 * x2 - G_TOUCH;
}

/* Energy released when a contact breaks at delta_c, in Fc delta0. */
inline double break_energy_ratio() { return energy_ratio(X_BREAK); }

/* d F_E / d delta in units of Fc/delta0; at x = 1 it is 6/5. */
inline double stiffness_ratio(double x)
{
  const double sx = std::sqrt(x);
  return (12.0 * x * x - 6.0 * sx) / (6.0 * x - 1.0 / sx);
}

/* The normal force of a contact at y = sqrt(a/a0), compressing at
   d(delta)/dt = rate: elastic F_E = Fc f(y^2) and damping
   F_D = C_D a0 y^2 rate. The one place the two are formed: contact_force()
   below and the vectorised loop of pair aggjkr (which holds Fc and C_D a0
   per contact). */
inline double elastic_force(double Fc, double y) { return Fc * force_ratio_of_root(y); }
inline double damping_force(double damping_a0, double y, double rate)
{
  return damping_a0 * (y * y) * rate;
}

/* Contact state for one evaluation. */
struct ContactForce {
  double a;         // contact radius
  double elastic;   // F_E, positive = repulsive
  double damping;   // F_D = C_D a d(delta)/dt
  double energy;    // U(delta), zero at touch
};

/* Force and energy of a contact that exists (delta >= delta_c). */
inline ContactForce contact_force(const Contact &c, double delta, double delta_rate)
{
  ContactForce out;
  const double y = contact_radius_root(delta / c.delta0);
  const double x = y * y;
  out.a = x * c.a0;
  out.elastic = elastic_force(c.Fc, y);
  out.damping = damping_force(c.damping * c.a0, y, delta_rate);
  out.energy = c.Fc * c.delta0 * energy_ratio(x);
  return out;
}

/* Hysteresis: a contact forms when the surfaces touch and breaks only below
   delta_c. Returns the new contact state. */
inline bool in_contact(const Contact &c, bool was_in_contact, double delta)
{
  return was_in_contact ? (delta >= c.delta_c) : (delta >= 0.0);
}

/* Oscillation period of a contact at equilibrium for reduced mass m_eff:
   2 pi sqrt(m_eff / k0), k0 = 6 Fc / (5 delta0). */
inline double contact_period(const Contact &c, double m_eff)
{
  const double k0 = 1.2 * c.Fc / c.delta0;
  return 2.0 * JKR_PI * std::sqrt(m_eff / k0);
}

/* The rate at which the damping force C_D a d(delta)/dt slows the relative
   motion of a contact at its equilibrium radius a0, 1/s. An explicit step
   dt with dt x rate > 2 amplifies the relative velocity at every step; the
   contact radius grows under compression, so this is a lower bound. */
inline double damping_rate(const Contact &c, double m_eff)
{
  return c.damping * c.a0 / m_eff;
}

}    // namespace AggJKR

#endif
