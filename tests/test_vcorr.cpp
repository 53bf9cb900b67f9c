// SPDX-License-Identifier: GPL-2.0-only
// compute vcorr/clm, run under mpirun -np 2: a simple cubic lattice with
// alternating window-averaged velocities has the analytic c(r) and pair
// counts (newton on and off, 1 and 2 ranks); a sheared interacting system
// gives the same c(r) on 1 and 2 ranks; errors.

#include "lammps_session.h"
#include "random_spheres.h"

#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

const int COLUMNS = 3;    // r, c(r), pair count

std::vector<double> vcorr_array(LammpsSession &lmp, const std::string &id, int nbins)
{
  auto **array = static_cast<double **>(
      lammps_extract_compute(lmp.handle(), id.c_str(), LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY));
  std::vector<double> values;
  for (int b = 0; b < nbins; b++)
    for (int k = 0; k < COLUMNS; k++) values.push_back(array[b][k]);
  return values;
}

bool is_rank0()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

int nranks()
{
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// 4x4x4 simple cubic lattice, spacing a = 1, in a periodic box of edge 4
const std::string lattice =
    "units lj\natom_style sphere\natom_modify map array\n"
    "lattice sc 1.0\nregion box block 0 4 0 4 0 4 units box\ncreate_box 1 box\n"
    "create_atoms 1 box\nset group all diameter 1.0\nset group all density 1.0\n"
    "neighbor 0.3 bin\ntimestep 0.005\nthermo 0\n";

// vbar_i = (-1)^(ix+iy+iz) u0 with u0 = (0.5, -0.25, 0.75), |u0|^2 = 0.875
// (dyadic, so the window average reproduces it exactly): no integrator, so
// the atoms stay on the lattice during the one window of 10 steps
const std::string alternating_window =
    "comm_modify cutoff 2.5\n"
    "variable parity atom 1-2*((round(x)+round(y)+round(z))%2)\n"
    "variable ux atom 0.5*v_parity\nvariable uy atom -0.25*v_parity\n"
    "variable uz atom 0.75*v_parity\nvelocity all set v_ux v_uy v_uz units box\n"
    "fix na all nonaffine/clm window 10\ncompute vc all vcorr/clm na 1.95 13\nrun 10 post no\n";

// bins of width 0.15: r = 1 in bin 6, sqrt2 in bin 9, sqrt3 in bin 11
// per atom 6, 12 and 8 neighbours at those distances, 64 atoms
void expect_alternating_correlation(const std::vector<double> &out)
{
  const double u2 = 0.875;
  for (int b = 0; b < 13; b++) {
    double correlation = 0.0, pairs = 0.0;
    if (b == 6) correlation = -u2, pairs = 64 * 6 / 2;
    if (b == 9) correlation = u2, pairs = 64 * 12 / 2;
    if (b == 11) correlation = -u2, pairs = 64 * 8 / 2;
    EXPECT_NEAR(out[b * COLUMNS], (b + 0.5) * 0.15, 1e-12) << "bin " << b;
    EXPECT_NEAR(out[b * COLUMNS + 1], correlation, 1e-12) << "bin " << b;
    EXPECT_EQ(out[b * COLUMNS + 2], pairs) << "bin " << b;
  }
}

std::vector<double> alternating_lattice(MPI_Comm comm, const std::string &newton)
{
  LammpsSession lmp(comm);
  lmp.run("newton " + newton + "\n" + lattice + alternating_window);
  return vcorr_array(lmp, "vc", 13);
}

class AlternatingLattice : public ::testing::TestWithParam<std::string> {};

}    // namespace

TEST_P(AlternatingLattice, AnalyticCorrelationOnOneAndTwoRanks)
{
  ASSERT_GE(nranks(), 2) << "run this test with mpirun -np 2";
  const std::vector<double> two = alternating_lattice(MPI_COMM_WORLD, GetParam());
  expect_alternating_correlation(two);
  if (is_rank0()) {
    const std::vector<double> one = alternating_lattice(MPI_COMM_SELF, GetParam());
    expect_alternating_correlation(one);
  }
}

INSTANTIATE_TEST_SUITE_P(Newton, AlternatingLattice, ::testing::Values("on", "off"));

// on the sub-group of the even sites only pairs with both atoms in it count: no pair at r = 1
// or sqrt3 (their partners are odd), the 12 even neighbours at sqrt2 of each of the 32 even
// atoms, all with the same vbar (correlation +|u0|^2)
TEST(Vcorr, OnlyPairsInsideTheGroup)
{
  LammpsSession lmp;
  std::string input = lattice + alternating_window;
  input.replace(input.find("compute vc all"), 14, "variable even atom v_parity>0\ngroup even variable even\n"
                "compute vc even");
  lmp.run(input);
  const std::vector<double> out = vcorr_array(lmp, "vc", 13);
  for (int b = 0; b < 13; b++) {
    const bool root2 = b == 9;
    EXPECT_NEAR(out[b * COLUMNS + 1], root2 ? 0.875 : 0.0, 1e-12) << "bin " << b;
    EXPECT_EQ(out[b * COLUMNS + 2], root2 ? 32 * 12 / 2 : 0) << "bin " << b;
  }
}

