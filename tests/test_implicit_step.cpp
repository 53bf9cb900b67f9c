// SPDX-License-Identifier: GPL-2.0-only
// fix nve/sphere/clm, the implicit lubrication step, inside LAMMPS:
// - its self resistance output against the analytic Jeffrey & Onishi X11A and Y11A;
// - one step of two and three spheres along oblique normals against a dense solve by hand;
// - a driven approach against the quasi-static solution at a step far beyond the explicit
//   limit (where nve/sphere fails, the control);
// - linear momentum of a sheared frictional packing over strain 1 (y and z to round-off, x
//   changed only by the Lees-Edwards shifts of spheres crossing the y face), both parts;
// - angular momentum of an isolated cluster: to round-off with central forces (the normal
//   law, frictionless contacts), to the law's O(h) with the full law and friction;
// - the invariants: newton on == off, 1 rank == 2 ranks, /omp == serial, restart;
// - its errors and the non-convergence error.

#include "jeffrey_onishi_reference.h"
#include "lammps_session.h"

#include "library.h"

#include <gtest/gtest.h>

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace JeffreyOnishiReference;

namespace {

const double PI = 3.14159265358979323846;

bool is_rank0()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

// the rows of a fix ave/time file (comment lines skipped)
std::vector<std::vector<double>> read_rows(const std::string &file)
{
  std::vector<std::vector<double>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<double> row;
    for (double v; words >> v;) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

// Three spheres: 1 (a = 0.5) at the origin, 2 (a = 0.7) on +x at gap h12, 3 (a = 0.5) on +y
// at gap h13. The velocity block of R_11 (per-atom output, force per velocity) is
// 6 pi eta a_1 [X11A(7/5, xi_12) xx + Y11A(7/5, xi_12) (yy + zz) + X11A(1, xi_13) yy +
// Y11A(1, xi_13) (xx + zz)] with implicit full; with implicit normal (the default) its squeeze
// part alone.
TEST(ImplicitStep, SelfResistanceIsTheJeffreyOnishiSum)
{
  if (!is_rank0()) return;
  const double a1 = 0.5, a2 = 0.7, a3 = 0.5, h12 = 0.01, h13 = 0.02, eta = 2.0;
  const double x12 = 6 * PI * eta * a1 * X11A(a2 / a1, 2 * h12 / (a1 + a2));
  const double y12 = 6 * PI * eta * a1 * Y11A(a2 / a1, 2 * h12 / (a1 + a2));
  const double x13 = 6 * PI * eta * a1 * X11A(1.0, 2 * h13 / (a1 + a3));
  const double y13 = 6 * PI * eta * a1 * Y11A(1.0, 2 * h13 / (a1 + a3));
  // "" is the default, which must be the squeeze part alone
  for (const std::string part : {"full", "normal", ""}) {
    LammpsSession lmp(MPI_COMM_SELF);
    lmp.run("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
            "region box block -6 6 -6 6 -6 6\ncreate_box 2 box\ncreate_atoms 1 single 0 0 0");
    lmp.run("create_atoms 2 single " + std::to_string(a1 + a2 + h12) + " 0 0");
    lmp.run("create_atoms 1 single 0 " + std::to_string(a1 + a3 + h13) + " 0");
    lmp.run("set atom 2 diameter 1.4\nset group all density 1.0\ncomm_modify vel yes\n"
            "neighbor 0.5 bin\npair_style lubricate/clm " + std::to_string(eta) +
            "\npair_coeff * * 1000 500 1.0 1.0\nfix int all nve/sphere/clm" +
            (part.empty() ? "" : " implicit " + part) + "\nrun 0 post no");
    const std::vector<double> s = lmp.gather_output("f_int", 6);
    const bool full = part == "full";
    const double xx = x12 + (full ? y13 : 0.0), yy = x13 + (full ? y12 : 0.0);
    const double zz = full ? y12 + y13 : 0.0;
    EXPECT_NEAR(s[0], xx, 1e-10 * xx) << part;
    EXPECT_NEAR(s[1], yy, 1e-10 * yy) << part;
    EXPECT_NEAR(s[2], zz, 1e-10 * x12) << part;
    for (int k = 3; k < 6; k++) EXPECT_NEAR(s[k], 0.0, 1e-12 * x12) << part << " " << k;
    // sphere 2 sees only its pair with 1 (the pair 2-3 is beyond h_max); for the symmetric
    // gap a_2 X22A = a_1 X11A and a_2 Y22A = a_1 Y11A
    EXPECT_NEAR(s[6], x12, 1e-10 * x12) << part;
    EXPECT_NEAR(s[7], full ? y12 : 0.0, 1e-10 * x12) << part;
    // the scalar: the largest dt trace(R_ii^vv)/m_i (sphere 1: dt = 0.005)
    const double m1 = 4.0 / 3.0 * PI * a1 * a1 * a1;
    lmp.run("variable ratio equal f_int");
    const double expected = 0.005 * (xx + yy + zz) / m1;
    EXPECT_NEAR(lmp.variable("ratio"), expected, 1e-9 * expected) << part;
  }
}

// One step of the scheme written out by hand for equal spheres (a = 0.5, m = 4/3 pi a^3) with
// the squeeze alone (pair resistance normal): each pair (i, j) at unit normal n and resistance
// c = 6 pi eta a X11A(1, h/a) adds c (e_i - e_j)(e_i - e_j)^T (x) n n to R and -c n n.(v_i - v_j)
// to the force of i. The fix's scheme: dU = (M + dt R)^-1 dt F from the forces at the start
// (its setup), v(1/2) = v + dU/2, x(1) = x + dt v(1/2), forces at x(1), v(1/2); dU' the same
// solve there, v(1) = v(1/2) + dU'/2. The 3N x 3N systems are solved here densely (Gaussian
// elimination with pivoting), independent of the fix's conjugate gradients.
struct HandSpheres {
  std::vector<std::array<double, 3>> x, v;
};

std::vector<double> dense_solve(std::vector<std::vector<double>> A, std::vector<double> b)
{
  const size_t n = b.size();
  for (size_t c = 0; c < n; c++) {
    size_t pivot = c;
    for (size_t r = c + 1; r < n; r++)
      if (std::fabs(A[r][c]) > std::fabs(A[pivot][c])) pivot = r;
    std::swap(A[c], A[pivot]);
    std::swap(b[c], b[pivot]);
    for (size_t r = c + 1; r < n; r++) {
      const double factor = A[r][c] / A[c][c];
      for (size_t k = c; k < n; k++) A[r][k] -= factor * A[c][k];
      b[r] -= factor * b[c];
    }
  }
  std::vector<double> out(n);
  for (size_t c = n; c-- > 0;) {
    double sum = b[c];
    for (size_t k = c + 1; k < n; k++) sum -= A[c][k] * out[k];
    out[c] = sum / A[c][c];
  }
  return out;
}

// the kick dU of the state s, for the pairs within the lubrication range h_max = 0.05 a
std::vector<double> hand_kick(const HandSpheres &s, double dt, double eta, double a, double mass)
{
  const size_t n = s.x.size();
  std::vector<std::vector<double>> A(3 * n, std::vector<double>(3 * n, 0.0));
  std::vector<double> rhs(3 * n, 0.0);
  for (size_t k = 0; k < 3 * n; k++) A[k][k] = mass;
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++) {
      double d[3], r = 0.0;
      for (int k = 0; k < 3; k++) {
        d[k] = s.x[i][k] - s.x[j][k];
        r += d[k] * d[k];
      }
      r = std::sqrt(r);
      const double h = r - 2 * a;
      if (h >= 0.05 * a) continue;
      const double c = 6 * PI * eta * a * X11A(1.0, h / a);
      double nrm[3], w = 0.0;
      for (int k = 0; k < 3; k++) {
        nrm[k] = d[k] / r;
        w += nrm[k] * (s.v[i][k] - s.v[j][k]);
      }
      for (int k = 0; k < 3; k++) {
        rhs[3 * i + k] -= dt * c * w * nrm[k];
        rhs[3 * j + k] += dt * c * w * nrm[k];
        for (int l = 0; l < 3; l++) {
          const double block = dt * c * nrm[k] * nrm[l];
          A[3 * i + k][3 * i + l] += block;
          A[3 * j + k][3 * j + l] += block;
          A[3 * i + k][3 * j + l] -= block;
          A[3 * j + k][3 * i + l] -= block;
        }
      }
    }
  return dense_solve(A, rhs);
}

TEST(ImplicitStep, ObliqueStepsEqualADenseHandSolve)
{
  if (!is_rank0()) return;
  // dt 2.4 times m/c of the closest pair (c = 126 at h = 0.01): past the explicit limit
  const double a = 0.5, eta = 1.0, dt = 1e-2, mass = 4.0 / 3.0 * PI * a * a * a;
  // two spheres along an oblique normal, then a third touching the first along another; the
  // pair 2-3 is beyond the lubrication range
  const double n12[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3}, n13[3] = {-2.0 / 7, 3.0 / 7, -6.0 / 7};
  HandSpheres three;
  three.x = {{0.0, 0.0, 0.0}, {0, 0, 0}, {0, 0, 0}};
  for (int k = 0; k < 3; k++) {
    three.x[1][k] = (1.0 + 0.01) * n12[k];
    three.x[2][k] = (1.0 + 0.015) * n13[k];
  }
  three.v = {{0.3, -0.2, 0.1}, {-0.1, 0.25, -0.3}, {0.2, 0.1, 0.4}};
  for (const size_t count : {size_t(2), size_t(3)}) {
    HandSpheres s{{three.x.begin(), three.x.begin() + count}, {three.v.begin(), three.v.begin() + count}};
    // the fix's step, by hand
    const std::vector<double> kick0 = hand_kick(s, dt, eta, a, mass);
    HandSpheres half = s;
    for (size_t i = 0; i < count; i++)
      for (int k = 0; k < 3; k++) {
        half.v[i][k] += 0.5 * kick0[3 * i + k];
        half.x[i][k] += dt * half.v[i][k];
      }
    const std::vector<double> kick1 = hand_kick(half, dt, eta, a, mass);
    std::vector<double> v1(3 * count), x1(3 * count);
    for (size_t i = 0; i < count; i++)
      for (int k = 0; k < 3; k++) {
        v1[3 * i + k] = half.v[i][k] + 0.5 * kick1[3 * i + k];
        x1[3 * i + k] = half.x[i][k];
      }
    // and LAMMPS's
    for (const std::string part : {"normal", "full"}) {
      LammpsSession lmp(MPI_COMM_SELF);
      std::ostringstream in;
      in.precision(17);
      in << "units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
            "region box block -6 6 -6 6 -6 6\ncreate_box 1 box\n";
      for (size_t i = 0; i < count; i++)
        in << "create_atoms 1 single " << s.x[i][0] << " " << s.x[i][1] << " " << s.x[i][2] << "\n";
      in << "set group all density 1.0\ncomm_modify vel yes\nneighbor 0.5 bin\n";
      for (size_t i = 0; i < count; i++)
        in << "set atom " << i + 1 << " vx " << s.v[i][0] << " vy " << s.v[i][1] << " vz "
           << s.v[i][2] << "\n";
      in << "pair_style lubricate/clm " << eta << " resistance normal\n"
            "pair_coeff * * 1000 500 0.0 1.0\nfix int all nve/sphere/clm implicit " << part
         << " tol 1e-14 maxiter 100\ntimestep " << dt << "\nthermo 0\nrun 1 post no";
      lmp.run(in.str());
      const std::vector<double> x = lmp.gather("x", 3), v = lmp.gather("v", 3);
      double vscale = 0.0;
      for (size_t k = 0; k < 3 * count; k++) vscale = std::max(vscale, std::fabs(v1[k] - s.v[k / 3][k % 3]));
      ASSERT_GT(vscale, 1e-3) << "the step must change the velocities";
      for (size_t k = 0; k < 3 * count; k++) {
        EXPECT_NEAR(v[k], v1[k], 1e-10 * vscale) << count << " spheres, " << part << ", " << k;
        EXPECT_NEAR(x[k], x1[k], 1e-13) << count << " spheres, " << part << ", " << k;
      }
    }
  }
}

// Sphere 1 pushed by a constant force F towards sphere 2 (held still): quasi-statically
// dh/dt = -F / c(h), c = 6 pi eta a X11A(1, h / a) for equal spheres, so the time from h0 to
// h1 is the integral of c(h)/F dh (h0 inside the lubrication range h_max = 0.05 d_ij = 0.025).
// Run for that time at a step 20 times the explicit limit m/c(h1): the implicit fix ends at
// h1; nve/sphere does not (it overshoots into contact, or loses the atom).
struct DrivenState {
  double gap;
  double fluid_virial_xx;    // compute stress/clm's fluid xx times the volume
  double pair_virial_xx;     // compute pressure NULL pair's xx times the volume
};

DrivenState driven_gap(const std::string &integrator, double dt, int steps, double force)
{
  DrivenState out{};
  {
    LammpsSession lmp(MPI_COMM_SELF);
    lmp.run("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
            "region box block -6 6 -6 6 -6 6\ncreate_box 1 box\ncreate_atoms 1 single 0 0 0\n"
            "create_atoms 1 single 1.02 0 0\nset group all density 1.0\ncomm_modify vel yes\n"
            "neighbor 0.5 bin\npair_style lubricate/clm 1.0 hmin 1e-4\n"
            "pair_coeff * * 1000 500 0.0 1.0\ngroup mover id 1\n"
            "fix int mover " + integrator + "\nfix push mover addforce " + std::to_string(force) +
            " 0.0 0.0\ntimestep " + std::to_string(dt) + "\ncompute s all stress/clm\n"
            "compute p all pressure NULL pair\n"
            "variable fluid equal c_s[2][1]*vol\nvariable pair equal c_p[1]*vol\n"
            "thermo_style custom step v_fluid v_pair\nthermo 0");
    lmp.run("run " + std::to_string(steps) + " post no");
    const std::vector<double> x = lmp.gather("x", 3);
    out.gap = x[3] - x[0] - 1.0;
    out.fluid_virial_xx = lmp.variable("fluid");
    out.pair_virial_xx = lmp.variable("pair");
  }
  return out;
}

TEST(ImplicitStep, DrivenApproachFollowsTheQuasiStaticGapBeyondTheExplicitStep)
{
  if (!is_rank0()) return;
  const double a = 0.5, eta = 1.0, force = 0.05, h0 = 0.02, h1 = 0.005;
  const double m = 4.0 / 3.0 * PI * a * a * a;
  auto c = [&](double h) { return 6 * PI * eta * a * X11A(1.0, h / a); };
  // Simpson's rule on [h1, h0]
  const int n = 2000;
  double time = 0.0;
  for (int k = 0; k <= n; k++) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    time += w * c(h1 + (h0 - h1) * k / n);
  }
  time *= (h0 - h1) / (3.0 * n) / force;
  const double dt = 20.0 * m / c(h1);
  const int steps = static_cast<int>(std::lround(time / dt));
  ASSERT_GE(steps, 20);
  for (const std::string part : {"normal", "full"}) {
    const DrivenState implicit =
        driven_gap("nve/sphere/clm implicit " + part, time / steps, steps, force);
    std::printf("quasi-static: gap %.4g -> %.4g in t = %.4g; %d steps of dt = %.3g "
                "(20 m/c(h1)): implicit %s %.5g; fluid virial xx %.6g (pair %.6g, r F %.6g)\n",
                h0, h1, time, steps, time / steps, part.c_str(), implicit.gap,
                implicit.fluid_virial_xx, implicit.pair_virial_xx, (1.0 + implicit.gap) * force);
    EXPECT_NEAR(implicit.gap, h1, 0.05 * h1) << part;
    // the stress is that of the force the spheres felt: the lubrication balances the push,
    // so the pair's virial is r F (the implicit force at the gap of the step, not the
    // lubrication of the step's start velocity at its end gap), in the fluid part
    const double rf = (1.0 + implicit.gap) * force;
    EXPECT_NEAR(implicit.fluid_virial_xx, rf, 5e-4 * rf) << part;
    EXPECT_NEAR(implicit.pair_virial_xx, implicit.fluid_virial_xx, 1e-12 * rf) << part;
  }
  double explicit_gap = 0.0;
  try {
    explicit_gap = driven_gap("nve/sphere", time / steps, steps, force).gap;
  } catch (const std::runtime_error &e) {    // e.g. lost atoms: the explicit step blew up
    std::printf("explicit nve/sphere at the same step: %s\n", e.what());
    return;
  }
  std::printf("explicit nve/sphere at the same step: %.5g\n", explicit_gap);
  EXPECT_FALSE(std::fabs(explicit_gap - h1) < 0.5 * h1) << "the control should fail";
}

