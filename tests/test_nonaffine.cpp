// SPDX-License-Identifier: GPL-2.0-only
// fix nonaffine/clm, run under mpirun -np 2: motions that are affine
// (rigid translation, pure shear, shear plus a uniform drift across the
// sheared boundary) give zero non-affine displacement; a known velocity
// fluctuation under shear integrates to its analytic displacement and
// window average; 1 rank == 2 ranks; restart continues the run; errors.

#include "lammps_session.h"
#include "random_spheres.h"

#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

const int COLUMNS = 6;    // dx dy dz vbar_x vbar_y vbar_z
const double dt = 0.005;

// 100 spheres at random positions in a 6^3 periodic box ready for shear,
// plus two at the lower and upper y faces; no forces
const std::string free_spheres =
    "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
    "region box prism 0 6 0 6 0 6 0 0 0\ncreate_box 1 box\n" +
    random_spheres(100, 6.0, 4821) +
    "create_atoms 1 single 1.0 0.001 1.0 units box\n"
    "create_atoms 1 single 2.0 5.999 2.0 units box\n"
    "set group all diameter 1.0\nset group all density 1.0\n"
    "timestep 0.005\nthermo 0\n";

const std::string shear = "fix shear all deform 1 xy erate 1.0 remap v\n";

double fix_vector(LammpsSession &lmp, const std::string &id, int index)
{
  auto *value = static_cast<double *>(
      lammps_extract_fix(lmp.handle(), id.c_str(), LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, index, 0));
  const double result = *value;
  lammps_free(value);
  return result;
}

double largest_magnitude(const std::vector<double> &values)
{
  double largest = 0.0;
  for (double v : values) largest = std::fmax(largest, std::fabs(v));
  return largest;
}

bool is_rank0()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

// a rigid translation or an affine shear: all of the fix's output is zero
void expect_no_nonaffine_motion(LammpsSession &lmp)
{
  const std::vector<double> out = lmp.gather_output("f_na", COLUMNS);
  EXPECT_LT(largest_magnitude(out), 1e-12);
  for (int k = 0; k < 3; k++) EXPECT_LT(fix_vector(lmp, "na", k), 1e-24);
}

}    // namespace

TEST(Nonaffine, RigidTranslationIsNotNonaffine)
{
  LammpsSession lmp;
  lmp.run(free_spheres + "velocity all set 0.3 -0.7 0.2 units box\nfix integrate all nve/sphere\n"
          "fix na all nonaffine/clm window 50\nrun 400 post no");
  expect_no_nonaffine_motion(lmp);
  EXPECT_EQ(fix_vector(lmp, "na", 3), 0.0);
}

TEST(Nonaffine, AffineShearIsNotNonaffine)
{
  // v_x = gdot * y with gdot = 1; the box flips at strain 0.5 and 1.5
  LammpsSession lmp;
  lmp.run(free_spheres + "velocity all ramp vx 0.0 6.0 y 0.0 6.0 units box\n"
          "fix integrate all nve/sphere\n" + shear + "fix na all nonaffine/clm window 50\n"
          "run 400 post no");
  expect_no_nonaffine_motion(lmp);
  EXPECT_NEAR(fix_vector(lmp, "na", 3), 400 * dt, 1e-12);
}

TEST(Nonaffine, AffineShearWithDriftAcrossTheShearedBoundary)
{
  // a uniform drift in y carries atoms across the y faces, where remap v
  // shifts v_x by gdot*Ly; v - u stays the same for all atoms. 90 steps end
  // before the first box flip (strain 0.5): at a flip, LAMMPS 4 Feb 2025
  // wraps atoms that crossed a y face since the last reneighboring without
  // the remap v shift (Domain::remap_all), a real velocity jump of gdot*Ly
  LammpsSession lmp;
  lmp.run(free_spheres + "velocity all ramp vx 0.0 6.0 y 0.0 6.0 units box\n"
          "velocity all set NULL 2.0 0.3 units box\nfix integrate all nve/sphere\n" + shear +
          "fix na all nonaffine/clm window 50\nrun 90 post no");
  expect_no_nonaffine_motion(lmp);
}

