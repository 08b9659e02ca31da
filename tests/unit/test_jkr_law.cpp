// SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
// Unit tests of the JKR contact law (src/USER-AGGJKR/aggjkr_jkr_law.h)
// against the paper's Table 1 and the law's own analytic properties.
#include "aggjkr_jkr_law.h"
#include "aggjkr_material.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace AggJKR;

namespace {
// ice, doc/model.rst section 1 (SI)
constexpr double r = 1.0e-7, E = 7.0e9, nu = 0.25, gamma_ice = 0.1, C_D = 0.7168;

Contact pair_contact() { return make_contact(reduced_radius(r, r), reduced_modulus(E, nu, E, nu), gamma_ice, C_D); }
Contact wall_contact() { return make_contact(r, reduced_modulus(E, nu, E, nu), gamma_ice, C_D); }

// round to the digits Table 1 prints
double digits(double v, int n) { const double p = std::pow(10.0, n); return std::round(v * p) / p; }

// composite Simpson on delta along the branch
double work(const Contact &c, double from, double to, int n)
{
  const double h = (to - from) / n;
  auto F = [&](double d) { return c.Fc * force_ratio(contact_radius_ratio(d / c.delta0)); };
  double s = F(from) + F(to);
  for (int k = 1; k < n; k++) s += F(from + k * h) * ((k % 2) ? 4.0 : 2.0);
  return s * h / 3.0;
}
}    // namespace

TEST(JKRLaw, Table1ParticleParticle)
{
  const Contact c = pair_contact();
  EXPECT_DOUBLE_EQ(digits(c.delta0 * 1e9, 3), 1.020);
  EXPECT_DOUBLE_EQ(digits(c.a0 * 1e9, 2), 12.37);
  EXPECT_DOUBLE_EQ(digits(c.Fc * 1e9, 2), 47.12);
}

TEST(JKRLaw, Table1ParticleWall)
{
  const Contact c = wall_contact();
  EXPECT_DOUBLE_EQ(digits(c.delta0 * 1e9, 3), 1.286);
  EXPECT_DOUBLE_EQ(digits(c.a0 * 1e9, 2), 19.64);
  EXPECT_DOUBLE_EQ(digits(c.Fc * 1e9, 2), 94.25);
}

TEST(JKRLaw, ModulusIsHalfOfRigidWallModulus)
{
  // a grain on a rigid body deforms alone: E* = E / (1 - nu^2), 7.4667 GPa
  // for ice; two like grains share the deformation, which halves it
  // (7 GPa / 0.9375 and half of it, by hand)
  EXPECT_NEAR(reduced_modulus(E, nu, 1.0e300, 0.3) / 1e9, 7.466667, 1e-6);
  EXPECT_NEAR(reduced_modulus(E, nu, E, nu) / 1e9, 3.733333, 1e-6);
}

TEST(JKRLaw, BreakConstants)
{
  EXPECT_NEAR(BREAK_RATIO, std::cbrt(9.0 / 16.0), 1e-15);
  EXPECT_NEAR(X_BREAK, std::pow(6.0, -2.0 / 3.0), 1e-14);
  // delta(x) at the tangent point is delta_c
  EXPECT_NEAR(delta_ratio(X_BREAK), -BREAK_RATIO, 1e-14);
  // G at touch: x = (2/3)^(2/3)
  const double xt = std::pow(2.0 / 3.0, 2.0 / 3.0);
  EXPECT_NEAR(energy_ratio(xt), 0.0, 1e-14);
  EXPECT_NEAR(delta_ratio(xt), 0.0, 1e-15);
}

