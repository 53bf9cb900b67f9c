// SPDX-License-Identifier: GPL-2.0-only
// Every documented error of pair lubricate/clm, triggered as a user would,
// with a check of the message (doc/pair_lubricate_clm.rst, "Errors").

#include "lammps_session.h"
#include "library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace {

// a box with two spheres, ready for a pair style
const std::string two_spheres =
    "units lj\natom_style sphere\natom_modify map array\nregion box block -4 4 -4 4 -4 4\n"
    "create_box 2 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 2 single 1.005 0 0\n"
    "set group all diameter 1.0\nset group all density 1.0\nneighbor 0.3 bin\n";

struct ErrorCase {
  const char *name;
  std::string setup;     // commands that must succeed
  std::string trigger;   // command(s) that must fail
  std::string message;   // a part of the error message
};

class PairErrors : public ::testing::TestWithParam<ErrorCase> {};

const std::string ok_style = "comm_modify vel yes\npair_style lubricate/clm 1.0\n";
// the same with radii fix adapt may change
const std::string dynamic_spheres =
    "units lj\natom_style sphere 1\natom_modify map array\nregion box block -4 4 -4 4 -4 4\n"
    "create_box 2 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 2 single 1.005 0 0\n"
    "set group all diameter 1.0\nset group all density 1.0\nneighbor 0.3 bin\n";

}    // namespace

TEST_P(PairErrors, ClearMessage)
{
  const ErrorCase &c = GetParam();
  LammpsSession lmp;
  lmp.run(c.setup);
  const std::string err = lmp.error_of(c.trigger);
  EXPECT_NE(err.find(c.message), std::string::npos) << "got: " << err;
}

