/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   The package's JKR law as sub-models of LAMMPS's granular framework
   (pair_style granular, fix wall/gran, fix wall/gran/region; LAMMPS
   2Aug2023 or newer, which has GRANULAR/gran_sub_mod.h):
     normal  aggjkr E nu gamma   the explicit a(delta) of aggjkr_jkr_law.h,
                                 contact from touch (delta >= 0) down to
                                 delta_c = -(9/16)^(1/3) delta0 (hysteresis)
     damping aggjkr C_D          F_D = C_D a d(delta)/dt
     tangential wada             the sliding, rolling and twisting springs
     rolling wada xi_r_crit      of pair aggjkr's 'tangential wada'
     twisting wada               (aggjkr_tangential_law.h), given together
   Thin classes: every formula is a call into aggjkr_jkr_law.h,
   aggjkr_tangential_law.h and aggjkr_material.h, the same functions pair
   aggjkr and fix wall/aggjkr use.
   Not built into the plugin (a plugin cannot register granular sub-models)
   nor against LAMMPS 29Sep2021 (no framework; USER-AGGJKR.cmake drops the
   .cpp there, and the .cpp guards itself for the make build).
------------------------------------------------------------------------- */

#ifdef GRAN_SUB_MOD_CLASS
// clang-format off
GranSubModStyle(aggjkr,GranSubModNormalAggJKR,NORMAL);
GranSubModStyle(aggjkr,GranSubModDampingAggJKR,DAMPING);
GranSubModStyle(wada,GranSubModTangentialWada,TANGENTIAL);
GranSubModStyle(wada,GranSubModRollingWada,ROLLING);
GranSubModStyle(wada,GranSubModTwistingWada,TWISTING);
// clang-format on
#else

#ifndef LMP_GRAN_SUB_MOD_AGGJKR_H
#define LMP_GRAN_SUB_MOD_AGGJKR_H

#include "aggjkr_jkr_law.h"
#include "aggjkr_tangential_law.h"
#include "gran_sub_mod_damping.h"
#include "gran_sub_mod_normal.h"

#include <string>
#include "gran_sub_mod_rolling.h"
#include "gran_sub_mod_tangential.h"
#include "gran_sub_mod_twisting.h"

namespace LAMMPS_NS {
namespace Granular_NS {

  class GranSubModNormalAggJKR : public GranSubModNormal {
   public:
    GranSubModNormalAggJKR(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
    void init() override;
    bool touch() override;
    double pulloff_distance(double, double) override;
    double calculate_contact_radius() override;
    double calculate_forces() override;
    void set_fncrit() override;

    // for damping aggjkr: the constants of the contact last evaluated and
    // sqrt(a/a0) there (valid after calculate_contact_radius())
    const AggJKR::Contact &contact() const { return c; }
    double root() const { return y; }
    // for tangential wada: the shear moduli G* (sliding) and G_t
    // (twisting) of the contact, and the nu of its sliding limit
    double shear_modulus() const { return gstar; }
    double twisting_modulus() const { return gtwist; }
    double contact_poisson() const { return nu_contact; }

   protected:
    double estar, gamma;    // effective modulus, surface energy of the contact
    double gstar, gtwist, nu_contact;    // as pair aggjkr mixes them (aggjkr_material.h)
    int mixed;              // estar came from mix_coeffs() (two materials)
    // the contact constants for the effective radius c_reff (cached: a
    // monodisperse pile has one), sqrt(a/a0) at delta y_delta
    AggJKR::Contact c;
    double c_reff, y, y_delta, felastic;
    void set_contact(double reff);
    // xi_r_crit of rolling wada, 0 without it (found once: the framework
    // does not change its sub-models after construction)
    double roll_crit;
    bool roll_crit_known;
    double rolling_critical_displacement();
    std::string range_problem(const AggJKR::Contact &, double reff, double radi, double radj);
  };

  /* ---------------------------------------------------------------------- */

  class GranSubModDampingAggJKR : public GranSubModDamping {
   public:
    GranSubModDampingAggJKR(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void init() override;
    double calculate_forces() override;

   protected:
    GranSubModNormalAggJKR *normal;
  };

  /* ----------------------------------------------------------------------
     the three springs are one law with one history and one orientation
     (aggjkr_tangential_law.h): tangential wada evaluates all three and
     keeps their history; rolling wada and twisting wada hand the
     framework the rolling force and twisting torque it computed
  ------------------------------------------------------------------------- */

  class GranSubModRollingWada;

  class GranSubModTangentialWada : public GranSubModTangential {
   public:
    GranSubModTangentialWada(class GranularModel *, class LAMMPS *);
    void init() override;
    void calculate_forces() override;

    // the springs' result of the contact last evaluated (for rolling and
    // twisting wada, which the framework calls after this)
    const AggJKR::TangentialResult &result() const { return out; }
    // how much farther from i's centre the framework applies the sliding
    // force than pair aggjkr does (0 for like radii; see the .cpp)
    double lever_gap() const { return gap; }

   protected:
    GranSubModNormalAggJKR *normal;
    GranSubModRollingWada *rolling;
    AggJKR::TangentialResult out;
    double gap;
  };

  /* ---------------------------------------------------------------------- */

  class GranSubModRollingWada : public GranSubModRolling {
   public:
    GranSubModRollingWada(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void init() override;
    void calculate_forces() override;

    double critical_displacement() const { return roll_crit; }

   protected:
    double roll_crit;    // xi_r_crit
    GranSubModTangentialWada *tangential;
  };

  /* ---------------------------------------------------------------------- */

  class GranSubModTwistingWada : public GranSubModTwisting {
   public:
    GranSubModTwistingWada(class GranularModel *, class LAMMPS *);
    void init() override;
    void calculate_forces() override;

   protected:
    GranSubModTangentialWada *tangential;
  };

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif
#endif
