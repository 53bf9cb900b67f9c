// SPDX-License-Identifier: GPL-2.0-only
// Two spheres in a real LAMMPS run: each force term of pair lubricate/clm
// against its analytic value (Jeffrey & Onishi / Reynolds / Hooke / CLM).

#include "jeffrey_onishi_reference.h"
#include "lammps_session.h"

#include "library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

using namespace JeffreyOnishiReference;

namespace {

const double PI = 3.14159265358979323846;

struct Pair2 {
  double ai = 0.5, aj = 0.7;    // radii of atom 1 (at the origin) and atom 2 (on +x)
  double gap = 0.01;
  double eta = 1.0;
  std::string style_args;       // extra pair_style keywords
  std::string coeffs = "1000 500 1.0 1.0";
  std::string setup;            // velocities, omegas, ...
  std::string units = "lj";
};

// Atom 1 at the origin, atom 2 at (a_i + a_j + gap, 0, 0); n = -x.
void build(LammpsSession &lmp, const Pair2 &p)
{
  lmp.run("units " + p.units + "\natom_style sphere\natom_modify map array\nboundary p p p\n"
          "region box block -6 6 -6 6 -6 6\ncreate_box 2 box\n"
          "create_atoms 1 single 0 0 0\n");
  lmp.run("create_atoms 2 single " + std::to_string(p.ai + p.aj + p.gap) + " 0 0");
  lmp.run("set atom 1 diameter " + std::to_string(2 * p.ai));
  lmp.run("set atom 2 diameter " + std::to_string(2 * p.aj));
  lmp.run("set group all density 1.0\ncomm_modify vel yes\nneighbor 0.5 bin");
  lmp.run("pair_style lubricate/clm " + std::to_string(p.eta) + " " + p.style_args);
  lmp.run("pair_coeff * * " + p.coeffs);
  lmp.run(p.setup);
}

struct Result {
  std::vector<double> f, t;
};

Result forces_at_setup(const Pair2 &p)
{
  LammpsSession lmp;
  build(lmp, p);
  lmp.run("run 0 post no");
  return {lmp.gather("f", 3), lmp.gather("torque", 3)};
}

double xi_of(const Pair2 &p, double h)
{
  return 2.0 * h / (p.ai + p.aj);
}

double dij_of(const Pair2 &p)
{
  return 4.0 * p.ai * p.aj / (2.0 * p.ai + 2.0 * p.aj);
}

}    // namespace

TEST(TwoSphere, SqueezeForceIsJeffreyOnishi)
{
  Pair2 p;
  p.setup = "set atom 1 vx 0.1";    // atom 1 approaches atom 2
  const Result r = forces_at_setup(p);
  const double l = p.aj / p.ai;
  const double expect = -6 * PI * p.eta * p.ai * X11A(l, xi_of(p, p.gap)) * 0.1;
  EXPECT_NEAR(r.f[0], expect, 1e-10 * std::fabs(expect));
  EXPECT_NEAR(r.f[3], -expect, 1e-10 * std::fabs(expect));
  EXPECT_EQ(r.f[1], 0.0);
  EXPECT_NEAR(r.t[2], 0.0, 1e-14);
}

TEST(TwoSphere, ReynoldsLimitAtSmallGap)
{
  Pair2 p;
  p.gap = 2e-3 * dij_of(p);
  p.style_args = "hmin 1e-4";
  p.setup = "set atom 1 vx 0.1";
  const Result r = forces_at_setup(p);
  const double reynolds = -6 * PI * p.eta * std::pow(p.ai * p.aj / (p.ai + p.aj), 2) / p.gap * 0.1;
  // next order: (g2/g1) xi ln(1/xi) ~ 1e-2 here
  EXPECT_NEAR(r.f[0] / reynolds, 1.0, 2e-2);
  EXPECT_GT(r.f[0] / reynolds, 1.0);
}