INSTANTIATE_TEST_SUITE_P(
    Documented, PairErrors,
    ::testing::Values(
        ErrorCase{"missing_eta", two_spheres, "pair_style lubricate/clm", "missing fluid viscosity"},
        ErrorCase{"nonnumeric_eta", two_spheres, "pair_style lubricate/clm water",
                  "eta_f (the first argument) must be a number, got 'water'"},
        ErrorCase{"keyword_before_eta", two_spheres, "pair_style lubricate/clm hmin 0.001 1.0",
                  "eta_f (the first argument) must be a number, got 'hmin' (usage: pair_style "
                  "lubricate/clm eta_f [hmin f]"},
        ErrorCase{"extra_argument", two_spheres, "pair_style lubricate/clm 1.0 0.001",
                  "Unknown pair_style lubricate/clm keyword: 0.001 (usage:"},
        ErrorCase{"nonnumeric_hmin", two_spheres, "pair_style lubricate/clm 1.0 hmin small",
                  "hmin must be a number, got 'small'"},
        ErrorCase{"nonnumeric_hmax", two_spheres, "pair_style lubricate/clm 1.0 hmax 5%",
                  "hmax must be a number, got '5%'"},
        ErrorCase{"negative_hmax", two_spheres, "pair_style lubricate/clm 1.0 hmax -0.05",
                  "hmax = -0.05 must be larger than hmin = 0.001"},
        ErrorCase{"negative_eta", two_spheres, "pair_style lubricate/clm -1", "eta_f = -1 must be >= 0"},
        ErrorCase{"unknown_keyword", two_spheres, "pair_style lubricate/clm 1.0 hmid 0.01",
                  "Unknown pair_style lubricate/clm keyword: hmid"},
        ErrorCase{"keyword_without_value", two_spheres, "pair_style lubricate/clm 1.0 hmax",
                  "keyword hmax needs a value"},
        ErrorCase{"hmin_not_positive", two_spheres, "pair_style lubricate/clm 1.0 hmin 0",
                  "hmin = 0 must be > 0"},
        ErrorCase{"dashpot_not_positive", two_spheres, "pair_style lubricate/clm 1.0 dashpot 0",
                  "dashpot = 0 must be > 0 (LF_DEM's contact.relaxation_time, a time)"},
        ErrorCase{"bad_drag", two_spheres, "pair_style lubricate/clm 1.0 drag maybe",
                  "drag must be yes or no, not maybe"},
        ErrorCase{"bad_gap", two_spheres, "pair_style lubricate/clm 1.0 gap clamp",
                  "gap must be floor or shift, not clamp"},
        ErrorCase{"dashpot_with_poly", two_spheres,
                  "pair_style lubricate/clm 1.0 resistance poly dashpot 0.02",
                  "keyword dashpot needs resistance jo, normal or seed"},
        ErrorCase{"hmin_above_hmax", two_spheres, "pair_style lubricate/clm 1.0 hmin 0.1 hmax 0.05",
                  "must be larger than hmin"},
        ErrorCase{"hmax_too_large", two_spheres, "pair_style lubricate/clm 1.0 hmax 1.5",
                  "must be < 1"},
        ErrorCase{"bad_pump", two_spheres, "pair_style lubricate/clm 1.0 resistance seed pump stokes",
                  "pump must be kk or seed"},
        ErrorCase{"pump_without_seed_law", two_spheres, "pair_style lubricate/clm 1.0 pump kk",
                  "keyword pump applies to 'resistance seed' only (resistance jo"},
        ErrorCase{"pump_with_stock_law", two_spheres,
                  "pair_style lubricate/clm 1.0 pump seed resistance poly",
                  "keyword pump applies to 'resistance seed' only (resistance poly"},
        ErrorCase{"bad_friction", two_spheres, "pair_style lubricate/clm 1.0 friction coulomb",
                  "friction must be clm or lfdem"},
        ErrorCase{"bad_resistance", two_spheres, "pair_style lubricate/clm 1.0 resistance stokes",
                  "resistance must be jo, normal, seed or poly"},
        ErrorCase{"coeff_count", two_spheres + ok_style, "pair_coeff * * 1000 500 1.0",
                  "takes 6 arguments, got 5"},
        ErrorCase{"coeff_extra", two_spheres + ok_style, "pair_coeff * * 1000 500 1.0 1.0 0.5",
                  "takes 6 arguments, got 7"},
        ErrorCase{"coeff_types_only", two_spheres + ok_style, "pair_coeff * *",
                  "takes 6 arguments, got 2"},
        ErrorCase{"coeff_negative", two_spheres + ok_style, "pair_coeff * * 1000 -1 1.0 1.0",
                  "kt = -1 must be >= 0"},
        ErrorCase{"coeff_negative_fcl", two_spheres + ok_style, "pair_coeff * * 1000 500 1.0 -2",
                  "F_CL = -2 must be >= 0"},
        ErrorCase{"coeff_nonnumeric", two_spheres + ok_style, "pair_coeff * * 1000 500 one 1.0",
                  "Pair coeff lubricate/clm: mu must be a number, got 'one' (usage: pair_coeff I J "
                  "kn kt mu F_CL)"},
        ErrorCase{"coeff_type_out_of_range", two_spheres + ok_style,
                  "pair_coeff 1 3 1000 500 1.0 1.0", "Numeric index 3 is out of bounds (1-2)"},
        ErrorCase{"coeff_types_reversed", two_spheres + ok_style, "pair_coeff 2* 1 1000 500 1.0 1.0",
                  "no type pair selected"},
        ErrorCase{"coeff_before_style", two_spheres, "pair_coeff * * 1000 500 1.0 1.0",
                  "Pair_coeff command without a pair style"},
        ErrorCase{"kn_zero", two_spheres + ok_style, "pair_coeff * * 0 500 1.0 1.0",
                  "kn must be > 0"},
        ErrorCase{"type_pair_unset",
                  two_spheres + ok_style + "pair_coeff 1 1 1000 500 1 1\npair_coeff 2 2 1000 500 1 1\n",
                  "run 0", "coefficients for type pair 1 2 are not set"},
        ErrorCase{"type_unset", two_spheres + ok_style + "pair_coeff 1 1 1000 500 1 1\n", "run 0",
                  "All pair coeffs are not set"},
        ErrorCase{"ghost_velocity_off",
                  two_spheres + "pair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\n",
                  "run 0", "comm_modify vel yes"},
        ErrorCase{"skin_too_small",
                  two_spheres + ok_style + "pair_coeff * * 1000 500 1 1\nneighbor 0.01 bin\n",
                  "run 0", "must exceed the lubrication range"},
        ErrorCase{"atom_style_without_radius",
                  "units lj\natom_style atomic\nregion box block -4 4 -4 4 -4 4\ncreate_box 1 box\n"
                  "create_atoms 1 single 0 0 0\nmass 1 1.0\ncomm_modify vel yes\n"
                  "pair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\n",
                  "run 0", "requires per-atom radius, rmass, omega and torque"},
        ErrorCase{"atom_ids_off",
                  "units lj\natom_style sphere\natom_modify id no\nregion box block -4 4 -4 4 -4 4\n"
                  "create_box 1 box\ncreate_atoms 1 single 0 0 0\ncomm_modify vel yes\n"
                  "pair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\n",
                  "run 0", "requires atom IDs for its contact history"},
        ErrorCase{"newton_changed_between_runs",
                  two_spheres + "newton on\n" + ok_style + "pair_coeff * * 1000 500 1 1\nrun 0\n",
                  "newton off on\nrun 0",
                  "newton pair changed to off after the first run, but the contact history is "
                  "kept for newton pair on"},
        ErrorCase{"radius_grew_during_run",
                  dynamic_spheres + ok_style + "pair_coeff * * 1000 500 1 1\n"
                  "fix integrate all nve/sphere\nvariable d equal 1.0+1e-3*step\n"
                  "fix grow all adapt 1 atom diameter v_d\n",
                  "run 5", "larger than the largest radius 0.5 of type 1 when the run started "
                  "(fix adapt ... diameter?)"},
        // numbers out of a double's range (refused by LAMMPS's own parser), values that are
        // numbers but not usable, repeated keywords
        ErrorCase{"eta_not_finite", two_spheres, "pair_style lubricate/clm 1e309",
                  "Floating point number 1e309 in input script or data file is out of range"},
        ErrorCase{"hmax_not_finite", two_spheres, "pair_style lubricate/clm 1.0 hmax -1e400",
                  "Floating point number -1e400 in input script or data file is out of range"},
        ErrorCase{"coeff_not_finite", two_spheres + ok_style, "pair_coeff * * 1e999 500 1 1",
                  "Floating point number 1e999 in input script or data file is out of range"},
        ErrorCase{"eta_overflows_resistance",
                  two_spheres + "comm_modify vel yes\npair_style lubricate/clm 1e308\n"
                  "pair_coeff * * 1000 500 1 1\n",
                  "run 0",
                  "the squeeze resistance at h_min of type pair 1 1 is not a finite number"},
        ErrorCase{"keyword_twice", two_spheres, "pair_style lubricate/clm 1.0 hmax 0.05 hmax 0.1",
                  "Pair style lubricate/clm: keyword hmax is given twice"},
        ErrorCase{"coeff_words_not_a_file", two_spheres + ok_style,
                  "pair_coeff * * stiff soft 1 1",
                  "Pair coeff lubricate/clm: 'stiff' is neither a number (kn of pair_coeff I J kn "
                  "kt mu F_CL) nor a parameter file"},
        ErrorCase{"radius_zero",
                  two_spheres + ok_style + "pair_coeff * * 1000 500 1 1\nset atom 2 diameter 0.0\n",
                  "run 0", "atom 2 has radius 0: every atom needs a radius > 0"},
        ErrorCase{"adapt_kn_negative",
                  two_spheres + ok_style + "pair_coeff * * 1000 500 1 1\n"
                  "fix integrate all nve/sphere\nvariable k equal -1000\n"
                  "fix soften all adapt 1 pair lubricate/clm kn * * v_k\n",
                  "run 1", "kn = -1000 of type pair 1 1 at step 0 must be finite and > 0 "
                  "(fix adapt?)"},
        ErrorCase{"adapt_eta_negative",
                  two_spheres + ok_style + "pair_coeff * * 1000 500 1 1\n"
                  "fix integrate all nve/sphere\nvariable e equal -1\n"
                  "fix thin all adapt 1 pair lubricate/clm eta * * v_e\n",
                  "run 1", "eta_f = -1 at step 0 must be finite and >= 0 (fix adapt?)"},
        ErrorCase{"force_not_finite",
                  two_spheres + ok_style + "pair_coeff * * 1000 500 1 1\nset atom 2 vx 1e308\n",
                  "run 0", "has a non-finite force or torque at step 0"},
        ErrorCase{"history_fix_deleted",
                  two_spheres + ok_style + "pair_coeff * * 1000 500 1 1\nrun 0\n"
                  "unfix NEIGH_HISTORY_LUBECLM\n",
                  "run 0", "Pair lubricate/clm could not find its history fix"},
        ErrorCase{"deform_before_pair",
                  two_spheres + "change_box all triclinic\ncomm_modify vel yes\n"
                  "fix d all deform 1 xy erate 0.01 remap v\n",
                  "pair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\nrun 0",
                  "must be defined before fix d deform"}),
    [](const ::testing::TestParamInfo<ErrorCase> &info) { return std::string(info.param.name); });

