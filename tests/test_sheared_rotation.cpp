// SPDX-License-Identifier: GPL-2.0-only
// Rotation in frictionless simple shear, run under mpirun -np 2: with the
// default law (the Jeffrey-Onishi pair resistance) the mean spin settles at the
// vorticity, -gdot/2 for u_x = gdot y, and the steady stress is symmetric; the
// paper's typeset law (resistance seed) lets the spin run away.
// Frictionless packings (mu = 0) of 400 spheres at phi 0.50 and 0.55, St = 0.2,
// sheared from the affine flow; averages over strain 1 to 2 in 10 blocks.

#include "lammps_session.h"

#define LAMMPS_LIB_MPI 1
#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

const std::string packing = std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing";
const double gdot = 0.2, dt = 1e-4;    // St = 0.2
const int steps_per_strain = 50000;    // 1/(gdot dt)

struct BlockMean {
  double mean, error;    // mean of the block means and its standard error
};

BlockMean block_mean(const std::vector<double> &blocks)
{
  const double n = blocks.size();
  double mean = 0.0, var = 0.0;
  for (double b : blocks) mean += b / n;
  for (double b : blocks) var += (b - mean) * (b - mean) / (n - 1);
  return {mean, std::sqrt(var / n)};
}

struct Spin {
  BlockMean omega_over_gdot, sigma_xy, antisymmetric_xy;
};

// strain_first to reach the steady state, then 10 blocks of block_strain
Spin sheared_spin(double phi, const std::string &law, double strain_first, double block_strain)
{
  LammpsSession lmp;
  char vars[128];
  std::snprintf(vars, sizeof(vars), "variable N equal 400\nvariable phi equal %.3f\nvariable seed equal 4242", phi);
  lmp.run(vars);
  lmp.run("include " + packing);
  lmp.run("pair_style lubricate/clm 1.0 " + law + "\npair_coeff * * 1.0e4 2857.0 0.0 0.0\n"
          "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
          "velocity all ramp vx 0.0 $(" + std::to_string(gdot) + "*ly) y 0.0 $(ly) sum no\n"
          "fix integrate all nve/sphere\n"
          "fix shear all deform 1 xy erate " + std::to_string(gdot) + " remap v flip yes\n"
          "fix flipv all flipv/clm\n"
          "timestep " + std::to_string(dt) + "\nthermo 0\n"
          "compute om all property/atom omegaz\ncompute omz all reduce ave c_om\n"
          "compute s all stress/clm\n"
          "variable omz equal c_omz/" + std::to_string(gdot) + "\n"
          "variable sxy equal c_s[2]\nvariable asym equal c_s[1][7]\n");
  lmp.run("run " + std::to_string(static_cast<int>(strain_first * steps_per_strain)) + " post no");
  const int block = static_cast<int>(block_strain * steps_per_strain), nevery = 100;
  lmp.run("fix avg all ave/time " + std::to_string(nevery) + " " + std::to_string(block / nevery) +
          " " + std::to_string(block) + " v_omz v_sxy v_asym");
  std::vector<double> om, sxy, asym;
  for (int b = 0; b < 10; b++) {
    lmp.run("run " + std::to_string(block) + " post no");
    for (int k = 0; k < 3; k++) {
      // a global vector element of a fix comes back in a buffer the caller frees
      auto *value = static_cast<double *>(
          lammps_extract_fix(lmp.handle(), "avg", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, k, 0));
      (k == 0 ? om : k == 1 ? sxy : asym).push_back(*value);
      lammps_free(value);
    }
  }
  return {block_mean(om), block_mean(sxy), block_mean(asym)};
}

void report(const char *what, double phi, const Spin &s)
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0)
    std::printf("%s phi %.2f: <omega_z>/gdot = %.4f +- %.4f, sigma_xy = %.4g +- %.2g, "
                "xy - yx = %.3g +- %.2g\n",
                what, phi, s.omega_over_gdot.mean, s.omega_over_gdot.error, s.sigma_xy.mean,
                s.sigma_xy.error, s.antisymmetric_xy.mean, s.antisymmetric_xy.error);
}

}    // namespace

TEST(ShearedRotation, SpinSettlesAtTheVorticityAndStressIsSymmetric)
{
  for (double phi : {0.50, 0.55}) {
    const Spin s = sheared_spin(phi, "", 1.0, 0.1);
    report("resistance jo", phi, s);
    EXPECT_NEAR(s.omega_over_gdot.mean, -0.5, 0.15 * 0.5) << "phi " << phi;
    ASSERT_GT(s.sigma_xy.mean, 0.0);
    // torque balance: the antisymmetric part vanishes within its error
    EXPECT_LT(std::fabs(s.antisymmetric_xy.mean),
              3.0 * s.antisymmetric_xy.error + 1e-3 * s.sigma_xy.mean)
        << "phi " << phi;
  }
}

TEST(ShearedRotation, TypesetLawSpinRunsAway)
{
  // strain 0.2 is enough: the spin grows without bound (-160 gdot measured there)
  const Spin s = sheared_spin(0.50, "resistance seed", 0.1, 0.01);
  report("resistance seed", 0.50, s);
  EXPECT_LT(s.omega_over_gdot.mean, -5.0);
}