TEST(JKRLaw, RoundTripOverWholeBranch)
{
  // delta(a(delta)) = delta to 1e-12 relative (relative to delta0 near 0)
  const int n = 400000;
  double worst = 0.0;
  for (int k = 0; k <= n; k++) {
    const double s = -BREAK_RATIO + k * (100.0 + BREAK_RATIO) / n;
    const double x = contact_radius_ratio(s);
    ASSERT_GE(x, X_BREAK * (1.0 - 1e-12)) << "left the stable branch at s = " << s;
    worst = std::fmax(worst, std::fabs(delta_ratio(x) - s) / std::fmax(std::fabs(s), 1.0));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(JKRLaw, LargerRootIsTheStableBranch)
{
  // on the stable branch a grows with delta
  double prev = 0.0;
  for (double s = -BREAK_RATIO; s < 10.0; s += 0.01) {
    const double x = contact_radius_ratio(s);
    EXPECT_GT(x, prev);
    prev = x;
  }
}

TEST(JKRLaw, ForceAtEquilibriumAndBreak)
{
  const Contact c = pair_contact();
  EXPECT_NEAR(contact_radius_ratio(1.0), 1.0, 1e-15);
  EXPECT_NEAR(force_ratio(contact_radius_ratio(1.0)), 0.0, 1e-14);
  const ContactForce eq = contact_force(c, c.delta0, 0.0);
  EXPECT_NEAR(eq.elastic / c.Fc, 0.0, 1e-13);
  EXPECT_NEAR(eq.a, c.a0, 1e-13 * c.a0);
  const ContactForce br = contact_force(c, c.delta_c, 0.0);
  EXPECT_NEAR(br.elastic / c.Fc, -5.0 / 9.0, 1e-7);    // sqrt(eps) at the tangent point
  EXPECT_NEAR(force_ratio(X_BREAK), -5.0 / 9.0, 1e-14);
  // touch: F = -(8/9) Fc
  EXPECT_NEAR(force_ratio(contact_radius_ratio(0.0)), -8.0 / 9.0, 1e-14);
}

TEST(JKRLaw, PullOffWork)
{
  // work to break a contact quasi-statically from equilibrium: 1.2734 Fc delta0
  const Contact c = pair_contact();
  const double w_quad = work(c, c.delta0, c.delta_c, 200000) / (c.Fc * c.delta0);
  EXPECT_NEAR(w_quad, 1.2734, 5e-5);
  const double w_energy = break_energy_ratio() - energy_ratio(1.0);
  EXPECT_NEAR(w_energy, 1.2734, 5e-5);
  EXPECT_NEAR(w_energy, w_quad, 1e-6);
}

TEST(JKRLaw, EnergyIsAntiderivativeOfForce)
{
  const Contact c = pair_contact();
  for (double s : {-0.8, -0.3, 0.5, 1.0, 3.0, 20.0}) {
    const double h = 1e-6 * c.delta0;
    const double d = s * c.delta0;
    const double Up = contact_force(c, d + h, 0).energy, Um = contact_force(c, d - h, 0).energy;
    EXPECT_NEAR((Up - Um) / (2 * h), contact_force(c, d, 0).elastic, 1e-6 * c.Fc) << "s = " << s;
  }
}

TEST(JKRLaw, StiffnessAtEquilibrium)
{
  const Contact c = pair_contact();
  EXPECT_NEAR(stiffness_ratio(1.0), 1.2, 1e-15);
  EXPECT_NEAR(1.2 * c.Fc / c.delta0, 55.4, 0.1);    // N/m, doc/model.rst section 2
  const double m = 1000.0 * 4.0 / 3.0 * JKR_PI * r * r * r;
  // 2 pi sqrt(m_eff / k) with k = 6 Fc / (5 delta0) from Table 1 of the
  // paper (delta0 = 1.020 nm, Fc = 47.12 nN): 1.2214 ns; Table 1 has 4 digits
  const double k_table = 6.0 * 47.12e-9 / (5.0 * 1.020e-9);
  const double period_table = 2.0 * JKR_PI * std::sqrt(0.5 * m / k_table);
  EXPECT_NEAR(contact_period(c, 0.5 * m) / period_table, 1.0, 5e-4);
}

TEST(JKRLaw, Hysteresis)
{
  const Contact c = pair_contact();
  EXPECT_FALSE(in_contact(c, false, -0.1 * c.delta0));    // apart: no contact in the band
  EXPECT_TRUE(in_contact(c, false, 0.0));                 // touch forms it
  EXPECT_TRUE(in_contact(c, true, -0.8 * c.delta0));      // kept in the attractive band
  EXPECT_FALSE(in_contact(c, true, -0.83 * c.delta0));    // broken past delta_c
}

TEST(JKRLaw, DampingForce)
{
  const Contact c = pair_contact();
  const ContactForce f = contact_force(c, c.delta0, 2.0);
  EXPECT_NEAR(f.damping, C_D * c.a0 * 2.0, 1e-20);
}

TEST(JKRLaw, InverseCubeRootToRoundOff)
{
  // the division-free inverse cube root of the closed form, over its whole
  // range of use (q = 1/36 at the break point, growing as s^(3/2))
  double worst = 0.0;
  for (double q = 1.0 / 36.0; q < 1e12; q *= 1.0137) {
    const double ref = 1.0 / std::cbrt(q);
    worst = std::fmax(worst, std::fabs(inverse_cube_root(q) - ref) / ref);
  }
  EXPECT_LT(worst, 1e-15);    // a few ulp
}

TEST(JKRLaw, ContactRadiusAgainstNewtonSolution)
{
  // x = a/a0 from the closed form against Newton's method on
  // 3y^4 - 2y - s = 0 in long double (an independent solution): 1e-14
  // relative away from the break point, where da/ddelta is finite
  double worst = 0.0;
  for (double s = -0.5; s < 50.0; s += 1e-3) {
    long double y = std::sqrt((long double) std::fmax(s, 1.0));
    for (int it = 0; it < 60; it++) y -= (3 * y * y * y * y - 2 * y - s) / (12 * y * y * y - 2);
    const double x = contact_radius_ratio(s);
    worst = std::fmax(worst, (double) std::fabs((x - y * y) / (y * y)));
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(JKRLaw, ClosedFormToItsRangeEnd)
{
  // deep compression up to MAX_REDUCED_COMPRESSION, the limit that
  // contact_problem() imposes: y = sqrt(a/a0) against Newton's method on
  // 3y^4 - 2y - s = 0 in long double, from s^(1/4) (an independent root)
  double worst = 0.0;
  for (double s = 100.0; s <= MAX_REDUCED_COMPRESSION; s *= 1.37) {
    long double ref = std::pow((long double) s / 3, 0.25L);
    for (int it = 0; it < 50; it++)
      ref -= (3 * ref * ref * ref * ref - 2 * ref - s) / (12 * ref * ref * ref - 2);
    worst = std::fmax(worst, (double) std::fabs((contact_radius_root(s) - ref) / ref));
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(JKRLaw, RangeOfGrainSizes)
{
  // ice grains of 0.1 um lie inside the law's range (Table 1: a0/R* = 12.37/50); 1 mm
  // grains with E = 100 GPa too; a0 passes R* for ice grains below
  // R* = 9 pi gamma / E* = 0.76 nm (a0/R* = (9 pi gamma / (E* R*))^(1/3)),
  // and delta0 falls below 1e-25 of the overlap for E of 1e300
  const double Es = reduced_modulus(E, nu, E, nu);
  EXPECT_EQ(contact_problem(pair_contact(), 0.5 * r, 2 * r, 8e-10), "");
  EXPECT_NEAR(pair_contact().a0 / (0.5 * r), 12.37 / 50.0, 1e-4);
  EXPECT_EQ(contact_problem(make_contact(5e-4, 1e11, 0.1, 0.0), 5e-4, 2e-3, 0.0), "");
  const double tiny = 0.5e-9;
  EXPECT_NE(contact_problem(make_contact(tiny, Es, gamma_ice, C_D), tiny, 4 * tiny, 0.0)
                .find("> reduced radius"), std::string::npos);
  const double small = 1.0e-9;
  EXPECT_EQ(contact_problem(make_contact(small, Es, gamma_ice, C_D), small, 4 * small, 0.0), "");
  EXPECT_NE(contact_problem(make_contact(0.5 * r, 1e300, gamma_ice, C_D), 0.5 * r, 2 * r, 0.0)
                .find("out of the contact law's range"), std::string::npos);
  EXPECT_NE(contact_problem(pair_contact(), 0.5 * r, 2 * r, 1e-6).find("xi_r_crit"),
            std::string::npos);
}

TEST(JKRLaw, ClampPositive)
{
  EXPECT_EQ(clamp_positive(-1e-300), 0.0);
  EXPECT_EQ(clamp_positive(0.37), 0.37);
  EXPECT_EQ(clamp_positive(0.0), 0.0);
}