// A sheared packing of 400 spheres at phi 0.55, made once (packings made on different rank
// counts differ), for the momentum test and the invariants.
const std::string packing_data = "implicit_step_packing.data";

class PackingEnvironment : public ::testing::Environment {
 public:
  void SetUp() override
  {
    LammpsSession lmp;
    lmp.run("variable N equal 400\nvariable phi equal 0.55\nvariable seed equal 777\ninclude " +
            std::string(LUBECLM_SOURCE_DIR) + "/examples/shear/in.packing\nwrite_data " +
            packing_data);
  }
};
const auto *packing_environment = ::testing::AddGlobalTestEnvironment(new PackingEnvironment);

std::string start_of(const std::string &newton)
{
  return "newton " + newton +
      "\nunits lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
      "read_data " + packing_data + "\n";
}
// lubrication and contacts with friction (F_CL 0.05: most contacts above it), from the
// affine flow
std::string model_of(const std::string &style)
{
  return "pair_style " + style + " 1.0\npair_coeff * * 1.0e5 2.857e4 1.0 0.05\n"
      "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
      "velocity all ramp vx 0.0 $(0.5*ly) y 0.0 $(ly) sum yes\n";
}
std::string shear_with(const std::string &integrator)
{
  return "fix integrate all " + integrator +
      "\nfix shear all deform 1 xy erate 0.5 remap v\ntimestep 2e-4\nthermo 0\n";
}
const std::string SHEAR = shear_with("nve/sphere/clm");

