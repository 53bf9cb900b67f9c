// SPDX-License-Identifier: GPL-2.0-only
/* A LAMMPS instance driven through the C library interface, with the
   lubricate/clm plugin loaded: the tests talk to the real LAMMPS. */
#ifndef LUBECLM_TESTS_LAMMPS_SESSION_H
#define LUBECLM_TESTS_LAMMPS_SESSION_H

#include <mpi.h>

#include <string>
#include <vector>

class LammpsSession {
 public:
  explicit LammpsSession(MPI_Comm comm = MPI_COMM_WORLD);
  ~LammpsSession();
  LammpsSession(const LammpsSession &) = delete;
  LammpsSession &operator=(const LammpsSession &) = delete;

  // run commands (one or several lines); a LAMMPS error throws std::runtime_error
  void run(const std::string &commands);
  // run commands and return the LAMMPS error message ("" when there was none)
  std::string error_of(const std::string &commands);

  // per-atom property (x, v, f, omega, torque, radius, ...) ordered by atom ID
  std::vector<double> gather(const std::string &name, int count);
  std::vector<int> gather_int(const std::string &name);
  // per-atom output of a fix or compute (f_ID, c_ID) ordered by atom ID
  std::vector<double> gather_output(const std::string &name, int count);
  double thermo(const std::string &keyword);
  double variable(const std::string &name);    // an equal-style variable, evaluated now
  long natoms();
  void *handle() const { return lmp_; }

 private:
  void *lmp_;
};

// whether the plugin registers lubricate/clm/omp (LAMMPS built with OPENMP), asked of a session
// of its own that is closed before the caller opens the next: with the probe still open, the
// next session's plugin load left pair_style lubricate/clm unknown there (LAMMPS 4 Feb 2025)
bool has_omp_style();

// Per-atom state of a sheared run (fix deform xy erate ... remap v), with the
// positions unwrapped and the Lees-Edwards velocity jumps undone, so that runs
// whose atoms crossed a boundary at different steps compare.
struct ShearedState {
  std::vector<double> x, v, omega, f;
  // with SPRING_COMPUTES defined before the run: the number of frictional contacts and the
  // sum of their |F_t| (compute pair/local p5, p4), so that a comparison of runs can assert
  // that the compared state has contact history to lose (-1: not counted)
  double frictional = -1.0, spring_force = -1.0;
};
ShearedState sheared_state(LammpsSession &lmp, double erate);
extern const char *const SPRING_COMPUTES;

// Two sheared states equal bit for bit (gtest expectations on x, v, omega, f).
void expect_identical(const ShearedState &a, const ShearedState &b);

// Largest |a_k - b_k| relative to the largest |b_k|.
double max_relative_difference(const std::vector<double> &a, const std::vector<double> &b);

#endif
