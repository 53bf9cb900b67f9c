// SPDX-License-Identifier: GPL-2.0-only
// pair_coeff I J file set [keyword value ...]: the named parameter sets of
// potentials/ness_sun_2016.clm give the same run as the numeric form with the
// values written out here, bit for bit; keywords override single values; the
// file is found through LAMMPS_POTENTIALS; bad input gives clear errors.

#include "lammps_session.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

const std::string source_dir = LUBECLM_SOURCE_DIR;
const std::string param_file = source_dir + "/potentials/ness_sun_2016.clm";
const std::string packing_data = "parameter_file_packing.data";

class PackingEnvironment : public ::testing::Environment {
 public:
  void SetUp() override
  {
    LammpsSession lmp;
    lmp.run("variable N equal 300\nvariable phi equal 0.60\nvariable seed equal 4242\n"
            "include " + source_dir + "/examples/shear/in.packing\nwrite_data " + packing_data);
  }
};
const auto *packing_environment = ::testing::AddGlobalTestEnvironment(new PackingEnvironment);

// a dense sheared packing, 300 steps with the given pair_coeff: frictional and
// frictionless contacts and lubrication all act (dt: below the contact limit of the set)
ShearedState sheared(const std::string &coeff, const std::string &dt = "1e-4")
{
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
          "read_data " + packing_data + "\npair_style lubricate/clm 1.0\n" + coeff +
          "\nneighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
          "velocity all ramp vx 0.0 $(0.5*ly) y 0.0 $(ly) sum no\n"
          "fix integrate all nve/sphere\nfix shear all deform 1 xy erate 0.5 remap v\n"
          "timestep " + dt + "\nthermo 0\n" + SPRING_COMPUTES + "run 300 post no");
  return sheared_state(lmp, 0.5);
}

}    // namespace

// the values of each set as documented in the file's table
TEST(ParameterFile, ViscousSetEqualsNumericForm)
{
  const ShearedState file = sheared("pair_coeff * * " + param_file + " viscous");
  const ShearedState numeric = sheared("pair_coeff * * 1.0e5 2.857142857e4 1.0 0.2356194490");
  expect_identical(file, numeric);
  // the run is sensitive to the values: another F_CL changes it
  const ShearedState other = sheared("pair_coeff * * 1.0e5 2.857142857e4 1.0 2.356194490");
  EXPECT_NE(file.f, other.f);
}

TEST(ParameterFile, OverrideReplacesOneValue)
{
  expect_identical(sheared("pair_coeff * * " + param_file + " viscous fcl 2.5 mu 0.5"),
                   sheared("pair_coeff * * 1.0e5 2.857142857e4 0.5 2.5"));
}

// kn and kt replaced: the run of the numeric form with those two values typed in (and a run
// that differs from the set's own, so that the replacement is not a no-op)
TEST(ParameterFile, OverrideReplacesKnAndKt)
{
  const ShearedState replaced = sheared("pair_coeff * * " + param_file + " viscous kn 2.0e5 kt 1.0e4");
  expect_identical(replaced, sheared("pair_coeff * * 2.0e5 1.0e4 1.0 0.2356194490"));
  EXPECT_NE(replaced.f, sheared("pair_coeff * * " + param_file + " viscous").f);
}

TEST(ParameterFile, FoundThroughLammpsPotentials)
{
  // a bare name: not in the working directory, so LAMMPS must search $LAMMPS_POTENTIALS
  ASSERT_EQ(setenv("LAMMPS_POTENTIALS", (source_dir + "/potentials").c_str(), 1), 0);
  const ShearedState file = sheared("pair_coeff * * ness_sun_2016.clm onset_st1");
  unsetenv("LAMMPS_POTENTIALS");
  expect_identical(file, sheared("pair_coeff * * 1.0e6 2.857142857e5 1.0 47.12388980"));
}

TEST(ParameterFile, StiffSetEqualsNumericForm)
{
  expect_identical(sheared("pair_coeff 1*2 1*2 " + param_file + " onset_st300", "3e-7"),
                   sheared("pair_coeff * * 1.0e11 2.857142857e10 1.0 47123889.80", "3e-7"));
}

// At set (c)'s own F_CL (4.7e7) no contact is frictional in these 300 steps, so its kt and mu
// play no part above; with F_CL lowered the set's kt and mu act, and must be the documented ones
TEST(ParameterFile, StiffSetFrictionValues)
{
  const ShearedState file =
      sheared("pair_coeff * * " + param_file + " onset_st300 fcl 1e-3", "3e-7");
  ASSERT_GE(file.frictional, 20.0) << "the comparison needs frictional contacts with springs";
  EXPECT_GT(file.spring_force, 0.0);
  const ShearedState numeric = sheared("pair_coeff * * 1.0e11 2.857142857e10 1.0 1e-3", "3e-7");
  expect_identical(file, numeric);
  EXPECT_EQ(file.frictional, numeric.frictional);
  // another kt or another mu changes the run
  EXPECT_NE(file.f, sheared("pair_coeff * * 1.0e11 1.0e10 1.0 1e-3", "3e-7").f);
  EXPECT_NE(file.f, sheared("pair_coeff * * 1.0e11 2.857142857e10 0.5 1e-3", "3e-7").f);
}

