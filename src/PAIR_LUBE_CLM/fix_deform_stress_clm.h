/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   fix deform/stress/clm: simple shear at imposed shear stress. The xy
   tilt rate follows a controller on sigma_xy of pair lubricate/clm
   (compute stress/clm, optionally with the kinetic part), at constant
   volume, with Lees-Edwards remap v. A child of fix deform, so LAMMPS
   (Domain, AtomVec, compute temp/deform) treats it as the box deformer;
   it reuses fix deform's box flips.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_DEFORM_STRESS_CLM_H
#define LMP_FIX_DEFORM_STRESS_CLM_H

#include "fix_deform.h"
#include "stress_controller.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixDeformStressCLM : public FixDeform {
 public:
  FixDeformStressCLM(class LAMMPS *, int, char **);
  ~FixDeformStressCLM() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_integrate() override;
  void end_of_step() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double compute_vector(int) override;

 private:
  FixDeformStressCLM(class LAMMPS *, int, char **, std::vector<char *> deform_args);
  // a larger shear in one step is a runaway controller, never a flow (an error)
  static constexpr double MAX_STEP_STRAIN = 0.01;
  void check_step_strain();
  LubeCLM::StressController controller;
  bool kinetic;           // include the kinetic stress (peculiar velocities)
  double sigma_now;       // stress measured in the last step
  double strain;          // accumulated shear strain since the fix was defined
  std::string id_stress, id_temp, id_flipv;
  class Compute *stress;
};

}    // namespace LAMMPS_NS

#endif
