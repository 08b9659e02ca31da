// SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
// Unit tests of the tangential law (src/USER-AGGJKR/aggjkr_tangential_law.h):
// properties any correct implementation has, checked on single contacts
// with random motions: objectivity (the springs of a rigidly rotating
// pair turn with it), the balance of forces and torques about any point, the
// i <-> j symmetry that fix NEIGH_HISTORY's negated partner values rely
// on, and the springs' energy against the work of their forces.
#include "aggjkr_tangential_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace AggJKR;

namespace {
constexpr double r = 1.0e-7, E = 7.0e9, nu = 0.25, gamma_ice = 0.1, roll_crit = 8.0e-10;

Tangential ice()
{
  const double Rstar = reduced_radius(r, r);
  const Contact c = make_contact(Rstar, reduced_modulus(E, nu, E, nu), gamma_ice, 0.0);
  return make_tangential(c, Rstar, reduced_shear_modulus(E, nu, E, nu),
                         twisting_shear_modulus(E, nu, E, nu), nu, roll_crit);
}

struct V {
  double x, y, z;
};
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V unit(V a)
{
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}

TangentialMotion motion(V n, double gap, V vrel, V wi, V wj)
{
  TangentialMotion m;
  m.nx = n.x;
  m.ny = n.y;
  m.nz = n.z;
  m.lever_i = m.lever_j = 0.5 * gap;
  m.vx = vrel.x;
  m.vy = vrel.y;
  m.vz = vrel.z;
  m.wix = wi.x;
  m.wiy = wi.y;
  m.wiz = wi.z;
  m.wjx = wj.x;
  m.wjy = wj.y;
  m.wjz = wj.z;
  return m;
}

// a stretched contact: springs below their limits, in the plane of n,
// stored with orientation +1 (a/a0 = 1)
TangentialHistory loaded(V n, std::mt19937 &rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Tangential t = ice();
  V a = unit(cross(n, {u(rng), u(rng), u(rng)}));
  V b = unit(cross(n, {u(rng), u(rng), u(rng)}));
  const double zs = 0.6 * t.slide_crit, xs = 0.6 * roll_crit;
  return TangentialHistory{zs * a.x, zs * a.y, zs * a.z, xs * b.x, xs * b.y, xs * b.z,
                           0.5 * TWIST_CRIT, 1.0};
}
}    // namespace

// v turned about the unit axis k by the angle a (Rodrigues)
V rotated(V v, V k, double a)
{
  const V c = cross(k, v);
  const double d = dot(k, v);
  return {v.x * std::cos(a) + c.x * std::sin(a) + k.x * d * (1 - std::cos(a)),
          v.y * std::cos(a) + c.y * std::sin(a) + k.y * d * (1 - std::cos(a)),
          v.z * std::cos(a) + c.z * std::sin(a) + k.z * d * (1 - std::cos(a))};
}

TEST(TangentialLaw, SpringsTurnWithARigidlyRotatingPair)
{
  // The pair turns as one body at Omega for 200 steps: its normal turns,
  // and the springs must turn with it (the same vectors in the pair's own
  // frame), whether Omega tilts n or spins the pair about n. A law that
  // kept the springs still would leave them 0.02 rad (the turn) off.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Tangential t = ice();
  const double dt = 1e-11, gap = 2 * r - 1e-9;
  const int steps = 200;
  for (int trial = 0; trial < 20; trial++) {
    const V n0 = unit({u(rng), u(rng), u(rng)});
    const V axis = unit({u(rng), u(rng), u(rng)});
    const double w = 1e7;    // rad/s: 1e-4 rad per step
    const V Omega = {w * axis.x, w * axis.y, w * axis.z};
    TangentialHistory h = loaded(n0, rng), h0 = h;
    TangentialResult out;
    for (int k = 0; k < steps; k++) {
      // n at the end of step k (the motion of the step brought it there)
      const V n = rotated(n0, axis, w * dt * (k + 1));
      const V d = {gap * n.x, gap * n.y, gap * n.z};
      tangential_step(t, motion(n, gap, cross(Omega, d), Omega, Omega), 1.0, dt, h, out);
    }
    const double turn = w * dt * steps;
    const V zeta = rotated({h0.zeta_x, h0.zeta_y, h0.zeta_z}, axis, turn);
    const V xi = rotated({h0.xi_x, h0.xi_y, h0.xi_z}, axis, turn);
    EXPECT_NEAR(h.zeta_x, zeta.x, 2e-4 * t.slide_crit) << trial;
    EXPECT_NEAR(h.zeta_y, zeta.y, 2e-4 * t.slide_crit) << trial;
    EXPECT_NEAR(h.zeta_z, zeta.z, 2e-4 * t.slide_crit) << trial;
    EXPECT_NEAR(h.xi_x, xi.x, 2e-4 * roll_crit) << trial;
    EXPECT_NEAR(h.xi_y, xi.y, 2e-4 * roll_crit) << trial;
    EXPECT_NEAR(h.xi_z, xi.z, 2e-4 * roll_crit) << trial;
    EXPECT_NEAR(h.phi, h0.phi, 1e-12 * TWIST_CRIT);
  }
}

