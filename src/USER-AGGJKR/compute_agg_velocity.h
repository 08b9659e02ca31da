/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: translational and rotational velocities of aggregates
   relative to the affine squeeze of fix wall/aggjkr (doc/model.rst section 5):
   V_tra = |v_agg - v_ref|, v_ref = (0, 0, -(z_agg - z_lo) v_wall / L_z),
   V_rot = r_agg sqrt(K_rot / (I/2)), K_rot = sum m |v_i - v_agg|^2 / 2,
   I = (2/5) M r_agg^2; RMS over aggregates; V_ch = 2 pi r_agg / tau.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(agg/velocity,ComputeAggVelocity);
// clang-format on
#else

#ifndef LMP_COMPUTE_AGG_VELOCITY_H
#define LMP_COMPUTE_AGG_VELOCITY_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeAggVelocity : public Compute {
 public:
  ComputeAggVelocity(class LAMMPS *, int, char **);
  ~ComputeAggVelocity() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;

 private:
  class AggregateCentres *centres;
  std::string wall_id;
  class FixWallAggJKR *wall;
  double r_agg;
  int maxrows;
  void evaluate();
};

}    // namespace LAMMPS_NS

#endif
#endif
