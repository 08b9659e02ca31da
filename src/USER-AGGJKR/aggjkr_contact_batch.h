/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   The contacts pair aggjkr gathers for one vectorised evaluation: the
   force loop's private layout, included by the pair's .cpp files only
   (pair_aggjkr.h declares it, as the LAMMPS style rule asks; it is
   PairAggJKR::ContactBatch there).
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_CONTACT_BATCH_H
#define LMP_AGGJKR_CONTACT_BATCH_H

#include "aggjkr_tangential_law.h"

namespace LAMMPS_NS {

// one per thread in the /omp style, side by side in a vector: the pads
// keep one thread's writes (n, the results) off the cache lines of the
// next thread's batch
struct AggJKRContactBatch {
  static constexpr int SIZE = 64;
  char pad_front[64];
  int n;
  int i[SIZE], j[SIZE];
  double dx[SIZE], dy[SIZE], dz[SIZE], rsq[SIZE], radsum[SIZE], vdot[SIZE], share[SIZE];
  double delta0_inv[SIZE], Fc[SIZE], damp_a0[SIZE], energy_scale[SIZE];
  double xr[SIZE], fpair[SIZE], power[SIZE];    // results of the vectorised pass
  // friction only: where each contact's springs live, and for the
  // vectorised pass their values, the share of r that is i's lever, the
  // constants (without UNIFORM) and the results (TangentialOut slots per
  // contact)
  double *history[SIZE];
  double staged[AggJKR::TANGENTIAL_HISTORY * SIZE];    // as in fix NEIGH_HISTORY
  double hist[AggJKR::TANGENTIAL_HISTORY * SIZE];      // value by value
  double lever_share[SIZE];
  AggJKR::Tangential tangential[SIZE];
  double tangential_out[AggJKR::TANGENTIAL_OUT * SIZE];
  char pad_back[64];
};

}    // namespace LAMMPS_NS

#endif