// argument mistakes of the computes (the fixes' are in test_nonaffine.cpp, vcorr/clm's in
// test_vcorr.cpp, the keyword errors of stress/clm in test_computes.cpp)
INSTANTIATE_TEST_SUITE_P(
    Computes, PairErrors,
    ::testing::Values(
        ErrorCase{"stress_extra_argument", two_spheres + ok_style, "compute s all stress/clm 5",
                  "Unknown compute stress/clm keyword: 5 (usage: compute ID group stress/clm"},
        ErrorCase{"stress_rate_nonnumeric", two_spheres + ok_style,
                  "compute s all stress/clm rate fast",
                  "Compute stress/clm: rate must be a number, got 'fast'"},
        ErrorCase{"stress_temperature_unknown", two_spheres + ok_style,
                  "pair_coeff * * 1000 500 1 1\ncompute s all stress/clm ke T\n"
                  "thermo_style custom step c_s[1]\nrun 0",
                  "could not find temperature compute ID T"},
        ErrorCase{"stress_keyword_twice", two_spheres + ok_style,
                  "compute s all stress/clm rate 1 rate 2",
                  "Compute stress/clm: keyword rate is given twice"},
        ErrorCase{"stress_of_a_group", two_spheres + ok_style + "group one id 1\n",
                  "compute s one stress/clm",
                  "Compute stress/clm: the global stress is the whole system's: use group all"},
        ErrorCase{"contacts_before_pair_style", two_spheres,
                  "compute c all contacts/clm\nthermo_style custom step c_c[1]\nrun 0",
                  "Compute contacts/clm requires pair_style lubricate/clm"}),
    [](const ::testing::TestParamInfo<ErrorCase> &info) { return std::string(info.param.name); });

