/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS: the tangential contact model of dust
   aggregates (Dominik & Tielens 1997; Wada et al. 2007, ApJ 661, 320),
   the option 'tangential wada' of pair aggjkr and fix wall/aggjkr.

   Stateless and header-only, like aggjkr_jkr_law.h: the pair style and the
   wall fix call the same function, so the physics lives in one place.
   doc/model.rst section 8 gives the equations and their sources.

   Three springs with a critical displacement each, beyond which the
   contact slips (the spring is held at its limit; the excess is
   dissipated):
     sliding   displacement zeta (length), force  -k_s zeta,
               k_s = 8 G* a0,          zeta_crit = (2 - nu) a0 / (16 pi)
     rolling   displacement xi (length), torque   k_r n x xi on grain i,
               k_r = 4 Fc (a/a0)^(3/2), xi_crit a material constant
               (elastic energy k_r xi^2 / (2 R*))
     twisting  angle phi, torque -k_t phi n on grain i,
               k_t = (16/3) G* a^3,    phi_crit = 1 / (16 pi)
   with 1/G* = 2 (2 - nu1)(1 + nu1)/E1 + 2 (2 - nu2)(1 + nu2)/E2.

   Incremental form: each step the stored displacements are turned into
   the current tangent plane (keeping their length), grown by the relative
   motion of the contact over dt, cut back to their limits. n is the unit
   vector from body j to body i. Rolling and twisting displacements are
   unchanged when i and j swap, but fix NEIGH_HISTORY hands the partner the
   negated values: they are stored times an orientation s = +1 or -1, so
   that either side reads them right. s is the sign of the stored a/a0,
   which is not zero once the contact has been evaluated (in the step it
   forms, before any hand-over): +1 on the side that first evaluates it,
   -1 on a partner handed its negated values.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_TANGENTIAL_LAW_H
#define LMP_AGGJKR_TANGENTIAL_LAW_H

#include "aggjkr_jkr_law.h"

#include <cmath>

// inlined into pair aggjkr's vectorised loop over contacts, which a call
// would keep scalar
#if defined(__GNUC__)
#define AGGJKR_TANGENTIAL_INLINE inline __attribute__((always_inline))
#else
#define AGGJKR_TANGENTIAL_INLINE inline
#endif

