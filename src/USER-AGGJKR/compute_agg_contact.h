/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: aggregate-aggregate contacts from centres of mass: pairs at
   d_agg <= 2 r_agg (minimum image), <Z_str>, <delta_agg>, the distribution
   of contact angles to z and the cumulative distribution of delta_agg;
   the contact list as local data.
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
  double r_agg, dmax;
  int nbins;
  struct Pair {
    int i, j;
    double d, delta, theta;
  };
  std::vector<Pair> pairs;
  int nlocal_rows;
  void find_contacts();
};

}    // namespace LAMMPS_NS

#endif
#endif
