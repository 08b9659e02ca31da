/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: the vectorised passes of pair aggjkr's force loop over a
   batch of contacts (normal forces; the tangential springs), built on the
   laws of aggjkr_jkr_law.h and aggjkr_tangential_law.h. No LAMMPS
   dependency; included by pair_aggjkr.cpp only, which owns the batch.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_KERNELS_H
#define LMP_AGGJKR_KERNELS_H

#include "aggjkr_jkr_law.h"
#include "aggjkr_tangential_law.h"

#include <cmath>
#include <cstring>

/* pass 2 of the force loop: everything per contact that is arithmetic --
   distance, compression, the closed-form contact radius, elastic and
   damping force -- in one loop without branches that the compiler
   vectorises; also built for AVX2 and AVX-512 and picked at run time where
   the CPU has them (doc/performance.md). Inputs and outputs are the batch's arrays. With UNIFORM (all
   contacts alike) radsum, delta0_inv, Fc and damp_a0 hold one value. */
#if defined(__GNUC__)
#define AGGJKR_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define AGGJKR_ALWAYS_INLINE inline
#endif
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX512F__)
#define AGGJKR_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define AGGJKR_SIMD_CLONES
#endif
// the loops' '#pragma omp simd': compiled with -fopenmp, or with
// -fopenmp-simd where the build also defines AGGJKR_OPENMP_SIMD (the
// plugin; LAMMPS built without OpenMP). Without it GCC 12 leaves the
// tangential springs' loop scalar, and friction costs twice as much.
#if defined(_OPENMP) || defined(AGGJKR_OPENMP_SIMD)
#define AGGJKR_OMP_SIMD _Pragma("omp simd")
#else
#define AGGJKR_OMP_SIMD
#endif

template <bool UNIFORM> static AGGJKR_ALWAYS_INLINE double per_contact(const double *a, int k)
{
  return UNIFORM ? a[0] : a[k];
}

template <bool UNIFORM>
static AGGJKR_ALWAYS_INLINE void contact_forces_body(
    int n, const double *__restrict rsq, const double *__restrict radsum,
    const double *__restrict vdot, const double *__restrict delta0_inv,
    const double *__restrict Fc, const double *__restrict damp_a0, double *__restrict xr,
    double *__restrict fpair, double *__restrict power)
{
  AGGJKR_OMP_SIMD
  for (int k = 0; k < n; k++) {
    const double r = std::sqrt(rsq[k]);
    const double rinv = 1.0 / r;
    const double y = AggJKR::contact_radius_root((per_contact<UNIFORM>(radsum, k) - r) *
                                                 per_contact<UNIFORM>(delta0_inv, k));
    const double rate = -vdot[k] * rinv;    // d(delta)/dt
    const double fdamp = AggJKR::damping_force(per_contact<UNIFORM>(damp_a0, k), y, rate);
    xr[k] = y * y;
    fpair[k] = (AggJKR::elastic_force(per_contact<UNIFORM>(Fc, k), y) + fdamp) * rinv;
    power[k] = fdamp * rate;
  }
}

#define AGGJKR_CONTACT_FORCES_ARGS                                                         \
  int n, const double *__restrict rsq, const double *__restrict radsum,                    \
      const double *__restrict vdot, const double *__restrict delta0_inv,                  \
      const double *__restrict Fc, const double *__restrict damp_a0, double *__restrict xr, \
      double *__restrict fpair, double *__restrict power
AGGJKR_SIMD_CLONES static void contact_forces(AGGJKR_CONTACT_FORCES_ARGS)
{
  contact_forces_body<false>(n, rsq, radsum, vdot, delta0_inv, Fc, damp_a0, xr, fpair, power);
}
AGGJKR_SIMD_CLONES static void contact_forces_uniform(AGGJKR_CONTACT_FORCES_ARGS)
{
  contact_forces_body<true>(n, rsq, radsum, vdot, delta0_inv, Fc, damp_a0, xr, fpair, power);
}

/* the springs of a batch between the layout of fix NEIGH_HISTORY, contact
   by contact (staged: copied whole, a few vector moves per contact), and
   the layout of the vectorised loop, value by value (stride entries per
   value). GCC turns these loops into in-register transposes of eight
   contacts at a time instead of 64 scalar loads and stores
   (doc/performance.md). */
static_assert(AggJKR::TANGENTIAL_HISTORY == 8, "the springs' transposes move 8 values");
static AGGJKR_ALWAYS_INLINE void springs_by_value(int n, int stride,
                                                  const double *__restrict staged,
                                                  double *__restrict hist)
{
  AGGJKR_OMP_SIMD
  for (int k = 0; k < n; k++) {
    hist[k] = staged[8 * k];
    hist[stride + k] = staged[8 * k + 1];
    hist[2 * stride + k] = staged[8 * k + 2];
    hist[3 * stride + k] = staged[8 * k + 3];
    hist[4 * stride + k] = staged[8 * k + 4];
    hist[5 * stride + k] = staged[8 * k + 5];
    hist[6 * stride + k] = staged[8 * k + 6];
    hist[7 * stride + k] = staged[8 * k + 7];
  }
}
static AGGJKR_ALWAYS_INLINE void springs_by_contact(int n, int stride,
                                                    const double *__restrict hist,
                                                    double *__restrict staged)
{
  AGGJKR_OMP_SIMD
  for (int k = 0; k < n; k++) {
    staged[8 * k] = hist[k];
    staged[8 * k + 1] = hist[stride + k];
    staged[8 * k + 2] = hist[2 * stride + k];
    staged[8 * k + 3] = hist[3 * stride + k];
    staged[8 * k + 4] = hist[4 * stride + k];
    staged[8 * k + 5] = hist[5 * stride + k];
    staged[8 * k + 6] = hist[6 * stride + k];
    staged[8 * k + 7] = hist[7 * stride + k];
  }
}

