/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: internal fix that keeps the running totals of pair aggjkr
   (contacts formed and broken, energy dissipated by damping, lost at
   breaks and, with friction, by slip and the springs' stiffening) and
   carries them through write_restart/read_restart; and, per atom, the ID
   each atom had at the last run, to stop a run after IDs were renumbered
   under the contact states (which fix NEIGH_HISTORY keys by partner ID).
   Created and deleted by the pair style; not meant for input scripts.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(AGGJKR_STATS,FixAggJKRStats);
// clang-format on
#else

#ifndef LMP_FIX_AGGJKR_STATS_H
#define LMP_FIX_AGGJKR_STATS_H

#include "fix.h"

namespace LAMMPS_NS {

class FixAggJKRStats : public Fix {
 public:
  enum { FORMED, BROKEN, DAMPING_ENERGY, BREAK_ENERGY, SLIP_ENERGY, STIFFENING, NTOTALS };

  FixAggJKRStats(class LAMMPS *, int, char **);
  ~FixAggJKRStats() override;
  int setmask() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  // an error if an atom's ID differs from the one it had at the last
  // check (atoms new since then have none); then records the IDs
  void check_ids_unchanged();

  // this rank's share of each total; the global value is the sum over ranks
  double totals[NTOTALS];

 private:
  double *id_seen;    // per atom: its ID at the last check, 0 if none
};

}    // namespace LAMMPS_NS

#endif
#endif
