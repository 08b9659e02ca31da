/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: centres of mass and velocities of aggregates (chunks of a
   compute chunk/atom, normally 'molecule'), with positions unwrapped by
   image flags so an aggregate spanning a periodic boundary stays whole,
   for the package's aggregate computes. The sums of compute com/chunk and
   vcm/chunk, not those computes, for the check that every grain is in an
   aggregate (com/chunk skips such grains silently), made in the same pass
   and reduction as masses, centres and velocities. Not for speed: a whole
   agg/contact evaluation costs what com/chunk and vcm/chunk alone do
   (doc/performance.md, compute_cost).
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_AGGREGATES_H
#define LMP_AGGJKR_AGGREGATES_H

#include "pointers.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class AggregateCentres : protected Pointers {
 public:
  AggregateCentres(class LAMMPS *, const std::string &chunk_id, const std::string &who);
  void init();
  // recompute for the current step; returns the number of aggregates
  int compute(int groupbit);

  int nchunk;
  std::vector<double> mass;       // per aggregate
  std::vector<double> com, vcm;   // per aggregate, 3 values each (com in the box)
  int *ichunk;                    // per local atom: 1..nchunk, 0 if not in one

 private:
  std::string chunk_id, who;
  class ComputeChunkAtom *cchunk;
};

/* Stops with an error naming 'who' unless every ghost atom holds the
   molecule ID of the atom it images: a fix property/atom holding 'mol'
   without 'ghost yes' leaves them stale. Checked by communicating the IDs
   and comparing, not by looking for some fix with 'ghost yes' (another
   fix may have it while the one holding mol does not). Collective; call
   when the ghosts are current (in a compute, not in init()). */
void check_ghost_molecules(class LAMMPS *lmp, const std::string &who);

}    // namespace LAMMPS_NS

#endif
