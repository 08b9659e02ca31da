/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: grain coordination from pair aggjkr's contact state (pairs
   in the attractive band count, unlike a geometric overlap test).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(agg/coordination,ComputeAggCoordination);
// clang-format on
#else

#ifndef LMP_COMPUTE_AGG_COORDINATION_H
#define LMP_COMPUTE_AGG_COORDINATION_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeAggCoordination : public Compute {
 public:
  ComputeAggCoordination(class LAMMPS *, int, char **);
  ~ComputeAggCoordination() override;
  void init() override;
  void compute_vector() override;
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  class PairAggJKR *pair;
  int nmax;
  double **z;          // per atom: contacts, contacts within the aggregate
  bool ghosts_checked; // ghosts' molecule IDs found communicated in this run
  void count();
};

}    // namespace LAMMPS_NS

#endif
#endif
