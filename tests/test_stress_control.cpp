// SPDX-License-Identifier: GPL-2.0-only
// fix deform/stress/clm in LAMMPS (run under mpirun -np 2):
//   Lees-Edwards images exact while the rate changes every step (and through
//   a box flip), the Newtonian check against rate control, the bounds and the stress average
//   against the controller's law written out by hand, restart continuation, and every
//   documented error.

#include "lammps_session.h"

#define LAMMPS_LIB_MPI 1
#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

namespace {

const std::string packing = std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing";

bool is_rank0()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

// element i (0-based) of a fix's global vector
double fix_vector(LammpsSession &lmp, const std::string &id, int i)
{
  auto *value = static_cast<double *>(
      lammps_extract_fix(lmp.handle(), id.c_str(), LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, i, 0));
  if (!value) throw std::runtime_error("no fix vector " + id);
  const double v = *value;
  lammps_free(value);
  return v;
}

double box_tilt(LammpsSession &lmp, double *len)
{
  double lo[3], hi[3], xy, yz, xz;
  int periodic[3], changed;
  lammps_extract_box(lmp.handle(), lo, hi, &xy, &yz, &xz, periodic, &changed);
  for (int k = 0; k < 3; k++) len[k] = hi[k] - lo[k];
  return xy;
}

struct Blocks {
  double mean, error;    // mean of the block values and its standard error
};
Blocks block_stats(const std::vector<double> &b)
{
  const double n = static_cast<double>(b.size());
  const double mean = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double var = 0.0;
  for (double v : b) var += (v - mean) * (v - mean);
  return {mean, std::sqrt(var / (n - 1) / n)};
}

}    // namespace

// Two identical pairs of spheres, A inside the box and B straddling the upper
// y face (its upper sphere is the image of an atom near the bottom), moved with
// the affine flow of the controller's current rate (fix move: v_x = gdot y).
// Lubrication acts within each pair. With exact Lees-Edwards images B sees the
// same gap and relative velocity as A at every step, so the forces agree to
// round-off, while the controller changes the rate several-fold and the box flips.
TEST(StressControl, ImagesFollowTheChangingRateExactly)
{
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
          "region box prism 0 6 0 8 0 4 2.5 0 0\ncreate_box 1 box\n"
          "create_atoms 1 single 2.0 3.5 2.0 units box\n"      // A: lower
          "create_atoms 1 single 2.3 4.53 2.0 units box\n"     // A: upper
          "create_atoms 1 single 4.0 7.485 2.0 units box\n"    // B: lower
          "create_atoms 1 single 1.8 0.515 2.0 units box\n"    // B: upper, image at (4.3, 8.515)
          "set group all diameter 1.0\nset group all density 1.0\n"
          "pair_style lubricate/clm 1.0 hmin 0.01 hmax 0.5\npair_coeff * * 1.0e4 2857.0 0.0 1.0\n"
          "neighbor 0.3 bin\nneigh_modify delay 0 every 1 check yes\n"
          // sigma(gdot0) is ~1/5 of the target: the rate grows ~5x, strain ~0.1
          "fix shear all deform/stress/clm 0.05 rate 0.2\n"
          "variable g equal f_shear[1]\nvariable vx atom v_g*y\nvariable zero equal 0.0\n"
          "fix move all move variable NULL NULL NULL v_vx v_zero v_zero\n"
          "timestep 1e-3\nthermo 0");
  const double rate0 = fix_vector(lmp, "shear", 0);
  lmp.run("run 10 post no");
  const double sigma_early = fix_vector(lmp, "shear", 1);
  ASSERT_GT(sigma_early, 0.0);
  lmp.run("run 400 post no");
  const double rate_end = fix_vector(lmp, "shear", 0);
  const double strain = fix_vector(lmp, "shear", 3);
  double len[3];
  const double xy = box_tilt(lmp, len);

  // the loop did its job: several-fold rate change, and the tilt flipped
  EXPECT_GT(rate_end / rate0, 3.0);
  EXPECT_GT(2.5 + strain * len[1], 0.5 * len[0]) << "no flip happened";
  EXPECT_LE(std::fabs(xy), 0.5 * len[0] + 1e-12);
  // the tilt moved by the strain the controller reports (modulo flips)
  const double shift = std::remainder(2.5 + strain * len[1] - xy, len[0]);
  EXPECT_LT(std::fabs(shift), 1e-9);

  const std::vector<double> x = lmp.gather("x", 3), f = lmp.gather("f", 3);
  // relative position of the upper sphere to the lower one, pair A and pair B
  // (B's upper sphere is atom 4 seen through the upper y face)
  auto wrap = [&](double dx) { return std::remainder(dx, len[0]); };
  const double ax = wrap(x[3] - x[0]), ay = x[4] - x[1];
  const double bx = wrap(x[9] + xy - x[6]), by = x[10] + len[1] - x[7];
  EXPECT_NEAR(bx, ax, 1e-10);
  EXPECT_NEAR(by, ay, 1e-12);
  EXPECT_GT(ax, 0.4);    // the pairs have sheared (x offset 0.3 at the start)
  double scale = 0.0;
  for (int k = 0; k < 3; k++) scale = std::max(scale, std::fabs(f[k]));
  ASSERT_GT(scale, 1e-3) << "the pairs do not interact";
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(f[6 + k], f[k], 1e-10 * scale) << "lower sphere, component " << k;
    EXPECT_NEAR(f[9 + k], f[3 + k], 1e-10 * scale) << "upper sphere, component " << k;
  }
}