namespace {

struct ErrorCase {
  const char *name;
  std::string units;
  std::string coeff;
  std::string message;
};

class ParameterFileErrors : public ::testing::TestWithParam<ErrorCase> {};

}    // namespace

TEST_P(ParameterFileErrors, ClearMessage)
{
  const ErrorCase &c = GetParam();
  {
    std::ofstream bad("bad_set.clm");
    bad << "# DATE: 2026-12-13 UNITS: lj\nshort 1.0 2.0 3.0\n";
    // numbers strtod reads but a decimal parser must not, and a set given twice
    std::ofstream nan_kn("nan_set.clm");
    nan_kn << "# DATE: 2026-12-21 UNITS: lj\nsoft nan 1.0 1.0 1.0\n";
    std::ofstream hex("hex_set.clm");
    hex << "# DATE: 2026-12-21 UNITS: lj\nhexed 1000 0x1p8 1.0 1.0\n";
    std::ofstream huge("huge_set.clm");
    huge << "# DATE: 2026-12-21 UNITS: lj\nhuge 1000 500 1e999 1.0\n";
    std::ofstream twice("twice_set.clm");
    twice << "# DATE: 2026-12-21 UNITS: lj\nfirst 1000 500 1 1\nsecond 1000 500 1 1\n"
             "second 2000 500 1 1\n";
  }
  LammpsSession lmp;
  lmp.run("units " + c.units + "\natom_style sphere\nregion box block -4 4 -4 4 -4 4\n"
          "create_box 2 box\ncomm_modify vel yes\npair_style lubricate/clm 1.0");
  const std::string err = lmp.error_of(c.coeff);
  EXPECT_NE(err.find(c.message), std::string::npos) << "got: " << err;
}

INSTANTIATE_TEST_SUITE_P(
    Documented, ParameterFileErrors,
    ::testing::Values(
        ErrorCase{"unknown_set", "lj", "pair_coeff * * " + param_file + " thick",
                  "no parameter set thick in " + param_file +
                      " (it has: viscous onset_st1 onset_st300)"},
        ErrorCase{"missing_file", "lj", "pair_coeff * * no_such.clm viscous",
                  "'no_such.clm' is neither a number (kn of pair_coeff I J kn kt mu F_CL) nor a "
                  "parameter file found as given or in $LAMMPS_POTENTIALS"},
        ErrorCase{"missing_set_name", "lj", "pair_coeff * * " + param_file,
                  "pair_coeff I J file set [keyword value ...]"},
        ErrorCase{"keyword_without_value", "lj", "pair_coeff * * " + param_file + " viscous fcl",
                  "pair_coeff I J file set [keyword value ...]"},
        ErrorCase{"unknown_keyword", "lj", "pair_coeff * * " + param_file + " viscous eta 2",
                  "Unknown pair_coeff lubricate/clm keyword eta (kn, kt, mu or fcl)"},
        ErrorCase{"negative_override", "lj", "pair_coeff * * " + param_file + " viscous fcl -1",
                  "F_CL = -1 must be >= 0"},
        ErrorCase{"wrong_units", "real", "pair_coeff * * " + param_file + " viscous",
                  "requires lj units but real units are in use"},
        ErrorCase{"short_entry", "lj", "pair_coeff * * bad_set.clm short",
                  "Incorrect format"},
        ErrorCase{"nan_value", "lj", "pair_coeff * * nan_set.clm soft",
                  "set soft in nan_set.clm: kn must be a finite decimal number, got 'nan'"},
        ErrorCase{"hex_value", "lj", "pair_coeff * * hex_set.clm hexed",
                  "set hexed in hex_set.clm: kt must be a finite decimal number, got '0x1p8'"},
        ErrorCase{"other_set_twice", "lj", "pair_coeff * * twice_set.clm first",
                  "set second appears twice in twice_set.clm"},
        ErrorCase{"override_twice", "lj",
                  "pair_coeff * * " + param_file + " viscous kn 1000 kn 2000",
                  "Pair coeff lubricate/clm: keyword kn is given twice"},
        ErrorCase{"override_not_finite", "lj", "pair_coeff * * " + param_file + " viscous fcl 1e999",
                  "Floating point number 1e999 in input script or data file is out of range"},
        ErrorCase{"file_value_out_of_range", "lj", "pair_coeff * * huge_set.clm huge",
                  "set huge in huge_set.clm: mu must be a finite decimal number, got '1e999'"}),
    [](const ::testing::TestParamInfo<ErrorCase> &info) { return std::string(info.param.name); });
