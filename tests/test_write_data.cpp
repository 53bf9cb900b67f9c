// SPDX-License-Identifier: GPL-2.0-only
// LAMMPS conventions of pair lubricate/clm: write_data (pair ij) and write_coeff store the
// coefficients at full precision, so that a run from the data file (or from the written
// pair_coeff commands) is bit-identical to one with the coefficients given in the input;
// the settings summary in the log at init; the citeme entries.

#include "lammps_session.h"

#define LAMMPS_LIB_MPI 1
#include "library.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

const std::string source_dir = LUBECLM_SOURCE_DIR;
const std::string packing_data = "write_data_packing.data";

// coefficients with all 16-17 significant digits in use (each written as the shortest decimal
// that reads back to the same double): %g (6 digits) would change them
const std::string coeffs = "pair_coeff 1 1 10000.123456789011 2857.1428571428573 0.8123456789012345 "
                           "0.14159265358979323\n"
                           "pair_coeff 1 2 12000.987654321098 3428.571428571429 0.6543210987654321 "
                           "0.27182818284590454\n"
                           "pair_coeff 2 2 14000.314159265357 4000.0000000000005 0.5 "
                           "0.3333333333333333\n";
const std::string rounded = "pair_coeff 1 1 10000.1 2857.14 0.812346 0.141593\n"
                            "pair_coeff 1 2 12001 3428.57 0.654321 0.271828\n"
                            "pair_coeff 2 2 14000.3 4000 0.5 0.333333\n";
const std::string style = "pair_style lubricate/clm 1.0 hmin 0.002 hmax 0.04\n";

std::string setup(const std::string &data)
{
  return "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n" + style +
      "read_data " + data + "\n";
}

// 300 steps of shear from the data file, with the extra pair commands given
ShearedState sheared_from(const std::string &data, const std::string &pair_commands)
{
  LammpsSession lmp;
  lmp.run(setup(data) + pair_commands +
          "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
          "velocity all ramp vx 0.0 $(0.5*ly) y 0.0 $(ly) sum no\n"
          "fix integrate all nve/sphere\nfix shear all deform 1 xy erate 0.5 remap v\n"
          "timestep 1e-4\nthermo 0\nrun 300 post no");
  return sheared_state(lmp, 0.5);
}

