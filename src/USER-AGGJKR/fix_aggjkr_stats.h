/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR: internal fix that keeps the running totals of pair aggjkr
   (contacts formed and broken, energy dissipated by damping, lost at
   breaks and, with friction, by slip and the springs' stiffening) and
   carries them through write_restart/read_restart; and, per atom, the ID
   each atom had at the last run, to stop a run after IDs were renumbered
   under the contact states (which fix NEIGH_HISTORY keys by partner ID);
   and the velocities of the last force evaluation, with which the next
   run continues the trajectory exactly (see continue_forces).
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

  void post_run() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  // an error if an atom's ID differs from the one it had at the last
  // check (atoms new since then have none); then records the IDs
  void check_ids_unchanged();

  // this rank's share of each total; the global value is the sum over ranks
  double totals[NTOTALS];

  // The velocities (and spins) each local grain had in the force
  // evaluation of step force_step, kept by the pair at the steps that need
  // them (VELOCITIES values per atom)
  enum { VELOCITIES = 6 };
  double **force_velocities;
  bigint force_step;    // -1: none
  void keep_force_velocities();

  // A run's setup evaluates the forces again, from the velocities of the
  // end of the last step, where that step's forces used the ones of half
  // a step before: with damping (and friction) the first step of the run
  // would differ from an uninterrupted one. When the setup is at
  // force_step (after read_restart or after the previous run), the setup's
  // forces take the kept velocities for every grain whose velocity has not
  // changed since (and its own for the others), so the trajectory goes on
  // as if never stopped. continuing(): that applies now; use() swaps
  // atom->v and atom->omega for the kept ones (ghosts included) until
  // release().
  bool continuing() const;
  // the ghosts' rows of force_velocities are this setup's
  bool ghosts_continue() const { return prepared && continuing(); }
  void begin_setup();    // a full setup (Pair::setup) starts: the ghosts are new
  void end_setup();      // the run's steps began
  void use_force_velocities();
  void release_force_velocities();

 private:
  double *id_seen;    // per atom: its ID at the last check, 0 if none
  double **end_velocities;    // per atom: its velocities at the end of force_step
  bool carried;               // force_step's state came with the atoms (restart, post_run)
  bool armed;                 // in a full setup, before the run's first step
  bool prepared;              // the setup's force velocities are set for this setup
  double **saved_v, **saved_omega;
  void prepare_continuation();
};

}    // namespace LAMMPS_NS

#endif
#endif
