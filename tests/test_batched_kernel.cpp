// SPDX-License-Identifier: GPL-2.0-only
// The batched pair loop (pair_style keyword kernel batched, the default) against the
// scalar one (kernel scalar) on a dense sheared bidisperse packing, run under
// mpirun -np 2: the same trajectory to round-off with explicit and implicit
// integration (the pairs recorded for fix nve/sphere/clm), newton off, the /omp style,
// 1 rank and 2, and spheres whose radii are not those of their type (the batched
// loop does those pairs by the scalar law).
//
// The two loops sum a sphere's pair forces in different orders, so their trajectories
// differ at round-off and not bitwise: each comparison also asserts that they differ,
// i.e. that both loops ran.

#include "lammps_session.h"

#define LAMMPS_LIB_MPI 1
#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <string>

namespace {

const std::string packing = std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing";
const std::string packing_data = "batched_kernel_packing.data";
const double erate = 0.5;
const int nsteps = 500;

class PackingEnvironment : public ::testing::Environment {
 public:
  void SetUp() override
  {
    LammpsSession lmp;
    lmp.run("variable N equal 400\nvariable phi equal 0.56\nvariable seed equal 4711\n"
            "include " + packing + "\nwrite_data " + packing_data);
  }
};
const auto *packing_environment = ::testing::AddGlobalTestEnvironment(new PackingEnvironment);

struct Settings {
  std::string kernel = "batched";
  std::string newton = "on";
  std::string integrator = "nve/sphere";
  int threads = 0;                  // > 0: the /omp style on that many threads
  bool odd_radii = false;           // some spheres of type 1 get d = 1.05
};

ShearedState sheared(MPI_Comm comm, const Settings &s)
{
  LammpsSession lmp(comm);
  if (s.threads > 0) lmp.run("package omp " + std::to_string(s.threads));
  lmp.run("newton " + s.newton +
          "\nunits lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
          "read_data " + packing_data);
  if (s.odd_radii) lmp.run("group thirds id 1:400:3\ngroup small type 1\ngroup odd intersect thirds small\n"
                         "set group odd diameter 1.05\n");
  lmp.run(std::string("pair_style lubricate/clm") + (s.threads > 0 ? "/omp" : "") +
          " 1.0 kernel " + s.kernel + "\npair_coeff * * 1.0e4 2857.0 1.0 2.0\n" +
          SPRING_COMPUTES +
          "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
          "velocity all create 0.02 4928459 loop all\n"
          "velocity all ramp vx 0.0 $(0.5*ly) y 0.0 $(ly) sum yes\n"
          "fix integrate all " + s.integrator + "\n"
          "fix shear all deform 1 xy erate " + std::to_string(erate) + " remap v\n"
          "timestep 5e-5\nthermo 0\nrun " + std::to_string(nsteps) + " post no");
  return sheared_state(lmp, erate);
}

// the same trajectory to round-off, with frictional contacts, and not bitwise equal
void expect_round_off(const ShearedState &batched, const ShearedState &scalar,
                      const std::string &what)
{
  const double dx = max_relative_difference(batched.x, scalar.x);
  const double dv = max_relative_difference(batched.v, scalar.v);
  const double dw = max_relative_difference(batched.omega, scalar.omega);
  const double df = max_relative_difference(batched.f, scalar.f);
  std::printf("%s: relative differences x %.3g v %.3g omega %.3g f %.3g; %g frictional contacts\n",
              what.c_str(), dx, dv, dw, df, scalar.frictional);
  EXPECT_LT(dx, 1e-11) << what;
  EXPECT_LT(dv, 1e-9) << what;
  EXPECT_LT(dw, 1e-9) << what;
  EXPECT_LT(df, 1e-9) << what;
  EXPECT_GT(dv + dw, 0.0) << what << ": bitwise equal, so one loop ran twice";
  EXPECT_GE(scalar.frictional, 20.0) << what;
  EXPECT_EQ(batched.frictional, scalar.frictional) << what;
}

void compare(MPI_Comm comm, Settings s, const std::string &what)
{
  s.kernel = "scalar";
  const ShearedState scalar = sheared(comm, s);
  s.kernel = "batched";
  const ShearedState batched = sheared(comm, s);
  expect_round_off(batched, scalar, what);
}

}    // namespace

TEST(BatchedKernel, MatchesScalarExplicit)
{
  compare(MPI_COMM_WORLD, Settings{}, "explicit, 2 ranks");
}

TEST(BatchedKernel, MatchesScalarImplicitDrag)
{
  Settings s;
  s.integrator = "nve/sphere/clm";
  compare(MPI_COMM_WORLD, s, "nve/sphere/clm, 2 ranks");
}

TEST(BatchedKernel, MatchesScalarNewtonOff)
{
  Settings s;
  s.newton = "off";
  s.integrator = "nve/sphere/clm";
  compare(MPI_COMM_WORLD, s, "newton off, 2 ranks");
}

TEST(BatchedKernel, MatchesScalarRadiiOffTheirType)
{
  Settings s;
  s.odd_radii = true;
  compare(MPI_COMM_WORLD, s, "radii off their type, 2 ranks");
}

TEST(BatchedKernel, MatchesScalarOneRankAndOpenMP)
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) return;
  Settings s;
  s.integrator = "nve/sphere/clm";
  compare(MPI_COMM_SELF, s, "nve/sphere/clm, 1 rank");
  if (!has_omp_style()) GTEST_SKIP() << "LAMMPS built without the OPENMP package: no /omp style";
  s.threads = 2;
  compare(MPI_COMM_SELF, s, "nve/sphere/clm, /omp 2 threads");
}

TEST(BatchedKernel, UnknownKernelIsAnError)
{
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\nregion b block 0 4 0 4 0 4\ncreate_box 1 b");
  const std::string err = lmp.error_of("pair_style lubricate/clm 1.0 kernel simd");
  EXPECT_NE(err.find("kernel must be batched or scalar, not simd"), std::string::npos) << err;
}
