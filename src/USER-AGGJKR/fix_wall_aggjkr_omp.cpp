/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   fix wall/aggjkr/omp
------------------------------------------------------------------------- */

#include "fix_wall_aggjkr_omp.h"

#ifdef AGGJKR_HAVE_OPENMP_PACKAGE

#include "atom.h"
#include "comm.h"

#include "omp_compat.h"

#include <vector>
#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

FixWallAggJKR::WallSums FixWallAggJKROMP::sum_walls(double ztop, double vtop)
{
  const int nlocal = atom->nlocal;
  const int nthreads = comm->nthreads;
  std::vector<WallSums> part(nthreads);
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(part, ztop, vtop)
#endif
  {
#if defined(_OPENMP)
    const int tid = omp_get_thread_num();
#else
    const int tid = 0;
#endif
    // contiguous blocks, as ThrOMP's loop_setup_thr splits a range
    const int chunk = (nlocal + nthreads - 1) / nthreads;
    const int from = tid * chunk;
    const int to = (from + chunk < nlocal) ? from + chunk : nlocal;
    // the sums in a variable of the thread's own, stored once: adjacent
    // entries of part share cache lines (as in pair aggjkr/omp)
    WallSums mine;
    if (from < to) wall_range(from, to, ztop, vtop, mine);
    part[tid] = mine;
  }
  WallSums sums;
  for (const WallSums &p : part) sums.add(p);
  return sums;
}

#endif