// Linear momentum over strain 1 (10^4 steps of 2e-4 at erate 0.5) with box flips, every
// step: sum m v_y and sum m v_z stay at round-off (the test asks 1e-10 of N m gdot d; the
// scheme it replaced drifted to 5e-2 of it), and sum m (v_x + gdot L_y iy) - the x momentum
// with the Lees-Edwards shift of each crossing of the y face undone - stays at its start.
TEST(ImplicitStepPhysics, LinearMomentumOfAShearedFrictionalPacking)
{
  for (const std::string part : {"normal", "full"}) {
    const std::string file = "implicit_step_momentum_" + part + ".dat";
    {
      LammpsSession lmp;
      lmp.run(start_of("on") + model_of("lubricate/clm") + SHEAR);
      lmp.run("unfix integrate\nfix integrate all nve/sphere/clm implicit " + part + "\n"
              "unfix shear\nfix shear all deform 1 xy erate 0.5 remap v flip yes\n"
              "fix flipv all flipv/clm\n"
              "compute iy all property/atom iy\n"
              "variable px atom mass*(vx+0.5*ly*c_iy)\nvariable py atom mass*vy\n"
              "variable pz atom mass*vz\ncompute p all reduce sum v_px v_py v_pz\n"
              "compute c all contacts/clm\n"
              "fix out all ave/time 1 1 1 c_p[1] c_p[2] c_p[3] c_c[2] format \" %.17g\" file " + file);
      lmp.run("run 10000 post no");
    }
    if (!is_rank0()) continue;
    const auto rows = read_rows(file);
    std::remove(file.c_str());
    ASSERT_EQ(rows.size(), 10001u) << part;
    const double m = PI / 6.0, scale = 400 * m * 0.5 * 1.0;    // N m gdot d
    double worst_yz = 0.0, worst_x = 0.0, most_frictional = 0.0;
    for (const auto &row : rows) {
      worst_yz = std::max({worst_yz, std::fabs(row[2]), std::fabs(row[3])});
      worst_x = std::max(worst_x, std::fabs(row[1] - rows[0][1]));
      most_frictional = std::max(most_frictional, row[4]);
    }
    std::printf("implicit %s: largest |sum m v_y|, |sum m v_z| = %.3g, |change of the x "
                "momentum| = %.3g (N m gdot d = %.3g); frictional Z up to %.3g\n",
                part.c_str(), worst_yz, worst_x, scale, most_frictional);
    EXPECT_GT(most_frictional, 0.5) << "frictional contacts active";
    EXPECT_LT(worst_yz, 1e-10 * scale) << part;
    EXPECT_LT(worst_x, 1e-10 * scale) << part;
  }
}

