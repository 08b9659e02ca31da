/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: aggregate-aggregate contacts from centres of mass: pairs at
   d_agg <= 2 r_agg (minimum image), <Z_str>, <delta_agg>, the distribution
   of contact angles to z and the cumulative distribution of delta_agg;
   the contact list as local data; with 'forces yes' also the net force the
   grain contacts across each aggregate pair transmit, and the contact
   stress sum (Love-Weber) over aggregate pairs.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(agg/contact,ComputeAggContact);
// clang-format on
#else

#ifndef LMP_COMPUTE_AGG_CONTACT_H
#define LMP_COMPUTE_AGG_CONTACT_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeAggContact : public Compute {
 public:
  ComputeAggContact(class LAMMPS *, int, char **);
  ~ComputeAggContact() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  class AggregateCentres *centres;
  class PairAggJKR *pair;
  double r_agg, dmax;
  int nbins;
  bool forces;    // 'forces yes': sum the grain contacts between aggregates
  bool ghosts_checked;    // ghosts' molecule IDs found communicated in this run
  bool friction_warned;   // the warning that friction is left out, given once
  bool stale_warned;      // the warning of an unannounced step, given once
  struct Pair {
    int i, j;                // aggregates (chunk IDs), i < j
    double d, delta, theta;
    double f[3];             // force on aggregate i from j (with 'forces yes')
    double fn;               // its component along the centre line, + apart
  };
  std::vector<Pair> pairs;
  double stress_sum;     // sum over aggregate pairs of F_z l_z (N m)
  double outside_pairs;  // touching aggregate pairs with centres beyond 2 r_agg
  int nlocal_rows;
  void find_contacts();
  void sum_forces();
};

}    // namespace LAMMPS_NS

#endif
#endif