// With lubrication only (frictionless, F_CL far above any force) at phi = 0.3,
// the suspension is Newtonian: imposing the stress measured at a fixed rate
// must give back that rate and viscosity, within the block error bars.
TEST(StressControl, NewtonianViscosityMatchesRateControl)
{
  const std::string data = "stress_control_newtonian.data";
  // a large hmin smooths the 1/h stress of the closest pairs (less noise) and
  // allows a large dt (the lubrication limit scales with hmin)
  const double rate = 0.2, dt = 2e-3;
  const int blocks = 10, steps = 1250;    // strain 0.5 per block
  const std::string model =
      "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
      "read_data " + data + "\n"
      "pair_style lubricate/clm 1.0 hmin 0.05 hmax 0.2\npair_coeff * * 1.0e4 2857.0 0.0 1.0e6\n"
      "neighbor 0.3 bin\nneigh_modify delay 0 every 1 check yes\n"
      "velocity all ramp vx 0.0 $(" + std::to_string(rate) + "*ly) y 0.0 $(ly) sum no\n"
      "fix integrate all nve/sphere\ntimestep " + std::to_string(dt) + "\nthermo 0\n";
  {
    LammpsSession lmp;
    lmp.run("variable N equal 300\nvariable phi equal 0.4\nvariable seed equal 4242\n"
            "include " + packing + "\nwrite_data " + data);
  }
  std::vector<double> eta_rate;
  double sigma_rate = 0.0;
  {
    LammpsSession lmp;
    lmp.run(model + "fix shear all deform 1 xy erate " + std::to_string(rate) +
            " remap v flip yes\nfix flipv all flipv/clm\ncompute s all stress/clm\n"
            "run " + std::to_string(steps) + " post no\n"    // transient
            "fix avg all ave/time 1 " + std::to_string(steps) + " " + std::to_string(steps) +
            " c_s[2] c_s[3]");
    for (int b = 0; b < blocks; b++) {
      lmp.run("run " + std::to_string(steps) + " post no");
      const double sigma = fix_vector(lmp, "avg", 0);
      eta_rate.push_back(sigma / rate);
      sigma_rate += sigma / blocks;
    }
  }
  std::vector<double> eta_stress, rate_stress;
  {
    LammpsSession lmp;
    lmp.run(model + "fix shear all deform/stress/clm " + std::to_string(sigma_rate) + " rate " +
            std::to_string(rate) + "\nrun " + std::to_string(steps) + " post no\n"
            "fix avg all ave/time 1 " + std::to_string(steps) + " " + std::to_string(steps) +
            " f_shear[2] f_shear[1]");
    for (int b = 0; b < blocks; b++) {
      lmp.run("run " + std::to_string(steps) + " post no");
      const double sigma = fix_vector(lmp, "avg", 0), gdot = fix_vector(lmp, "avg", 1);
      eta_stress.push_back(sigma / gdot);
      rate_stress.push_back(gdot);
    }
  }
  if (is_rank0()) std::remove(data.c_str());
  const Blocks er = block_stats(eta_rate), es = block_stats(eta_stress);
  const Blocks gs = block_stats(rate_stress);
  const double combined = std::hypot(er.error, es.error);
  std::printf("eta at fixed rate %.4f +- %.4f, at fixed stress %.4f +- %.4f (gdot %.5f +- %.5f "
              "for %.5f)\n", er.mean, er.error, es.mean, es.error, gs.mean, gs.error, rate);
  // the check can fail: the error bars are ~4 % of eta (measured: 1.674 +- 0.064
  // at fixed rate, 1.613 +- 0.041 at fixed stress, gdot 0.2089 +- 0.0055)
  EXPECT_LT(combined, 0.08 * er.mean);
  EXPECT_LT(std::fabs(es.mean - er.mean), 3.0 * combined);
  EXPECT_LT(std::fabs(gs.mean - rate), 3.0 * std::hypot(gs.error, rate * er.error / er.mean));
}