TEST(TangentialLaw, RollingForceAndTwistGiveTheCouple)
{
  // the rolling force and twisting torque that the granular sub-models
  // rolling wada and twisting wada hand LAMMPS's framework: the torques on
  // i and j are the sliding force's moments plus the couple R* n x
  // roll_f + twist n (on i; its opposite on j), roll_f in the contact
  // plane; on either side of a contact (the stored orientation +1, and
  // -1 for the negated values a partner is handed)
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Tangential t = ice();
  for (int trial = 0; trial < 20; trial++) {
    const V n = unit({u(rng), u(rng), u(rng)});
    const double gap = 2 * r - 1e-9;
    TangentialHistory h = loaded(n, rng);
    if (trial % 2) {
      h = TangentialHistory{-h.zeta_x, -h.zeta_y, -h.zeta_z, -h.xi_x, -h.xi_y,
                            -h.xi_z,   -h.phi,    -h.x_last};
    }
    TangentialResult out;
    const TangentialMotion m = motion(n, gap, {u(rng), u(rng), u(rng)},
                                      {1e6 * u(rng), 1e6 * u(rng), 1e6 * u(rng)},
                                      {1e6 * u(rng), 1e6 * u(rng), 1e6 * u(rng)});
    tangential_step(t, m, 1.1, 1e-11, h, out);
    const V nf = cross(n, {out.fx, out.fy, out.fz});
    const V roll = cross(n, {out.roll_fx, out.roll_fy, out.roll_fz});
    const V couple = {t.rstar * roll.x + out.twist * n.x, t.rstar * roll.y + out.twist * n.y,
                      t.rstar * roll.z + out.twist * n.z};
    const double scale = std::sqrt(out.tix * out.tix + out.tiy * out.tiy + out.tiz * out.tiz);
    ASSERT_GT(std::fabs(out.twist), 0.0);
    ASSERT_GT(std::sqrt(dot(roll, roll)), 0.0);
    EXPECT_NEAR(out.tix, couple.x - m.lever_i * nf.x, 1e-12 * scale) << trial;
    EXPECT_NEAR(out.tiy, couple.y - m.lever_i * nf.y, 1e-12 * scale) << trial;
    EXPECT_NEAR(out.tiz, couple.z - m.lever_i * nf.z, 1e-12 * scale) << trial;
    EXPECT_NEAR(out.tjx, -couple.x - m.lever_j * nf.x, 1e-12 * scale) << trial;
    EXPECT_NEAR(out.tjy, -couple.y - m.lever_j * nf.y, 1e-12 * scale) << trial;
    EXPECT_NEAR(out.tjz, -couple.z - m.lever_j * nf.z, 1e-12 * scale) << trial;
    const double roll_mag = std::sqrt(out.roll_fx * out.roll_fx + out.roll_fy * out.roll_fy +
                                      out.roll_fz * out.roll_fz);
    EXPECT_NEAR(out.roll_fx * n.x + out.roll_fy * n.y + out.roll_fz * n.z, 0.0,
                1e-12 * roll_mag);
  }
}

TEST(TangentialLaw, ForcesAndTorquesBalance)
{
  // the force on i at -lever_i n, the opposite on j at +lever_j n, and the
  // torques: no net force, no net torque about j's centre (levers sum to r)
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Tangential t = ice();
  for (int trial = 0; trial < 20; trial++) {
    const V n = unit({u(rng), u(rng), u(rng)});
    const double gap = 2 * r - 1e-9;
    TangentialHistory h = loaded(n, rng);
    TangentialResult out;
    tangential_step(t, motion(n, gap, {u(rng), u(rng), u(rng)}, {1e6 * u(rng), 0, 0},
                              {0, 1e6 * u(rng), 0}),
                    1.0, 1e-11, h, out);
    const V F = {out.fx, out.fy, out.fz};
    const V couple_of_forces = cross({gap * n.x, gap * n.y, gap * n.z}, F);
    const double scale = std::sqrt(dot(F, F)) * gap + 1e-30;
    EXPECT_NEAR(couple_of_forces.x + out.tix + out.tjx, 0.0, 1e-12 * scale);
    EXPECT_NEAR(couple_of_forces.y + out.tiy + out.tjy, 0.0, 1e-12 * scale);
    EXPECT_NEAR(couple_of_forces.z + out.tiz + out.tjz, 0.0, 1e-12 * scale);
    EXPECT_NEAR(dot(F, n), 0.0, 1e-12 * std::sqrt(dot(F, F)));    // tangential
  }
}