namespace AggJKR {

// per-contact history of the tangential model: zeta (3), xi (3), phi (1),
// and x = a/a0 at the contact's last step (for the stiffening energy)
constexpr int TANGENTIAL_HISTORY = 8;
// phi_crit = 1 / (16 pi) rad (Wada et al. 2007)
constexpr double TWIST_CRIT = 1.0 / (16.0 * JKR_PI);

/* Effective shear modulus: 1/G* = 2(2 - nu1)(1 + nu1)/E1 + 2(2 - nu2)(1 + nu2)/E2. */
inline double reduced_shear_modulus(double E1, double nu1, double E2, double nu2)
{
  return 1.0 / (2.0 * (2.0 - nu1) * (1.0 + nu1) / E1 + 2.0 * (2.0 - nu2) * (1.0 + nu2) / E2);
}

/* Shear modulus of the twisting spring, k_t = (16/3) G_t a^3. A bonded
   circular contact twisted against a rigid punch has the torsional stiffness
   (16/3) G a^3 (Johnson 1985, Contact Mechanics, section 3.9); two bodies
   twist in series, each by its share of the relative angle, so
   1/G_t = 1/G1 + 1/G2 with G = E / (2 (1 + nu)): G/2 for two like grains. */
inline double twisting_shear_modulus(double E1, double nu1, double E2, double nu2)
{
  return 1.0 / (2.0 * (1.0 + nu1) / E1 + 2.0 * (1.0 + nu2) / E2);
}

/* What the vectorised pass of the tangential springs gives per contact,
   slot by slot: force on i, torques on i and j, energy dissipated by slip
   and gained by stiffening in this step. */
enum TangentialOut {
  OUT_FX, OUT_FY, OUT_FZ, OUT_TIX, OUT_TIY, OUT_TIZ, OUT_TJX, OUT_TJY, OUT_TJZ,
  OUT_DISSIPATED, OUT_STIFFENING, TANGENTIAL_OUT
};

/* The constants of one contact type, derived once. */
struct Tangential {
  double k_slide;       // k_s = 8 G* a0
  double slide_crit;    // zeta_crit = (2 - nu) a0 / (16 pi)
  double k_roll0;       // 4 Fc: k_r at a = a0
  double roll_crit;     // xi_crit
  double rstar;         // R*
  double k_twist_a3;    // (16/3) G_t: k_t / a^3
  double a0;            // equilibrium contact radius: a = x a0
};

/* Gstar: the sliding spring's G*; Gtwist: the twisting spring's G_t; nu:
   Poisson's ratio in zeta_crit (the mean of the two for unlike bodies). */
inline Tangential make_tangential(const Contact &c, double Rstar, double Gstar, double Gtwist,
                                  double nu, double roll_crit)
{
  Tangential t;
  t.k_slide = 8.0 * Gstar * c.a0;
  t.slide_crit = (2.0 - nu) * c.a0 / (16.0 * JKR_PI);
  t.k_roll0 = 4.0 * c.Fc;
  t.roll_crit = roll_crit;
  t.rstar = Rstar;
  t.k_twist_a3 = 16.0 / 3.0 * Gtwist;
  t.a0 = c.a0;
  return t;
}

/* The structs below hold plain doubles, set and read field by field, and
   the arithmetic uses scalar locals: GCC vectorises an omp simd loop over
   contacts that inlines tangential_step only so (lane-private arrays
   passed by pointer, or structs copied whole, stop it). */

/* The motion of one contact over a step, in the lab frame. */
struct TangentialMotion {
  double nx, ny, nz;    // unit normal, from j to i
  double lever_i;       // centre of i to the contact point (along -n)
  double lever_j;       // centre of j to the contact point (along +n); 0 for a wall
  double vx, vy, vz;    // v_i - v_j
  double wix, wiy, wiz, wjx, wjy, wjz;    // omega_i, omega_j
};

/* The orientation of a contact from its stored a/a0, x_last (see above);
   +1 for a new contact's zeros and for a wall, whose contacts never swap. */
AGGJKR_TANGENTIAL_INLINE double stored_orientation(double x_last)
{
  return std::copysign(1.0, x_last);
}

/* The per-contact history: sliding displacement zeta, rolling
   displacement xi and twisting angle phi, the latter two as stored (times
   the orientation), and x = a/a0 at the last step (also times the
   orientation, being symmetric); TANGENTIAL_HISTORY values in this order. */
struct TangentialHistory {
  double zeta_x, zeta_y, zeta_z, xi_x, xi_y, xi_z, phi, x_last;
};

/* What a contact exerts: force on i (j gets the opposite), torques on i
   and j, the springs' elastic energy, the energy dissipated by slip in
   this step, and the energy the rolling and twisting springs gained
   because the contact radius changed (k_r and k_t grow with a, so the
   model is not conservative: this is the work that appears without a
   force doing it, and it closes the energy balance). The rolling and
   twisting parts of the torques also on their own, in the form LAMMPS's
   granular framework takes from its rolling and twisting sub-models: the
   rolling spring as the force k_r xi / R* at the contact (its couple on i
   is R* n x that force), the twisting torque on i as its component along
   n (granular sub-models rolling wada and twisting wada,
   gran_sub_mod_aggjkr.h). */
struct TangentialResult {
  double fx, fy, fz, tix, tiy, tiz, tjx, tjy, tjz;
  double energy, dissipated, stiffening;
  double roll_fx, roll_fy, roll_fz, twist;
};

namespace detail {
  // (x, y, z) turned into the plane normal to n, its length kept (the
  // contact turned). Selects instead of branches here and below.
  AGGJKR_TANGENTIAL_INLINE void turn_into_plane(double &x, double &y, double &z,
                                                const TangentialMotion &m)
  {
    const double old_sq = x * x + y * y + z * z;
    const double along = x * m.nx + y * m.ny + z * m.nz;
    x -= along * m.nx;
    y -= along * m.ny;
    z -= along * m.nz;
    const double new_sq = x * x + y * y + z * z;
    // v along n (new_sq = 0) is 0 now whatever the scale; the select is on
    // the divisor, as a sqrt under a condition would stop vectorisation
    const double scale = std::sqrt(old_sq / (new_sq > 0.0 ? new_sq : 1.0));
    x *= scale;
    y *= scale;
    z *= scale;
  }
  // (x, y, z), in the plane normal to n, turned about n by the pair's mean
  // spin (omega_i + omega_j).n / 2 over the step, its length kept: the
  // contact points turn with their grains, so a pair that spins as one
  // body about its normal carries its springs round (turn_into_plane
  // follows only a turn of n itself)
  AGGJKR_TANGENTIAL_INLINE void spin_with_pair(double &x, double &y, double &z,
                                               const TangentialMotion &m, double step)
  {
    const double angle = 0.5 *
        ((m.wix + m.wjx) * m.nx + (m.wiy + m.wjy) * m.ny + (m.wiz + m.wjz) * m.nz) * step;
    const double old_sq = x * x + y * y + z * z;
    const double cx = m.ny * z - m.nz * y, cy = m.nz * x - m.nx * z, cz = m.nx * y - m.ny * x;
    x += angle * cx;
    y += angle * cy;
    z += angle * cz;
    const double new_sq = x * x + y * y + z * z;
    const double scale = std::sqrt(old_sq / (new_sq > 0.0 ? new_sq : 1.0));
    x *= scale;
    y *= scale;
    z *= scale;
  }
  // (x, y, z) cut back to length crit; returns by how much it was longer
  AGGJKR_TANGENTIAL_INLINE double limit_length(double &x, double &y, double &z, double crit)
  {
    const double len = std::sqrt(x * x + y * y + z * z);
    const double scale = crit / (len > crit ? len : crit);
    x *= scale;
    y *= scale;
    z *= scale;
    return len > crit ? len - crit : 0.0;
  }
}    // namespace detail

/* Elastic energy of the springs of a contact with reduced contact radius
   x: (1/2) k_s zeta^2 + k_r xi^2 / (2 R*) + (1/2) k_t phi^2. What a contact
   that breaks releases besides its JKR energy. */
AGGJKR_TANGENTIAL_INLINE double spring_energy(const Tangential &t, double x, double zeta_sq,
                                              double xi_sq, double phi)
{
  const double a = x * t.a0;
  return 0.5 * t.k_slide * zeta_sq + 0.5 * t.k_roll0 * x * std::sqrt(x) / t.rstar * xi_sq +
      0.5 * t.k_twist_a3 * a * a * a * phi * phi;
}

/* The springs' energy at the contact's last step, from the
   TANGENTIAL_HISTORY values h as stored (zeta, xi, phi, +-a/a0 there; the
   signs do not matter): what a breaking contact releases, and what pair
   aggjkr tallies as the springs' energy of a step. */
inline double stored_spring_energy(const Tangential &t, const double *h)
{
  return spring_energy(t, std::fabs(h[7]), h[0] * h[0] + h[1] * h[1] + h[2] * h[2],
                       h[3] * h[3] + h[4] * h[4] + h[5] * h[5], h[6]);
}

/* One evaluation of the three springs of a contact with reduced contact
   radius x = a/a0. h: the contact's history (zero when it forms), updated
   in place. step: the timestep, or 0 for the force evaluation at the setup
   of a run, which must not move the springs (the motion of that step was
   counted when it was taken). */
AGGJKR_TANGENTIAL_INLINE void tangential_step(const Tangential &t, const TangentialMotion &m,
                                              double x, double step, TangentialHistory &h,
                                              TangentialResult &out)
{
  const double nx = m.nx, ny = m.ny, nz = m.nz;
  const double s = stored_orientation(h.x_last);
  const double a = x * t.a0;
  const double k_roll = t.k_roll0 * x * std::sqrt(x);
  const double k_twist = t.k_twist_a3 * a * a * a;

  // sliding: velocity of i's contact point relative to j's, in the plane:
  // vt = v_i - v_j - (lever_i omega_i + lever_j omega_j) x n
  const double sx = m.lever_i * m.wix + m.lever_j * m.wjx;
  const double sy = m.lever_i * m.wiy + m.lever_j * m.wjy;
  const double sz = m.lever_i * m.wiz + m.lever_j * m.wjz;
  double vtx = m.vx - (sy * nz - sz * ny);
  double vty = m.vy - (sz * nx - sx * nz);
  double vtz = m.vz - (sx * ny - sy * nx);
  const double vn = vtx * nx + vty * ny + vtz * nz;
  vtx -= vn * nx;
  vty -= vn * ny;
  vtz -= vn * nz;
  // the springs in locals: helpers that take references to the fields of
  // h would stop vectorisation
  double zx = h.zeta_x, zy = h.zeta_y, zz = h.zeta_z;
  double xx = h.xi_x, xy = h.xi_y, xz = h.xi_z;
  detail::turn_into_plane(zx, zy, zz, m);
  detail::spin_with_pair(zx, zy, zz, m, step);
  zx += vtx * step;
  zy += vty * step;
  zz += vtz * step;
  // rolling: d xi/dt = R* n x (omega_i - omega_j); twisting: (omega_i - omega_j).n
  const double dwx = m.wix - m.wjx, dwy = m.wiy - m.wjy, dwz = m.wiz - m.wjz;
  const double roll = s * t.rstar * step;
  detail::turn_into_plane(xx, xy, xz, m);
  detail::spin_with_pair(xx, xy, xz, m, step);
  // the springs as they stand, at this step's contact radius and the last
  const double xi_sq = xx * xx + xy * xy + xz * xz;
  out.stiffening = spring_energy(t, x, 0.0, xi_sq, h.phi) -
      spring_energy(t, s * h.x_last, 0.0, xi_sq, h.phi);
  xx += roll * (ny * dwz - nz * dwy);
  xy += roll * (nz * dwx - nx * dwz);
  xz += roll * (nx * dwy - ny * dwx);
  double phi_stored = h.phi + s * (dwx * nx + dwy * ny + dwz * nz) * step;

  // slip: each spring held at its limit; the slip dissipates the limit
  // force (torque) times the slipped length (angle), the work the force
  // that acts on the grains does on that motion
  const double slid = detail::limit_length(zx, zy, zz, t.slide_crit);
  const double rolled = detail::limit_length(xx, xy, xz, t.roll_crit);
  const double twist_abs = std::fabs(phi_stored);
  const double twisted = twist_abs > TWIST_CRIT ? twist_abs - TWIST_CRIT : 0.0;
  phi_stored = phi_stored > TWIST_CRIT ? TWIST_CRIT : phi_stored;
  phi_stored = phi_stored < -TWIST_CRIT ? -TWIST_CRIT : phi_stored;
  h.zeta_x = zx;
  h.zeta_y = zy;
  h.zeta_z = zz;
  h.xi_x = xx;
  h.xi_y = xy;
  h.xi_z = xz;
  h.phi = phi_stored;
  h.x_last = s * x;
  out.dissipated = t.k_slide * t.slide_crit * slid + k_roll / t.rstar * t.roll_crit * rolled +
      k_twist * TWIST_CRIT * twisted;

  // sliding force on i at its contact point -lever_i n; j: the opposite at
  // +lever_j n; rolling couple k_r n x xi on i, its opposite on j;
  // twisting -k_t phi n on i, its opposite on j
  out.fx = -t.k_slide * zx;
  out.fy = -t.k_slide * zy;
  out.fz = -t.k_slide * zz;
  const double nfx = ny * out.fz - nz * out.fy;
  const double nfy = nz * out.fx - nx * out.fz;
  const double nfz = nx * out.fy - ny * out.fx;
  const double xix = s * xx, xiy = s * xy, xiz = s * xz;
  const double phi = s * phi_stored;
  const double cx = k_roll * (ny * xiz - nz * xiy) - k_twist * phi * nx;
  const double cy = k_roll * (nz * xix - nx * xiz) - k_twist * phi * ny;
  const double cz = k_roll * (nx * xiy - ny * xix) - k_twist * phi * nz;
  out.tix = cx - m.lever_i * nfx;
  out.tiy = cy - m.lever_i * nfy;
  out.tiz = cz - m.lever_i * nfz;
  out.tjx = -m.lever_j * nfx - cx;
  out.tjy = -m.lever_j * nfy - cy;
  out.tjz = -m.lever_j * nfz - cz;
  out.roll_fx = k_roll / t.rstar * xix;
  out.roll_fy = k_roll / t.rstar * xiy;
  out.roll_fz = k_roll / t.rstar * xiz;
  out.twist = -k_twist * phi;
  out.energy = spring_energy(t, x, zx * zx + zy * zy + zz * zz, xx * xx + xy * xy + xz * xz,
                             phi_stored);
}

/* Oscillation period of the sliding spring for two solid spheres of
   reduced mass m_eff: the spring moves the contact points through
   translation and rotation together, an effective mass (2/7) m_eff. */
inline double sliding_period(const Tangential &t, double m_eff)
{
  return 2.0 * JKR_PI * std::sqrt(2.0 / 7.0 * m_eff / t.k_slide);
}

}    // namespace AggJKR

#endif