// An isolated cluster of 18 spheres (two sizes) touching or nearly touching in a large box,
// with random velocities and spins, for 2000 steps at 4.5 times the explicit squeeze limit.
// Angular momentum about the origin, L = sum m x x v + I omega, every step:
// - central forces (resistance normal, frictionless contacts): conserved to the solver's
//   tolerance (here 1e-12: its residual is the only torque left), for both implicit parts;
// - the full law with friction: its pair torques are exact only to O(h) (the lever arms are
//   the radii, not half the centre distance), so L drifts as much as the explicit integrator
//   at a resolved step lets it (the comparison) and no more.
struct ClusterRun {
  std::vector<double> L;    // |L - L(0)| per step
  double scale = 0.0;       // sum |m x x v| + |I omega| at the start
};

ClusterRun cluster_run(const std::string &law, double fcl, const std::string &integrator,
                       double dt, int steps)
{
  const std::string file = "implicit_step_cluster.dat";
  ClusterRun out;
  {
    LammpsSession lmp(MPI_COMM_SELF);
    lmp.run("units lj\natom_style sphere\natom_modify map array\nboundary f f f\n"
            "region box block -10 10 -10 10 -10 10\ncreate_box 2 box\n"
            "lattice sc $(1.0/1.002^3)\nregion blob block 0 2.5 0 2.5 0 1.5\n"
            "create_atoms 1 region blob\nset type 1 diameter 1.0\n"
            "group big id 2 6 10 14 18\nset group big type 2\nset type 2 diameter 1.003\n"
            "set group all density 1.0\ncomm_modify vel yes\nneighbor 0.2 bin\n"
            "neigh_modify delay 0 every 1 check yes\n"
            "pair_style lubricate/clm 1.0 resistance " + law +
            "\npair_coeff * * 1.0e4 2857.0 1.0 " + std::to_string(fcl) +
            "\nvelocity all create 0.002 4928 dist gaussian mom no rot no\n"
            "variable wx atom 0.2*normal(0,1,31)\nvariable wy atom 0.2*normal(0,1,32)\n"
            "variable wz atom 0.2*normal(0,1,33)\nset group all omega v_wx v_wy v_wz\n"
            "compute w all property/atom omegax omegay omegaz\n"
            "variable lx atom mass*(y*vz-z*vy)+0.4*mass*radius^2*c_w[1]\n"
            "variable ly atom mass*(z*vx-x*vz)+0.4*mass*radius^2*c_w[2]\n"
            "variable lz atom mass*(x*vy-y*vx)+0.4*mass*radius^2*c_w[3]\n"
            "variable sx atom abs(mass*(y*vz-z*vy))+abs(0.4*mass*radius^2*c_w[1])\n"
            "compute L all reduce sum v_lx v_ly v_lz v_sx\n"
            "fix integrate all " + integrator + "\ntimestep " + std::to_string(dt) +
            "\nthermo 0\nfix out all ave/time 1 1 1 c_L[1] c_L[2] c_L[3] c_L[4] format \" %.17g\" file " + file);
    lmp.run("run " + std::to_string(steps) + " post no");
  }
  const auto rows = read_rows(file);
  std::remove(file.c_str());
  out.scale = rows.at(0).at(4);
  for (const auto &row : rows) {
    double d2 = 0.0;
    for (int k = 1; k <= 3; k++) d2 += (row[k] - rows[0][k]) * (row[k] - rows[0][k]);
    out.L.push_back(std::sqrt(d2));
  }
  return out;
}

