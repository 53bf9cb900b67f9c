// SPDX-License-Identifier: GPL-2.0-only
// fix nve/sphere/clm: the self squeeze resistance it integrates implicitly against its
// analytic value (Jeffrey & Onishi X11A), a driven approach against the quasi-static
// solution at a step far beyond the explicit limit (where nve/sphere fails, the control),
// and the invariants: newton on == off, 1 rank == 2 ranks, /omp == serial.

#include "jeffrey_onishi_reference.h"
#include "lammps_session.h"

#include "library.h"

#include <gtest/gtest.h>

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

using namespace JeffreyOnishiReference;

namespace {

const double PI = 3.14159265358979323846;

bool is_rank0()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

// Three spheres: 1 (a = 0.5) at the origin, 2 (a = 0.7) on +x at gap h12, 3 (a = 0.5) on +y
// at gap h13; S_1 = 6 pi eta a_1 [X11A(7/5, xi_12) x x + X11A(1, xi_13) y y].
TEST(ImplicitDrag, SelfSqueezeIsTheSumOfThePairSqueezeCoefficients)
{
  if (!is_rank0()) return;
  {
    LammpsSession lmp(MPI_COMM_SELF);
    const double a1 = 0.5, a2 = 0.7, a3 = 0.5, h12 = 0.01, h13 = 0.02, eta = 2.0;
    lmp.run("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
            "region box block -6 6 -6 6 -6 6\ncreate_box 2 box\ncreate_atoms 1 single 0 0 0");
    lmp.run("create_atoms 2 single " + std::to_string(a1 + a2 + h12) + " 0 0");
    lmp.run("create_atoms 1 single 0 " + std::to_string(a1 + a3 + h13) + " 0");
    lmp.run("set atom 2 diameter 1.4\nset group all density 1.0\ncomm_modify vel yes\n"
            "neighbor 0.5 bin\npair_style lubricate/clm " + std::to_string(eta) +
            "\npair_coeff * * 1000 500 1.0 1.0\nfix int all nve/sphere/clm\nrun 0 post no");
    const std::vector<double> s = lmp.gather_output("f_int", 6);
    const double x12 = 6 * PI * eta * a1 * X11A(a2 / a1, 2 * h12 / (a1 + a2));
    const double x13 = 6 * PI * eta * a1 * X11A(1.0, 2 * h13 / (a1 + a3));
    EXPECT_NEAR(s[0], x12, 1e-10 * x12);
    EXPECT_NEAR(s[1], x13, 1e-10 * x13);
    EXPECT_NEAR(s[2], 0.0, 1e-12 * x12);
    for (int k = 3; k < 6; k++) EXPECT_NEAR(s[k], 0.0, 1e-12 * x12) << k;
    // sphere 2 sees only its pair with 1 (the pair 2-3 is beyond h_max): X22A = X11A(5/7)
    // scaled by a_2, which for the symmetric gap is the same force coefficient
    EXPECT_NEAR(s[6], x12, 1e-10 * x12);
    // the scalar: the largest dt trace(S)/m
    const double m1 = 4.0 / 3.0 * PI * a1 * a1 * a1;
    lmp.run("variable ratio equal f_int");
    EXPECT_NEAR(lmp.variable("ratio"), 0.005 * (x12 + x13) / m1, 1e-9 * (x12 + x13) / m1);
  }
}

// Sphere 1 pushed by a constant force F towards sphere 2 (held still): quasi-statically
// dh/dt = -F / c(h), c = 6 pi eta a X11A(1, h / a) for equal spheres, so the time from h0 to
// h1 is the integral of c(h)/F dh (h0 inside the lubrication range h_max = 0.05 d_ij = 0.025).
// Run for that time at a step 20 times the explicit limit m/c(h1): the implicit fix ends at
// h1; nve/sphere does not (it overshoots into contact, or loses the atom).
double driven_gap(const std::string &integrator, double dt, int steps, double force)
{
  double gap = 0.0;
  {
    LammpsSession lmp(MPI_COMM_SELF);
    lmp.run("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
            "region box block -6 6 -6 6 -6 6\ncreate_box 1 box\ncreate_atoms 1 single 0 0 0\n"
            "create_atoms 1 single 1.02 0 0\nset group all density 1.0\ncomm_modify vel yes\n"
            "neighbor 0.5 bin\npair_style lubricate/clm 1.0 hmin 1e-4\n"
            "pair_coeff * * 1000 500 0.0 1.0\ngroup mover id 1\n"
            "fix int mover " + integrator + "\nfix push mover addforce " + std::to_string(force) +
            " 0.0 0.0\ntimestep " + std::to_string(dt) + "\nthermo 0");
    lmp.run("run " + std::to_string(steps) + " post no");
    const std::vector<double> x = lmp.gather("x", 3);
    gap = x[3] - x[0] - 1.0;
  }
  return gap;
}

TEST(ImplicitDrag, DrivenApproachFollowsTheQuasiStaticGapBeyondTheExplicitStep)
{
  if (!is_rank0()) return;
  const double a = 0.5, eta = 1.0, force = 0.05, h0 = 0.02, h1 = 0.005;
  const double m = 4.0 / 3.0 * PI * a * a * a;
  auto c = [&](double h) { return 6 * PI * eta * a * X11A(1.0, h / a); };
  // Simpson's rule on [h1, h0]
  const int n = 2000;
  double time = 0.0;
  for (int k = 0; k <= n; k++) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    time += w * c(h1 + (h0 - h1) * k / n);
  }
  time *= (h0 - h1) / (3.0 * n) / force;
  const double dt = 20.0 * m / c(h1);
  const int steps = static_cast<int>(std::lround(time / dt));
  ASSERT_GE(steps, 20);
  const double implicit = driven_gap("nve/sphere/clm", time / steps, steps, force);
  std::printf("quasi-static: gap %.4g -> %.4g in t = %.4g; %d steps of dt = %.3g "
              "(20 m/c(h1)): implicit %.5g\n", h0, h1, time, steps, time / steps, implicit);
  EXPECT_NEAR(implicit, h1, 0.05 * h1);
  double explicit_gap = 0.0;
  try {
    explicit_gap = driven_gap("nve/sphere", time / steps, steps, force);
  } catch (const std::runtime_error &e) {    // e.g. lost atoms: the explicit step blew up
    std::printf("explicit nve/sphere at the same step: %s\n", e.what());
    return;
  }
  std::printf("explicit nve/sphere at the same step: %.5g\n", explicit_gap);
  EXPECT_FALSE(std::fabs(explicit_gap - h1) < 0.5 * h1) << "the control should fail";
}