TEST(TangentialLaw, SwappingIAndJWithNegatedHistoryIsTheSameContact)
{
  // what fix NEIGH_HISTORY does when a pair moves to j's list: the partner
  // reads the negated values, whose stored a/a0 gives it the opposite
  // orientation
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Tangential t = ice();
  for (int trial = 0; trial < 20; trial++) {
    const V n = unit({u(rng), u(rng), u(rng)});
    const double gap = 2 * r - 1e-9;
    const V v = {u(rng), u(rng), u(rng)}, wi = {1e6 * u(rng), 1e6 * u(rng), 0},
            wj = {0, 1e6 * u(rng), 1e6 * u(rng)};
    TangentialHistory a = loaded(n, rng);
    TangentialHistory b{-a.zeta_x, -a.zeta_y, -a.zeta_z, -a.xi_x, -a.xi_y,
                        -a.xi_z,   -a.phi,    -a.x_last};
    TangentialResult ra, rb;
    ASSERT_EQ(stored_orientation(b.x_last), -stored_orientation(a.x_last));
    tangential_step(t, motion(n, gap, v, wi, wj), 1.0, 1e-11, a, ra);
    tangential_step(t, motion({-n.x, -n.y, -n.z}, gap, {-v.x, -v.y, -v.z}, wj, wi), 1.0, 1e-11,
                    b, rb);
    const double f = std::sqrt(ra.fx * ra.fx + ra.fy * ra.fy + ra.fz * ra.fz);
    EXPECT_NEAR(rb.fx, -ra.fx, 1e-12 * f);    // the force on j is minus that on i
    EXPECT_NEAR(rb.fy, -ra.fy, 1e-12 * f);
    EXPECT_NEAR(rb.tix, ra.tjx, 1e-12 * f * r);
    EXPECT_NEAR(rb.tjz, ra.tiz, 1e-12 * f * r);
    EXPECT_NEAR(b.phi, -a.phi, 1e-12 * TWIST_CRIT);
    EXPECT_NEAR(b.xi_y, -a.xi_y, 1e-12 * roll_crit);
    EXPECT_NEAR(rb.energy, ra.energy, 1e-12 * ra.energy);
    // what each side stores stays the other's negation, a/a0 included
    EXPECT_NEAR(b.x_last, -a.x_last, 1e-15);
    EXPECT_NEAR(rb.stiffening, ra.stiffening, 1e-12 * ra.energy);
  }
}

TEST(TangentialLaw, ElasticWorkIsTheChangeOfSpringEnergy)
{
  // below the limits and at fixed contact radius, the work the springs'
  // forces and torques do on the grains over a small step is minus the
  // change of their energy (to second order in the step)
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Tangential t = ice();
  const V n = {0, 0, 1};
  const double gap = 2 * r - 1e-9, dt = 1e-12;
  for (int trial = 0; trial < 20; trial++) {
    const V v = {0.01 * u(rng), 0.01 * u(rng), 0}, wi = {1e5 * u(rng), 1e5 * u(rng), 1e5 * u(rng)},
            wj = {1e5 * u(rng), 1e5 * u(rng), 1e5 * u(rng)};
    TangentialHistory h = loaded(n, rng);
    TangentialResult before, after;
    TangentialHistory h_still = h;
    tangential_step(t, motion(n, gap, v, wi, wj), 1.0, 0.0, h_still, before);
    tangential_step(t, motion(n, gap, v, wi, wj), 1.0, dt, h, after);
    // power of the mean force and torques over the step
    const double power = 0.5 * ((before.fx + after.fx) * v.x + (before.fy + after.fy) * v.y) +
        0.5 * ((before.tix + after.tix) * wi.x + (before.tiy + after.tiy) * wi.y +
               (before.tiz + after.tiz) * wi.z + (before.tjx + after.tjx) * wj.x +
               (before.tjy + after.tjy) * wj.y + (before.tjz + after.tjz) * wj.z);
    EXPECT_EQ(after.dissipated, 0.0);
    EXPECT_NEAR(after.energy - before.energy, -power * dt,
                1e-6 * std::fabs(after.energy - before.energy) + 1e-40);
  }
}
