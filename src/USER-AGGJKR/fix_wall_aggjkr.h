/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   fix wall/aggjkr: the two walls normal to z that squeeze a sample, a fixed
   bottom wall and a top wall moving as L_z(t) = L_z,0 exp(-t/tau) or at
   constant speed, with the JKR contact law of pair aggjkr (aggjkr_jkr_law.h,
   R* = r, same-material wall) and per-grain contact hysteresis; with
   'tangential wada' (the default when pair aggjkr has it) also the
   sliding, rolling and twisting springs (aggjkr_tangential_law.h).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/aggjkr,FixWallAggJKR);
// clang-format on
#else

#ifndef LMP_FIX_WALL_AGGJKR_H
#define LMP_FIX_WALL_AGGJKR_H

#include "fix.h"

#include <string>
#include <vector>

// the laws' types (aggjkr_jkr_law.h, aggjkr_tangential_law.h,
// aggjkr_material.h), which only the package's .cpp files need in full
namespace AggJKR {
struct Contact;
struct ContactMaterial;
struct Material;
struct Tangential;
}    // namespace AggJKR

namespace LAMMPS_NS {

class FixWallAggJKR : public Fix {
 public:
  // entries of the global vector (1-based in input scripts)
  enum {
    FORCE_BOTTOM, FORCE_TOP, PRESSURE_BOTTOM, PRESSURE_TOP, GAP, TOP_POSITION, TOP_SPEED,
    FILLING, WORK_BOTTOM, WORK_TOP, WALL_ENERGY, DAMPING_ENERGY, BREAK_ENERGY,
    CONTACTS_BOTTOM, CONTACTS_TOP, SLIP_ENERGY, STIFFENING, SQUEEZE_TIME, NVECTOR
  };
  enum Squeeze { NONE, EXPONENTIAL, VELOCITY };

  FixWallAggJKR(class LAMMPS *, int, char **);
  ~FixWallAggJKR() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  // top-wall position and velocity (dz/dt) at elapsed time t
  double top_position(double t) const;
  double top_velocity(double t) const;
  // for the aggregate computes: the walls now, the squeeze speed v_wall
  // (positive when the gap closes) and tau (0 unless squeeze exp)
  double bottom_now() const { return zlo; }
  double top_now() const { return top_position(elapsed()); }
  double wall_speed_now() const { return -top_velocity(elapsed()); }
  double squeeze_tau() const { return squeeze == EXPONENTIAL ? tau : 0.0; }
  // the fix wall/aggjkr with this ID, or an error naming 'who' needs it
  static FixWallAggJKR *find(class LAMMPS *, const std::string &id, const std::string &who);

 protected:
  double zlo, zhi0;       // bottom wall; top wall at creation
  Squeeze squeeze;
  double tau, speed;      // exp time scale; constant speed (positive: down)
  bool resume, restored;    // must continue from restart state; that state was read
  bool contacts_restored;   // this rank's grains got their wall contacts from the file
  // the 'material E nu gamma C_D [xi_r_crit]' keyword's (one entry), or
  // none: each grain type's own from pair aggjkr
  std::vector<AggJKR::Material> wall_material;
  bool own_material() const { return !wall_material.empty(); }
  // per grain type, set in init(): the constants of its contacts with the
  // walls (wall and grain both of the wall's material, else of the type's),
  // and whether the type has a material at all
  std::vector<AggJKR::ContactMaterial> type_wall;
  std::vector<char> type_has_wall;
  class PairAggJKR *pair;
  int tangential_keyword;    // -1: as pair aggjkr; else PairAggJKR::TangentialModel
  bool frictional;           // this run: walls with the tangential springs

  // time the grains have been integrated since the fix was created: dt
  // per step of a run, kept in restart files; unlike LAMMPS's clock it
  // does not go back to zero with reset_timestep
  double elapsed_time;
  double elapsed() const { return elapsed_time; }

  // per grain: in contact with bottom [0] / top [1] wall; with friction
  // then the springs of the bottom and the top contact
  // (AggJKR::TANGENTIAL_HISTORY values each)
  double **state;
  int state_width;

  // this rank's share of the current step's sums
  enum {
    STEP_FORCE_BOTTOM, STEP_FORCE_TOP, STEP_WALL_ENERGY, STEP_CONTACTS_BOTTOM,
    STEP_CONTACTS_TOP, NSTEP_SUMS
  };
  double step_sum[NSTEP_SUMS];
  // this rank's share of the running totals, in this order in restart files
  enum {
    TOTAL_WORK_BOTTOM, TOTAL_WORK_TOP, TOTAL_DAMPING_ENERGY, TOTAL_BREAK_ENERGY,
    TOTAL_SLIP_ENERGY, TOTAL_STIFFENING, NTOTALS
  };
  double totals[NTOTALS];
  double prev_force[2], prev_position[2];    // at the previous evaluation
  bool reduced;
  double global[NVECTOR];
  bool checked_start;
  // fix adapt resizes grains at any step, fix pour and fix deposit insert
  // them at a reneighboring: their wall contacts are checked then
  bool adapting, inserting;

  // one evaluation's sums over grains: forces on the walls, contact energy,
  // contacts, damping power, energy lost at breaks
  struct WallSums {
    double force[2] = {0.0, 0.0}, energy = 0.0, contacts[2] = {0.0, 0.0};
    double power = 0.0, break_energy = 0.0, slip_energy = 0.0, stiffening = 0.0;
    // a grain of a type without a material that reached a wall (its ID), 0: none
    tagint untyped = 0;
    int untyped_type = 0;
    void add(const WallSums &o)
    {
      if (!untyped) {
        untyped = o.untyped;
        untyped_type = o.untyped_type;
      }
      slip_energy += o.slip_energy;
      stiffening += o.stiffening;
      for (int w = 0; w < 2; w++) {
        force[w] += o.force[w];
        contacts[w] += o.contacts[w];
      }
      energy += o.energy;
      power += o.power;
      break_energy += o.break_energy;
    }
  };
  AggJKR::Contact wall_contact(int itype, double radius) const;
  double wall_force(int i, int wall, double delta, double rate, double vwall, bool advance,
                    WallSums &);
  void wall_springs(int i, int wall, const AggJKR::Contact &, double delta, double vwall,
                    bool advance, WallSums &);
  AggJKR::Tangential wall_tangential(int itype, double radius, const AggJKR::Contact &) const;
  bool advancing;    // this evaluation is a step of a run (not its setup)
  void wall_range(int from, int to, double ztop, double vtop, WallSums &);
  // all local grains; threaded in wall/aggjkr/omp
  virtual WallSums sum_walls(double ztop, double vtop);
  void reduce();
  void apply_walls(bool step_taken);
  void check_grains_inside();
  void check_contact_range(bool resized);
  void check_changed_radii();
  std::string wall_range_problem(int type, double radius) const;
  void check_damping_step();
  void check_contacts_restored();
};

}    // namespace LAMMPS_NS

#endif
#endif