// A sheared packing of 400 spheres at a step where the implicit treatment matters
// (dt trace(S)/m well above 1), for the invariants. One packing for all runs, made once
// (packings made on different rank counts differ).
const std::string packing_data = "implicit_drag_packing.data";

class PackingEnvironment : public ::testing::Environment {
 public:
  void SetUp() override
  {
    LammpsSession lmp;
    lmp.run("variable N equal 400\nvariable phi equal 0.55\nvariable seed equal 777\ninclude " +
            std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing\nwrite_data " +
            packing_data);
  }
};
const auto *packing_environment = ::testing::AddGlobalTestEnvironment(new PackingEnvironment);

// the runs below: the packing read, the model (style lubricate/clm or /omp) from the affine
// flow, and the shear with the implicit fix
std::string start_of(const std::string &newton)
{
  return "newton " + newton +
      "\nunits lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
      "read_data " + packing_data + "\n";
}
std::string model_of(const std::string &style)
{
  return "pair_style " + style + " 1.0\npair_coeff * * 1.0e5 2.857e4 1.0 0.05\n"
      "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
      "velocity all ramp vx 0.0 $(0.5*ly) y 0.0 $(ly) sum yes\n";
}
const std::string SHEAR = "fix integrate all nve/sphere/clm\n"
                          "fix shear all deform 1 xy erate 0.5 remap v\ntimestep 2e-4\nthermo 0\n";

ShearedState sheared(MPI_Comm comm, const std::string &newton, const std::string &style,
                     double *stiffness = nullptr)
{
  LammpsSession lmp(comm);
  if (style == "lubricate/clm/omp") lmp.run("package omp 2");
  lmp.run(start_of(newton) + model_of(style) + SPRING_COMPUTES + SHEAR + "run 300 post no");
  if (stiffness) {
    lmp.run("variable ratio equal f_integrate");
    *stiffness = lmp.variable("ratio");
  }
  return sheared_state(lmp, 0.5);
}