// Translation of atom 1 along y at a gap small enough (xi ~ 1.7e-5) that the
// rotational couplings are their published log terms to ~1e-7: the force is
// a_i Y11A in full, the torques are its reciprocal couplings Y11B.
TEST(TwoSphere, TranslationForceAndTorques)
{
  Pair2 p;
  p.gap = 1e-5;
  p.style_args = "hmin 1e-7";
  p.setup = "set atom 1 vy 0.1";
  const Result r = forces_at_setup(p);
  const double l = p.aj / p.ai, xi = xi_of(p, p.gap);
  const double fy = -6 * PI * p.eta * p.ai * Y11A(l, xi) * 0.1;
  EXPECT_NEAR(r.f[1], fy, 1e-10 * std::fabs(fy));
  EXPECT_NEAR(r.f[4], -fy, 1e-10 * std::fabs(fy));
  EXPECT_NEAR(r.f[0], 0.0, 1e-14);
  // n = -x, n x v_1 = -0.1 z: T_1 = -4 pi eta a_i^2 Y11B(l) n x v_1 (reciprocal to
  // the force of a spin), T_2 = -4 pi eta a_j^2 Y11B(1/l) n x v_1
  const double ti = -4 * PI * p.eta * p.ai * p.ai * Y11B_log(l, xi) * -0.1;
  const double tj = -4 * PI * p.eta * p.aj * p.aj * Y11B_log(1 / l, xi) * -0.1;
  EXPECT_LT(ti, 0.0);    // the drag on the facing surface turns sphere 1 backwards
  EXPECT_NEAR(r.t[2], ti, 1e-5 * std::fabs(ti));
  EXPECT_NEAR(r.t[5], tj, 1e-5 * std::fabs(tj));
}

// Spin of atom 1 about z: the published Y11B, Y11C and Y12C log terms.
TEST(TwoSphere, SpinOfOneSphere)
{
  Pair2 p;
  p.gap = 1e-5;
  p.style_args = "hmin 1e-7";
  p.setup = "set atom 1 omega 0.0 0.0 0.2";
  const Result r = forces_at_setup(p);
  const double l = p.aj / p.ai, xi = xi_of(p, p.gap);
  // n x omega = (-x) x (0.2 z) = 0.2 y
  const double fy = 4 * PI * p.eta * p.ai * p.ai * Y11B_log(l, xi) * 0.2;
  const double ti = -8 * PI * p.eta * std::pow(p.ai, 3) * Y11C_log(l, xi) * 0.2;
  const double tj = -PI * p.eta * std::pow(p.ai + p.aj, 3) * Y12C_log(l, xi) * 0.2;
  EXPECT_LT(fy, 0.0);    // the facing surface of 1 moves along +y: dragged back
  EXPECT_NEAR(r.f[1], fy, 1e-5 * std::fabs(fy));
  EXPECT_NEAR(r.f[4], -fy, 1e-5 * std::fabs(fy));
  EXPECT_NEAR(r.t[2], ti, 1e-5 * std::fabs(ti));
  EXPECT_NEAR(r.t[5], tj, 1e-5 * std::fabs(tj));
  // rotation about the line of centres is not resisted (X^C has no singular term)
  p.setup = "set atom 1 omega 0.2 0.0 0.0";
  const Result twist = forces_at_setup(p);
  for (double v : twist.f) EXPECT_EQ(v, 0.0);
  for (double v : twist.t) EXPECT_EQ(v, 0.0);
}

// Co-rotating equal spheres: their facing surfaces slide past each other, so
// the spin is resisted: T = -(8 pi eta a^3 Y11C + pi eta (2a)^3 Y12C) omega on
// each. The typeset law (resistance seed) resists only omega_1 - omega_2 = 0.
TEST(TwoSphere, CoRotationIsResisted)
{
  Pair2 p;
  p.ai = p.aj = 0.5;
  p.gap = 1e-5;
  p.setup = "set group all omega 0.0 0.0 0.2";
  p.style_args = "hmin 1e-7";
  const Result r = forces_at_setup(p);
  const double xi = xi_of(p, p.gap), a = p.ai;
  const double t = -(8 * PI * std::pow(a, 3) * Y11C_log(1, xi) +
                     PI * std::pow(2 * a, 3) * Y12C_log(1, xi)) * p.eta * 0.2;
  EXPECT_NEAR(r.t[2], t, 1e-5 * std::fabs(t));
  EXPECT_NEAR(r.t[5], t, 1e-5 * std::fabs(t));
  p.style_args = "hmin 1e-7 resistance seed";
  const Result seed = forces_at_setup(p);
  EXPECT_EQ(seed.t[2], 0.0);
  EXPECT_EQ(seed.f[1], 0.0);
}