std::string read_file(const std::string &name)
{
  std::ifstream in(name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// the written files, once: a data file with the PairIJ section, one without
// coefficients, and the pair_coeff commands of write_coeff
class WrittenFiles : public ::testing::Environment {
 public:
  void SetUp() override
  {
    {
      LammpsSession lmp;
      lmp.run("variable N equal 300\nvariable phi equal 0.60\nvariable seed equal 777\n"
              "include " + source_dir + "/examples/shear/in.packing\nwrite_data " + packing_data);
    }
    LammpsSession lmp;
    lmp.run(setup(packing_data) + coeffs + "neighbor 0.1 bin\n" +
            "write_data written_ij.data pair ij\nwrite_data written_none.data nocoeff\n"
            "write_coeff written.coeff");
  }
};
const auto *written_files = ::testing::AddGlobalTestEnvironment(new WrittenFiles);

}    // namespace

TEST(WriteData, PairIJSectionHoldsEveryTypePairAtFullPrecision)
{
  const std::string text = read_file("written_ij.data");
  ASSERT_NE(text.find("PairIJ Coeffs # lubricate/clm"), std::string::npos) << text.substr(0, 2000);
  EXPECT_NE(text.find("\n1 1 10000.123456789011 2857.1428571428573 0.8123456789012345 "
                      "0.14159265358979323\n"),
            std::string::npos);
  EXPECT_NE(text.find("\n1 2 12000.987654321098 3428.571428571429 0.6543210987654321 "
                      "0.27182818284590454\n"),
            std::string::npos);
  EXPECT_NE(text.find("\n2 2 14000.314159265357 4000.0000000000005 0.5 0.3333333333333333\n"),
            std::string::npos);
}

TEST(WriteData, RunFromDataFileIsBitIdentical)
{
  const ShearedState given = sheared_from("written_none.data", coeffs);
  const ShearedState from_file = sheared_from("written_ij.data", "");
  expect_identical(from_file, given);
  // the run resolves the coefficients: 6-digit values would not reproduce it
  const ShearedState six_digits = sheared_from("written_none.data", rounded);
  EXPECT_NE(six_digits.f, given.f);
}

TEST(WriteData, RunFromWriteCoeffIsBitIdentical)
{
  const std::string text = read_file("written.coeff");
  EXPECT_NE(text.find("pair_coeff 1 2 12000.987654321098 "), std::string::npos) << text;
  expect_identical(sheared_from("written_none.data", "include written.coeff\n"),
                   sheared_from("written_none.data", coeffs));
}

TEST(WriteData, NoCoefficientsNoRun)
{
  LammpsSession lmp;
  const std::string err = lmp.error_of(setup("written_none.data") + "run 0 post no");
  EXPECT_NE(err.find("pair coeffs are not set"), std::string::npos) << err;
}

// one paragraph at init with the law, the gap range, the friction rule and the timestep
// against its stability limits; printed again only when something in it changed
TEST(SettingsSummary, PrintedOncePerChange)
{
  {
    LammpsSession lmp;
    lmp.run("log summary.log\n" + setup("written_ij.data") +
            "pair_style lubricate/clm 2.0 hmin 0.003 hmax 0.045 friction lfdem\n" + coeffs +
            "neighbor 0.1 bin\ntimestep 1e-4\nrun 0 post no\nrun 0 post no\n"
            "timestep 2e-4\nrun 0 post no\nlog none");
  }
  std::string text = read_file("summary.log");
  // undo the wrapping (continuation lines are indented by two spaces)
  for (size_t at; (at = text.find("\n  ")) != std::string::npos;) text.replace(at, 3, " ");
  const std::string head = "pair lubricate/clm: lubrication law jo (Jeffrey-Onishi pair resistance "
                           "with rotation), eta_f = 2, gap floor hmin = 0.003 d_ij, cut-off hmax = "
                           "0.045 d_ij; friction lfdem";
  size_t count = 0;
  for (size_t at = text.find(head); at != std::string::npos; at = text.find(head, at + 1)) count++;
  EXPECT_EQ(count, 2u) << text;
  EXPECT_NE(text.find("timestep 0.0001, limits 0.2 sqrt(m/kn) = "), std::string::npos) << text;
  EXPECT_NE(text.find("timestep 0.0002, limits 0.2 sqrt(m/kn) = "), std::string::npos) << text;
  EXPECT_NE(text.find(" and m/(6 pi eta a_sq(h_min)) = "), std::string::npos) << text;
}

TEST(SettingsSummary, NamesTheLaw)
{
  for (const auto &[options, law] :
       {std::pair<std::string, std::string>{"resistance poly", "poly (stock"},
        {"resistance seed pump seed", "seed (the paper's typeset law, pump seed"},
        {"resistance seed", "seed (the paper's typeset law, pump kk"}}) {
    {
      LammpsSession lmp;
      lmp.run("log summary_law.log\n" + setup("written_ij.data") + "pair_style lubricate/clm 1.0 " +
              options + "\n" + coeffs + "neighbor 0.1 bin\nrun 0 post no\nlog none");
    }
    std::string text = read_file("summary_law.log");
    // undo the wrapping (continuation lines are indented by two spaces)
    for (size_t at; (at = text.find("\n  ")) != std::string::npos;) text.replace(at, 3, " ");
    EXPECT_NE(text.find("pair lubricate/clm: lubrication law " + law), std::string::npos)
        << options << "\n" << text;
  }
}

TEST(Citeme, NessSunAndJeffreyOnishi)
{
  const char *args[] = {"lmp", "-log", "none", "-screen", "none", "-cite", "citations.txt"};
  void *lmp = lammps_open(7, const_cast<char **>(args), MPI_COMM_WORLD, nullptr);
  ASSERT_NE(lmp, nullptr);
  lammps_commands_string(lmp, (std::string("plugin load ") + LUBECLM_PLUGIN_FILE + "\n" +
                               setup("written_ij.data") + "neighbor 0.1 bin\nrun 0 post no")
                                  .c_str());
  ASSERT_FALSE(lammps_has_error(lmp));
  lammps_close(lmp);
  const std::string text = read_file("citations.txt");
  EXPECT_NE(text.find("Shear thickening regimes of dense non-{B}rownian suspensions"),
            std::string::npos) << text;
  EXPECT_NE(text.find("Soft Matter"), std::string::npos);
  EXPECT_NE(text.find("Calculation of the resistance and mobility functions for two unequal"),
            std::string::npos) << text;
}