// run 2N == run N + write_restart + read_restart + run N, on a dense packing
// with lubrication and CLM friction, the kinetic stress included; the
// controller state (rate, averaged stress, strain) is in the restart file
TEST(StressControl, RestartContinuesExactly)
{
  const std::string data = "stress_control_restart.data", file = "stress_control_restart.bin";
  const int n = 400;
  // a fast controller, so that the rate changes within the short runs
  const std::string fix =
      "fix shear all deform/stress/clm 3.0 rate 0.05 gain 200 average 0.001 kinetic yes\n";
  const std::string setup =
      "comm_modify vel yes\nneighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
      "fix integrate all nve/sphere\n" + fix + "thermo 0\n";
  {
    LammpsSession lmp;
    lmp.run("variable N equal 200\nvariable phi equal 0.55\nvariable seed equal 99\n"
            "include " + packing + "\nwrite_data " + data);
  }
  const std::string start = "units lj\natom_style sphere\natom_modify map array\nread_data " + data +
      "\npair_style lubricate/clm 1.0\npair_coeff * * 1.0e4 2857.0 1.0 0.2\n"
      "velocity all ramp vx 0.0 $(0.05*ly) y 0.0 $(ly) sum no\ntimestep 1e-4\n" + setup +
      "run " + std::to_string(n) + " post no\n";
  std::vector<double> x0, v0, f0, state0;
  {
    LammpsSession lmp;
    lmp.run(start + "run " + std::to_string(n) + " post no");
    x0 = lmp.gather("x", 3);
    v0 = lmp.gather("v", 3);
    f0 = lmp.gather("f", 3);
    for (int i = 0; i < 4; i++) state0.push_back(fix_vector(lmp, "shear", i));
  }
  {
    LammpsSession lmp;
    lmp.run(start + "write_restart " + file);
  }
  std::vector<double> x1, v1, f1, state1;
  {
    LammpsSession lmp;
    lmp.run("read_restart " + file + "\n" + setup + "run " + std::to_string(n) + " post no");
    x1 = lmp.gather("x", 3);
    v1 = lmp.gather("v", 3);
    f1 = lmp.gather("f", 3);
    for (int i = 0; i < 4; i++) state1.push_back(fix_vector(lmp, "shear", i));
  }
  if (is_rank0()) {
    std::remove(data.c_str());
    std::remove(file.c_str());
  }
  EXPECT_GT(std::fabs(state0[0] / 0.05 - 1.0), 0.01) << "the rate did not change";
  EXPECT_LT(max_relative_difference(x1, x0), 1e-10);
  EXPECT_LT(max_relative_difference(v1, v0), 1e-10);
  EXPECT_LT(max_relative_difference(f1, f0), 1e-10);
  EXPECT_LT(max_relative_difference(state1, state0), 1e-10);
}

