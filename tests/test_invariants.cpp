// SPDX-License-Identifier: GPL-2.0-only
// Invariants of the full model (lubrication + CLM contacts) on a dense
// sheared packing, run under mpirun -np 2:
//   Newton's third law, newton on == off, 1 rank == 2 ranks, and
//   run 2N == run N + write_restart + read_restart + run N.

#include "lammps_session.h"

#define LAMMPS_LIB_MPI 1
#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

const std::string packing = std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing";

const double erate = 0.5;

// One packing for all runs, made before any test, so that the runs differ
// only in what is tested (packings made under different settings differ at
// round-off, and contacts at 1e-14 overlaps then come and go).
const std::string packing_data = "invariants_packing.data";

class PackingEnvironment : public ::testing::Environment {
 public:
  void SetUp() override
  {
    LammpsSession lmp;
    lmp.run("variable N equal 400\nvariable phi equal 0.55\nvariable seed equal 777\n"
            "include " + packing + "\nwrite_data " + packing_data);
  }
};
const auto *packing_environment = ::testing::AddGlobalTestEnvironment(new PackingEnvironment);

const char *const DEFAULT_MODEL = " 1.0\npair_coeff * * 1.0e4 2857.0 1.0 2.0\n";

// packing + model + shear set up, nothing run yet; the frictional contacts are counted
// (SPRING_COMPUTES) so that every comparison can assert there is contact history to compare
void set_up(LammpsSession &lmp, const std::string &newton, int threads = 0,
            const std::string &model = DEFAULT_MODEL)
{
  // threads > 0: the /omp style on that many OpenMP threads
  if (threads > 0) lmp.run("package omp " + std::to_string(threads));
  lmp.run("newton " + newton +
          "\nunits lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
          "read_data " + packing_data);
  lmp.run(std::string("pair_style lubricate/clm") + (threads > 0 ? "/omp" : "") + model +
          SPRING_COMPUTES +
          "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
          "velocity all create 0.02 4928459 loop all\n"
          "velocity all ramp vx 0.0 $(0.5*ly) y 0.0 $(ly) sum yes\n"
          "fix integrate all nve/sphere\n"
          "fix shear all deform 1 xy erate " + std::to_string(erate) + " remap v\n"
          "timestep 1e-4\nthermo 0");
}

ShearedState sheared(MPI_Comm comm, const std::string &newton, int nsteps, int threads = 0)
{
  LammpsSession lmp(comm);
  set_up(lmp, newton, threads);
  lmp.run("run " + std::to_string(nsteps) + " post no");
  return sheared_state(lmp, erate);
}

bool is_rank0()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

// The compared states have frictional contacts with springs (at least 20 of them), the same
// number in both runs and the same spring forces: a comparison that history could pass
// without (springs lost, never formed) fails here.
void expect_same_springs(const ShearedState &a, const ShearedState &b, const std::string &what)
{
  std::printf("%s: %g frictional contacts, sum |F_t| %.6g (reference %g, %.6g)\n", what.c_str(),
              a.frictional, a.spring_force, b.frictional, b.spring_force);
  EXPECT_GE(b.frictional, 20.0) << what;
  EXPECT_GT(b.spring_force, 0.0) << what;
  EXPECT_EQ(a.frictional, b.frictional) << what;
  EXPECT_NEAR(a.spring_force, b.spring_force, 1e-8 * b.spring_force) << what;
}

// a restarted run ends where the uninterrupted one does: to round-off, not bitwise
// (read_restart reorders atoms, hence the summation order), springs included
void expect_continues(const ShearedState &restarted, const ShearedState &straight,
                      const std::string &what)
{
  EXPECT_LT(max_relative_difference(restarted.x, straight.x), 1e-10) << what;
  EXPECT_LT(max_relative_difference(restarted.v, straight.v), 1e-10) << what;
  EXPECT_LT(max_relative_difference(restarted.omega, straight.omega), 1e-10) << what;
  EXPECT_LT(max_relative_difference(restarted.f, straight.f), 1e-10) << what;
  expect_same_springs(restarted, straight, what);
}

}    // namespace