// The typeset law of the paper (resistance seed): shear force on the
// translational velocity, lever-arm torques, pump torque Y11C on omega_1 - omega_2.
TEST(TwoSphere, TypesetLawShearAndPumpKimKarrila)
{
  Pair2 p;
  p.style_args = "resistance seed";
  p.setup = "set atom 1 vy 0.1";
  Result r = forces_at_setup(p);
  const double l = p.aj / p.ai, xi = xi_of(p, p.gap);
  const double fy = -6 * PI * p.eta * p.ai * Y11A(l, xi) * 0.1;
  EXPECT_NEAR(r.f[1], fy, 1e-10 * std::fabs(fy));
  // Gamma = -a n x F at each surface, n = -x: both torques are a F_y along +z
  EXPECT_NEAR(r.t[2], p.ai * fy, 1e-10 * std::fabs(p.ai * fy));
  EXPECT_NEAR(r.t[5], p.aj * fy, 1e-10 * std::fabs(p.aj * fy));

  p.setup = "set atom 1 omega 0.0 0.0 0.2";
  r = forces_at_setup(p);
  const double ti = -8 * PI * p.eta * std::pow(p.ai, 3) * Y11C(l, xi) * 0.2;
  const double tj = 8 * PI * p.eta * std::pow(p.aj, 3) * Y11C(1 / l, xi) * 0.2;
  EXPECT_NEAR(r.t[2], ti, 1e-10 * std::fabs(ti));
  EXPECT_NEAR(r.t[5], tj, 1e-10 * std::fabs(tj));
  EXPECT_EQ(r.f[1], 0.0);    // no rotation term in the typeset force
}

TEST(TwoSphere, TypesetLawPumpSeedForm)
{
  Pair2 p;
  p.style_args = "resistance seed pump seed";
  p.setup = "set atom 1 omega 0.0 0.0 0.2";
  const Result r = forces_at_setup(p);
  const double b = p.aj / p.ai, xi = xi_of(p, p.gap), L = std::log(1 / xi);
  const double apu = b * (4 + b) / (10 * std::pow(1 + b, 2)) * L +
      (32 - 33 * b + 83 * b * b + 43 * b * b * b) / (250 * std::pow(1 + b, 2)) * xi * L;
  const double ti = -8 * PI * p.eta * std::pow(p.ai, 3) * apu * 0.2;
  EXPECT_NEAR(r.t[2], ti, 1e-10 * std::fabs(ti));
}

TEST(TwoSphere, GapClampedAtHmin)
{
  Pair2 p;
  p.setup = "set atom 1 vx 0.1";
  p.gap = 0.001 * dij_of(p);
  const double at_floor = forces_at_setup(p).f[0];
  p.gap = 0.4 * 0.001 * dij_of(p);
  const double below = forces_at_setup(p).f[0];
  EXPECT_NEAR(below, at_floor, 1e-12 * std::fabs(at_floor));
  // overlapping spheres keep the h_min lubrication (on top of the contact)
  p.gap = -1e-4;
  p.coeffs = "1e-300 0 0 0";    // a negligible spring: only lubrication is left
  EXPECT_NEAR(forces_at_setup(p).f[0], at_floor, 1e-10 * std::fabs(at_floor));
}

// The comparison mode (keyword dashpot t_r): inside a contact the squeeze is LF_DEM's dashpot,
// kn t_r for two spheres of the smallest radius (here both 0.5), on top of the spring; outside
// contacts nothing changes; the batched and scalar kernels agree (the mode takes the scalar).
TEST(TwoSphere, LfdemDashpotInsideContacts)
{
  Pair2 p;
  p.ai = p.aj = 0.5;
  p.coeffs = "1000 0 0 0";
  p.setup = "set atom 1 vx 0.1";
  p.gap = -1e-3;
  p.style_args = "dashpot 0.01";
  const double kn = 1000.0, t_r = 0.01, v = 0.1, overlap = 1e-3;
  EXPECT_NEAR(forces_at_setup(p).f[0], -kn * overlap - kn * t_r * v, 1e-9);
  p.style_args = "dashpot 0.01 kernel scalar";
  EXPECT_NEAR(forces_at_setup(p).f[0], -kn * overlap - kn * t_r * v, 1e-9);
  // without it, the squeeze at the floor: far stiffer than the dashpot
  p.style_args = "";
  EXPECT_LT(forces_at_setup(p).f[0], -kn * overlap - 100.0 * kn * t_r * v);
  // unequal spheres (0.5, 0.7): the unit is the smaller radius, 0.5
  p.aj = 0.7;
  p.style_args = "dashpot 0.01";
  const double l = 0.7 / 0.5, g1 = 2.0 * l * l / std::pow(1.0 + l, 3);
  EXPECT_NEAR(forces_at_setup(p).f[0], -kn * overlap - 6.0 * PI * 0.5 * g1 * 4.0 * kn * t_r / (6.0 * PI * 0.5) * v,
              1e-9);
  // a gap: the lubrication of the default law, untouched
  p.gap = 0.01;
  const double with = forces_at_setup(p).f[0];
  p.style_args = "";
  EXPECT_EQ(forces_at_setup(p).f[0], with);
}

