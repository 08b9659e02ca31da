/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   pair_style aggjkr/omp
------------------------------------------------------------------------- */

#include "pair_aggjkr_omp.h"

#include "aggjkr_contact_batch.h"

#ifdef AGGJKR_HAVE_OPENMP_PACKAGE

#include "atom.h"
#include "comm.h"
#include "fix_aggjkr_stats.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "suffix.h"

#include "omp_compat.h"
#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

PairAggJKROMP::PairAggJKROMP(LAMMPS *lmp) : PairAggJKR(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

PairAggJKROMP::~PairAggJKROMP() = default;

/* ---------------------------------------------------------------------- */

void PairAggJKROMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  check_changed_radii();
  const bool continuing = begin_forces();

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;
  if ((int) thread_batch.size() < nthreads) thread_batch.resize(nthreads);
  thread_tally.assign(nthreads, Tally());
  // not ThrOMP's loop_setup_thr (equal atom counts): the work is per
  // neighbour, and grains inside a pile have more neighbours than those at
  // its surface, so ranges of equal neighbour counts, set at each rebuild
  // (measured gain on the pile deck: doc/performance.md, pile_scaling)
  if (neighbor->ago == 0 || (int) thread_start.size() != nthreads + 1 ||
      thread_start[nthreads] != inum)
    split_by_neighbors(inum, nthreads);

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
  {
#if defined(_OPENMP)
    const int tid = omp_get_thread_num();
#else
    const int tid = 0;
#endif
    const int ifrom = thread_start[tid], ito = thread_start[tid + 1];
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    // the counts in a variable of the thread's own, written to the shared
    // vector once: adjacent Tally entries share a cache line, and updating
    // them per contact made two threads no faster than one
    Tally counts;
    contact_loop(ifrom, ito, thr->get_f(), thr->get_torque(), thread_batch[tid], eflag, counts,
                 thr);
    thread_tally[tid] = counts;
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  if (continuing) fix_stats->release_force_velocities();
  // counts summed in thread order, so that they do not depend on timing
  Tally tally;
  for (const Tally &t : thread_tally) tally.add(t);
  finish_step(tally);
}

/* ----------------------------------------------------------------------
   thread_start[t] .. thread_start[t+1]-1: the list entries of thread t,
   cut where the running sum of neighbour counts passes t/nthreads of all
------------------------------------------------------------------------- */

void PairAggJKROMP::split_by_neighbors(int inum, int nthreads)
{
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  bigint total = 0;
  for (int ii = 0; ii < inum; ii++) total += numneigh[ilist[ii]];
  thread_start.assign(nthreads + 1, inum);
  thread_start[0] = 0;
  bigint sum = 0;
  int t = 1;
  for (int ii = 0; ii < inum && t < nthreads; ii++) {
    sum += numneigh[ilist[ii]];
    while (t < nthreads && sum * nthreads >= total * t) thread_start[t++] = ii + 1;
  }
}

/* ---------------------------------------------------------------------- */

void PairAggJKROMP::tally_pair(int i, int j, int nlocal, int newton_pair, double evdwl,
                               double fpair, double dx, double dy, double dz, void *thr)
{
  ev_tally_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fpair, dx, dy, dz,
               static_cast<ThrData *>(thr));
}

/* ---------------------------------------------------------------------- */

void PairAggJKROMP::tally_pair_xyz(int i, int j, int nlocal, int newton_pair, double evdwl,
                                   double fx, double fy, double fz, double dx, double dy,
                                   double dz, void *thr)
{
  ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, dx, dy, dz,
                   static_cast<ThrData *>(thr));
}

/* ---------------------------------------------------------------------- */

double PairAggJKROMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairAggJKR::memory_usage();
  bytes += (double) thread_batch.size() * sizeof(ContactBatch);
  return bytes;
}

#endif