TEST(Invariants, PairForcesSumToZero)
{
  const ShearedState s = sheared(MPI_COMM_WORLD, "on", 500);
  double sum[3] = {0, 0, 0}, scale = 0.0;
  for (size_t i = 0; i < s.f.size(); i++) {
    sum[i % 3] += s.f[i];
    scale += std::fabs(s.f[i]);
  }
  ASSERT_GT(scale, 0.0);
  for (double c : sum) EXPECT_LT(std::fabs(c), 1e-12 * scale);
}

TEST(Invariants, NewtonOnAndOffAgree)
{
  const int n = 1000;
  const ShearedState on = sheared(MPI_COMM_WORLD, "on", n);
  const ShearedState off = sheared(MPI_COMM_WORLD, "off", n);
  EXPECT_LT(max_relative_difference(on.x, off.x), 1e-10);
  EXPECT_LT(max_relative_difference(on.v, off.v), 1e-10);
  EXPECT_LT(max_relative_difference(on.omega, off.omega), 1e-10);
  expect_same_springs(off, on, "newton off vs on");
}

TEST(Invariants, OneAndTwoRanksAgree)
{
  int nranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  ASSERT_GE(nranks, 2) << "run this test with mpirun -np 2";
  const int n = 1000;
  const ShearedState two = sheared(MPI_COMM_WORLD, "on", n);
  if (is_rank0()) {
    const ShearedState one = sheared(MPI_COMM_SELF, "on", n);
    EXPECT_LT(max_relative_difference(one.x, two.x), 1e-10);
    EXPECT_LT(max_relative_difference(one.v, two.v), 1e-10);
    EXPECT_LT(max_relative_difference(one.omega, two.omega), 1e-10);
    expect_same_springs(one, two, "1 vs 2 ranks");
  }
}

TEST(Invariants, OpenMPThreadsAgreeWithSerial)
{
  if (!has_omp_style())
    GTEST_SKIP() << "LAMMPS built without the OPENMP package: no lubricate/clm/omp";
  const int n = 500;
  const ShearedState serial = sheared(MPI_COMM_WORLD, "on", n);
  const ShearedState threaded = sheared(MPI_COMM_WORLD, "on", n, 2);
  EXPECT_LT(max_relative_difference(threaded.x, serial.x), 1e-10);
  EXPECT_LT(max_relative_difference(threaded.v, serial.v), 1e-10);
  EXPECT_LT(max_relative_difference(threaded.omega, serial.omega), 1e-10);
  EXPECT_LT(max_relative_difference(threaded.f, serial.f), 1e-10);
  expect_same_springs(threaded, serial, "omp vs serial");
}

TEST(Invariants, RestartContinuesExactly)
{
  const int n = 500;
  const std::string file = "invariants_restart.bin";
  ShearedState straight;
  {
    // the same two runs without the restart in between
    LammpsSession lmp;
    set_up(lmp, "on");
    lmp.run("run " + std::to_string(n) + " post no\nrun " + std::to_string(n) + " post no");
    straight = sheared_state(lmp, erate);
  }
  {
    LammpsSession lmp;
    set_up(lmp, "on");
    lmp.run("run " + std::to_string(n) + " post no\nwrite_restart " + file);
  }
  ShearedState restarted;
  {
    LammpsSession lmp;
    lmp.run("read_restart " + file +
            "\ncomm_modify vel yes\nneighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
            "fix integrate all nve/sphere\nfix shear all deform 1 xy erate " + std::to_string(erate) +
            " remap v\n"
            "thermo 0\n" + SPRING_COMPUTES + "run " + std::to_string(n) + " post no");
    restarted = sheared_state(lmp, erate);
  }
  if (is_rank0()) std::remove(file.c_str());
  expect_continues(restarted, straight, "restart");
}