// The controller in a run, against its law written out here (doc/fix_deform_stress_clm.rst):
// each step d_gamma = |gdot| dt, sigma_bar += (1 - exp(-d_gamma/gamma_a)) (sigma - sigma_bar)
// from sigma_bar = the target, |gdot| *= exp(k d_gamma (1 - sigma_bar/target)), clipped to
// [rate/min, rate/max]. Two spheres held (no integrator) overlapping by delta along
// (1, -1, 0)/sqrt2: sigma_xy = r kn delta / (2 V) at every step. A target below it drives the
// rate down to rate/min, one above it up to rate/max: both bounds are reached and held, and
// the rate and vector 3 (sigma_bar) end on the hand values.
TEST(StressControl, BoundsAndStressAverageFollowTheLawInARun)
{
  const double kn = 1.0e4, delta = 0.01, r = 1.0 - delta, volume = 216.0, dt = 1e-3;
  const double sigma = r * kn * delta / (2.0 * volume);
  const double gain = 20.0, average = 0.0125, rate0 = 0.1;
  struct Case {
    double target;
    std::string bound;
    double rmin, rmax;
  };
  for (const Case &c : {Case{1e-3, "rate/min 0.01", 0.01, 1e300}, Case{10.0, "rate/max 0.2", 0.0, 0.2}}) {
    SCOPED_TRACE(c.bound);
    double rate = rate0, bar = c.target;
    bool clipped = false;
    for (int n = 0; n < 1000; n++) {
      const double dgamma = std::fabs(rate) * dt;
      bar += -std::expm1(-dgamma / average) * (sigma - bar);
      const double magnitude = std::fabs(rate) * std::exp(gain * dgamma * (1.0 - bar / c.target));
      rate = std::min(std::max(magnitude, c.rmin), c.rmax);
      clipped = clipped || rate != magnitude;
    }
    ASSERT_TRUE(clipped) << "the bound must be reached";
    LammpsSession lmp;
    char buf[512];
    std::snprintf(buf, sizeof(buf),
                  "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
                  "region box prism 0 6 0 6 0 6 0 0 0\ncreate_box 1 box\n"
                  "create_atoms 1 single 2 3 3\ncreate_atoms 1 single %.17g %.17g 3\n"
                  "set group all diameter 1.0\nset group all density 1.0\nneighbor 0.3 bin\n"
                  "pair_style lubricate/clm 0.0\npair_coeff * * %.17g 0.0 0.0 0.0\n"
                  "fix s all deform/stress/clm %.17g rate %.17g %s\ntimestep %.17g\nthermo 0\n"
                  "run 1000 post no",
                  2.0 + r / std::sqrt(2.0), 3.0 - r / std::sqrt(2.0), kn, c.target, rate0,
                  c.bound.c_str(), dt);
    lmp.run(buf);
    EXPECT_NEAR(fix_vector(lmp, "s", 1), sigma, 1e-12 * sigma);    // the stress held
    EXPECT_NEAR(fix_vector(lmp, "s", 0), rate, 1e-12 * rate);
    EXPECT_NEAR(fix_vector(lmp, "s", 2), bar, 1e-10 * std::fabs(bar));
  }
}