// gap shift (LF_DEM's regularisation 1/(h + delta)): the squeeze at gap h is the floor law's at
// h + h_min (the force of a normal approach depends on the gap only); inside a contact both take
// h_min (LF_DEM's gap there is 0, shifted: delta).
TEST(TwoSphere, GapShiftIsTheFloorLawAtTheShiftedGap)
{
  Pair2 p;
  p.ai = p.aj = 0.5;    // d_ij 0.5, h_min 5e-4: gaps the input writes exactly (6 decimals)
  p.setup = "set atom 1 vx 0.1";
  const double hmin = 0.001 * dij_of(p);
  for (double h : {0.5 * hmin, 3.0 * hmin, 0.02 * dij_of(p)}) {
    p.style_args = "gap shift";
    p.gap = h;
    const Result shifted = forces_at_setup(p);
    p.style_args = "";
    p.gap = h + hmin;
    const Result floor = forces_at_setup(p);
    EXPECT_NEAR(shifted.f[0], floor.f[0], 1e-12 * std::fabs(floor.f[0])) << "h = " << h;
    EXPECT_NEAR(shifted.f[3], -shifted.f[0], 1e-12 * std::fabs(floor.f[0])) << "h = " << h;
    // and by hand: the Jeffrey-Onishi squeeze at the shifted gap h + h_min
    const double hand = -6 * PI * p.eta * p.ai * X11A(1.0, xi_of(p, h + hmin)) * 0.1;
    EXPECT_NEAR(shifted.f[0], hand, 1e-10 * std::fabs(hand)) << "h = " << h;
  }
  p.coeffs = "1e-300 0 0 0";
  p.gap = -1e-4;
  p.style_args = "gap shift";
  const double inside = forces_at_setup(p).f[0];
  p.style_args = "";
  EXPECT_EQ(forces_at_setup(p).f[0], inside);
}

// drag yes: every sphere feels 6 pi eta a (U_inf - v) and 8 pi eta a^3 (Omega_inf - omega), by
// hand. At rest fluid (no deformation) on a lone sphere; then in simple shear, xy erate 0.2 and
// remap v, after one step without an integrator: U_inf = (0.2 (y - ylo), 0, 0),
// Omega_inf = (0, 0, -0.1). The pair of lubricated spheres keeps its pair forces (the drag adds
// to them, equal for both: the force sum is the drag sum)
TEST(TwoSphere, StokesDragInTheAffineFlow)
{
  const double eta = 1.5, a = 0.5;
  const double v[3] = {0.3, -0.2, 0.1}, w[3] = {0.4, 0.5, -0.6};
  for (const bool sheared : {false, true}) {
    SCOPED_TRACE(sheared ? "sheared" : "at rest");
    LammpsSession lmp;
    lmp.run("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
            "region box prism -6 6 -6 6 -6 6 0 0 0\ncreate_box 1 box\ncreate_atoms 1 single 1 2 3\n"
            "set group all diameter 1.0\nset group all density 1.0\ncomm_modify vel yes\n"
            "neighbor 0.5 bin\nset atom 1 vx 0.3 vy -0.2 vz 0.1 omega 0.4 0.5 -0.6\n"
            "pair_style lubricate/clm 1.5 drag yes\npair_coeff * * 1000 500 1 1\n" +
            std::string(sheared ? "fix shear all deform 1 xy erate 0.2 remap v\nrun 1 post no"
                                : "run 0 post no"));
    const std::vector<double> f = lmp.gather("f", 3), t = lmp.gather("torque", 3),
                              x = lmp.gather("x", 3);
    const double u[3] = {sheared ? 0.2 * (x[1] + 6.0) : 0.0, 0.0, 0.0};
    const double spin[3] = {0.0, 0.0, sheared ? -0.1 : 0.0};
    for (int k = 0; k < 3; k++) {
      const double fk = 6 * PI * eta * a * (u[k] - v[k]);
      const double tk = 8 * PI * eta * a * a * a * (spin[k] - w[k]);
      EXPECT_NEAR(f[k], fk, 1e-12 * std::fabs(fk) + 1e-15) << k;
      EXPECT_NEAR(t[k], tk, 1e-12 * std::fabs(tk) + 1e-15) << k;
    }
  }
  // with a lubricated neighbour: the pair forces stay equal and opposite, the drag adds its own
  Pair2 p;
  p.setup = "set atom 1 vx 0.1";
  const Result without = forces_at_setup(p);
  p.style_args = "drag yes";
  const Result with = forces_at_setup(p);
  const double drag1 = -6 * PI * p.eta * p.ai * 0.1;
  EXPECT_NEAR(with.f[0] - without.f[0], drag1, 1e-12 * std::fabs(drag1));
  EXPECT_NEAR(with.f[3] - without.f[3], 0.0, 1e-15);
}

