/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   pair_style aggjkr: JKR contacts between spherical grains with contact
   hysteresis (forms at touch, breaks at delta_c) and viscous damping
   C_D a d(delta)/dt; frictionless by default, with 'tangential wada' also
   sliding, rolling and twisting resistance. The contact laws themselves
   are aggjkr_jkr_law.h and aggjkr_tangential_law.h.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(aggjkr,PairAggJKR);
// clang-format on
#else

#ifndef LMP_PAIR_AGGJKR_H
#define LMP_PAIR_AGGJKR_H

#include "pair.h"

#include <functional>
#include <string>
#include <vector>

// the laws' types (aggjkr_jkr_law.h, aggjkr_tangential_law.h,
// aggjkr_material.h), which only the package's .cpp files need in full
namespace AggJKR {
struct Contact;
struct ContactForce;
struct Material;
struct Tangential;
}    // namespace AggJKR

namespace LAMMPS_NS {

struct AggJKRContactBatch;    // aggjkr_contact_batch.h

class PairAggJKR : public Pair {
 public:
  // entries of the global vector (compute pair ID all pair aggjkr)
  enum { CONTACTS, FORMED, BROKEN, DAMPING_ENERGY, BREAK_ENERGY, SLIP_ENERGY, STIFFENING, NSTATS };

  // one grain material (aggjkr_material.h): what pair_coeff I I sets and
  // fix wall/aggjkr reuses
  using Material = AggJKR::Material;
  // contact model in the tangential plane
  enum TangentialModel { TANGENTIAL_NONE = 0, TANGENTIAL_WADA = 1 };

  PairAggJKR(class LAMMPS *);
  ~PairAggJKR() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void setup() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  double memory_usage() override;

  // material of grain type itype (pair_coeff I I); nullptr if not set
  const Material *type_material(int itype) const;
  // 'tangential wada': grain-grain contacts have sliding, rolling, twisting
  bool frictional() const { return tangential == TANGENTIAL_WADA; }
  // an error naming 'who' unless the contact flags of the neighbor list
  // exist, i.e. a force evaluation has run. Collective: a rank that owns
  // no grains (a pile on the lower half of a box split in z) has no flags
  // and is fine, and a rank-local error->all would leave the other ranks
  // waiting in their next collective call for ever
  void check_contact_flags(const std::string &who) const;
  // touch(i, j) for each pair of grains in contact in this rank's half
  // neighbor list: i local, j local or a ghost (with newton off a contact
  // with a ghost is listed by both owners); after check_contact_flags()
  void for_each_contact(const std::function<void(int, int)> &touch) const;
  // the running totals and the kept force velocities
  class FixAggJKRStats *stats_fix() const { return fix_stats; }
  // the run's one pair aggjkr (or aggjkr/omp), nullptr if there is none;
  // several instances under pair_style hybrid stop the run, naming 'who'
  static PairAggJKR *instance(class LAMMPS *, const std::string &who);
  // per atom type the smallest and largest radius of a group's grains on
  // all ranks (rmax 0 where a type has none); collective
  static void radius_extremes(class LAMMPS *, int groupbit, std::vector<double> &rmin,
                              std::vector<double> &rmax);
  // normal force (JKR elastic + damping) of grains i and j in contact, at
  // d = x_i - x_j, over the distance: the force on i is fpair d
  double contact_fpair(int i, int j, double dx, double dy, double dz) const;
  // compute c re-evaluates contacts at the end of the steps it is invoked
  // on (its timeflag list): the pair keeps the velocities its forces used
  // there (called from the compute's init, after the pair's init_style)
  void request_force_velocities(class Compute *c);
  // this step's force velocities are kept (or it is a setup, where
  // atom->v holds them): a re-evaluated contact is what the pair applied
  bool force_velocities_current() const;

 protected:
  Material **pairmat;     // per type pair: (E, nu, gamma, C_D) as given
  double **estar;         // effective modulus per type pair
  double **gamma_ij;      // surface energy per type pair
  double **damping_ij;    // C_D per type pair
  double **gstar;         // effective shear modulus per type pair (sliding)
  double **gtwist;        // twisting spring's shear modulus, 1/G_t = 1/G_i + 1/G_j
  double **nu_ij;         // Poisson's ratio in the sliding limit per type pair
  double **roll_crit_ij;  // critical rolling displacement per type pair
  int **explicit_coeff;   // 1 if pair_coeff I J was given for this pair
  // when both types are monodisperse, the contact constants per type pair
  AggJKR::Contact **fixed_contact;
  AggJKR::Tangential **fixed_tangential;
  int **fixed_flag;
  double *type_rmin, *type_rmax, *type_mmin;
  int uniform_type;    // the one grain type, all of one radius, or 0
  bool check_cores;    // pair_style keyword: too many threads is an error
  int tangential;      // TangentialModel
  int restart_tangential;    // the model a restart file's contacts carry, -1: none read
  int history_values;        // values per contact in fix NEIGH_HISTORY