TEST(ImplicitStepPhysics, AngularMomentumOfAnIsolatedCluster)
{
  if (!is_rank0()) return;
  // the explicit squeeze limit of two small spheres: m_red / X(h_min) = 1.1e-4; the contact
  // limit 0.2 sqrt(m_red/kn) = 1e-3
  const double dt = 5e-4;
  for (const std::string part : {"normal", "full"}) {
    const ClusterRun central =
        cluster_run("normal", 1e10, "nve/sphere/clm tol 1e-12 implicit " + part, dt, 2000);
    const double worst = *std::max_element(central.L.begin(), central.L.end());
    std::printf("central forces, implicit %s: largest |L - L0| = %.3g of %.3g\n", part.c_str(),
                worst, central.scale);
    EXPECT_LT(worst, 1e-11 * central.scale) << part;
  }
  // the full law with friction: implicit beyond the explicit limit against explicit at a
  // twentieth of that limit, over the same time
  const ClusterRun implicit = cluster_run("jo", 1e-4, "nve/sphere/clm implicit full", dt, 2000);
  const ClusterRun reference = cluster_run("jo", 1e-4, "nve/sphere", dt / 100, 200000);
  const double law = reference.L.back(), ours = implicit.L.back();
  std::printf("full law with friction: |L - L0| = %.3g (implicit), %.3g (explicit, dt/100), "
              "of %.3g\n", ours, law, implicit.scale);
  EXPECT_GT(law, 1e-10 * implicit.scale) << "the law's own O(h) torque is there to compare";
  EXPECT_LT(ours, 2.0 * law + 1e-12 * implicit.scale);
}