TEST(PairNoNaN, DeepOverlapGivesFiniteForces)
{
  // centres 1e-6 apart: the gap is clamped at h_min, the spring is huge but finite
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\natom_modify map array\nregion box block -4 4 -4 4 -4 4\n"
          "create_box 1 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 1e-6 0 0\n"
          "set group all diameter 1.0\nset group all density 1.0\nneighbor 0.3 bin\n"
          "comm_modify vel yes\nset atom 1 vx 1.0 vy 0.5\n"
          "pair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\nrun 0 post no");
  for (double f : lmp.gather("f", 3)) EXPECT_TRUE(std::isfinite(f));
  for (double t : lmp.gather("torque", 3)) EXPECT_TRUE(std::isfinite(t));
}

// A sphere that shrank since the run started (fix adapt ... diameter) keeps its lubrication:
// the forces are those of the same spheres made at that size
TEST(PairRadii, ShrunkSpheresKeepTheirLubrication)
{
  const std::string pair = "units lj\natom_style sphere 1\natom_modify map array\n"
                           "region box block -4 4 -4 4 -4 4\ncreate_box 1 box\n"
                           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.002 0.1 0\n"
                           "set group all diameter 1.0\nset group all density 1.0\n"
                           "neighbor 0.3 bin\ncomm_modify vel yes\n"
                           "velocity all set 0.3 -0.2 0.1 sum no\nset atom 2 vx -0.4\n"
                           "pair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\n"
                           "fix integrate all nve/sphere\n";
  std::vector<double> shrunk, made;
  {
    LammpsSession lmp;
    lmp.run(pair + "variable d equal 0.996\nfix shrink all adapt 1 atom diameter v_d\n"
            "run 0 post no");
    EXPECT_NEAR(lmp.gather("radius", 1)[0], 0.498, 1e-12);
    shrunk = lmp.gather("f", 3);
  }
  {
    LammpsSession lmp;
    lmp.run(pair + "set group all diameter 0.996\nset group all density 1.0\nrun 0 post no");
    made = lmp.gather("f", 3);
  }
  EXPECT_GT(std::fabs(made[0]), 0.1);    // a lubricated pair (gap 0.0081, h_max 0.0249)
  for (size_t k = 0; k < made.size(); k++) EXPECT_DOUBLE_EQ(shrunk[k], made[k]) << k;
}