  // the local grains' velocities of the last force evaluation, kept in
  // fix AGGJKR_STATS at the steps a compute re-evaluates contacts, a run
  // ends or a restart file is written (see keep_force_velocities)
  std::vector<class Compute *> velocity_users;
  bool velocities_every_step;    // a compute calls single() at steps it does not announce
  void keep_force_velocities();
  const double *force_velocity(int i) const;
  bool begin_forces();

  // contacts gathered for one vectorised evaluation (aggjkr_contact_batch.h)
  using ContactBatch = AggJKRContactBatch;
  struct Tally {
    double contacts = 0.0, formed = 0.0, broken = 0.0, power = 0.0, break_energy = 0.0;
    double slip_energy = 0.0, stiffening = 0.0;
    void add(const Tally &o)
    {
      slip_energy += o.slip_energy;
      stiffening += o.stiffening;
      contacts += o.contacts;
      formed += o.formed;
      broken += o.broken;
      power += o.power;
      break_energy += o.break_energy;
    }
  };
  ContactBatch *batch;
  // the force loop over neighbor-list entries [iifrom, iito), shared with
  // the /omp style (one batch, force and torque array and tally per
  // thread; torque is used with friction only)
  void contact_loop(int iifrom, int iito, double **f, double **torque, ContactBatch &,
                    int eflag, Tally &, void *thr);
  template <bool UNIFORM, bool NEWTON, bool FRICTION>
  void contact_loop_t(int iifrom, int iito, double **f, double **torque, ContactBatch &,
                      int eflag, Tally &, void *thr);
  template <bool UNIFORM, bool NEWTON, bool FRICTION>
  void evaluate_batch(ContactBatch &, double **f, double **torque, int eflag, Tally &,
                      void *thr);
  void finish_step(const Tally &);
  // energy and virial of one contact: ev_tally here, per thread in /omp
  virtual void tally_pair(int i, int j, int nlocal, int newton_pair, double evdwl, double fpair,
                          double dx, double dy, double dz, void * /*thr*/)
  {
    ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, dx, dy, dz);
  }
  // the same for a force (fx, fy, fz) on i that is not along dx, dy, dz
  virtual void tally_pair_xyz(int i, int j, int nlocal, int newton_pair, double evdwl,
                              double fx, double fy, double fz, double dx, double dy, double dz,
                              void * /*thr*/)
  {
    ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, dx, dy, dz);
  }

  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  class FixAggJKRStats *fix_stats;
  std::vector<int> radius_varies;    // per type: fix pour/deposit/adapt change radii
  // per type pair (i * (ntypes + 1) + j): init_one() set it up for this
  // style (under pair_style hybrid not every pair is this style's)
  std::vector<char> style_pair;
  bool adapting;                     // a fix adapt exists
  bool inserting;                    // a fix pour or fix deposit exists
  std::string id_history, id_stats;  // IDs of the internal fixes

  void allocate();
  void set_pair(int, int, const Material &);
  void mix_pair(int, int);
  void read_material_file(const std::string &, int, char **, Material *, int *);
  AggJKR::Contact pair_contact(int, int, double, double) const;
  AggJKR::Tangential pair_tangential(int, int, double, double) const;
  // the springs' constants of a contact whose normal constants are c
  inline AggJKR::Tangential contact_tangential(int itype, int jtype, const AggJKR::Contact &c,
                                               double radi, double radj) const;
  AggJKR::Tangential tangential_of(int, int, const AggJKR::Contact &, double, double) const;
  void check_friction_setup();
  void check_timestep();
  // resized: during a run, for grains fix adapt, pour or deposit changed
  void check_contact_range(int, int, const double *rmin, const double *rmax, bool resized);
  void find_uniform_type();
  void check_changed_radii();
  void check_radii_within_cutoff();
  void check_overlaps();
  int find_touch(int, int) const;
  AggJKR::ContactForce normal_force(int i, int j, const AggJKR::Contact &, double r) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
