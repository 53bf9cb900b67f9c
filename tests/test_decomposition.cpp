// SPDX-License-Identifier: GPL-2.0-only
// Domain decomposition, run under mpirun -np 4 (oversubscribed on small machines):
// 1, 2, 3 and 4 ranks, with processors grids that split the sheared (y) direction, give the
// same sheared run (thermo and per-atom state) to round-off over 1000 steps, with the explicit
// integrator and with the implicit step (to its tolerance, and with newton off); a box flip of
// the tilted box keeps the contact history and the stress: the run with flips equals the
// same run with flip no.

#include "lammps_session.h"

#define LAMMPS_LIB_MPI 1
#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

const std::string packing = std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing";
const std::string packing_data = "decomposition_packing.data";
const double erate = 0.5;

// one packing read by every run (create_atoms random IDs depend on the rank count)
class PackingEnvironment : public ::testing::Environment {
 public:
  void SetUp() override
  {
    LammpsSession lmp;
    lmp.run("variable N equal 400\nvariable phi equal 0.58\nvariable seed equal 4321\n"
            "include " + packing + "\nwrite_data " + packing_data);
  }
  void TearDown() override
  {
    int me = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (me == 0) std::remove(packing_data.c_str());
  }
};
const auto *packing_environment = ::testing::AddGlobalTestEnvironment(new PackingEnvironment);

// lubrication + frictional contacts (F_CL well below the typical normal force), sheared
void set_up(LammpsSession &lmp, const std::string &processors, const std::string &flip,
            const std::string &integrator = "nve/sphere")
{
  lmp.run("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n" +
          processors + "\nread_data " + packing_data +
          "\npair_style lubricate/clm 1.0\npair_coeff * * 1.0e4 2857.0 1.0 0.05\n"
          "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
          "velocity all ramp vx 0.0 $(" + std::to_string(erate) + "*ly) y 0.0 $(ly) sum yes\n"
          "fix integrate all " + integrator + "\n"
          "fix shear all deform 1 xy erate " + std::to_string(erate) + " remap v flip " + flip +
          "\ncompute s all stress/clm\ncompute c all contacts/clm\n" + SPRING_COMPUTES +
          "variable sxy equal c_s[2]\nvariable P equal c_s[1]\nvariable zfr equal c_c[2]\n"
          "variable zfl equal c_c[1]\nvariable maxov equal c_c[5]\n"
          "thermo_style custom step ke v_sxy v_P v_zfl v_zfr v_maxov\n"
          "timestep 1e-4\nthermo 0");
}

struct Trajectory {
  std::vector<double> thermo;    // ke, sigma_xy, P, Z_frictionless, Z_frictional, max overlap
  ShearedState state;
};

// `chunks` runs of `steps` steps each, thermo after each
Trajectory shear_run(LammpsSession &lmp, int chunks, int steps)
{
  Trajectory t;
  for (int k = 0; k < chunks; k++) {
    lmp.run("run " + std::to_string(steps) + " post no");
    t.thermo.push_back(lmp.thermo("ke"));
    for (const char *v : {"sxy", "P", "zfl", "zfr", "maxov"}) t.thermo.push_back(lmp.variable(v));
  }
  t.state = sheared_state(lmp, erate);
  return t;
}

int world_rank()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

// the 1000-step run on the first `nranks` ranks of the world with a processors grid;
// the result is meaningful on world rank 0
Trajectory decomposed(int nranks, const std::string &processors,
                      const std::string &integrator = "nve/sphere")
{
  MPI_Comm comm;
  MPI_Comm_split(MPI_COMM_WORLD, world_rank() < nranks ? 0 : MPI_UNDEFINED, 0, &comm);
  Trajectory t;
  if (comm != MPI_COMM_NULL) {
    LammpsSession lmp(comm);
    set_up(lmp, processors, "no", integrator);
    t = shear_run(lmp, 10, 100);
    MPI_Comm_free(&comm);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return t;
}

// Summation order differs between decompositions (1e-16); 1000 steps of a dense frictional
// packing amplify that to 1e-10 .. 5e-10 (measured: thermo, velocities), and 1e-13 in x
const double round_off = 5e-9;

// largest relative difference over the thermo columns (each against its own scale)
double thermo_difference(const Trajectory &t, const Trajectory &ref)
{
  double worst = 0.0;
  for (size_t q = 0; q < 6; q++) {
    std::vector<double> a, b;
    for (size_t k = q; k < t.thermo.size(); k += 6) {
      a.push_back(t.thermo[k]);
      b.push_back(ref.thermo[k]);
    }
    worst = std::max(worst, max_relative_difference(a, b));
  }
  return worst;
}

struct Decomposition {
  int ranks;
  const char *processors;
};

}    // namespace

