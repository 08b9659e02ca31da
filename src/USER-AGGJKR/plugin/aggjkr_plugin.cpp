/* ----------------------------------------------------------------------
   SPDX-License-Identifier: GPL-2.0-only (USER-AGGJKR, as LAMMPS; see LICENSE)
   USER-AGGJKR as a LAMMPS plugin: 'plugin load aggjkrplugin.so' into a
   LAMMPS of the same version built with the PLUGIN package registers every
   style of the package. Linked with -Bsymbolic so the plugin's classes
   never bind to same-named classes already compiled into LAMMPS.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_agg_contact.h"
#include "compute_agg_coordination.h"
#include "compute_agg_section.h"
#include "compute_agg_velocity.h"
#include "fix_aggjkr_stats.h"
#include "fix_wall_aggjkr.h"
#include "pair_aggjkr.h"

using namespace LAMMPS_NS;

namespace {

template <class T> void *create_pair(LAMMPS *lmp)
{
  return (void *) new T(lmp);
}

template <class T> void *create_styled(LAMMPS *lmp, int argc, char **argv)
{
  return (void *) new T(lmp, argc, argv);
}

void add(lammpsplugin_regfunc reg, void *lmp, void *handle, const char *style, const char *name,
         const char *info, lammpsplugin_factory1 *v1, lammpsplugin_factory2 *v2)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "USER-AGGJKR developers";
  if (v1)
    plugin.creator.v1 = v1;
  else
    plugin.creator.v2 = v2;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);
}

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  add(reg, lmp, handle, "pair", "aggjkr", "JKR grains with hysteresis and damping (USER-AGGJKR)",
      (lammpsplugin_factory1 *) &create_pair<PairAggJKR>, nullptr);
  add(reg, lmp, handle, "fix", "AGGJKR_STATS", "running totals of pair aggjkr (internal)", nullptr,
      (lammpsplugin_factory2 *) &create_styled<FixAggJKRStats>);
  add(reg, lmp, handle, "fix", "wall/aggjkr", "squeezing walls with the JKR law (USER-AGGJKR)",
      nullptr, (lammpsplugin_factory2 *) &create_styled<FixWallAggJKR>);
  add(reg, lmp, handle, "compute", "agg/contact", "aggregate-aggregate contacts (USER-AGGJKR)",
      nullptr, (lammpsplugin_factory2 *) &create_styled<ComputeAggContact>);
  add(reg, lmp, handle, "compute", "agg/coordination", "grain coordination (USER-AGGJKR)",
      nullptr, (lammpsplugin_factory2 *) &create_styled<ComputeAggCoordination>);
  add(reg, lmp, handle, "compute", "agg/section", "phi_sect(z) between the walls (USER-AGGJKR)",
      nullptr, (lammpsplugin_factory2 *) &create_styled<ComputeAggSection>);
  add(reg, lmp, handle, "compute", "agg/velocity", "aggregate V_tra and V_rot (USER-AGGJKR)",
      nullptr, (lammpsplugin_factory2 *) &create_styled<ComputeAggVelocity>);
}
