// SPDX-License-Identifier: GPL-2.0-only
// The lubeclm-model binary: each command runs and writes the documented CSV header; bad input
// gives a clear message and a non-zero exit status.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ToolRun {
  int status;
  std::string output;  // stdout and stderr
  std::string first_line() const { return output.substr(0, output.find('\n')); }
  int lines() const {
    int n = 0;
    for (char c : output) n += c == '\n';
    return n;
  }
};

ToolRun run_tool(const std::string& arguments) {
  const std::string command = std::string("'") + LUBECLM_MODEL_TOOL + "' " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, ""};
  std::string output;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

const std::string example = std::string("--params '") + LUBECLM_MODEL_EXAMPLE_PARAMS + "' ";
const std::string flow_header =
    "phi,gdot,gdot_over_gdot0,St,P,sigma_xy,eta_r,f,phi_c,mu,branch,stable";

TEST(Cli, FlowWritesHeaderAndRows) {
  const ToolRun r = run_tool("flow " + example + "--phi 0.5,0.575");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.first_line(), flow_header);
  EXPECT_GT(r.lines(), 100);
}

TEST(Cli, FlowAtImposedRateAndStress) {
  for (const char* control : {"rate --range 0.01:1:5", "stress --range 0.1:10:3"}) {
    const ToolRun r = run_tool("flow " + example + "--phi 0.575 --control " + control);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.first_line(), flow_header);
    EXPECT_GT(r.lines(), 3) << control;
  }
}

TEST(Cli, RegimeWritesHeader) {
  const ToolRun r =
      run_tool("regime " + example + "--phi-range 0.5:0.62:3 --rate-range 0.01:1:3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.first_line(),
            "phi,gdot,gdot_over_gdot0,St,P,sigma_xy,eta_r,f,phi_c,mu,regime,friction,jamming,"
            "n_solutions,branch,stable");
  EXPECT_GE(r.lines(), 10);
}

TEST(Cli, FitReadsFlowOutputAndReportsParameters) {
  const std::string data = ::testing::TempDir() + "lubeclm_cli_flow.csv";
  const ToolRun flow = run_tool("flow " + example + "--phi 0.5,0.55 --control rate --range " +
                            "0.001:1:12 --output '" + data + "'");
  ASSERT_EQ(flow.status, 0) << flow.output;
  const std::string table = ::testing::TempDir() + "lubeclm_cli_residuals.csv";
  const ToolRun fit = run_tool("fit " + example + "--set phi_m=0.575 --data '" + data +
                               "' --free phi_m,P_star --residuals '" + table + "'");
  ASSERT_EQ(fit.status, 0) << fit.output;
  EXPECT_EQ(fit.first_line(), "parameter,initial,fitted,std_error,corr_phi_m,corr_P_star");
  EXPECT_NE(fit.output.find("\nphi_m,0.575,0.58"), std::string::npos) << fit.output;
  EXPECT_NE(fit.output.find("\nP_star,1,"), std::string::npos) << fit.output;
  // the model's own curve fitted back: one residual row per datum, each near zero
  std::ifstream in(table);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "phi,gdot,eta_f,k_n,sigma_xy,sigma_xy_model,residual_sigma,P,P_model,residual_P");
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 10u) << line;
    EXPECT_LT(std::fabs(std::stod(cells[6])), 1e-3) << line;
  }
  EXPECT_GE(rows, 20);
  std::remove(table.c_str());
  std::remove(data.c_str());
}

TEST(Cli, ParamsPrintsEveryKey) {
  const ToolRun r = run_tool("params --set alpha_QS=0.5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\nalpha_QS = 0.5"), std::string::npos);
  EXPECT_NE(r.output.find("\nfriction_model = pdf"), std::string::npos);
}

TEST(Cli, BadInputGivesClearErrors) {
  ToolRun r = run_tool("flow --phi 0.5 --set phi_q=1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("unknown key 'phi_q'"), std::string::npos) << r.output;
  r = run_tool("flow --phi 0.5 --set k_n=stiff");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("value 'stiff' for key 'k_n' is not a finite number"),
            std::string::npos)
      << r.output;
  r = run_tool("flow --phi 1.2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("volume fraction 1.2 is out of range (0, 1)"), std::string::npos)
      << r.output;
  r = run_tool("flows");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown command 'flows'"), std::string::npos) << r.output;
  r = run_tool("fit --data /nonexistent/data.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot read data file"), std::string::npos) << r.output;
}

}  // namespace

TEST(Cli, VersionIsTheProjectVersion) {
  const ToolRun run = run_tool("--version");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.first_line(), std::string("lubeclm-model ") + LUBECLM_VERSION + " (lubricate/clm)");
}