// Convergence against the explicit integrator below its limit, on the same start (the packing
// sheared to strain 0.05; frictionless, kn 1e4, gdot 0.05, the examples' spheres): eta_r and
// its fluid and contact parts averaged over every step of strain 0.02. At dt 2e-4 (1.8 times
// the explicit squeeze limit, a fifth of the contact limit) eta_r is within 0.01 % of explicit
// at 1e-5 and each part within 0.5 % of eta_r; the parts' error is first order (it halves
// with dt: the step-to-step shift between fluid and contact stress of overlapping pairs,
// which velocity Verlet has as well).
struct WindowAverages {
  double eta_r, fluid, contact;
};

const std::string converged_start = "implicit_step_converged.restart";

WindowAverages window_average(const std::string &integrator, double dt)
{
  const int steps = static_cast<int>(std::lround(0.4 / dt));
  const std::string file = "implicit_step_window.dat";
  {
    LammpsSession lmp;
    lmp.run("read_restart " + converged_start + "\ncomm_modify vel yes\nreset_timestep 0\n"
            "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
            "fix integrate all " + integrator +
            "\nfix shear all deform 1 xy erate 0.05 remap v flip yes\nfix flipv all flipv/clm\n"
            "timestep " + std::to_string(dt) + "\nthermo 0\ncompute s all stress/clm\n"
            "variable eta_r equal c_s[3]\nvariable fluid equal -c_s[2][4]/0.05\n"
            "variable contact equal -c_s[3][4]/0.05\n"
            "fix avg all ave/time 1 " + std::to_string(steps) + " " + std::to_string(steps) +
            " v_eta_r v_fluid v_contact format \" %.17g\" file " + file + "\n"
            "run " + std::to_string(steps) + " post no");
  }
  WindowAverages out{0.0, 0.0, 0.0};
  if (is_rank0()) {
    const auto rows = read_rows(file);
    std::remove(file.c_str());
    out = {rows.at(0).at(1), rows.at(0).at(2), rows.at(0).at(3)};
  }
  return out;
}