/* the tangential springs of a batch (aggjkr_tangential_law.h), vectorised
   like contact_forces: inputs and outputs are arrays of 'stride' entries
   per value (history: TANGENTIAL_HISTORY values; out: the TangentialOut
   slots). With UNIFORM one set of constants (tc[0]) and levers of r/2.
   The springs' energy is not computed here: pass 3 derives it from the
   updated history on the steps that tally energy. */
template <bool UNIFORM>
static AGGJKR_ALWAYS_INLINE void tangential_forces_body(
    int n, int stride, const AggJKR::Tangential *__restrict tc, const int *__restrict ci,
    const int *__restrict cj, const double *__restrict dx, const double *__restrict dy,
    const double *__restrict dz, const double *__restrict rsq, const double *__restrict xr,
    const double *__restrict lever_share, const double *__restrict v,
    const double *__restrict omega, double dt, bool advance, double *__restrict staged,
    double *__restrict hist, double *__restrict out)
{
  const double step = advance ? dt : 0.0;
  springs_by_value(n, stride, staged, hist);
  AGGJKR_OMP_SIMD
  for (int k = 0; k < n; k++) {
    const AggJKR::Tangential &t = tc[UNIFORM ? 0 : k];
    const double r = std::sqrt(rsq[k]);
    const double rinv = 1.0 / r;
    const int i = ci[k], j = cj[k];
    // field by field: whole-struct copies would stop vectorisation
    AggJKR::TangentialMotion m;
    m.nx = dx[k] * rinv;
    m.ny = dy[k] * rinv;
    m.nz = dz[k] * rinv;
    m.lever_i = r * (UNIFORM ? 0.5 : lever_share[k]);
    m.lever_j = r - m.lever_i;
    m.vx = v[3 * i] - v[3 * j];
    m.vy = v[3 * i + 1] - v[3 * j + 1];
    m.vz = v[3 * i + 2] - v[3 * j + 2];
    m.wix = omega[3 * i];
    m.wiy = omega[3 * i + 1];
    m.wiz = omega[3 * i + 2];
    m.wjx = omega[3 * j];
    m.wjy = omega[3 * j + 1];
    m.wjz = omega[3 * j + 2];
    AggJKR::TangentialHistory h;
    h.zeta_x = hist[k];
    h.zeta_y = hist[stride + k];
    h.zeta_z = hist[2 * stride + k];
    h.xi_x = hist[3 * stride + k];
    h.xi_y = hist[4 * stride + k];
    h.xi_z = hist[5 * stride + k];
    h.phi = hist[6 * stride + k];
    h.x_last = hist[7 * stride + k];
    AggJKR::TangentialResult res;
    AggJKR::tangential_step(t, m, xr[k], step, h, res);
    hist[k] = h.zeta_x;
    hist[stride + k] = h.zeta_y;
    hist[2 * stride + k] = h.zeta_z;
    hist[3 * stride + k] = h.xi_x;
    hist[4 * stride + k] = h.xi_y;
    hist[5 * stride + k] = h.xi_z;
    hist[6 * stride + k] = h.phi;
    hist[7 * stride + k] = h.x_last;
    out[AggJKR::OUT_FX * stride + k] = res.fx;
    out[AggJKR::OUT_FY * stride + k] = res.fy;
    out[AggJKR::OUT_FZ * stride + k] = res.fz;
    out[AggJKR::OUT_TIX * stride + k] = res.tix;
    out[AggJKR::OUT_TIY * stride + k] = res.tiy;
    out[AggJKR::OUT_TIZ * stride + k] = res.tiz;
    out[AggJKR::OUT_TJX * stride + k] = res.tjx;
    out[AggJKR::OUT_TJY * stride + k] = res.tjy;
    out[AggJKR::OUT_TJZ * stride + k] = res.tjz;
    out[AggJKR::OUT_DISSIPATED * stride + k] = res.dissipated;
    out[AggJKR::OUT_STIFFENING * stride + k] = res.stiffening;
  }
  springs_by_contact(n, stride, hist, staged);
}

#define AGGJKR_TANGENTIAL_FORCES_ARGS                                                       \
  int n, int stride, const AggJKR::Tangential *__restrict tc, const int *__restrict ci,     \
      const int *__restrict cj, const double *__restrict dx, const double *__restrict dy,   \
      const double *__restrict dz, const double *__restrict rsq, const double *__restrict xr, \
      const double *__restrict lever_share, const double *__restrict v,                     \
      const double *__restrict omega, double dt, bool advance, double *__restrict staged,   \
      double *__restrict hist, double *__restrict out
AGGJKR_SIMD_CLONES static void tangential_forces(AGGJKR_TANGENTIAL_FORCES_ARGS)
{
  tangential_forces_body<false>(n, stride, tc, ci, cj, dx, dy, dz, rsq, xr, lever_share, v,
                                omega, dt, advance, staged, hist, out);
}
AGGJKR_SIMD_CLONES static void tangential_forces_uniform(AGGJKR_TANGENTIAL_FORCES_ARGS)
{
  tangential_forces_body<true>(n, stride, tc, ci, cj, dx, dy, dz, rsq, xr, lever_share, v,
                               omega, dt, advance, staged, hist, out);
}

#endif