TEST(TwoSphere, NoLubricationBeyondHmax)
{
  Pair2 p;
  p.setup = "set atom 1 vx 0.1 vy 0.1\nset atom 1 omega 0.1 0.2 0.3";
  p.gap = 1.01 * 0.05 * dij_of(p);
  const Result out = forces_at_setup(p);
  for (double v : out.f) EXPECT_EQ(v, 0.0);
  for (double v : out.t) EXPECT_EQ(v, 0.0);
  p.gap = 0.99 * 0.05 * dij_of(p);
  EXPECT_LT(forces_at_setup(p).f[0], 0.0);
}

TEST(TwoSphere, HookeanNormalContact)
{
  Pair2 p;
  p.eta = 0.0;
  p.gap = -2e-3;
  const Result r = forces_at_setup(p);
  EXPECT_NEAR(r.f[0], -1000 * 2e-3, 1e-10);    // atom 1 pushed to -x
  EXPECT_NEAR(r.f[3], 1000 * 2e-3, 1e-10);
}

TEST(TwoSphere, ThirdLawForUnequalSpheres)
{
  Pair2 p;
  p.gap = 0.004;
  p.setup = "set atom 1 vx 0.3 vy -0.2 vz 0.1\nset atom 2 vx -0.1 vy 0.05\n"
            "set atom 1 omega 0.1 -0.4 0.3\nset atom 2 omega -0.2 0.1 0.5";
  for (const char *set : {"resistance jo", "resistance seed", "resistance seed pump seed"}) {
    p.style_args = set;
    const Result r = forces_at_setup(p);
    for (int k = 0; k < 3; k++) EXPECT_EQ(r.f[k], -r.f[3 + k]) << set << " component " << k;
  }
  // the stock coefficient set is not equal and opposite (each side normalised by its own
  // radius)
  p.style_args = "resistance poly";
  const Result s = forces_at_setup(p);
  EXPECT_GT(std::fabs(s.f[0] + s.f[3]), 1e-3 * std::fabs(s.f[0]));
}

// ---------------------------------------------------------------- friction

namespace {

// Two touching spheres with a tangential relative velocity, positions held
// (no integrator): after n steps the spring is n dt vt unless friction is off.
double tangential_force_after(double overlap, double fcl, int nsteps)
{
  LammpsSession lmp;
  Pair2 p;
  p.eta = 0.0;
  p.gap = -overlap;
  p.coeffs = "1000 500 1.0 " + std::to_string(fcl);
  p.setup = "set atom 1 vy 0.01\ntimestep 0.001";
  build(lmp, p);
  lmp.run("run " + std::to_string(nsteps) + " post no");
  return lmp.gather("f", 3)[1];
}

}    // namespace

