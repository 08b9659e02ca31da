/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   pair_style aggjkr/omp: pair aggjkr with OpenMP threads (the OPENMP
   package's ThrOMP: -sf omp, package omp N). Each thread takes a range of
   the neighbor list with its own force array, contact batch and counts;
   the contact state of a pair lives in the list entry of its owner atom,
   which one thread alone visits, so contacts form and break exactly as in
   pair aggjkr. Built only when the OPENMP package is present.
------------------------------------------------------------------------- */

#include "aggjkr_omp_available.h"

#ifdef AGGJKR_HAVE_OPENMP_PACKAGE

#ifdef PAIR_CLASS
// clang-format off
PairStyle(aggjkr/omp,PairAggJKROMP);
// clang-format on
#else

#ifndef LMP_PAIR_AGGJKR_OMP_H
#define LMP_PAIR_AGGJKR_OMP_H

#include "pair_aggjkr.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

class PairAggJKROMP : public PairAggJKR, public ThrOMP {
 public:
  PairAggJKROMP(class LAMMPS *);
  ~PairAggJKROMP() override;    // in the .cpp, where ContactBatch is complete
  void compute(int, int) override;
  double memory_usage() override;

 protected:
  std::vector<ContactBatch> thread_batch;
  std::vector<Tally> thread_tally;
  std::vector<int> thread_start;    // list entries of thread t: [start[t], start[t+1])
  void split_by_neighbors(int inum, int nthreads);
  void tally_pair(int i, int j, int nlocal, int newton_pair, double evdwl, double fpair,
                  double dx, double dy, double dz, void *thr) override;
  void tally_pair_xyz(int i, int j, int nlocal, int newton_pair, double evdwl, double fx,
                      double fy, double fz, double dx, double dy, double dz, void *thr) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
#endif
