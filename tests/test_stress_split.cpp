// SPDX-License-Identifier: GPL-2.0-only
// The stress split of compute stress/clm, compute stress/clm/atom, the pair energy, eta_r and
// every compute pair/local column, on hand-placed two- and three-sphere configurations with
// lubrication, normal contact and friction all active. Every expected value is computed here,
// from the force laws (Jeffrey & Onishi's X11A and Y11A in tests/jeffrey_onishi_reference.h,
// Hooke, the spring integrated over the steps, the Coulomb limit), never from the plugin.
//
// Positions are held (no integrator), so the velocities stay what `set` gave them and the
// spring of a frictional contact after N steps is exactly N dt times the tangential relative
// velocity (setup does not advance it; no spins, so the surface velocity is the centres').
// The options that the default run does not exercise are checked on the same configurations,
// each with an expected value that differs from the default's: per-type-pair coefficients,
// several radii within one atom type, friction lfdem, fix adapt of kn/kt/mu/fcl, dimension 2.

#include "jeffrey_onishi_reference.h"
#include "lammps_session.h"

#include "library.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace JeffreyOnishiReference;

namespace {

const double PI = 3.14159265358979323846;
using Vec = std::array<double, 3>;
using Sym = std::array<double, 9>;    // xx yy zz xy xz yz, then xy-yx xz-zx yz-zy

std::string num(double v)
{
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

struct Sphere {
  double radius;
  Vec x, v;
  int type;
};

struct Coeffs {
  double kn, kt, mu, fcl;
};

struct Config {
  std::vector<Sphere> spheres;
  double eta = 0.1;
  double hmin = 0.001, hmax = 0.05;
  std::string friction = "clm";
  Coeffs c11{1000, 500, 1.0, 1.0}, c12{1000, 500, 1.0, 1.0}, c22{1000, 500, 1.0, 1.0};
  int nsteps = 10;
  double dt = 0.001;
  double box = 6.0;    // box [-box, box]^3
  bool two_d = false;
  double skin = 0.5;
  std::string extra;   // commands before the run (fix adapt, ...)
};

// What the test expects of one pair, computed by hand
struct PairHand {
  int i, j;
  double gap = 0, gap_over_dij = 0;
  Vec fluid{}, normal{}, tangential{};    // forces on i
  double fn = 0, ft = 0, fn_lube = 0, ft_lube = 0;
  bool frictional = false;
  double energy = 0;
  Vec del{};
};

Vec sub(const Vec &a, const Vec &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec &a, const Vec &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec &a) { return std::sqrt(dot(a, a)); }

Sym virial(const Vec &del, const Vec &f)
{
  return {del[0] * f[0], del[1] * f[1], del[2] * f[2], del[0] * f[1], del[0] * f[2],
          del[1] * f[2], del[0] * f[1] - del[1] * f[0], del[0] * f[2] - del[2] * f[0],
          del[1] * f[2] - del[2] * f[1]};
}

const Coeffs &coeffs_of(const Config &s, int ti, int tj)
{
  if (ti == 1 && tj == 1) return s.c11;
  if (ti == 2 && tj == 2) return s.c22;
  return s.c12;
}

// The pair (i, j) by hand: lubrication -6 pi eta a_i [X11A (v.n) n + Y11A (I - nn) v] at
// h_eff = max(h, hmin d_ij) for pure translation, Hooke k_n delta, the spring
// -k_t N dt v_t capped at the Coulomb limit (mu F_n, or mu (F_n - F_CL) with lfdem; 0 at or
// below F_CL).
PairHand hand_pair(const Config &s, int i, int j)
{
  const Sphere &a = s.spheres[i], &b = s.spheres[j];
  PairHand p;
  p.i = i;
  p.j = j;
  p.del = sub(a.x, b.x);
  const double r = norm(p.del);
  const Vec n = {p.del[0] / r, p.del[1] / r, p.del[2] / r};
  const double ai = a.radius, aj = b.radius;
  const double dij = 2 * ai * aj / (ai + aj);
  p.gap = r - ai - aj;
  p.gap_over_dij = p.gap / dij;
  const Vec v = sub(a.v, b.v);
  const double vn = dot(v, n);
  const Vec vt = {v[0] - vn * n[0], v[1] - vn * n[1], v[2] - vn * n[2]};
  if (s.eta > 0 && p.gap < s.hmax * dij) {
    const double heff = std::max(p.gap, s.hmin * dij), xi = 2 * heff / (ai + aj), l = aj / ai;
    const double cx = -6 * PI * s.eta * ai * X11A(l, xi), cy = -6 * PI * s.eta * ai * Y11A(l, xi);
    for (int k = 0; k < 3; k++) p.fluid[k] = cx * vn * n[k] + cy * vt[k];
    p.fn_lube = dot(p.fluid, n);
    p.ft_lube = std::fabs(cy) * norm(vt);
  }
  if (p.gap < 0) {
    const Coeffs &c = coeffs_of(s, a.type, b.type);
    const double delta = -p.gap;
    p.fn = c.kn * delta;
    for (int k = 0; k < 3; k++) p.normal[k] = p.fn * n[k];
    p.frictional = p.fn > c.fcl;
    const double limit = !p.frictional ? 0.0 : (s.friction == "clm" ? c.mu * p.fn : c.mu * (p.fn - c.fcl));
    Vec u = {s.nsteps * s.dt * vt[0], s.nsteps * s.dt * vt[1], s.nsteps * s.dt * vt[2]};
    const double spring = c.kt * norm(u);
    if (spring > limit) {
      const double scale = limit / spring;    // the stored displacement is rescaled too
      for (double &uk : u) uk *= scale;
    }
    for (int k = 0; k < 3; k++) p.tangential[k] = -c.kt * u[k];
    p.ft = norm(p.tangential);
    p.energy = 0.5 * c.kn * delta * delta + 0.5 * c.kt * dot(u, u);
  }
  return p;
}

struct Measured {
  double rows[6][9];
  double pvec[3];
  double pressure[6];               // compute pressure NULL pair
  std::vector<double> peratom;      // 18 per atom (stress/clm/atom)
  std::vector<double> stock_atom;   // 6 per atom (stress/atom NULL pair)
  std::vector<std::array<double, 7>> local;    // pair/local p1..p7
  std::vector<double> eng_local;    // pair/local eng
  double evdwl;
  std::vector<double> f;
};

Measured run_setup(const Config &s, const std::string &pair_extra = "")
{
  LammpsSession lmp;
  const std::string L = num(s.box);
  lmp.run(std::string("units lj\natom_style sphere\natom_modify map array\n") +
          (s.two_d ? "dimension 2\nboundary p p p\nregion box block -" + L + " " + L + " -" + L +
                         " " + L + " -0.5 0.5\n"
                   : "boundary p p p\nregion box block -" + L + " " + L + " -" + L + " " + L +
                         " -" + L + " " + L + "\n") +
          "create_box 2 box");
  for (const Sphere &sp : s.spheres)
    lmp.run("create_atoms " + std::to_string(sp.type) + " single " + num(sp.x[0]) + " " +
            num(sp.x[1]) + " " + num(sp.x[2]));
  for (size_t k = 0; k < s.spheres.size(); k++) {
    const Sphere &sp = s.spheres[k];
    const std::string id = std::to_string(k + 1);
    lmp.run("set atom " + id + " diameter " + num(2 * sp.radius) + "\nset atom " + id + " vx " +
            num(sp.v[0]) + " vy " + num(sp.v[1]) + (s.two_d ? "" : " vz " + num(sp.v[2])));
  }
  auto coeff = [](const std::string &types, const Coeffs &c) {
    return "pair_coeff " + types + " " + num(c.kn) + " " + num(c.kt) + " " + num(c.mu) + " " +
        num(c.fcl) + "\n";
  };
  lmp.run("set group all density 1.0\ncomm_modify vel yes\nneighbor " + num(s.skin) + " bin\n"
          "pair_style lubricate/clm " + num(s.eta) + " hmin " + num(s.hmin) + " hmax " +
          num(s.hmax) + " friction " + s.friction + " " + pair_extra + "\n" +
          coeff("1 1", s.c11) + coeff("1 2", s.c12) + coeff("2 2", s.c22) +
          "timestep " + num(s.dt) + "\n"
          "compute pp all pressure NULL pair\ncompute sc all stress/clm rate 0.2\n"
          "compute sa all stress/clm/atom\ncompute st all stress/atom NULL pair\n"
          "compute pl all pair/local p1 p2 p3 p4 p5 p6 p7\ncompute pe all pair/local eng\n"
          "dump peratom all custom " + std::to_string(s.nsteps) + " /dev/null c_sa[*] c_st[*]\n"
          "thermo_style custom step evdwl c_pp[1] c_sc[1][1] c_sc[3]\nthermo_modify norm no\nthermo " +
          std::to_string(s.nsteps) + "\n" + s.extra);
  lmp.run("run " + std::to_string(s.nsteps) + " post no");
  Measured m;
  auto **rows = (double **) lammps_extract_compute(lmp.handle(), "sc", LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY);
  auto *vec = (double *) lammps_extract_compute(lmp.handle(), "sc", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  auto *p = (double *) lammps_extract_compute(lmp.handle(), "pp", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR);
  for (int r = 0; r < 6; r++)
    for (int k = 0; k < 9; k++) m.rows[r][k] = rows[r][k];
  for (int k = 0; k < 3; k++) m.pvec[k] = vec[k];
  for (int k = 0; k < 6; k++) m.pressure[k] = p[k];
  m.peratom = lmp.gather_output("c_sa", 18);
  m.stock_atom = lmp.gather_output("c_st", 6);
  auto **pl = (double **) lammps_extract_compute(lmp.handle(), "pl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY);
  auto *nrows = (int *) lammps_extract_compute(lmp.handle(), "pl", LMP_STYLE_LOCAL, LMP_SIZE_ROWS);
  for (int r = 0; r < *nrows; r++) {
    std::array<double, 7> row;
    for (int k = 0; k < 7; k++) row[k] = pl[r][k];
    m.local.push_back(row);
  }
  auto *eng = (double *) lammps_extract_compute(lmp.handle(), "pe", LMP_STYLE_LOCAL, LMP_TYPE_VECTOR);
  auto *neng = (int *) lammps_extract_compute(lmp.handle(), "pe", LMP_STYLE_LOCAL, LMP_SIZE_VECTOR);
  m.eng_local.assign(eng, eng + *neng);
  m.evdwl = lmp.thermo("evdwl");
  m.f = lmp.gather("f", 3);
  return m;
}

enum Row { TOTAL, FLUID, CONTACT, CONTACT_NORMAL, CONTACT_TANGENTIAL, KINETIC };

// Compare every output of the run with the hand values of all pairs within reach.
void check_all(const Config &s, const Measured &m, const std::vector<PairHand> &pairs,
               const std::string &what)
{
  const double volume = std::pow(2 * s.box, s.two_d ? 2 : 3);
  Sym part[3] = {};    // fluid, normal, tangential
  double energy = 0;
  for (const PairHand &p : pairs) {
    const Vec *f[3] = {&p.fluid, &p.normal, &p.tangential};
    for (int q = 0; q < 3; q++) {
      const Sym w = virial(p.del, *f[q]);
      for (int k = 0; k < 9; k++) part[q][k] += w[k] / volume;
    }
    energy += p.energy;
  }
  if (s.two_d)
    for (Sym &w : part)
      for (int k : {2, 4, 5, 7, 8}) w[k] = 0.0;
  double scale = 0;
  for (const Sym &w : part)
    for (double x : w) scale = std::max(scale, std::fabs(x));
  ASSERT_GT(scale, 0.0);
  const double tol = 1e-10 * scale;
  const Row prow[3] = {FLUID, CONTACT_NORMAL, CONTACT_TANGENTIAL};
  for (int k = 0; k < 9; k++) {
    for (int q = 0; q < 3; q++)
      EXPECT_NEAR(m.rows[prow[q]][k], part[q][k], tol) << what << " row " << prow[q] << " col " << k + 1;
    EXPECT_NEAR(m.rows[CONTACT][k], part[1][k] + part[2][k], tol) << what << " contact col " << k + 1;
    EXPECT_NEAR(m.rows[TOTAL][k], part[0][k] + part[1][k] + part[2][k], tol) << what << " total col " << k + 1;
    EXPECT_EQ(m.rows[KINETIC][k], 0.0);
  }
  // the total against LAMMPS's own pair pressure, and the vector P, sigma_xy, eta_r
  for (int k = 0; k < 6; k++) EXPECT_NEAR(m.rows[TOTAL][k], m.pressure[k], 1e-12 * scale) << what;
  const int dims = s.two_d ? 2 : 3;
  double trace = 0;
  for (int k = 0; k < dims; k++) trace += part[0][k] + part[1][k] + part[2][k];
  EXPECT_NEAR(m.pvec[0], trace / dims, tol) << what;
  const double wxy = part[0][3] + part[1][3] + part[2][3];
  EXPECT_NEAR(m.pvec[1], -wxy, tol) << what;
  EXPECT_NEAR(m.pvec[2], -m.pressure[3] / (s.eta * 0.2), 1e-12 * scale / (s.eta * 0.2)) << what;
  EXPECT_NEAR(m.pvec[2], -wxy / (s.eta * 0.2), tol / (s.eta * 0.2)) << what;

  // per atom: each atom of a pair gets -1/2 of the pair's virial (pressure x volume units)
  const size_t natoms = s.spheres.size();
  std::vector<double> hand(18 * natoms, 0.0);
  for (const PairHand &p : pairs) {
    const Vec *f[3] = {&p.fluid, &p.normal, &p.tangential};
    for (int q = 0; q < 3; q++) {
      const Sym w = virial(p.del, *f[q]);
      for (int k = 0; k < 6; k++) {
        hand[18 * p.i + 6 * q + k] -= 0.5 * w[k];
        hand[18 * p.j + 6 * q + k] -= 0.5 * w[k];
      }
    }
  }
  const double tol_atom = tol * volume;
  for (size_t a = 0; a < natoms; a++)
    for (int k = 0; k < 6; k++) {
      double sum = 0;
      for (int q = 0; q < 3; q++) {
        const double got = m.peratom[18 * a + 6 * q + k];
        sum += got;
        if (s.two_d && (k == 2 || k == 4 || k == 5)) continue;
        EXPECT_NEAR(got, hand[18 * a + 6 * q + k], tol_atom)
            << what << " atom " << a + 1 << " part " << q << " col " << k + 1;
      }
      EXPECT_NEAR(sum, m.stock_atom[6 * a + k], 1e-12 * scale * volume)
          << what << " atom " << a + 1 << " col " << k + 1 << " against compute stress/atom";
    }

  // pair energy, global and per pair
  EXPECT_NEAR(m.evdwl, energy, 1e-12 * std::max(energy, 1e-300)) << what;

  // compute pair/local: one row per pair within the cut-off, found by its gap
  size_t matched = 0;
  for (const PairHand &p : pairs) {
    if (p.gap >= s.hmax * 2 * s.spheres[p.i].radius * s.spheres[p.j].radius /
                     (s.spheres[p.i].radius + s.spheres[p.j].radius))
      continue;
    int found = -1;
    for (size_t r = 0; r < m.local.size(); r++)
      if (std::fabs(m.local[r][0] - p.gap) < 1e-12) found = static_cast<int>(r);
    ASSERT_GE(found, 0) << what << " no pair/local row for pair " << p.i + 1 << "-" << p.j + 1;
    matched++;
    const auto &row = m.local[found];
    const std::string pair = what + " pair " + std::to_string(p.i + 1) + "-" + std::to_string(p.j + 1);
    EXPECT_NEAR(row[1], p.gap_over_dij, 1e-12) << pair << " p2";
    EXPECT_NEAR(row[2], p.fn, 1e-12 * std::max(1.0, p.fn)) << pair << " p3";
    EXPECT_NEAR(row[3], p.ft, 1e-12 * std::max(1.0, p.ft)) << pair << " p4";
    EXPECT_EQ(row[4], p.frictional ? 1.0 : 0.0) << pair << " p5";
    EXPECT_NEAR(row[5], p.fn_lube, 1e-10 * std::fabs(p.fn_lube) + 1e-300) << pair << " p6";
    EXPECT_NEAR(row[6], p.ft_lube, 1e-10 * p.ft_lube + 1e-300) << pair << " p7";
    EXPECT_NEAR(m.eng_local[found], p.energy, 1e-12 * std::max(p.energy, 1e-300)) << pair << " eng";
  }
  EXPECT_GT(matched, 0u);
}

std::vector<PairHand> all_pairs(const Config &s)
{
  std::vector<PairHand> out;
  for (size_t i = 0; i < s.spheres.size(); i++)
    for (size_t j = i + 1; j < s.spheres.size(); j++) out.push_back(hand_pair(s, i, j));
  return out;
}

// Atom 1 (a = 0.5, type 1) at the origin approaching and sliding past atom 2 (a = 0.7, type 2)
// on +x, overlap 1.5e-3: k_n delta = 1.5 > F_CL = 1, so the contact is frictional; atom 2 moves
// along z. Every part of the virial is nonzero, and each differs from the others.
Config two_spheres()
{
  Config s;
  const double overlap = 1.5e-3;
  s.spheres = {{0.5, {0, 0, 0}, {0.02, 0.01, 0}, 1},
               {0.7, {1.2 - overlap, 0, 0}, {0, 0, 0.005}, 2}};
  return s;
}

// ... plus atom 3 (a = 0.5, type 1) below atom 1, overlap 5e-4: k_n delta = 0.5 < F_CL, a
// frictionless contact with its lubrication at h_min; 2-3 are beyond h_max.
Config three_spheres()
{
  Config s = two_spheres();
  s.spheres.push_back({0.5, {0, -(1.0 - 5e-4), 0}, {-0.01, 0.015, 0.004}, 1});
  return s;
}

double tangential_row_xy(const Measured &m)
{
  return m.rows[CONTACT_TANGENTIAL][3];
}

}    // namespace

TEST(StressSplit, TwoSpheresByHand)
{
  const Config s = two_spheres();
  const std::vector<PairHand> pairs = all_pairs(s);
  ASSERT_TRUE(pairs[0].frictional);
  ASSERT_GT(pairs[0].ft, 0.0);
  ASSERT_LT(pairs[0].ft, pairs[0].fn);    // below the Coulomb limit: the spring is N dt v_t
  check_all(s, run_setup(s), pairs, "two spheres");
}

TEST(StressSplit, ThreeSpheresByHand)
{
  const Config s = three_spheres();
  const std::vector<PairHand> pairs = all_pairs(s);
  ASSERT_FALSE(pairs[1].frictional);    // 1-3
  ASSERT_GT(norm(pairs[1].fluid), 0.0);
  ASSERT_EQ(norm(pairs[2].fluid), 0.0);    // 2-3 beyond h_max
  check_all(s, run_setup(s), pairs, "three spheres");
}

// Per-type-pair coefficients that differ: 1-1 (the frictionless contact) takes c11, 1-2 takes c12.
TEST(StressSplit, PerTypePairCoefficients)
{
  Config s = three_spheres();
  s.c11 = {2000, 300, 0.5, 0.8};     // 1-3: F_n = 1.0 > 0.8, now frictional, mu 0.5
  s.c12 = {1500, 800, 0.7, 2.0};     // 1-2: F_n = 2.25 > 2
  s.c22 = {9000, 9000, 9.0, 9.0};    // no 2-2 pair: must not be used
  const std::vector<PairHand> pairs = all_pairs(s);
  ASSERT_TRUE(pairs[0].frictional);
  ASSERT_TRUE(pairs[1].frictional);
  const Measured m = run_setup(s);
  check_all(s, m, pairs, "per-type coefficients");
  // differs from the default coefficients' answer
  const Measured d = run_setup(three_spheres());
  EXPECT_GT(std::fabs(tangential_row_xy(m) - tangential_row_xy(d)), 0.1 * std::fabs(tangential_row_xy(d)));
}

// Several radii within one atom type: the geometry is not tabulated per type pair.
TEST(StressSplit, SeveralRadiiInOneType)
{
  Config s = three_spheres();
  for (Sphere &sp : s.spheres) sp.type = 1;
  s.spheres[2].radius = 0.6;    // 1-3: a third radius, overlap 5e-4 again
  s.spheres[2].x = {0, -(1.1 - 5e-4), 0};
  s.c22 = s.c12 = s.c11;
  check_all(s, run_setup(s), all_pairs(s), "several radii in type 1");
}

// friction lfdem: sliding at mu (F_n - F_CL), not mu F_n
TEST(StressSplit, FrictionLfdemCoulombLimit)
{
  Config s = two_spheres();
  s.nsteps = 2000;    // far beyond the Coulomb limit: sliding
  s.friction = "lfdem";
  const std::vector<PairHand> pairs = all_pairs(s);
  ASSERT_NEAR(pairs[0].ft, 1.0 * (1.5 - 1.0), 1e-12);
  const Measured m = run_setup(s);
  check_all(s, m, pairs, "friction lfdem");
  s.friction = "clm";
  const std::vector<PairHand> clm = all_pairs(s);
  ASSERT_NEAR(clm[0].ft, 1.5, 1e-12);
  check_all(s, run_setup(s), clm, "friction clm sliding");
}

// fix adapt of kn, kt, mu and fcl (the values are set before the first force evaluation)
TEST(StressSplit, FixAdaptContactCoefficients)
{
  struct Case {
    const char *name;
    double value;
  };
  for (const Case &c : {Case{"kn", 1800.0}, Case{"kt", 250.0}, Case{"mu", 0.02}, Case{"fcl", 2.0}}) {
    Config s = three_spheres();
    s.extra = std::string("variable adapted equal ") + num(c.value) + "\nfix ad all adapt 1 pair lubricate/clm " +
        c.name + " * * v_adapted reset no\n";
    Config hand = s;
    for (Coeffs *k : {&hand.c11, &hand.c12, &hand.c22}) {
      if (std::string(c.name) == "kn") k->kn = c.value;
      if (std::string(c.name) == "kt") k->kt = c.value;
      if (std::string(c.name) == "mu") k->mu = c.value;
      if (std::string(c.name) == "fcl") k->fcl = c.value;
    }
    const std::vector<PairHand> pairs = all_pairs(hand), base = all_pairs(three_spheres());
    // the adapted value changes the answer
    ASSERT_GT(std::fabs(pairs[0].ft - base[0].ft) + std::fabs(pairs[0].fn - base[0].fn), 1e-3) << c.name;
    check_all(s, run_setup(s), pairs, std::string("fix adapt ") + c.name);
  }
}

// dimension 2: the stress is per area, the z columns are zero
TEST(StressSplit, DimensionTwo)
{
  Config s = three_spheres();
  s.two_d = true;
  for (Sphere &sp : s.spheres) sp.v[2] = 0.0;
  check_all(s, run_setup(s), all_pairs(s), "dimension 2");
}

// hmin and hmax as set: the 1-3 gap clamped at hmin 0.01, a 2-3 gap lubricated with hmax 0.8
TEST(StressSplit, NonDefaultHminHmax)
{
  Config s = three_spheres();
  s.hmin = 0.01;
  s.hmax = 0.8;
  s.skin = 1.7;
  const std::vector<PairHand> pairs = all_pairs(s);
  ASSERT_GT(norm(pairs[2].fluid), 0.0);
  check_all(s, run_setup(s), pairs, "hmin 0.01 hmax 0.8");
}