// ---------------------------------------------------------------------------

namespace {

// random soft spheres sheared at gdot = 1 in a 6^3 box, windows of 50 steps
std::vector<double> sheared_soft_spheres(MPI_Comm comm)
{
  LammpsSession lmp(comm);
  lmp.run("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes cutoff 3.0\n"
          "region box prism 0 6 0 6 0 6 0 0 0\ncreate_box 1 box\n" +
          random_spheres(150, 6.0, 9113) + "set group all diameter 1.0\n"
          "set group all density 1.0\npair_style soft 1.0\npair_coeff * * 20.0\n"
          "neighbor 0.3 bin\nneigh_modify delay 0 every 1\ntimestep 0.005\nthermo 0\n"
          "velocity all create 0.5 87287 loop all\n"
          "velocity all ramp vx 0.0 6.0 y 0.0 6.0 units box sum yes\n"
          "fix integrate all nve/sphere\nfix shear all deform 1 xy erate 1.0 remap v\n"
          "fix na all nonaffine/clm window 50\ncompute vc all vcorr/clm na 2.5 10\n"
          "run 200 post no");
  return vcorr_array(lmp, "vc", 10);
}

}    // namespace

TEST(Vcorr, ShearedSystemOneAndTwoRanksAgree)
{
  ASSERT_GE(nranks(), 2) << "run this test with mpirun -np 2";
  const std::vector<double> two = sheared_soft_spheres(MPI_COMM_WORLD);
  if (is_rank0()) {
    const std::vector<double> one = sheared_soft_spheres(MPI_COMM_SELF);
    double largest = 0.0;
    for (int b = 0; b < 10; b++) largest = std::fmax(largest, std::fabs(two[b * COLUMNS + 1]));
    ASSERT_GT(largest, 1e-3);    // the velocities are correlated at all
    EXPECT_LT(max_relative_difference(one, two), 1e-10);
  }
}

// ---------------------------------------------------------------------------

namespace {

struct ErrorCase {
  const char *name;
  std::string trigger;    // command(s) after the lattice that must fail
  std::string message;    // a part of the error message
};

class VcorrErrors : public ::testing::TestWithParam<ErrorCase> {};

const std::string windowed_fix = "comm_modify cutoff 2.5\nfix na all nonaffine/clm window 10\n";

}    // namespace

TEST_P(VcorrErrors, ClearMessage)
{
  const ErrorCase &c = GetParam();
  LammpsSession lmp;
  lmp.run(lattice);
  const std::string err = lmp.error_of(c.trigger);
  EXPECT_NE(err.find(c.message), std::string::npos) << "got: " << err;
}

INSTANTIATE_TEST_SUITE_P(
    Documented, VcorrErrors,
    ::testing::Values(
        ErrorCase{"argument_count", windowed_fix + "compute vc all vcorr/clm na 1.5",
                  "expected 'compute ID group vcorr/clm fix-ID rmax nbins', got 2 arguments"},
        ErrorCase{"rmax_not_positive", windowed_fix + "compute vc all vcorr/clm na 0 10",
                  "Compute vcorr/clm: rmax = 0 must be > 0"},
        ErrorCase{"rmax_not_numeric", windowed_fix + "compute vc all vcorr/clm na far 10",
                  "Compute vcorr/clm: rmax must be a number, got 'far'"},
        ErrorCase{"arguments_in_wrong_order", windowed_fix + "compute vc all vcorr/clm 1.5 10 na",
                  "Compute vcorr/clm: nbins must be an integer, got 'na' (usage: compute ID group "
                  "vcorr/clm fix-ID rmax nbins)"},
        ErrorCase{"nbins_not_positive", windowed_fix + "compute vc all vcorr/clm na 1.5 0",
                  "Compute vcorr/clm: nbins = 0 must be >= 1"},
        ErrorCase{"unknown_fix", windowed_fix + "compute vc all vcorr/clm nope 1.5 10\nrun 0",
                  "Compute vcorr/clm: fix ID nope does not exist"},
        ErrorCase{"wrong_fix_style",
                  windowed_fix +
                      "fix move all nve/sphere\ncompute vc all vcorr/clm move 1.5 10\nrun 0",
                  "Compute vcorr/clm: fix move is a fix nve/sphere, not a fix nonaffine/clm"},
        ErrorCase{"fix_without_window",
                  "comm_modify cutoff 2.5\nfix na all nonaffine/clm\n"
                  "compute vc all vcorr/clm na 1.5 10\nrun 0",
                  "Compute vcorr/clm: fix na has no averaging window"},
        ErrorCase{"rmax_beyond_ghosts",
                  "fix na all nonaffine/clm window 10\ncompute vc all vcorr/clm na 1.5 10\nrun 0",
                  "exceeds the ghost atom cutoff 0: use 'comm_modify cutoff 1.8' (or larger)"}),
    [](const ::testing::TestParamInfo<ErrorCase> &info) { return info.param.name; });