TEST(ImplicitStepPhysics, ConvergesToTheExplicitStepBelowItsLimit)
{
  {
    LammpsSession lmp;
    lmp.run(start_of("on") +
            "pair_style lubricate/clm 1.0\npair_coeff * * 1.0e4 2857.0 1.0 1.0e10\n"
            "neighbor 0.1 bin\nneigh_modify delay 0 every 1 check yes\n"
            "velocity all ramp vx 0.0 $(0.05*ly) y 0.0 $(ly) sum no\n"
            "fix integrate all nve/sphere/clm\n"
            "fix shear all deform 1 xy erate 0.05 remap v flip yes\nfix flipv all flipv/clm\n"
            "timestep 2e-4\nthermo 0\nrun 5000 post no\nwrite_restart " + converged_start);
  }
  const WindowAverages reference = window_average("nve/sphere", 1e-5);
  const WindowAverages step1 = window_average("nve/sphere/clm", 1e-4);
  const WindowAverages step2 = window_average("nve/sphere/clm", 2e-4);
  if (!is_rank0()) return;
  std::remove(converged_start.c_str());
  auto report = [&](const char *what, const WindowAverages &a) {
    std::printf("%s: eta_r %.6g (%+.3g %%), fluid %.6g (%+.3g %% of eta_r), contact %.6g "
                "(%+.3g %% of eta_r)\n", what, a.eta_r,
                100 * (a.eta_r - reference.eta_r) / reference.eta_r, a.fluid,
                100 * (a.fluid - reference.fluid) / reference.eta_r, a.contact,
                100 * (a.contact - reference.contact) / reference.eta_r);
  };
  report("explicit dt 1e-5", reference);
  report("implicit dt 1e-4", step1);
  report("implicit dt 2e-4", step2);
  const double scale = reference.eta_r;
  EXPECT_LT(std::fabs(step2.eta_r - reference.eta_r), 1e-4 * scale);
  EXPECT_LT(std::fabs(step2.fluid - reference.fluid), 5e-3 * scale);
  EXPECT_LT(std::fabs(step2.contact - reference.contact), 5e-3 * scale);
  // first order: the parts' error halves with the step
  const double ratio = (step2.fluid - reference.fluid) / (step1.fluid - reference.fluid);
  std::printf("fluid part's error, dt 2e-4 over dt 1e-4: %.3g\n", ratio);
  EXPECT_GT(ratio, 1.6);
  EXPECT_LT(ratio, 2.5);
}

// newton on == off, 1 rank == 2 ranks, /omp == serial: to the solver's tolerance (here 1e-12;
// the default 1e-5 keeps the velocities' change of a step to 1e-5)
const std::string TIGHT = shear_with("nve/sphere/clm tol 1e-12");

ShearedState sheared(MPI_Comm comm, const std::string &newton, const std::string &style,
                     const std::string &shear = TIGHT, int steps = 1000)
{
  LammpsSession lmp(comm);
  if (style == "lubricate/clm/omp") lmp.run("package omp 2");
  lmp.run(start_of(newton) + model_of(style) + SPRING_COMPUTES + shear + "run " +
          std::to_string(steps) + " post no");
  return sheared_state(lmp, 0.5);
}

TEST(ImplicitStep, NewtonOnAndOffAgree)
{
  const ShearedState off = sheared(MPI_COMM_WORLD, "off", "lubricate/clm");
  const ShearedState on = sheared(MPI_COMM_WORLD, "on", "lubricate/clm");
  EXPECT_LT(max_relative_difference(off.x, on.x), 1e-10);
  EXPECT_LT(max_relative_difference(off.v, on.v), 1e-8);
  EXPECT_LT(max_relative_difference(off.omega, on.omega), 1e-8);
}

TEST(ImplicitStep, OneAndTwoRanksAgree)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  if (nprocs < 2) GTEST_SKIP() << "needs 2 ranks";
  const ShearedState two = sheared(MPI_COMM_WORLD, "on", "lubricate/clm");
  if (!is_rank0()) return;
  const ShearedState single = sheared(MPI_COMM_SELF, "on", "lubricate/clm");
  EXPECT_LT(max_relative_difference(two.x, single.x), 1e-10);
  EXPECT_LT(max_relative_difference(two.v, single.v), 1e-8);
  EXPECT_LT(max_relative_difference(two.omega, single.omega), 1e-8);
}

TEST(ImplicitStep, OpenMPStyleAgreesWithSerial)
{
  if (!has_omp_style())
    GTEST_SKIP() << "LAMMPS built without the OPENMP package: no lubricate/clm/omp";
  const ShearedState serial = sheared(MPI_COMM_WORLD, "on", "lubricate/clm");
  const ShearedState omp = sheared(MPI_COMM_WORLD, "on", "lubricate/clm/omp");
  EXPECT_LT(max_relative_difference(omp.x, serial.x), 1e-10);
  EXPECT_LT(max_relative_difference(omp.v, serial.v), 1e-8);
}