TEST(ImplicitDrag, NewtonOnAndOffAgree)
{
  double stiffness = 0.0;
  const ShearedState off = sheared(MPI_COMM_WORLD, "off", "lubricate/clm");
  const ShearedState on = sheared(MPI_COMM_WORLD, "on", "lubricate/clm", &stiffness);
  if (is_rank0()) std::printf("largest dt trace(S)/m: %.3g\n", stiffness);
  EXPECT_GT(stiffness, 3.0);    // far beyond the explicit limit
  EXPECT_LT(max_relative_difference(off.x, on.x), 1e-10);
  EXPECT_LT(max_relative_difference(off.v, on.v), 1e-8);
  EXPECT_LT(max_relative_difference(off.omega, on.omega), 1e-8);
}

TEST(ImplicitDrag, OneAndTwoRanksAgree)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (nprocs < 2) GTEST_SKIP() << "needs 2 ranks";
  const ShearedState two = sheared(MPI_COMM_WORLD, "on", "lubricate/clm");
  if (!is_rank0()) return;
  const ShearedState single = sheared(MPI_COMM_SELF, "on", "lubricate/clm");
  EXPECT_LT(max_relative_difference(two.x, single.x), 1e-10);
  EXPECT_LT(max_relative_difference(two.v, single.v), 1e-8);
}

TEST(ImplicitDrag, OpenMPStyleAgreesWithSerial)
{
  {
    LammpsSession probe;
    if (!lammps_has_style(probe.handle(), "pair", "lubricate/clm/omp"))
      GTEST_SKIP() << "LAMMPS built without the OPENMP package: no lubricate/clm/omp";
  }
  const ShearedState serial = sheared(MPI_COMM_WORLD, "on", "lubricate/clm");
  const ShearedState omp = sheared(MPI_COMM_WORLD, "on", "lubricate/clm/omp");
  EXPECT_LT(max_relative_difference(omp.x, serial.x), 1e-10);
  EXPECT_LT(max_relative_difference(omp.v, serial.v), 1e-8);
}

// The fix keeps no state: S is recomputed by the force evaluation of the restarted run's
// setup, so run 2N == run N + write_restart + read_restart + run N (to round-off: the
// restart reorders atoms).
TEST(ImplicitDrag, RestartContinuesTheRun)
{
  const std::string file = "implicit_drag_restart.bin";
  const std::string start = start_of("on"), model = model_of("lubricate/clm");
  ShearedState straight, restarted;
  {
    LammpsSession lmp;
    lmp.run(start + model + SHEAR + "run 200 post no\nrun 200 post no");
    straight = sheared_state(lmp, 0.5);
  }
  {
    LammpsSession lmp;
    lmp.run(start + model + SHEAR + "run 200 post no\nwrite_restart " + file);
  }
  {
    LammpsSession lmp;
    lmp.run("read_restart " + file + "\ncomm_modify vel yes\nneighbor 0.1 bin\n"
            "neigh_modify delay 0 every 1 check yes\n" + SHEAR + "run 200 post no");
    restarted = sheared_state(lmp, 0.5);
  }
  if (is_rank0()) std::remove(file.c_str());
  EXPECT_LT(max_relative_difference(restarted.x, straight.x), 1e-10);
  EXPECT_LT(max_relative_difference(restarted.v, straight.v), 1e-8);
  EXPECT_LT(max_relative_difference(restarted.omega, straight.omega), 1e-8);
}

TEST(ImplicitDrag, NamesWhatItNeeds)
{
  if (!is_rank0()) return;
  {
    LammpsSession lmp(MPI_COMM_SELF);
    lmp.run("units lj\natom_style sphere\nregion box block 0 4 0 4 0 4\ncreate_box 1 box\n"
            "create_atoms 1 single 1 1 1\npair_style zero 1.0\npair_coeff * *\n"
            "fix int all nve/sphere/clm");
    EXPECT_NE(lmp.error_of("run 0 post no").find("requires pair_style lubricate/clm"),
              std::string::npos);
    EXPECT_NE(lmp.error_of("fix bad all nve/sphere/clm extra").find("takes no arguments"),
              std::string::npos);
  }
}

}    // namespace
