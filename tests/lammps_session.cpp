// SPDX-License-Identifier: GPL-2.0-only
#include "lammps_session.h"

#define LAMMPS_LIB_MPI 1
#include "library.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

LammpsSession::LammpsSession(MPI_Comm comm) : lmp_(nullptr)
{
  const char *args[] = {"lmp", "-log", "none", "-screen", "none", "-nocite"};
  lmp_ = lammps_open(6, const_cast<char **>(args), comm, nullptr);
  if (!lmp_) throw std::runtime_error("could not create a LAMMPS instance");
  run(std::string("plugin load ") + LUBECLM_PLUGIN_FILE);
}

LammpsSession::~LammpsSession()
{
  lammps_close(lmp_);
}

std::string LammpsSession::error_of(const std::string &commands)
{
  lammps_commands_string(lmp_, commands.c_str());
  if (!lammps_has_error(lmp_)) return "";
  char buf[2048];
  lammps_get_last_error_message(lmp_, buf, sizeof(buf));
  return buf;
}

void LammpsSession::run(const std::string &commands)
{
  const std::string err = error_of(commands);
  if (!err.empty()) throw std::runtime_error("LAMMPS error: " + err);
}

std::vector<double> LammpsSession::gather(const std::string &name, int count)
{
  std::vector<double> data(static_cast<size_t>(natoms()) * count);
  lammps_gather_atoms(lmp_, name.c_str(), 1, count, data.data());
  return data;
}

bool has_omp_style()
{
  LammpsSession probe;
  return lammps_has_style(probe.handle(), "pair", "lubricate/clm/omp");
}

std::vector<double> LammpsSession::gather_output(const std::string &name, int count)
{
  std::vector<double> data(static_cast<size_t>(natoms()) * count);
  lammps_gather(lmp_, name.c_str(), 1, count, data.data());
  if (lammps_has_error(lmp_)) {
    char buf[2048];
    lammps_get_last_error_message(lmp_, buf, sizeof(buf));
    throw std::runtime_error(std::string("LAMMPS error: ") + buf);
  }
  return data;
}

std::vector<int> LammpsSession::gather_int(const std::string &name)
{
  std::vector<int> data(static_cast<size_t>(natoms()));
  lammps_gather_atoms(lmp_, name.c_str(), 0, 1, data.data());
  return data;
}

double LammpsSession::thermo(const std::string &keyword)
{
  return lammps_get_thermo(lmp_, keyword.c_str());
}

double LammpsSession::variable(const std::string &name)
{
  // lammps_get_thermo() knows only the built-in thermo keywords, not v_name
  auto *value = static_cast<double *>(lammps_extract_variable(lmp_, name.c_str(), nullptr));
  if (!value) throw std::runtime_error("no equal-style variable " + name);
  const double result = *value;
  lammps_free(value);
  return result;
}

long LammpsSession::natoms()
{
  return static_cast<long>(lammps_get_natoms(lmp_));
}

double max_relative_difference(const std::vector<double> &a, const std::vector<double> &b)
{
  if (a.size() != b.size()) return INFINITY;
  double scale = 0.0, diff = 0.0;
  for (size_t k = 0; k < a.size(); k++) {
    scale = std::max(scale, std::fabs(b[k]));
    diff = std::max(diff, std::fabs(a[k] - b[k]));
  }
  return scale > 0.0 ? diff / scale : diff;
}

const char *const SPRING_COMPUTES =
    "compute lubeclm_pl all pair/local p5 p4\n"
    "compute lubeclm_springs all reduce sum c_lubeclm_pl[1] c_lubeclm_pl[2] inputs local\n";

ShearedState sheared_state(LammpsSession &lmp, double erate)
{
  ShearedState s{lmp.gather("x", 3), lmp.gather("v", 3), lmp.gather("omega", 3), lmp.gather("f", 3)};
  const std::vector<int> image = lmp.gather_int("image");
  double lo[3], hi[3], xy, yz, xz;
  int periodic[3], changed;
  lammps_extract_box(lmp.handle(), lo, hi, &xy, &yz, &xz, periodic, &changed);
  const double len[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  for (size_t i = 0; i < image.size(); i++) {
    // image flags: 10 bits per dimension, offset 512 (LAMMPS_SMALLBIG)
    const int ix = (image[i] & 1023) - 512, iy = ((image[i] >> 10) & 1023) - 512,
              iz = (image[i] >> 20) - 512;
    s.x[3 * i] += ix * len[0] + iy * xy + iz * xz;
    s.x[3 * i + 1] += iy * len[1] + iz * yz;
    s.x[3 * i + 2] += iz * len[2];
    s.v[3 * i] += iy * erate * len[1];
  }
  if (lammps_has_id(lmp.handle(), "compute", "lubeclm_springs")) {
    auto *sums = static_cast<double *>(
        lammps_extract_compute(lmp.handle(), "lubeclm_springs", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR));
    if (sums) {
      s.frictional = sums[0];
      s.spring_force = sums[1];
    }
  }
  return s;
}

void expect_identical(const ShearedState &a, const ShearedState &b)
{
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.f, b.f);
}
