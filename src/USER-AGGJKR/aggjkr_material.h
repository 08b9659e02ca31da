/* -*- c++ -*- ----------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR package for LAMMPS

   Grain materials: what one material is (E, nu, gamma, C_D, xi_r_crit),
   the paper's ice, which values are usable, how one line of a material
   file reads, and how two materials make the constants of one contact.
   LAMMPS-free and stateless, like the laws: pair aggjkr, fix wall/aggjkr
   and aggjkr-build share it, so that they accept the same materials.
------------------------------------------------------------------------- */

#ifndef LMP_AGGJKR_MATERIAL_H
#define LMP_AGGJKR_MATERIAL_H

#include "aggjkr_jkr_law.h"
#include "aggjkr_tangential_law.h"

#include <cmath>
#include <sstream>
#include <string>

namespace AggJKR {

// one grain (or wall) material; roll_crit, the critical rolling
// displacement, is 0 where not given (only 'tangential wada' needs it)
struct Material {
  double E, nu, gamma, damping, roll_crit;
};
// doubles per Material, in this order, in restart files and broadcasts
constexpr int MATERIAL_VALUES = 5;

// The paper's ice (Arakawa, Furuichi & Nishiura, section 2.1, with Arakawa
// et al. 2023): E = 7 GPa, nu = 0.25, gamma = 0.1 J/m^2, C_D = 0.7168
// kg/m/s; xi_r_crit = 8 A (Wada et al. 2007). potentials/ice.aggjkr and the
// Python package's jkr.ICE carry the same numbers; tests/python/test_tools.py
// checks all three against each other.
constexpr Material ICE{7.0e9, 0.25, 0.1, 0.7168, 8.0e-10};

// Why m cannot be used, as a phrase for an error message; empty if it can.
// gamma = 0 is refused: the JKR law is scaled by the adhesion (a0, F_c),
// and without it there is no pull-off force and no equilibrium contact.
inline std::string material_problem(const Material &m)
{
  std::ostringstream why;
  if (!(m.E > 0.0 && std::isfinite(m.E)))
    why << "Young's modulus E = " << m.E << " must be a finite number > 0";
  else if (!(m.nu > -1.0 && m.nu <= 0.5))    // 0.5: incompressible, E* and G* finite
    why << "Poisson ratio nu = " << m.nu << " must lie in (-1, 0.5]";
  else if (!(m.gamma > 0.0 && std::isfinite(m.gamma)))
    why << "surface energy gamma = " << m.gamma
        << " must be a finite number > 0: the JKR law is scaled by the adhesion, and gamma = 0 has no pull-off "
           "force or equilibrium contact (for contacts without adhesion use pair_style granular "
           "with hertz)";
  else if (!(m.damping >= 0.0 && std::isfinite(m.damping)))
    why << "damping coefficient C_D = " << m.damping << " must be a finite number >= 0";
  else if (!(m.roll_crit >= 0.0 && std::isfinite(m.roll_crit)))
    why << "critical rolling displacement xi_r_crit = " << m.roll_crit
        << " must be >= 0 (0: none given; tangential wada needs > 0, Wada et al. 2007 use "
           "8e-10 m for ice)";
  return why.str();
}

// Why a material's (or a mixed pair's) critical rolling displacement cannot
// serve Wada's friction (tangential wada, the granular rolling model wada),
// as a phrase; empty if it can. A valid material may carry xi_r_crit = 0
// (none given: frictionless runs need none), so this is asked only where
// friction is on; each caller adds where the value goes in its own syntax.
inline std::string friction_problem(double roll_crit)
{
  if (roll_crit > 0.0) return std::string();
  std::ostringstream why;
  why << "xi_r_crit = " << roll_crit
      << " must be > 0 for Wada's friction (the critical rolling displacement; Wada et al. "
         "2007 use 8e-10 m for ice)";
  return why.str();
}

// Why a contact of reduced radius Rstar, compressed by at most max_overlap
// (the sum of the radii for two grains, the radius at a flat wall), is
// outside what the law describes, as a phrase; empty if it is not. Each
// limit keeps a run from hanging or printing NaN on values that pass
// material_problem() but not with grains of this size:
// - a0 <= R*: JKR's contact radius is small against the body (ice grains
//   of 0.1 um have a0/R* = 0.25); beyond it the break distance and the
//   cutoff grow past the grains (E = 0.25 Pa puts it at 1e-4 m);
// - every overlap within MAX_REDUCED_COMPRESSION delta0, where the closed
//   form is exact (E = 1e300 or gamma = 1e-300 give delta0 ~ 1e-200 m);
// - xi_r_crit <= R*, a rolling displacement below the grain's size, for
//   contacts that roll (roll_crit > 0).
inline std::string contact_problem(const Contact &c, double Rstar, double max_overlap,
                                   double roll_crit)
{
  const bool small_contact = c.a0 <= Rstar;
  const bool in_range =
      max_overlap <= MAX_REDUCED_COMPRESSION * c.delta0 && c.Fc > 0.0 && std::isfinite(c.Fc);
  const bool rolls_within = !(roll_crit > 0.0) || roll_crit <= Rstar;
  if (small_contact && in_range && rolls_within) return "";    // the common case, cheap
  std::ostringstream why;
  why.precision(4);
  if (!small_contact)
    why << "contact radius a0 = " << c.a0 << " > reduced radius R* = " << Rstar
        << " (JKR needs a << R): E is too small or gamma too large";
  else if (!in_range)
    why << "delta0 = " << c.delta0 << " is out of the contact law's range (an overlap of "
        << max_overlap << " would be more than " << MAX_REDUCED_COMPRESSION
        << " delta0, where its closed form ends): E is too large or gamma too small";
  else
    why << "xi_r_crit = " << roll_crit << " > reduced radius R* = " << Rstar
        << " (the critical rolling displacement of ice: 8e-10 m)";
  return why.str();
}

// One line of a material file, 'name E nu gamma C_D [xi_r_crit]' (comments
// already stripped): the name and the material, or the problem with the line.
inline std::string parse_material_line(const std::string &line, std::string &name,
                                       Material &m)
{
  std::istringstream in(line);
  double v[MATERIAL_VALUES] = {0.0, 0.0, 0.0, 0.0, 0.0};
  if (!(in >> name)) return "an empty line";
  int n = 0;
  std::string word;
  while (in >> word) {
    if (n == MATERIAL_VALUES)
      return "material '" + name + "' has more than 6 columns (name E nu gamma C_D xi_r_crit): '" +
          line + "'";
    std::size_t used = 0;
    try {
      v[n] = std::stod(word, &used);
    } catch (...) {
      used = 0;
    }
    if (used != word.size())
      return "material '" + name + "': '" + word + "' is not a number";
    n++;
  }
  if (n < MATERIAL_VALUES - 1)
    return "material '" + name + "' needs E nu gamma C_D (and optionally xi_r_crit)";
  m = Material{v[0], v[1], v[2], v[3], v[4]};
  return "";
}

// The constants of a contact between a body of material a and one of b:
// 1/E* and 1/G* summed (a flat wall of material b is the second body),
// 1/G_t = 1/G_a + 1/G_b for the twisting spring, geometric means for
// gamma, C_D and xi_r_crit, the mean nu in the sliding limit. For a = b
// each is a's own value exactly (sqrt(x x) = x in IEEE arithmetic).
struct ContactMaterial {
  double estar, gamma, damping, gstar, gtwist, nu, roll_crit;
};

inline ContactMaterial mix(const Material &a, const Material &b)
{
  return ContactMaterial{reduced_modulus(a.E, a.nu, b.E, b.nu),
                         std::sqrt(a.gamma * b.gamma),
                         std::sqrt(a.damping * b.damping),
                         reduced_shear_modulus(a.E, a.nu, b.E, b.nu),
                         twisting_shear_modulus(a.E, a.nu, b.E, b.nu),
                         0.5 * (a.nu + b.nu),
                         std::sqrt(a.roll_crit * b.roll_crit)};
}

}    // namespace AggJKR

#endif