// ------------------------------------------------------------- warnings

namespace {

// the LAMMPS log of a two-sphere run (warnings go to the log file)
std::string log_of(const std::string &setup, const std::string &name)
{
  const std::string file = "warnings_" + name + ".log";
  {
    LammpsSession lmp;
    lmp.run("log " + file + "\n" + setup);
  }
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(file.c_str());
  return text.str();
}

const std::string touching_pair =
    "units lj\natom_style sphere\natom_modify map array\nregion box block -4 4 -4 4 -4 4\n"
    "create_box 1 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.999 0 0\n"
    "set group all diameter 1.0\nset group all density 1.0\nneighbor 0.3 bin\n"
    "comm_modify vel yes\nfix integrate all nve/sphere\n";

}    // namespace

TEST(PairWarnings, TimestepAboveLubricationLimit)
{
  // m/(6 pi eta a_sq(h_min)) = 1.1e-4 for d = 1, density 1, eta_f = 1; explicit steps of a
  // dense suspension need about half of it (5.5e-5), fix nve/sphere/clm none
  const std::string base = touching_pair + "pair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\n";
  EXPECT_EQ(log_of(base + "timestep 3e-5\nrun 1", "dt_ok").find("WARNING"), std::string::npos);
  const std::string big = log_of(base + "timestep 1e-4\nrun 1", "dt_big");
  EXPECT_NE(big.find("is above 0.5 m/(6 pi eta a_sq(h_min))"), std::string::npos) << big;
  EXPECT_NE(big.find("for type pair 1 1"), std::string::npos);
  EXPECT_NE(big.find("use fix nve/sphere/clm"), std::string::npos);
  const std::string implicit = log_of(base + "unfix integrate\nfix integrate all nve/sphere/clm\n"
                                      "timestep 1e-4\nrun 1", "dt_implicit");
  EXPECT_EQ(implicit.find("WARNING"), std::string::npos) << implicit;
}

TEST(PairWarnings, TimestepAboveContactLimit)
{
  // 0.2 sqrt(m/kn) = 3.2e-3 for two spheres of mass pi/6 (reduced mass pi/12), kn = 1000
  const std::string base = touching_pair + "pair_style lubricate/clm 0.0\npair_coeff * * 1000 500 1 1\n";
  EXPECT_EQ(log_of(base + "timestep 2e-3\nrun 1", "kn_ok").find("WARNING"), std::string::npos);
  EXPECT_NE(log_of(base + "timestep 5e-3\nrun 1", "kn_big").find("contact spring is under-resolved"),
            std::string::npos);
}