TEST(Nonaffine, DriftAcrossTheShearedBoundaryThroughFlipsWithFlipv)
{
  // as above, through two box flips (strain 1.5): with fix flipv/clm the
  // atoms re-imaged by a flip get the remap v shift and the motion stays
  // affine; without it they are kicked (the LAMMPS defect the fix corrects)
  const std::string drift = free_spheres + "velocity all ramp vx 0.0 6.0 y 0.0 6.0 units box\n"
                            "velocity all set NULL 2.0 0.3 units box\nfix integrate all nve/sphere\n" +
                            shear;
  {
    LammpsSession lmp;
    lmp.run(drift + "fix flipv all flipv/clm\nfix na all nonaffine/clm window 50\nrun 300 post no");
    expect_no_nonaffine_motion(lmp);
    auto *n = static_cast<double *>(
        lammps_extract_fix(lmp.handle(), "flipv", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, 0, 0));
#if LAMMPS_VERSION_NUMBER < 20260704
    EXPECT_GT(*n, 0.0);    // the flips did re-image atoms
#else
    EXPECT_EQ(*n, 0.0);    // the fix stands down
#endif
    lammps_free(n);
  }
  LammpsSession lmp;
  lmp.run(drift + "fix na all nonaffine/clm window 50\nrun 300 post no");
#if LAMMPS_VERSION_NUMBER < 20260704
  EXPECT_GT(largest_magnitude(lmp.gather_output("f_na", COLUMNS)), 1e-3);
#else
  expect_no_nonaffine_motion(lmp);    // LAMMPS 4 Jul 2026 shifts the velocities at flips
#endif
}

TEST(Nonaffine, FlipvErrors)
{
  LammpsSession lmp;
  lmp.run(free_spheres + "fix integrate all nve/sphere\n");
  EXPECT_NE(lmp.error_of("fix f all flipv/clm 1").find("takes no arguments"), std::string::npos);
  lmp.run("fix f all flipv/clm");
  EXPECT_NE(lmp.error_of("run 1").find("requires fix deform"), std::string::npos);
  lmp.run(shear);
  EXPECT_NE(lmp.error_of("run 1").find("must be defined after fix shear"), std::string::npos);
}

TEST(Nonaffine, KnownFluctuationUnderShear)
{
  // v = (gdot y, w_i, 0), w_i = +-w by atom ID parity (group mean zero):
  // the non-affine velocity is (-gdot w_i t, w_i, 0) exactly, so
  // dx_i = -gdot w_i t^2/2, dy_i = w_i t, and the window average over
  // (t_a, t_b] is (-gdot w_i (t_a + t_b)/2, w_i, 0)
  const double gdot = 1.0, w = 0.5;
  const int nsteps = 300, window = 100;
  LammpsSession lmp;
  lmp.run(free_spheres + "velocity all ramp vx 0.0 6.0 y 0.0 6.0 units box\n"
          "variable wy atom 0.5*(1-2*(id%2))\nvelocity all set NULL v_wy 0.0 units box\n"
          "fix integrate all nve/sphere\n" + shear + "fix na all nonaffine/clm window 100\n"
          "run 300 post no");
  const double t = nsteps * dt, t_a = (nsteps - window) * dt;
  std::vector<double> expected(lmp.natoms() * COLUMNS);
  for (long i = 0; i < lmp.natoms(); i++) {
    const double wi = ((i + 1) % 2) ? -w : w;    // atom IDs start at 1
    const double row[COLUMNS] = {-gdot * wi * t * t / 2, wi * t, 0.0,
                                 -gdot * wi * (t_a + t) / 2, wi, 0.0};
    for (int k = 0; k < COLUMNS; k++) expected[i * COLUMNS + k] = row[k];
  }
  EXPECT_LT(max_relative_difference(lmp.gather_output("f_na", COLUMNS), expected), 1e-10);
  const double dx2 = std::pow(gdot * w * t * t / 2, 2), dy2 = std::pow(w * t, 2);
  EXPECT_NEAR(fix_vector(lmp, "na", 0), dx2, 1e-10 * dx2);
  EXPECT_NEAR(fix_vector(lmp, "na", 1), dy2, 1e-10 * dy2);
  EXPECT_LT(fix_vector(lmp, "na", 2), 1e-24);
  EXPECT_NEAR(fix_vector(lmp, "na", 3), gdot * t, 1e-12);
}