// The fix keeps no state a restart needs: the setup of a run recomputes dU from its forces
// (from zero, never from the last step's), so run 2N == run N + write_restart + read_restart
// + run N (to round-off: the restart reorders atoms).
TEST(ImplicitStep, RestartContinuesTheRun)
{
  const std::string file = "implicit_step_restart.bin";
  const std::string start = start_of("on"), model = model_of("lubricate/clm");
  ShearedState straight, restarted;
  {
    LammpsSession lmp;
    lmp.run(start + model + TIGHT + "run 200 post no\nrun 200 post no");
    straight = sheared_state(lmp, 0.5);
  }
  {
    LammpsSession lmp;
    lmp.run(start + model + TIGHT + "run 200 post no\nwrite_restart " + file);
  }
  {
    LammpsSession lmp;
    lmp.run("read_restart " + file + "\ncomm_modify vel yes\nneighbor 0.1 bin\n"
            "neigh_modify delay 0 every 1 check yes\n" + TIGHT + "run 200 post no");
    restarted = sheared_state(lmp, 0.5);
  }
  if (is_rank0()) std::remove(file.c_str());
  EXPECT_LT(max_relative_difference(restarted.x, straight.x), 1e-10);
  EXPECT_LT(max_relative_difference(restarted.v, straight.v), 1e-8);
  EXPECT_LT(max_relative_difference(restarted.omega, straight.omega), 1e-8);
}

// the iterations and the residual it reports, and a solve that cannot converge in maxiter
TEST(ImplicitStep, ReportsItsSolvesAndStopsWhenOneFails)
{
  if (!is_rank0()) return;
  LammpsSession lmp(MPI_COMM_SELF);
  lmp.run(start_of("on") + model_of("lubricate/clm") + SHEAR + "run 50 post no");
  lmp.run("variable it equal f_integrate[1]\nvariable res equal f_integrate[2]\n"
          "variable mean equal f_integrate[3]\nvariable most equal f_integrate[4]\n"
          "variable fifth equal f_integrate[5]\nvariable scalar equal f_integrate");
  EXPECT_GE(lmp.variable("it"), 1.0);
  EXPECT_LT(lmp.variable("res"), 1e-5);    // the default tol
  EXPECT_GE(lmp.variable("most"), lmp.variable("mean"));
  EXPECT_GT(lmp.variable("scalar"), 0.0);
  EXPECT_EQ(lmp.variable("fifth"), lmp.variable("scalar"));    // vector 5 is the scalar
  const std::string err = lmp.error_of(
      "unfix integrate\nfix integrate all nve/sphere/clm tol 1e-14 maxiter 1\nrun 5 post no");
  EXPECT_NE(err.find("the implicit lubrication solve did not converge"), std::string::npos)
      << err;
  // the default maxiter is 200: a tolerance no solve reaches stops after 200 iterations
  const std::string at_default = lmp.error_of(
      "unfix integrate\nfix integrate all nve/sphere/clm tol 1e-300\nrun 5 post no");
  EXPECT_NE(at_default.find("after 200 iterations (tol 1e-300)"), std::string::npos) << at_default;
}

TEST(ImplicitStep, NamesWhatItNeeds)
{
  if (!is_rank0()) return;
  const std::string box = "units lj\natom_style sphere\nregion box block 0 4 0 4 0 4\n"
                          "create_box 1 box\ncreate_atoms 1 single 1 1 1\n";
  struct Case {
    std::string setup, trigger, message;
  };
  const std::vector<Case> cases = {
      {box + "pair_style zero 1.0\npair_coeff * *\nfix int all nve/sphere/clm\n", "run 0 post no",
       "requires pair_style lubricate/clm"},
      {box, "fix bad all nve/sphere/clm extra", "Unknown fix nve/sphere/clm keyword: extra"},
      {box, "fix bad all nve/sphere/clm tol", "keyword tol needs a value"},
      {box, "fix bad all nve/sphere/clm tol 2", "tol = 2 must be > 0 and < 1"},
      {box, "fix bad all nve/sphere/clm tol small", "tol must be a number, got 'small'"},
      {box, "fix bad all nve/sphere/clm maxiter 0", "maxiter = 0 must be >= 1"},
      {box, "fix bad all nve/sphere/clm implicit all", "implicit must be normal or full, not all"},
      {box + "comm_modify vel yes\npair_style lubricate/clm 1.0 resistance poly\n"
             "pair_coeff * * 1000 500 1 1\nfix int all nve/sphere/clm\n",
       "run 0 post no", "does not support pair_style lubricate/clm resistance poly"},
      {box + "comm_modify vel yes\npair_style hybrid/overlay lubricate/clm 1.0 zero 1.0\n"
             "pair_coeff * * lubricate/clm 1000 500 1 1\npair_coeff * * zero\n"
             "fix int all nve/sphere/clm\n",
       "run 0 post no", "does not support pair_style hybrid: use pair_style lubricate/clm alone"},
      {box, "fix bad all nve/sphere/clm tol 1e-5 tol 1e-6",
       "Fix nve/sphere/clm: keyword tol is given twice"},
  };
  for (const Case &c : cases) {
    LammpsSession lmp(MPI_COMM_SELF);
    lmp.run(c.setup);
    const std::string err = lmp.error_of(c.trigger);
    EXPECT_NE(err.find(c.message), std::string::npos) << c.trigger << ": " << err;
  }
}

}    // namespace
