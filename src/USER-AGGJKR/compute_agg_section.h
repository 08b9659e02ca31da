/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: phi_sect(z), the grains' cross-section area in the plane at
   height z over L_x L_y, on n heights across the gap of fix wall/aggjkr.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(agg/section,ComputeAggSection);
// clang-format on
#else

#ifndef LMP_COMPUTE_AGG_SECTION_H
#define LMP_COMPUTE_AGG_SECTION_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeAggSection : public Compute {
 public:
  ComputeAggSection(class LAMMPS *, int, char **);
  ~ComputeAggSection() override;
  void init() override;
  void compute_array() override;

 private:
  std::string wall_id;
  class FixWallAggJKR *wall;
  int nbins;
  double *local;
};

}    // namespace LAMMPS_NS

#endif
#endif
