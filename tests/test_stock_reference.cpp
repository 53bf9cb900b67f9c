// SPDX-License-Identifier: GPL-2.0-only
// Against code nobody here wrote: stock LAMMPS styles in the same binary.
//  (a) eta_f = 0, F_CL = 0: a sheared dense random packing follows the
//      trajectory of pair gran/hooke/history (same kn, kt, mu, no damping).
//  (b) resistance poly: two spheres match pair lubricate/poly (flaglog 1,
//      flagfld 0) force for force.

#include "lammps_session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

const std::string packing = std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing";

struct Trajectory {
  std::vector<double> x, v, omega;
};

Trajectory sheared_packing(const std::string &pair_commands, int nsteps)
{
  LammpsSession lmp;
  lmp.run("variable N equal 400\nvariable phi equal 0.60\nvariable seed equal 2024\n"
          "include " + packing);
  lmp.run(pair_commands);
  lmp.run("neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
          "velocity all create 0.05 4928459 loop geom\n"
          "velocity all ramp vx 0.0 $(0.5*ly) y 0.0 $(ly) sum yes\n"
          "fix integrate all nve/sphere\n"
          "fix shear all deform 1 xy erate 0.5 remap v\n"
          "timestep 5e-4\nthermo 0\n"
          "run " + std::to_string(nsteps) + " post no");
  return {lmp.gather("x", 3), lmp.gather("v", 3), lmp.gather("omega", 3)};
}

}    // namespace

TEST(StockReference, ContactsOnlyFollowGranHookeHistoryTrajectory)
{
  const std::string ours_pair = "pair_style lubricate/clm 0.0\npair_coeff * * 1.0e4 2857.0 0.5 0.0";
  const std::string stock_pair = "pair_style gran/hooke/history 1.0e4 2857.0 0.0 0.0 0.5 0\npair_coeff * *";
  // Over 50 steps the two agree to round-off (measured 3e-13 in omega). The
  // dense sheared packing then amplifies the round-off of a different
  // summation order and of FMA (about 1e4 times over 1500 steps: 4e-9 was
  // measured), so the long run is held to 1e-7, four orders of magnitude
  // below what a wrong friction law gives (checked last).
  const Trajectory ours_short = sheared_packing(ours_pair, 50);
  const Trajectory stock_short = sheared_packing(stock_pair, 50);
  EXPECT_LT(max_relative_difference(ours_short.x, stock_short.x), 1e-12);
  EXPECT_LT(max_relative_difference(ours_short.v, stock_short.v), 1e-11);
  EXPECT_LT(max_relative_difference(ours_short.omega, stock_short.omega), 1e-11);

  const int nsteps = 1500;
  const Trajectory ours = sheared_packing(ours_pair, nsteps);
  const Trajectory stock = sheared_packing(stock_pair, nsteps);
  EXPECT_LT(max_relative_difference(ours.x, stock.x), 1e-7);
  EXPECT_LT(max_relative_difference(ours.v, stock.v), 1e-7);
  EXPECT_LT(max_relative_difference(ours.omega, stock.omega), 1e-7);
  // the run must have produced sliding contacts, or the test proves little
  const Trajectory frictionless = sheared_packing(
      "pair_style lubricate/clm 0.0\npair_coeff * * 1.0e4 2857.0 0.0 0.0", nsteps);
  EXPECT_GT(max_relative_difference(frictionless.omega, stock.omega), 1e-3);
}

namespace {

std::string num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

struct TwoSpheres {
  double ai, aj, gap;
  std::string motion;
};

std::vector<double> two_sphere_run(const TwoSpheres &c, const std::string &pair_commands,
                                   const std::string &newton)
{
  // atom 2 off the axes, at centre distance a_i + a_j + gap
  const double dir[3] = {1.0, 0.3, -0.2};
  const double scale = (c.ai + c.aj + c.gap) / std::sqrt(1.0 + 0.09 + 0.04);
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\natom_modify map array\nboundary p p p\nnewton " + newton +
          "\nregion box block -6 6 -6 6 -6 6\ncreate_box 2 box\ncreate_atoms 1 single 0 0 0\n"
          "create_atoms 2 single " + num(scale * dir[0]) + " " + num(scale * dir[1]) + " " +
          num(scale * dir[2]) + "\n"
          "set atom 1 diameter " + num(2 * c.ai) + "\nset atom 2 diameter " + num(2 * c.aj) + "\nset group all density 1.0\ncomm_modify vel yes\n"
          "neighbor 0.5 bin\n" + pair_commands + "\n" + c.motion + "\nrun 0 post no");
  std::vector<double> out = lmp.gather("f", 3);
  const std::vector<double> t = lmp.gather("torque", 3);
  out.insert(out.end(), t.begin(), t.end());
  return out;
}