// Non-default settings survive the restart file (hmin, hmax, friction lfdem, the typeset law
// with the seed pump, the dashpot, gap shift and the Stokes drag, per-type-pair coefficients that differ), and a file written on 2 ranks
// is read on 1: run 2N on 2 ranks == run N on 2 ranks + write_restart + read_restart on 1
// rank + run N. With any setting lost the restarted run would fall back to the default,
// which gives another trajectory (checked: the default run differs by far more).
TEST(Invariants, RestartNonDefaultSettingsTwoRanksToOne)
{
  const int n = 300;
  const std::string file = "invariants_restart_settings.bin";
  const std::string model =
      " 1.0 hmin 0.003 hmax 0.08 friction lfdem resistance seed pump seed dashpot 0.02 gap shift"
      " drag yes\n"
      "pair_coeff 1 1 1.0e4 2857.0 1.0 1.0\npair_coeff 1 2 1.4e4 4000.0 0.6 1.5\n"
      "pair_coeff 2 2 2.0e4 5714.0 0.8 2.5\n";
  ShearedState straight, fresh_default;
  {
    LammpsSession lmp;
    set_up(lmp, "on", 0, model);
    lmp.run("run " + std::to_string(n) + " post no\nwrite_restart " + file);
    lmp.run("run " + std::to_string(n) + " post no");
    straight = sheared_state(lmp, erate);
  }
  {
    LammpsSession lmp;
    set_up(lmp, "on");
    lmp.run("run " + std::to_string(2 * n) + " post no");
    fresh_default = sheared_state(lmp, erate);
  }
  if (is_rank0()) {
    LammpsSession lmp(MPI_COMM_SELF);
    lmp.run("read_restart " + file +
            "\ncomm_modify vel yes\nneighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
            "fix integrate all nve/sphere\nfix shear all deform 1 xy erate " + std::to_string(erate) +
            " remap v\nthermo 0\n" + SPRING_COMPUTES + "run " + std::to_string(n) + " post no");
    const ShearedState restarted = sheared_state(lmp, erate);
    std::remove(file.c_str());
    expect_continues(restarted, straight, "restart of non-default settings, 2 ranks -> 1");
    // the settings matter: the default model gives another state
    EXPECT_GT(max_relative_difference(fresh_default.v, straight.v), 1e-3);
  }
}

// A restart file written by the serial style and read with `suffix omp` (lubricate/clm/omp on
// 2 threads) continues the serial run: the contact history must reach the /omp style (its
// history fix once took the /omp suffix, and LAMMPS then dropped the file's springs).
TEST(Invariants, RestartIntoOpenMPKeepsSprings)
{
  if (!has_omp_style())
    GTEST_SKIP() << "LAMMPS built without the OPENMP package: no lubricate/clm/omp";
  const int n = 300;
  const std::string file = "invariants_restart_omp.bin";
  ShearedState straight;
  {
    LammpsSession lmp;
    set_up(lmp, "on");
    lmp.run("run " + std::to_string(n) + " post no\nwrite_restart " + file);
    lmp.run("run " + std::to_string(n) + " post no");
    straight = sheared_state(lmp, erate);
  }
  ShearedState restarted;
  {
    LammpsSession lmp;
    lmp.run("package omp 2\nsuffix omp\nread_restart " + file +
            "\ncomm_modify vel yes\nneighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
            "fix integrate all nve/sphere\nfix shear all deform 1 xy erate " + std::to_string(erate) +
            " remap v\nthermo 0\n" + SPRING_COMPUTES + "run " + std::to_string(n) + " post no");
    restarted = sheared_state(lmp, erate);
  }
  if (is_rank0()) std::remove(file.c_str());
  expect_continues(restarted, straight, "restart into /omp");
}