TEST(Decomposition, RankCountsAndGridsAgree)
{
  int nranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  ASSERT_GE(nranks, 4) << "run this test with mpirun -np 4";
  const Trajectory reference = decomposed(1, "processors * * *");
  const Decomposition cases[] = {{2, "processors * * *"}, {2, "processors 1 2 1"},
                                 {3, "processors 1 3 1"}, {3, "processors 3 1 1"},
                                 {4, "processors 1 4 1"}, {4, "processors 2 2 1"},
                                 {4, "processors 1 2 2"}};
  for (const Decomposition &d : cases) {
    const Trajectory t = decomposed(d.ranks, d.processors);
    if (world_rank() != 0) continue;
    SCOPED_TRACE(std::to_string(d.ranks) + " ranks, " + d.processors);
    ASSERT_EQ(t.thermo.size(), reference.thermo.size());
    const double dthermo = thermo_difference(t, reference);
    const double dx = max_relative_difference(t.state.x, reference.state.x);
    const double dv = max_relative_difference(t.state.v, reference.state.v);
    const double dw = max_relative_difference(t.state.omega, reference.state.omega);
    std::printf("%d ranks, %-18s thermo %.2e  x %.2e  v %.2e  omega %.2e\n", d.ranks,
                d.processors, dthermo, dx, dv, dw);
    EXPECT_LT(dthermo, round_off);
    EXPECT_LT(dx, round_off);
    EXPECT_LT(dv, round_off);
    EXPECT_LT(dw, round_off);
    // the compared state has the same frictional contacts with the same springs
    EXPECT_EQ(t.state.frictional, reference.state.frictional);
    EXPECT_NEAR(t.state.spring_force, reference.state.spring_force,
                round_off * reference.state.spring_force);
  }
  // the run is not trivial: frictional contacts exist and the stress is positive
  if (world_rank() == 0) {
    EXPECT_GT(reference.thermo[reference.thermo.size() - 2], 0.0);
    EXPECT_GT(reference.thermo[1], 0.0);
    std::printf("reference: %g frictional contacts, sum |F_t| %.6g\n", reference.state.frictional,
                reference.state.spring_force);
    EXPECT_GE(reference.state.frictional, 20.0);
    EXPECT_GT(reference.state.spring_force, 0.0);
  }
}

// The implicit step (fix nve/sphere/clm) on 1, 2, 3 and 4 ranks and with newton off: the same
// run to the solver's tolerance (1e-12 here) over 1000 steps, both implicit parts
TEST(Decomposition, ImplicitStepRankCountsAgree)
{
  int nranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  ASSERT_GE(nranks, 4) << "run this test with mpirun -np 4";
  for (const std::string part : {"normal", "full"}) {
    const std::string integrator = "nve/sphere/clm tol 1e-12 implicit " + part;
    const Trajectory reference = decomposed(1, "processors * * *", integrator);
    const std::vector<Decomposition> cases =
        part == "normal"
            ? std::vector<Decomposition>{{2, "processors 1 2 1"}, {4, "processors 2 2 1"},
                                         {4, "newton off"}}
            : std::vector<Decomposition>{{3, "processors 3 1 1"}};
    for (const Decomposition &d : cases) {
      const Trajectory t = decomposed(d.ranks, d.processors, integrator);
      if (world_rank() != 0) continue;
      SCOPED_TRACE(part + ": " + std::to_string(d.ranks) + " ranks, " + d.processors);
      ASSERT_EQ(t.thermo.size(), reference.thermo.size());
      const double dthermo = thermo_difference(t, reference);
      const double dx = max_relative_difference(t.state.x, reference.state.x);
      const double dv = max_relative_difference(t.state.v, reference.state.v);
      const double dw = max_relative_difference(t.state.omega, reference.state.omega);
      std::printf("implicit %s, %d ranks, %-18s thermo %.2e  x %.2e  v %.2e  omega %.2e\n",
                  part.c_str(), d.ranks, d.processors, dthermo, dx, dv, dw);
      EXPECT_LT(dthermo, round_off);
      EXPECT_LT(dx, round_off);
      EXPECT_LT(dv, round_off);
      EXPECT_LT(dw, round_off);
      EXPECT_EQ(t.state.frictional, reference.state.frictional);
    }
  }
}