// The default window 0 keeps no window averages (columns 4-6 stay 0 while columns 1-3 grow),
// and atoms outside the group get zeros in every column, with the group mean taken over the
// group alone (the odd atoms all move by -w: no non-affine motion relative to their mean)
TEST(Nonaffine, DefaultWindowAndAtomsOutsideTheGroup)
{
  LammpsSession lmp;
  lmp.run(free_spheres + "variable wy atom 0.5*(1-2*(id%2))\n"
          "velocity all set 0.0 v_wy 0.0 units box\nfix integrate all nve/sphere\n"
          "variable odd atom id%2\ngroup odd variable odd\n"
          "fix na all nonaffine/clm\nfix nodd odd nonaffine/clm\nrun 100 post no");
  const std::vector<double> all = lmp.gather_output("f_na", COLUMNS);
  const std::vector<double> odd = lmp.gather_output("f_nodd", COLUMNS);
  for (long i = 0; i < lmp.natoms(); i++) {
    EXPECT_NEAR(std::fabs(all[i * COLUMNS + 1]), 0.5 * 100 * dt, 1e-12) << i;
    for (int k = 3; k < COLUMNS; k++) EXPECT_EQ(all[i * COLUMNS + k], 0.0) << i << " " << k;
    for (int k = 0; k < COLUMNS; k++) {
      if ((i + 1) % 2 == 0) EXPECT_EQ(odd[i * COLUMNS + k], 0.0) << "outside, " << i << " " << k;
      else EXPECT_NEAR(odd[i * COLUMNS + k], 0.0, 1e-12) << "inside, " << i << " " << k;
    }
  }
}

TEST(Nonaffine, NoWindowAverageBeforeTheFirstCompleteWindow)
{
  // defined at step 30 with window 50: the window ending at step 50 is
  // short and discarded, the one ending at step 100 is complete
  LammpsSession lmp;
  lmp.run(free_spheres + "variable wy atom 0.5*(1-2*(id%2))\n"
          "velocity all set 0.0 v_wy 0.0 units box\nfix integrate all nve/sphere\n"
          "run 30 post no\nfix na all nonaffine/clm window 50\nrun 40 post no");
  std::vector<double> out = lmp.gather_output("f_na", COLUMNS);
  for (long i = 0; i < lmp.natoms(); i++) {
    EXPECT_NEAR(std::fabs(out[i * COLUMNS + 1]), 0.5 * 40 * dt, 1e-12);
    EXPECT_EQ(out[i * COLUMNS + 4], 0.0);
  }
  lmp.run("run 30 post no");
  out = lmp.gather_output("f_na", COLUMNS);
  for (long i = 0; i < lmp.natoms(); i++) EXPECT_NEAR(std::fabs(out[i * COLUMNS + 4]), 0.5, 1e-12);
}

TEST(Nonaffine, AtomsCreatedLaterStartFromZero)
{
  LammpsSession lmp;
  lmp.run(free_spheres + "variable wy atom 0.5*(1-2*(id%2))\n"
          "velocity all set 0.0 v_wy 0.0 units box\nfix integrate all nve/sphere\n"
          "fix na all nonaffine/clm window 10\nrun 20 post no\n"
          "create_atoms 1 single 3.0 3.0 3.0 units box");
  const std::vector<double> out = lmp.gather_output("f_na", COLUMNS);
  ASSERT_EQ(lmp.natoms(), 103);
  EXPECT_GT(largest_magnitude(out), 0.0);
  for (int k = 0; k < COLUMNS; k++) EXPECT_EQ(out[102 * COLUMNS + k], 0.0) << "column " << k;
}

// ---------------------------------------------------------------------------
// an interacting sheared system: soft repulsion between random spheres