TEST(PairWarnings, DeepOverlapOncePerRun)
{
  const std::string deep =
      "units lj\natom_style sphere\natom_modify map array\nregion box block -4 4 -4 4 -4 4\n"
      "create_box 1 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.94 0 0\n"
      "set group all diameter 1.0\nset group all density 1.0\nneighbor 0.3 bin\n"
      "comm_modify vel yes\npair_style lubricate/clm 0.0\npair_coeff * * 1000 500 1 1\n"
      "timestep 1e-4\n";
  // overlap 0.06 = 0.12 d_ij (d_ij = 0.5): above 0.1 d_ij, reported once
  const std::string text = log_of(deep + "run 5", "deep");
  const auto first = text.find("overlaps above 0.1 d_ij");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(text.find("overlaps above 0.1 d_ij", first + 1), std::string::npos);
  // 0.04 = 0.08 d_ij: no warning
  std::string shallow = deep;
  shallow.replace(shallow.find("0.94 0 0"), 8, "0.96 0 0");
  EXPECT_EQ(log_of(shallow + "run 5", "shallow").find("overlaps above"), std::string::npos);
  // the threaded style reports it the same way, once
  if (!has_omp_style())
    GTEST_SKIP() << "LAMMPS built without the OPENMP package: no lubricate/clm/omp";
  const std::string omp = log_of("package omp 2\nsuffix omp\n" + deep + "run 5", "deep_omp");
  const auto first_omp = omp.find("overlaps above 0.1 d_ij");
  ASSERT_NE(first_omp, std::string::npos);
  EXPECT_NE(omp.find("lubricate/clm/omp"), std::string::npos) << "the /omp style ran";
  EXPECT_EQ(omp.find("overlaps above 0.1 d_ij", first_omp + 1), std::string::npos);
}

// a skin above the lubrication range but below twice it leaves too little for the relative
// drift between rebuilds: a warning naming both; twice the range or more: none
TEST(PairWarnings, SkinBelowTwiceTheLubricationRange)
{
  const std::string pair =
      "units lj\natom_style sphere\natom_modify map array\nregion box block -4 4 -4 4 -4 4\n"
      "create_box 1 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.01 0 0\n"
      "set group all diameter 1.0\nset group all density 1.0\ncomm_modify vel yes\n"
      "pair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\n";
  // h_max d_ij = 0.05 x 0.5 = 0.025
  const std::string narrow = log_of(pair + "neighbor 0.04 bin\nrun 0", "skin_narrow");
  EXPECT_NE(narrow.find("neighbor skin 0.04 leaves less than hmax*d_ij = 0.025 for relative drift"),
            std::string::npos) << narrow;
  EXPECT_EQ(log_of(pair + "neighbor 0.05 bin\nrun 0", "skin_wide").find("leaves less than"),
            std::string::npos);
}

TEST(PairWarnings, RunZeroUnderFixDeformRemapV)
{
  // fix deform sets domain->h_rate to 0 in a run of 0 steps (LAMMPS 4 Feb 2025: every style;
  // 4 Jul 2026: final, delta and vel, not erate): ghost velocities across the sheared
  // boundary lose the shear jump, so run 0 warns; run 1, remap x and a kept rate do not
  const std::string sheared =
      "units lj\natom_style sphere\natom_modify map array\n"
      "region box prism -4 4 -4 4 -4 4 0 0 0\ncreate_box 1 box\n"
      "create_atoms 1 single 0 3.5 0\ncreate_atoms 1 single 0 -3.5 0\n"
      "set group all diameter 1.0\nset group all density 1.0\nneighbor 0.3 bin\n"
      "comm_modify vel yes\npair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\n"
      "fix integrate all nve/sphere\ntimestep 1e-4\n";
  const std::string message = "in a run of 0 steps fix deform sets the deformation rate to zero";
  const std::string remap_v = sheared + "fix shear all deform 1 xy final 0.4 remap v\n";
  EXPECT_NE(log_of(remap_v + "run 0", "run0_v").find(message), std::string::npos);
  EXPECT_EQ(log_of(remap_v + "run 1", "run1_v").find(message), std::string::npos);
  int version = 0;
  {
    LammpsSession lmp;
    version = lammps_version(lmp.handle());
  }
  const bool erate_zeroed = version < 20260704;
  const std::string erate = sheared + "fix shear all deform 1 xy erate 0.1 remap v\n";
  EXPECT_EQ(log_of(erate + "run 0", "run0_erate").find(message) != std::string::npos,
            erate_zeroed)
      << "LAMMPS " << version;
  EXPECT_EQ(log_of(sheared + "fix shear all deform 1 xy erate 0.1 remap x\nrun 0", "run0_x")
                .find(message),
            std::string::npos);
}