TEST(Decomposition, BoxFlipKeepsHistoryAndStress)
{
  // start just below the flip (xy = 0.5 lx): at erate 0.5 the box flips after ~100 steps
  const std::string tilt = "change_box all xy final $(0.499*lx) remap units box\n";
  Trajectory flipped, unflipped;
  double corrected = 0.0, xy_end = 0.0;
  {
    LammpsSession lmp;
    lmp.run("processors 1 2 2");
    set_up(lmp, "", "yes");
    lmp.run(tilt + "fix flipv all flipv/clm");
    flipped = shear_run(lmp, 20, 20);
    auto *count = static_cast<double *>(
        lammps_extract_fix(lmp.handle(), "flipv", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, 0, 0));
    corrected = *count;
    lammps_free(count);    // a fix's scalar is handed out in malloc'd memory
    double lo[3], hi[3], xy, yz, xz;
    int periodic[3], changed;
    lammps_extract_box(lmp.handle(), lo, hi, &xy, &yz, &xz, periodic, &changed);
    xy_end = xy;
  }
  {
    LammpsSession lmp;
    lmp.run("processors 1 2 2");
    set_up(lmp, "", "no");
    lmp.run(tilt);
    unflipped = shear_run(lmp, 20, 20);
  }
  EXPECT_LT(xy_end, 0.0);    // the box did flip
  if (world_rank() == 0) std::printf("box flip: %g atoms given the remap-v shift\n", corrected);
  ASSERT_EQ(flipped.thermo.size(), unflipped.thermo.size());
  const double dthermo = thermo_difference(flipped, unflipped);
  const double dx = max_relative_difference(flipped.state.x, unflipped.state.x);
  const double dv = max_relative_difference(flipped.state.v, unflipped.state.v);
  const double dw = max_relative_difference(flipped.state.omega, unflipped.state.omega);
  if (world_rank() == 0) std::printf("flip yes vs no: thermo %.2e  x %.2e  v %.2e  omega %.2e\n", dthermo, dx, dv, dw);
  // stress and contact numbers every 20 steps through the flip, and the state after it
  EXPECT_LT(dthermo, round_off);
  EXPECT_GT(flipped.thermo[flipped.thermo.size() - 2], 0.0);    // frictional contacts kept
  if (world_rank() == 0)
    std::printf("flip: %g frictional contacts, sum |F_t| %.6g (no flip: %g, %.6g)\n",
                flipped.state.frictional, flipped.state.spring_force, unflipped.state.frictional,
                unflipped.state.spring_force);
  EXPECT_GE(unflipped.state.frictional, 20.0);
  EXPECT_GT(unflipped.state.spring_force, 0.0);
  EXPECT_EQ(flipped.state.frictional, unflipped.state.frictional);
  EXPECT_NEAR(flipped.state.spring_force, unflipped.state.spring_force,
              round_off * unflipped.state.spring_force);
  EXPECT_LT(dx, round_off);
  EXPECT_LT(dv, round_off);
  EXPECT_LT(dw, round_off);
}