namespace {

const std::string soft_sheared =
    free_spheres +
    "pair_style soft 1.0\npair_coeff * * 20.0\nneighbor 0.3 bin\nneigh_modify delay 0 every 1\n"
    "velocity all create 0.5 87287 loop all\n"
    "velocity all ramp vx 0.0 6.0 y 0.0 6.0 units box sum yes\n"
    "fix integrate all nve/sphere\n" + shear + "fix na all nonaffine/clm window 150\n";

struct Output {
  std::vector<double> peratom, global;
};

Output output_of(LammpsSession &lmp)
{
  Output o{lmp.gather_output("f_na", COLUMNS), {}};
  for (int k = 0; k < 4; k++) o.global.push_back(fix_vector(lmp, "na", k));
  return o;
}

Output soft_sheared_run(MPI_Comm comm, int nsteps)
{
  LammpsSession lmp(comm);
  lmp.run(soft_sheared + "run " + std::to_string(nsteps) + " post no");
  return output_of(lmp);
}

}    // namespace

TEST(Nonaffine, OneAndTwoRanksAgree)
{
  int nranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  ASSERT_GE(nranks, 2) << "run this test with mpirun -np 2";
  const Output two = soft_sheared_run(MPI_COMM_WORLD, 300);
  if (is_rank0()) {
    const Output one = soft_sheared_run(MPI_COMM_SELF, 300);
    ASSERT_GT(largest_magnitude(two.peratom), 0.05);    // there is non-affine motion
    EXPECT_LT(max_relative_difference(one.peratom, two.peratom), 1e-10);
    EXPECT_LT(max_relative_difference(one.global, two.global), 1e-10);
  }
}

TEST(Nonaffine, RestartContinuesExactly)
{
  // the restart at step 100 falls inside the window 0..150 whose averages
  // are the final output, so the window state must survive it
  const std::string file = "nonaffine_restart.bin";
  Output straight;
  {
    LammpsSession lmp;
    lmp.run(soft_sheared + "run 100 post no\nrun 100 post no");
    straight = output_of(lmp);
  }
  {
    LammpsSession lmp;
    lmp.run(soft_sheared + "run 100 post no\nwrite_restart " + file);
  }
  Output restarted;
  {
    LammpsSession lmp;
    lmp.run("read_restart " + file +
            "\ncomm_modify vel yes\nneighbor 0.3 bin\nneigh_modify delay 0 every 1\n"
            "fix integrate all nve/sphere\n" + shear +
            "fix na all nonaffine/clm window 150\nthermo 0\nrun 100 post no");
    restarted = output_of(lmp);
  }
  if (is_rank0()) std::remove(file.c_str());
  ASSERT_GT(largest_magnitude(straight.peratom), 0.05);
  // not bitwise: read_restart reorders atoms, hence the summation order
  EXPECT_LT(max_relative_difference(restarted.peratom, straight.peratom), 1e-10);
  EXPECT_LT(max_relative_difference(restarted.global, straight.global), 1e-10);
}

// ---------------------------------------------------------------------------

namespace {

struct ErrorCase {
  const char *name;
  std::string trigger;    // command(s) after free_spheres that must fail
  std::string message;    // a part of the error message
};

class NonaffineErrors : public ::testing::TestWithParam<ErrorCase> {};

}    // namespace

TEST_P(NonaffineErrors, ClearMessage)
{
  const ErrorCase &c = GetParam();
  LammpsSession lmp;
  lmp.run(free_spheres);
  const std::string err = lmp.error_of(c.trigger);
  EXPECT_NE(err.find(c.message), std::string::npos) << "got: " << err;
}

INSTANTIATE_TEST_SUITE_P(
    Documented, NonaffineErrors,
    ::testing::Values(
        ErrorCase{"window_without_value", "fix na all nonaffine/clm window",
                  "Illegal fix nonaffine/clm command: keyword window needs a value"},
        ErrorCase{"window_negative", "fix na all nonaffine/clm window -5",
                  "Fix nonaffine/clm: window = -5 must be >= 0"},
        ErrorCase{"window_not_integer", "fix na all nonaffine/clm window 2.5",
                  "Fix nonaffine/clm: window must be an integer, got '2.5'"},
        ErrorCase{"unknown_keyword", "fix na all nonaffine/clm every 10",
                  "Unknown fix nonaffine/clm keyword: every"},
        ErrorCase{"respa", "fix na all nonaffine/clm\nrun_style respa 2 2\nrun 0",
                  "Fix nonaffine/clm does not support run_style respa"}),
    [](const ::testing::TestParamInfo<ErrorCase> &info) { return info.param.name; });
