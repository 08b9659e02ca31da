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
   Thin classes: every formula is a call into aggjkr_jkr_law.h and
   aggjkr_material.h, the same functions pair aggjkr and fix wall/aggjkr use.
   Not built into the plugin (a plugin cannot register granular sub-models)
   nor against LAMMPS 29Sep2021 (no framework; USER-AGGJKR.cmake drops the
   .cpp there, and the .cpp guards itself for the make build).
------------------------------------------------------------------------- */

#ifdef GRAN_SUB_MOD_CLASS
// clang-format off
GranSubModStyle(aggjkr,GranSubModNormalAggJKR,NORMAL);
GranSubModStyle(aggjkr,GranSubModDampingAggJKR,DAMPING);
// clang-format on
#else

#ifndef LMP_GRAN_SUB_MOD_AGGJKR_H
#define LMP_GRAN_SUB_MOD_AGGJKR_H

#include "aggjkr_jkr_law.h"
#include "gran_sub_mod_damping.h"
#include "gran_sub_mod_normal.h"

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

   protected:
    double estar, gamma;    // effective modulus, surface energy of the contact
    int mixed;              // estar came from mix_coeffs() (two materials)
    // the contact constants for the effective radius c_reff (cached: a
    // monodisperse pile has one), sqrt(a/a0) at delta y_delta
    AggJKR::Contact c;
    double c_reff, y, y_delta, felastic;
    void set_contact(double reff);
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

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif
#endif