// kinetic yes: the controlled stress is the pair's plus the kinetic stress of the peculiar
// velocities (stock compute temp/deform); kinetic no: the pair's alone. Three spheres far
// apart (no pair stress) with velocities off the affine flow: the fix's measured sigma_xy
// (vector 2) is that of a compute stress/clm with ke temp/deform, or exactly 0. The rate is
// held (rate/min = rate/max), so that temp/deform subtracts the streaming velocity of the rate
// the fix measured with (it sets the next step's rate in the same end of step)
TEST(StressControl, KineticKeywordAddsThePeculiarMomentumFlux)
{
  for (const std::string kinetic : {"yes", "no"}) {
    SCOPED_TRACE(kinetic);
    LammpsSession lmp;
    lmp.run("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
            "region box prism 0 6 0 6 0 6 0 0 0\ncreate_box 1 box\ncreate_atoms 1 single 1 1 1\n"
            "create_atoms 1 single 3 3 3\ncreate_atoms 1 single 5 1.5 4.5\n"
            "set group all diameter 1.0\nset group all density 1.0\nneighbor 0.3 bin\n"
            "set atom 1 vx 0.3 vy 0.2\nset atom 2 vx -0.1 vy 0.4 vz 0.1\nset atom 3 vx 0.2 vy -0.3\n"
            "pair_style lubricate/clm 1.0\npair_coeff * * 1.0e4 2857.0 1.0 1.0\n"
            "fix integrate all nve/sphere\n"
            "fix s all deform/stress/clm 1.0e-3 rate 0.05 rate/min 0.05 rate/max 0.05 kinetic " +
            kinetic + "\n"
            "compute td all temp/deform\ncompute st all stress/clm ke td\n"
            "thermo_style custom step f_s[2] c_st[2]\ntimestep 1e-3\nthermo 0\nrun 20 post no");
    auto *st = (double *) lammps_extract_compute(lmp.handle(), "st", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
    ASSERT_NE(st, nullptr);
    ASSERT_GT(std::fabs(st[1]), 1e-6) << "the peculiar velocities carry a shear stress";
    const double measured = fix_vector(lmp, "s", 1);
    if (kinetic == "yes")
      EXPECT_NEAR(measured, st[1], 1e-12 * std::fabs(st[1]));
    else
      EXPECT_EQ(measured, 0.0);
  }
}

// the documented defaults gain 20 and average 0.0125 are those values: a run without the
// keywords is bit for bit the run with them typed in (and not the run at another gain)
TEST(StressControl, DefaultGainAndAverageAreTheDocumentedValues)
{
  auto run = [](const std::string &keywords) {
    LammpsSession lmp;
    lmp.run("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
            "region box prism 0 6 0 6 0 6 0 0 0\ncreate_box 1 box\ncreate_atoms 1 single 2 3 3\n"
            "create_atoms 1 single 2.7 2.3 3\nset group all diameter 1.0\nset group all density 1.0\n"
            "neighbor 0.3 bin\npair_style lubricate/clm 0.0\npair_coeff * * 1e4 0.0 0.0 0.0\n"
            "fix s all deform/stress/clm 1e-3 rate 0.1" + keywords + "\ntimestep 1e-3\nthermo 0\n"
            "run 200 post no");
    return std::vector<double>{fix_vector(lmp, "s", 0), fix_vector(lmp, "s", 2)};
  };
  const std::vector<double> defaults = run("");
  EXPECT_EQ(defaults, run(" gain 20 average 0.0125"));
  EXPECT_NE(defaults[0], run(" gain 21")[0]);
  EXPECT_NE(defaults[1], run(" average 0.0126")[1]);
}

// ---- errors -------------------------------------------------------------

namespace {

struct ErrorCase {
  const char *name;
  std::string trigger;    // command(s) that must fail
  std::string message;    // a part of the error message
};

class StressControlErrors : public ::testing::TestWithParam<ErrorCase> {};

const std::string sheared_box =
    "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
    "region box prism 0 6 0 6 0 6 0 0 0\ncreate_box 1 box\ncreate_atoms 1 single 1 1 1\n"
    "create_atoms 1 single 2.02 1 1\nset group all diameter 1.0\nset group all density 1.0\n"
    "neighbor 0.3 bin\npair_style lubricate/clm 1.0\npair_coeff * * 1.0e4 2857.0 1.0 1.0\n"
    "fix integrate all nve/sphere\n";

}    // namespace

TEST_P(StressControlErrors, ClearMessage)
{
  const ErrorCase &c = GetParam();
  LammpsSession lmp;
  lmp.run(sheared_box);
  const std::string err = lmp.error_of(c.trigger);
  EXPECT_NE(err.find(c.message), std::string::npos) << "got: " << err;
}

INSTANTIATE_TEST_SUITE_P(
    Documented, StressControlErrors,
    ::testing::Values(
        ErrorCase{"missing_target", "fix s all deform/stress/clm", "missing target sigma_xy"},
        ErrorCase{"nonnumeric_target", "fix s all deform/stress/clm big rate 0.1",
                  "Fix deform/stress/clm: sigma_xy (the first argument) must be a number, got "
                  "'big' (usage: fix ID group deform/stress/clm sigma_xy rate gdot0"},
        ErrorCase{"nonnumeric_rate", "fix s all deform/stress/clm 1.0 rate fast",
                  "Fix deform/stress/clm: rate must be a number, got 'fast'"},
        ErrorCase{"nonnumeric_gain", "fix s all deform/stress/clm 1.0 rate 0.1 gain high",
                  "Fix deform/stress/clm: gain must be a number, got 'high'"},
        ErrorCase{"nonnumeric_rate_max", "fix s all deform/stress/clm 1.0 rate 0.1 rate/max x",
                  "Fix deform/stress/clm: rate/max must be a number, got 'x'"},
        ErrorCase{"zero_target", "fix s all deform/stress/clm 0 rate 0.1",
                  "target sigma_xy = 0 must be nonzero"},
        ErrorCase{"missing_rate", "fix s all deform/stress/clm 1.0", "needs the keyword rate"},
        ErrorCase{"zero_rate", "fix s all deform/stress/clm 1.0 rate 0",
                  "rate = 0 must be nonzero with the sign of sigma_xy"},
        ErrorCase{"rate_of_other_sign", "fix s all deform/stress/clm 1.0 rate -0.1",
                  "rate = -0.1 must be nonzero with the sign of sigma_xy"},
        ErrorCase{"gain_not_positive", "fix s all deform/stress/clm 1.0 rate 0.1 gain 0",
                  "gain = 0 must be > 0"},
        ErrorCase{"average_not_positive", "fix s all deform/stress/clm 1.0 rate 0.1 average -1",
                  "average = -1 must be > 0"},
        ErrorCase{"kinetic_not_logical", "fix s all deform/stress/clm 1.0 rate 0.1 kinetic maybe",
                  "Fix deform/stress/clm: kinetic must be yes or no, got 'maybe'"},
        ErrorCase{"keyword_without_value", "fix s all deform/stress/clm 1.0 rate 0.1 gain",
                  "keyword gain needs a value"},
        ErrorCase{"unknown_keyword", "fix s all deform/stress/clm 1.0 rate 0.1 damping 2",
                  "Unknown fix deform/stress/clm keyword: damping"},
        ErrorCase{"bounds_reversed",
                  "fix s all deform/stress/clm 1.0 rate 0.1 rate/min 0.5 rate/max 0.2",
                  "rate/min = 0.5 is above rate/max = 0.2"},
        ErrorCase{"rate_outside_bounds", "fix s all deform/stress/clm 1.0 rate 0.1 rate/max 0.05",
                  "|rate| = 0.1 is outside rate/min, rate/max"},
        ErrorCase{"keyword_twice", "fix s all deform/stress/clm 1.0 rate 0.1 gain 20 gain 80",
                  "Fix deform/stress/clm: keyword gain is given twice"},
        // the two spheres are side by side along x: shear in xy never loads them, the target
        // is out of reach and the rate grows until a step would shear by 0.01 (~step 500)
        ErrorCase{"runaway_unreachable_target",
                  "fix s all deform/stress/clm 1.0 rate 0.1\ntimestep 1e-3\nthermo 0\nrun 1000 post no",
                  "Fix deform/stress/clm: the shear rate ran away to"},
        // rate/max above the limit does not lift it: at rate/max 20 a step would shear by 0.02
        ErrorCase{"runaway_below_rate_max",
                  "fix s all deform/stress/clm 1.0 rate 0.1 rate/max 20\ntimestep 1e-3\nthermo 0\n"
                  "run 1000 post no",
                  "per step, above 0.01)"},
        ErrorCase{"runaway_huge_gain",
                  "fix s all deform/stress/clm 1.0 rate 0.1 gain 1e300\ntimestep 1e-3\nthermo 0\n"
                  "run 10 post no",
                  "at step 1 (a strain of"},
        ErrorCase{"initial_rate_too_large",
                  "fix s all deform/stress/clm 1.0 rate 100\ntimestep 1e-3\nrun 0 post no",
                  "the shear rate ran away to 100 at step 0"},
        ErrorCase{"two_deforms",  // Domain::init refuses it first
                  "fix d all deform 1 xy erate 0.1 remap v\nfix s all deform/stress/clm 1.0 rate "
                  "0.1\nrun 0",
                  "multiple fixes change box parameter xy"},
        ErrorCase{"second_flipv",
                  "fix s all deform/stress/clm 1.0 rate 0.1\nfix f all flipv/clm\nrun 0",
                  "remove the other fix flipv/clm"},
        ErrorCase{"other_pair_style",
                  "pair_style gran/hooke 1000.0 0.0 0.0 0.0 0.0 0\npair_coeff * *\n"
                  "fix s all deform/stress/clm 1.0 rate 0.1\nrun 0",
                  "requires pair_style lubricate/clm"}),
    [](const ::testing::TestParamInfo<ErrorCase> &info) { return std::string(info.param.name); });

TEST(StressControlErrors, OrthogonalBoxIsRefused)
{
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\nregion box block 0 6 0 6 0 6\ncreate_box 1 box\n");
  const std::string err = lmp.error_of("fix s all deform/stress/clm 1.0 rate 0.1");
  EXPECT_NE(err.find("tilt factors require triclinic box"), std::string::npos) << "got: " << err;
}

TEST(StressControlErrors, RestartRateOfTheOtherSign)
{
  const std::string file = "stress_control_sign.bin";
  {
    LammpsSession lmp;
    lmp.run(sheared_box + "fix s all deform/stress/clm 1.0 rate 0.1\ntimestep 1e-4\nthermo 0\n"
            "run 2 post no\nwrite_restart " + file);
  }
  LammpsSession lmp;
  lmp.run("read_restart " + file);
  const std::string err = lmp.error_of("fix s all deform/stress/clm -1.0 rate -0.1");
  if (is_rank0()) std::remove(file.c_str());
  EXPECT_NE(err.find("restart's rate has the other sign"), std::string::npos) << "got: " << err;
}

// a restart continues at the saved rate, clipped to the bounds of the new fix command: saved
// near 0.1, continued with rate/max 0.05 (and rate/min 0.15) the coming step's rate is the bound
TEST(StressControl, RestartRateClippedToTheNewBounds)
{
  const std::string file = "stress_control_bounds.bin";
  double saved = 0.0;
  {
    LammpsSession lmp;
    lmp.run(sheared_box + "fix s all deform/stress/clm 1.0 rate 0.1\ntimestep 1e-4\nthermo 0\n"
            "run 2 post no\nwrite_restart " + file);
    saved = fix_vector(lmp, "s", 0);
  }
  ASSERT_GT(saved, 0.05);
  ASSERT_LT(saved, 0.15);
  for (const std::string bounds : {"rate 0.04 rate/max 0.05", "rate 0.2 rate/min 0.15", "rate 0.05"}) {
    SCOPED_TRACE(bounds);
    LammpsSession lmp;
    lmp.run("read_restart " + file + "\ncomm_modify vel yes\nneighbor 0.3 bin\n"
            "fix s all deform/stress/clm 1.0 " + bounds + "\nthermo 0\nrun 0 post no");
    const double expected = bounds == "rate 0.05" ? saved : (bounds.find("max") != std::string::npos ? 0.05 : 0.15);
    EXPECT_DOUBLE_EQ(fix_vector(lmp, "s", 0), expected);
  }
  if (is_rank0()) std::remove(file.c_str());
}
