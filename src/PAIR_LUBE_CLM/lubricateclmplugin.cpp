/* ----------------------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   Registers the package's styles with LAMMPS (`plugin load`, or
   automatically from a folder in LAMMPS_PLUGIN_PATH).
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "utils.h"
#include "version.h"

#include "compute_contacts_clm.h"
#include "compute_stress_clm.h"
#include "compute_vcorr_clm.h"
#include "fix_deform_stress_clm.h"
#include "fix_flipv_clm.h"
#include "fix_nonaffine_clm.h"
#include "fix_nve_sphere_clm.h"
#include "pair_lubricate_clm.h"
#ifdef LUBECLM_OMP_STYLE
#include "pair_lubricate_clm_omp.h"
#endif

using namespace LAMMPS_NS;

template <class T> static Pair *pair_creator(LAMMPS *lmp)
{
  return new T(lmp);
}

template <class T, class Base> static Base *style_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  // the project's version (VERSION file) and the LAMMPS it was compiled against
  utils::logmesg(static_cast<LAMMPS *>(lmp), "lubricate/clm {} (compiled for LAMMPS {})\n",
                 LUBECLM_VERSION, LAMMPS_VERSION);
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "lubricate/clm developers";
  plugin.handle = handle;

  auto add = [&](const char *style, const char *name, const char *info) {
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    (*register_plugin)(&plugin, lmp);
  };

  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_creator<PairLubricateCLM>;
  add("pair", "lubricate/clm",
      "Lubrication + Critical Load Model contacts for dense suspensions (Ness & Sun)");
#ifdef LUBECLM_OMP_STYLE    // LAMMPS built with the OPENMP package
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_creator<PairLubricateCLMOMP>;
  add("pair", "lubricate/clm/omp", "lubricate/clm on OpenMP threads (package omp)");
#endif

  plugin.creator.v2 = (lammpsplugin_factory2 *) &style_creator<ComputeStressCLM, Compute>;
  add("compute", "stress/clm",
      "Stress of lubricate/clm split into fluid, contact normal and tangential parts");
  add("compute", "stress/clm/atom",
      "Per-atom stress of lubricate/clm split into fluid, contact normal and tangential");
  plugin.creator.v2 = (lammpsplugin_factory2 *) &style_creator<ComputeContactsCLM, Compute>;
  add("compute", "contacts/clm",
      "Contact numbers and fabric of lubricate/clm split by friction state");
  plugin.creator.v2 = (lammpsplugin_factory2 *) &style_creator<ComputeVcorrCLM, Compute>;
  add("compute", "vcorr/clm", "Radial correlation c(r) of window-averaged non-affine velocities");
  plugin.creator.v2 = (lammpsplugin_factory2 *) &style_creator<FixNonaffineCLM, Fix>;
  add("fix", "nonaffine/clm", "Non-affine displacements and window-averaged velocity fluctuations");
  plugin.creator.v2 = (lammpsplugin_factory2 *) &style_creator<FixFlipVCLM, Fix>;
  add("fix", "flipv/clm", "Remap-v velocity shift for atoms re-imaged by box flips of fix deform");
  plugin.creator.v2 = (lammpsplugin_factory2 *) &style_creator<FixNVESphereCLM, Fix>;
  add("fix", "nve/sphere/clm",
      "Velocity Verlet for spheres with the lubrication squeeze resistance taken implicitly");
  plugin.creator.v2 = (lammpsplugin_factory2 *) &style_creator<FixDeformStressCLM, Fix>;
  add("fix", "deform/stress/clm",
      "Simple shear at imposed shear stress (xy tilt rate from a controller on sigma_xy)");
}
