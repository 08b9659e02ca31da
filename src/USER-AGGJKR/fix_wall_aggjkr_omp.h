/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   fix wall/aggjkr/omp: fix wall/aggjkr with the grains split over OpenMP
   threads (-sf omp, package omp N). A grain's wall force and contact state
   are its own, so they are exactly those of fix wall/aggjkr; the sums over
   grains (wall forces, energies) are added up per thread and then in thread
   order, so they agree to the round-off of that order. Built only when the
   OPENMP package is present.
------------------------------------------------------------------------- */

#include "aggjkr_omp_available.h"

#ifdef AGGJKR_HAVE_OPENMP_PACKAGE

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/aggjkr/omp,FixWallAggJKROMP);
// clang-format on
#else

#ifndef LMP_FIX_WALL_AGGJKR_OMP_H
#define LMP_FIX_WALL_AGGJKR_OMP_H

#include "fix_wall_aggjkr.h"

namespace LAMMPS_NS {

class FixWallAggJKROMP : public FixWallAggJKR {
 public:
  FixWallAggJKROMP(class LAMMPS *lmp, int narg, char **arg) : FixWallAggJKR(lmp, narg, arg) {}

 protected:
  WallSums sum_walls(double ztop, double vtop) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
#endif