std::string stock_poly(const TwoSpheres &c)
{
  // lubricate/poly takes absolute centre distances per type pair
  auto cuts = [](double a, double b) {
    const double dij = 2 * a * b / (a + b);
    return num(a + b + 0.001 * dij) + " " + num(a + b + 0.05 * dij);
  };
  return "pair_style lubricate/poly 2.0 1 0 1.0 1.1 1 0\npair_coeff 1 1 " + cuts(c.ai, c.ai) +
      "\npair_coeff 1 2 " + cuts(c.ai, c.aj) + "\npair_coeff 2 2 " + cuts(c.aj, c.aj);
}

const std::string ours_poly =
    "pair_style lubricate/clm 2.0 resistance poly\npair_coeff * * 1.0e4 0 0 0";

}    // namespace

TEST(StockReference, PolySetMatchesLubricatePolyTranslation)
{
  const std::string motion = "set atom 1 vx 0.3 vy -0.2 vz 0.1\nset atom 2 vx -0.1 vy 0.05";
  for (const TwoSpheres &c : {TwoSpheres{0.5, 0.5, 0.01, motion}, TwoSpheres{0.5, 0.5, 2e-4, motion},
                              TwoSpheres{0.5, 0.7, 0.012, motion}, TwoSpheres{0.5, 0.7, 1e-4, motion}}) {
    const auto stock = two_sphere_run(c, stock_poly(c), "off");
    for (const char *newton : {"on", "off"}) {
      const auto ours = two_sphere_run(c, ours_poly, newton);
      EXPECT_LT(max_relative_difference(ours, stock), 1e-12)
          << "radii " << c.ai << " " << c.aj << " gap " << c.gap << " newton " << newton;
    }
  }
}

// The whole law, surface velocities included: unequal spheres with arbitrary
// translation and rotation of both (no fix deform: stock then subtracts no
// streaming velocity).
TEST(StockReference, PolySetMatchesLubricatePolyTranslationAndRotation)
{
  const std::string motion = "set atom 1 vx 0.3 vy -0.2 vz 0.1\nset atom 2 vx -0.1 vy 0.05\n"
                             "set atom 1 omega 0.1 -0.4 0.3\nset atom 2 omega -0.2 0.1 0.5";
  for (const TwoSpheres &c : {TwoSpheres{0.5, 0.5, 0.01, motion}, TwoSpheres{0.5, 0.7, 0.012, motion},
                              TwoSpheres{0.5, 0.7, 1e-4, motion}, TwoSpheres{0.7, 0.5, 3e-3, motion}}) {
    const auto stock = two_sphere_run(c, stock_poly(c), "off");
    for (const char *newton : {"on", "off"}) {
      const auto ours = two_sphere_run(c, ours_poly, newton);
      EXPECT_LT(max_relative_difference(ours, stock), 1e-12)
          << "radii " << c.ai << " " << c.aj << " gap " << c.gap << " newton " << newton;
    }
    // the default law is not stock's: stock adds Y11C on omega_i - omega_j to the
    // lever-arm torque of the sliding force, counting the spin resistance twice
    const auto jo = two_sphere_run(c, "pair_style lubricate/clm 2.0\npair_coeff * * 1.0e4 0 0 0", "on");
    const std::vector<double> jo_torque(jo.begin() + 6, jo.end()), stock_torque(stock.begin() + 6, stock.end());
    EXPECT_GT(max_relative_difference(jo_torque, stock_torque), 0.1);
  }
}

TEST(StockReference, PolySetMatchesLubricatePolyPumpTorque)
{
  // counter-rotating equal spheres: no relative surface velocity, so stock's
  // rotation terms in the force vanish and only the pump torque is left
  const TwoSpheres c{0.5, 0.5, 0.008, "set atom 1 omega 0.1 0.2 0.3\nset atom 2 omega -0.1 -0.2 -0.3"};
  const auto stock = two_sphere_run(c, stock_poly(c), "off");
  const auto ours = two_sphere_run(c, ours_poly, "on");
  EXPECT_LT(max_relative_difference(ours, stock), 1e-12);
  EXPECT_GT(std::fabs(stock[8]), 1e-3);    // a real torque was compared
}