TEST(TwoSphere, FrictionSwitchesOnAtCriticalLoad)
{
  const double fcl = 1.0, kn = 1000.0;
  const double below = tangential_force_after(0.999 * fcl / kn, fcl, 10);
  const double above = tangential_force_after(1.001 * fcl / kn, fcl, 10);
  EXPECT_EQ(below, 0.0);
  // spring after 10 steps (setup does not advance it): u = 10 dt vt
  EXPECT_NEAR(above, -500.0 * 10 * 0.001 * 0.01, 1e-12);
}

TEST(TwoSphere, CoulombLimitedSliding)
{
  const double overlap = 2e-3;    // |F_n| = 2, Coulomb limit mu |F_n| = 2
  const double f = tangential_force_after(overlap, 0.0, 2000);
  EXPECT_NEAR(f, -2.0, 1e-9);
}

TEST(TwoSphere, PairLocalReportsGapForcesAndFrictionState)
{
  LammpsSession lmp;
  Pair2 p;
  p.gap = -1.5e-3;
  p.coeffs = "1000 500 1.0 1.0";
  p.setup = "set atom 1 vx 0.1";
  build(lmp, p);
  lmp.run("compute pl all pair/local p1 p2 p3 p4 p5 p6 cutoff radius\n"
          "run 0 post no");
  auto **pl = (double **) lammps_extract_compute(lmp.handle(), "pl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY);
  ASSERT_NE(pl, nullptr);
  EXPECT_NEAR(pl[0][0], -1.5e-3, 1e-12);
  EXPECT_NEAR(pl[0][1], -1.5e-3 / dij_of(p), 1e-12);
  EXPECT_NEAR(pl[0][2], 1.5, 1e-9);    // kn delta
  EXPECT_EQ(pl[0][4], 1.0);            // 1.5 > F_CL = 1: frictional
  // lubrication at h_min on an approaching pair: repulsive on i
  EXPECT_GT(pl[0][5], 0.0);
}

// single()'s force for compute pair/local force fx fy fz: a resting contact along x carries
// kn delta (repulsive, so fx has the sign of x_i - x_j); approaching adds the normal
// lubrication p6 to it
TEST(TwoSphere, PairLocalForceIsTheNormalForce)
{
  for (const char *velocity : {"", "set atom 1 vx 0.1"}) {
    SCOPED_TRACE(velocity);
    LammpsSession lmp;
    Pair2 p;
    p.gap = -1.5e-3;
    p.setup = velocity;
    build(lmp, p);
    lmp.run("compute pl all pair/local p3 p6 force fx fy fz dx cutoff radius\nrun 0 post no");
    auto **pl = (double **) lammps_extract_compute(lmp.handle(), "pl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY);
    ASSERT_NE(pl, nullptr);
    const double expected = *velocity ? 1.5 + pl[0][1] : 1.5;
    if (*velocity) EXPECT_GT(pl[0][1], 0.0);
    else EXPECT_EQ(pl[0][1], 0.0);
    EXPECT_NEAR(pl[0][0], 1.5, 1e-9);
    EXPECT_NEAR(pl[0][2], expected, 1e-9 * expected);
    EXPECT_NEAR(pl[0][3], expected * (pl[0][6] > 0 ? 1.0 : -1.0), 1e-9 * expected);
    EXPECT_EQ(pl[0][4], 0.0);
    EXPECT_EQ(pl[0][5], 0.0);
  }
}

// resistance poly on unequal spheres: F_j != -F_i, and the pair virial is the average of the
// two sides, W_ab = del_a (F_i - F_j)_b / 2 with del = x_i - x_j (compute pressure NULL pair)
TEST(TwoSphere, PolyVirialIsTheAverageOfTheTwoSides)
{
  LammpsSession lmp;
  Pair2 p;    // radii 0.5 and 0.7, gap 0.01 along x
  p.style_args = "resistance poly";
  p.setup = "set atom 1 vx 0.1 vy 0.05\ncompute pp all pressure NULL pair\n"
            "variable wxx equal c_pp[1]*vol\nvariable wxy equal c_pp[4]*vol\n"
            "thermo_style custom step v_wxx v_wxy";
  build(lmp, p);
  lmp.run("run 0 post no");
  const std::vector<double> f = lmp.gather("f", 3);
  ASSERT_GT(std::fabs(f[0] + f[3]), 1e-6 * std::fabs(f[0])) << "poly: not equal and opposite";
  const double del_x = -(p.ai + p.aj + p.gap);    // atom 1 at the origin, atom 2 on +x
  const double wxx = del_x * (f[0] - f[3]) / 2, wxy = del_x * (f[1] - f[4]) / 2;
  EXPECT_NEAR(lmp.variable("wxx"), wxx, 1e-10 * std::fabs(wxx));
  EXPECT_NEAR(lmp.variable("wxy"), wxy, 1e-10 * std::fabs(wxx));
}

TEST(TwoSphere, FixAdaptChangesViscosity)
{
  // extract("eta"): fix adapt can change eta_f during a run (stock lubricate cannot)
  Pair2 p;
  p.setup = "set atom 1 vx 0.1";
  const double base = forces_at_setup(p).f[0];
  p.setup += "\nvariable eta2 equal 2.5\nfix visc all adapt 1 pair lubricate/clm eta * * v_eta2";
  EXPECT_NEAR(forces_at_setup(p).f[0], 2.5 * base, 1e-12 * std::fabs(base));
}

// ------------------------------------------------------- Lees-Edwards

namespace {

// Two spheres in the affine shear flow u_x = gdot y: atom 1 at height y1,
// atom 2 at y1 + 1.005 and x + 0.1 (gap ~0.01, lubricated), wrapped into the
// box if above it. Positions stay (no integrator); one step of fix deform
// ... remap v, so the ghost image of a wrapped atom carries the boundary
// velocity gdot L_y.
std::vector<double> sheared_pair_forces(double y1)
{
  // spins of both atoms (not shifted across the boundary: the vorticity is uniform)
  const double gdot = 0.1, L = 8.0;
  const double y2 = y1 + 1.005, y2_wrapped = y2 >= L ? y2 - L : y2;
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    return std::string(buf);
  };
  LammpsSession lmp;
  lmp.run("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
          "region box prism 0 " + num(L) + " 0 " + num(L) + " 0 " + num(L) + " 0 0 0\n"
          "create_box 1 box\ncreate_atoms 1 single 4.0 " + num(y1) + " 4.0\n"
          "create_atoms 1 single 4.1 " + num(y2_wrapped) + " 4.0\n"
          "set group all diameter 1.0\nset group all density 1.0\ncomm_modify vel yes\n"
          "neighbor 0.3 bin\npair_style lubricate/clm 1.0\npair_coeff * * 1000 500 1 1\n"
          "set atom 1 vx " + num(gdot * y1) + "\nset atom 2 vx " + num(gdot * y2_wrapped) +
          "\nset atom 1 omega 0.01 -0.02 -0.05\nset atom 2 omega -0.03 0.01 -0.04" +
          "\nfix shear all deform 1 xy erate " + num(gdot) + " remap v\ntimestep 1e-6\nrun 1 post no");
  std::vector<double> out = lmp.gather("f", 3);
  const std::vector<double> t = lmp.gather("torque", 3);
  out.insert(out.end(), t.begin(), t.end());
  return out;
}

}    // namespace

TEST(TwoSphere, LeesEdwardsBoundaryGivesTheInteriorForce)
{
  const auto inside = sheared_pair_forces(3.0);
  const auto across = sheared_pair_forces(7.5);    // atom 2 wrapped to y = 0.505
  ASSERT_GT(std::fabs(inside[0]), 1e-3);           // a real shear force along x
  ASSERT_GT(std::fabs(inside[8]), 1e-4);           // and a real torque
  EXPECT_LT(max_relative_difference(across, inside), 1e-6);
}

// ------------------------------------------------ stress and LAMMPS units

namespace {

// compute stress/clm of two spheres with atom 2 sliding along y, in the
// given LAMMPS units (the same numbers for every quantity)
std::vector<double> two_sphere_stress(const std::string &units, Pair2 p)
{
  LammpsSession lmp;
  p.units = units;
  p.setup = "set atom 2 vy 0.1\ncompute s all stress/clm rate 0.2\n"
            "thermo_style custom step c_s[3]\nrun 0 post no";
  build(lmp, p);
  auto **rows = (double **) lammps_extract_compute(lmp.handle(), "s", LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY);
  auto *vec = (double *) lammps_extract_compute(lmp.handle(), "s", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  std::vector<double> out(rows[1], rows[1] + 9);    // the fluid row
  out.push_back(vec[2]);                            // eta_r
  out.push_back(lmp.gather("f", 3)[1]);             // F_y on atom 1
  return out;
}

}    // namespace

// The fluid row of stress/clm, by hand from the force on atom 1: atom 1 at the
// origin, atom 2 at r = a_i + a_j + gap on +x, so del = x_1 - x_2 = (-r, 0, 0)
// and the only virial entry is W_xy = del_x F_y; its antisymmetric part xy - yx
// is the same number (W_yx = del_y F_x = 0).
TEST(TwoSphere, StressRowsAndAntisymmetricPartByHand)
{
  Pair2 p;
  const std::vector<double> s = two_sphere_stress("lj", p);
  const double r = p.ai + p.aj + p.gap, V = 12.0 * 12.0 * 12.0, fy = s[10];
  ASSERT_GT(fy, 0.0);    // atom 2 (at larger x) moves along +y: a positive shear stress
  const double wxy = -r * fy / V;
  EXPECT_NEAR(s[3], wxy, 1e-14 * std::fabs(wxy));       // xy
  EXPECT_NEAR(s[6], wxy, 1e-14 * std::fabs(wxy));       // xy - yx
  for (int k : {0, 1, 2, 4, 5, 7, 8}) EXPECT_EQ(s[k], 0.0) << "column " << k + 1;
  // eta_r = sigma_xy / (eta gdot) = -W_xy / (eta rate)
  EXPECT_NEAR(s[9], -wxy / (p.eta * 0.2), 1e-12 * std::fabs(wxy / 0.2));
}

// eta_r is dimensionless: the same numbers in every LAMMPS unit system give the
// same eta_r (forces carry vxmu2f, stresses nktv2p; eta_r must carry both)
TEST(TwoSphere, RelativeViscosityIndependentOfUnits)
{
  Pair2 p;
  const double lj = two_sphere_stress("lj", p)[9];
  ASSERT_GT(lj, 0.0);
  for (const char *units : {"real", "metal", "si", "cgs", "micro", "nano"})
    EXPECT_NEAR(two_sphere_stress(units, p)[9], lj, 1e-10 * lj) << "units " << units;
}

// The lubrication timestep warning, in units real, at m / (ftm2v 6 pi eta
// vxmu2f a_i X11A(h_min)) computed here with LAMMPS's real-unit constants
// (update.cpp: ftm2v = 1/48.88821291^2, vxmu2f = 1.4393264316e4).
TEST(TwoSphere, LubricationTimestepWarningInRealUnits)
{
  const double ftm2v = 1.0 / 48.88821291 / 48.88821291, vxmu2f = 1.4393264316e4;
  Pair2 p;
  p.coeffs = "1e-12 0 0 0";    // a negligible spring: only the lubrication limit matters
  p.units = "real";
  double smallest = 1e300;
  {
    LammpsSession lmp;
    build(lmp, p);
    const std::vector<double> m = lmp.gather("rmass", 1);
    const double radius[2] = {p.ai, p.aj};
    for (int a = 0; a < 2; a++)
      for (int b = a; b < 2; b++) {
        const double ai = radius[a], aj = radius[b];
        const double hmin = 0.001 * 2 * ai * aj / (ai + aj), xi = 2 * hmin / (ai + aj);
        const double drag = 6 * PI * p.eta * vxmu2f * ai * X11A(aj / ai, xi);
        const double mred = m[a] * m[b] / (m[a] + m[b]);
        smallest = std::min(smallest, mred / (ftm2v * drag));
      }
  }
  auto warned_at = [&](double dt) {
    LammpsSession lmp;
    const std::string log = "lube_dt_warning.log";
    lmp.run("log " + log);
    build(lmp, p);
    char step[64];
    std::snprintf(step, sizeof(step), "timestep %.17g", dt);
    lmp.run(std::string(step) + "\nfix nve all nve/sphere\nrun 0 post no\nlog none");
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.find("touching pairs is integrated unstably") != std::string::npos;
  };
  // the warning is at half the single-pair time (the explicit step a dense suspension
  // needs, bench/timestep_scan.py)
  EXPECT_FALSE(warned_at(0.95 * 0.5 * smallest));
  EXPECT_TRUE(warned_at(1.05 * 0.5 * smallest));
}
