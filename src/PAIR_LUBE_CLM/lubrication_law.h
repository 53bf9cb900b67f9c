/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   Near-field lubrication between two unequal spheres: the resistance
   coefficients and the forces and torques of a pair.

   Pure functions of the radii, the effective gap and the velocities: no
   LAMMPS dependency, so the unit tests call them directly.
   doc/pair_lubricate_clm.rst has the equations and the table of each term.

   Laws (pair_style keyword resistance):
     JeffreyOnishi  (jo, default) the near-field, O(ln 1/xi), pair resistance
                    of Jeffrey & Onishi (J. Fluid Mech. 139, 1984) / Kim &
                    Karrila, translation and rotation of both spheres, written
                    with the symmetric gap xi = 2 h / (a_i + a_j) as
                      squeeze  X11A on (v_ij.n) n
                      sliding  C_s on s = (I - nn) v_ij - (a_i w_i + a_j w_j) x n
                      tilt     C_e on e = t (I - nn) v_ij - kappa (a_i w_i - a_j w_j) x n
                    (t = (1/a_j - 1/a_i)/2, kappa = 1/(2 a*), a* = a_i a_j/(a_i + a_j)):
                    dissipation C_s|s|^2 + C_e|e|^2 >= 0, a symmetric
                    resistance matrix, no force on a rigidly moving pair. For
                    pure translation it is Y11A; its log terms are JO's Y11A,
                    Y11B, Y12B, Y11C and Y12C.
     Seed           (seed) the law as typeset in the Ness & Sun paper: the
                    shear force on the translational velocity only, a "pump"
                    torque on omega_i - omega_j (pump kk: Y11C; pump seed: the
                    paper's coefficient). Not dissipative, not reciprocal:
                    for comparison only.
     StockPoly      (poly) the law of LAMMPS pair lubricate/poly (flaglog 1,
                    flagfld 0): per-sphere coefficients in the gap h/a_i, shear
                    force on the relative surface velocity s, pump torque Y11C
                    on omega_i - omega_j. F_ji != -F_ij for a_i != a_j.
     Normal         (normal) the squeeze mode of JeffreyOnishi alone, the
                    tangential and rotational resistances off (LF_DEM's
                    lubrication_model normal): central pair forces.
------------------------------------------------------------------------- */

#ifndef LUBECLM_LUBRICATION_LAW_H
#define LUBECLM_LUBRICATION_LAW_H

#include <cmath>

#include "lubeclm_inline.h"
#include "simd_math.h"
#include "vec3.h"

namespace LubeCLM {

// the law (pair_style keyword resistance); the values are stored in restart files
enum class ResistanceSet { JeffreyOnishi = 0, StockPoly = 1, Seed = 2, Normal = 3 };

// the laws written as the pair resistance (pair_forces_jo): JeffreyOnishi, and Normal, its
// squeeze mode alone
constexpr bool is_pair_resistance(ResistanceSet set)
{
  return set == ResistanceSet::JeffreyOnishi || set == ResistanceSet::Normal;
}
// pump coefficient of the Seed law (keyword pump)
enum class PumpForm { KimKarrila, Seed };

// Resistances of one pair at one gap. Squeeze, shear and sliding have the
// dimension of a length, tilt of a length^3, pump is dimensionless; forces are
// 6 pi eta times (length x velocity), the pump torque 8 pi eta a^3 pump omega.
struct Resistance {
  double squeeze_i, squeeze_j;    // X11A (all laws)
  double shear_i, shear_j;        // Y11A on translation (Seed, StockPoly)
  double pump_i, pump_j;          // torque on omega_i - omega_j (Seed, StockPoly)
  double sliding, tilt;           // the two tangential modes (JeffreyOnishi)
};

// Pair length scale of the paper: d_ij = d_i d_j / (d_i + d_j) = 2 a_i a_j / (a_i + a_j).
inline double pair_diameter(double ai, double aj)
{
  return 2.0 * ai * aj / (ai + aj);
}

// Every near-field resistance here is a series in a scaled gap x:
//   R(x) = c_inv / x + (c_log + c_xlog x) ln(1/x)
struct GapSeries {
  double c_inv, c_log, c_xlog;
  // at x, given 1/x and ln(1/x) (computed once per pair)
  double at(double x, double inv_x, double log_inv_x) const
  {
    return c_inv * inv_x + (c_log + c_xlog * x) * log_inv_x;
  }
};

// The coefficients of one pair (they depend on the radii only, so a pair
// style can tabulate them per type pair), and the gap scale of each side:
// x_i = h_eff * inv_scale_i. The Jeffrey-Onishi and Seed laws share one x = xi.
struct ResistanceCoeffs {
  double inv_scale_i, inv_scale_j;
  bool shared_gap;
  GapSeries squeeze_i, squeeze_j, shear_i, shear_j, pump_i, pump_j;
  GapSeries sliding, tilt;
  double ai, aj;
  double tilt_t;    // t = (1/a_j - 1/a_i)/2: translation in the tilt mode (odd under i <-> j)
  double kappa;     // 1/(2 a*) = (a_i + a_j)/(2 a_i a_j)
};

namespace JeffreyOnishi {

  // a_i X11A(xi; lambda = a_j/a_i), written with s = a_i + a_j, p = a_i a_j.
  inline GapSeries squeeze(double s, double p)
  {
    const double s2 = s * s, s3 = s2 * s;
    // a^4 + 18 a^3 b - 29 a^2 b^2 + 18 a b^3 + b^4 in s, p
    const double quartic = s2 * s2 + 14.0 * p * s2 - 63.0 * p * p;
    return {2.0 * p * p / s3, p * (s2 + 5.0 * p) / (5.0 * s3), quartic / (42.0 * s3)};
  }

  // a_i Y11A(xi; lambda)
  inline GapSeries shear(double s, double p)
  {
    const double s2 = s * s, s3 = s2 * s;
    // 16 a^4 - 45 a^3 b + 58 a^2 b^2 - 45 a b^3 + 16 b^4 in s, p
    const double quartic = 16.0 * s2 * s2 - 109.0 * p * s2 + 180.0 * p * p;
    return {0.0, 4.0 * p * (2.0 * s2 - 3.0 * p) / (15.0 * s3), 2.0 * quartic / (375.0 * s3)};
  }

  // sliding mode, C_s / (6 pi eta): a*/3 ln(1/xi) plus Y11A's O(xi ln) term,
  // so that sliding + tilt t^2 = a_i Y11A for pure translation
  inline GapSeries sliding(double s, double p)
  {
    return {0.0, p / (3.0 * s), shear(s, p).c_xlog};
  }

  // tilt mode, C_e / (6 pi eta) = (4/5) a*^3 ln(1/xi)
  inline GapSeries tilt(double s, double p)
  {
    const double astar = p / s;
    return {0.0, 0.8 * astar * astar * astar, 0.0};
  }

  // Y11C(xi; lambda): rotation of i relative to j (Kim & Karrila eq. 9.27)
  inline GapSeries pump_kk(double lambda)
  {
    return {0.0, 2.0 * lambda / (5.0 * (1.0 + lambda)),
            (8.0 + 6.0 * lambda + 33.0 * lambda * lambda) / (125.0 * (1.0 + lambda))};
  }

  // The seed paper's pump coefficient. Its leading term is the paper's
  // beta(4+beta)/(10(1+beta)^2) (the form stock LAMMPS used before 2016);
  // the correction takes Jeffrey & Onishi's Y11B g3 numerator with the
  // literature's xi ln(1/xi) gap dependence (the paper prints d_i/(2h) ln).
  inline GapSeries pump_seed(double lambda)
  {
    const double l1 = 1.0 + lambda;
    return {0.0, lambda * (4.0 + lambda) / (10.0 * l1 * l1),
            (32.0 - 33.0 * lambda + 83.0 * lambda * lambda + 43.0 * lambda * lambda * lambda) /
                (250.0 * l1 * l1)};
  }

}    // namespace JeffreyOnishi

namespace StockPoly {

  // pair lubricate/poly (flaglog 1) coefficients for sphere i, in its own
  // gap hs = h/a_i, beta = a_j/a_i; same units as the JeffreyOnishi ones.
  inline GapSeries squeeze(double ai, double beta)
  {
    const double b1 = 1.0 + beta, b2 = beta * beta;
    return {ai * b2 / (b1 * b1), ai * (1.0 + 7.0 * beta + b2) / (5.0 * b1 * b1 * b1),
            ai * (1.0 + 18.0 * beta - 29.0 * b2 + 18.0 * b2 * beta + b2 * b2) /
                (21.0 * b1 * b1 * b1 * b1)};
  }

  inline GapSeries shear(double ai, double beta)
  {
    const double b1 = 1.0 + beta, b2 = beta * beta;
    return {0.0, ai * 4.0 * beta * (2.0 + beta + 2.0 * b2) / (15.0 * b1 * b1 * b1),
            ai * 4.0 * (16.0 - 45.0 * beta + 58.0 * b2 - 45.0 * b2 * beta + 16.0 * b2 * b2) /
                (375.0 * b1 * b1 * b1 * b1)};
  }

  inline GapSeries pump(double beta)
  {
    const double b1 = 1.0 + beta;
    return {0.0, 2.0 * beta / (5.0 * b1), 2.0 * (8.0 + 6.0 * beta + 33.0 * beta * beta) / (125.0 * b1 * b1)};
  }

}    // namespace StockPoly

inline ResistanceCoeffs resistance_coeffs(double ai, double aj, ResistanceSet set, PumpForm pump)
{
  ResistanceCoeffs c{};
  c.ai = ai;
  c.aj = aj;
  c.tilt_t = 0.5 * (1.0 / aj - 1.0 / ai);
  c.kappa = 0.5 * (ai + aj) / (ai * aj);
  if (set == ResistanceSet::StockPoly) {
    c.inv_scale_i = 1.0 / ai;
    c.inv_scale_j = 1.0 / aj;
    c.shared_gap = false;
    c.squeeze_i = StockPoly::squeeze(ai, aj / ai);
    c.squeeze_j = StockPoly::squeeze(aj, ai / aj);
    c.shear_i = StockPoly::shear(ai, aj / ai);
    c.shear_j = StockPoly::shear(aj, ai / aj);
    c.pump_i = StockPoly::pump(aj / ai);
    c.pump_j = StockPoly::pump(ai / aj);
    return c;
  }
  const double s = ai + aj, p = ai * aj;
  c.inv_scale_i = c.inv_scale_j = 2.0 / s;
  c.shared_gap = true;
  c.squeeze_i = c.squeeze_j = JeffreyOnishi::squeeze(s, p);
  c.shear_i = c.shear_j = JeffreyOnishi::shear(s, p);
  if (set != ResistanceSet::Normal) {    // Normal: the squeeze mode only
    c.sliding = JeffreyOnishi::sliding(s, p);
    c.tilt = JeffreyOnishi::tilt(s, p);
  }
  if (pump == PumpForm::KimKarrila) {
    c.pump_i = JeffreyOnishi::pump_kk(aj / ai);
    c.pump_j = JeffreyOnishi::pump_kk(ai / aj);
  } else {
    c.pump_i = JeffreyOnishi::pump_seed(aj / ai);
    c.pump_j = JeffreyOnishi::pump_seed(ai / aj);
  }
  return c;
}

// The resistances of the laws with the symmetric gap (JeffreyOnishi, Seed)
// at x = xi, given 1/x and ln(1/x): no call, so a batched loop vectorises it.
LUBECLM_ALWAYS_INLINE Resistance resistance_shared_gap(const ResistanceCoeffs &c, double x,
                                                       double inv_x, double log_inv_x)
{
  Resistance r;
  r.squeeze_i = r.squeeze_j = c.squeeze_i.at(x, inv_x, log_inv_x);
  r.shear_i = r.shear_j = c.shear_i.at(x, inv_x, log_inv_x);
  r.pump_i = c.pump_i.at(x, inv_x, log_inv_x);
  r.pump_j = c.pump_j.at(x, inv_x, log_inv_x);
  r.sliding = c.sliding.at(x, inv_x, log_inv_x);
  r.tilt = c.tilt.at(x, inv_x, log_inv_x);
  return r;
}

// LF_DEM's contact dashpot (the comparison mode, pair_style keyword dashpot t_r). LF_DEM
// switches lubrication off inside a contact and puts there a dashpot whose normal resistance is
// the squeeze's leading term, 1/xi replaced by 4 kn t_r in its units (force 6 pi eta a^2 gdot,
// length a the smallest radius, time 1/gdot): 4 kn t_r / (6 pi eta a) in ours, gdot cancels.
// Two equal spheres of radius a then relax their overlap in t_r: (6 pi eta) (a/4) 4 kn t_r /
// (6 pi eta a) = kn t_r. Its tangential resistances (the leading ln terms at the shifted gap
// floor, ln(1/delta)) are those of the floor here: only the squeeze changes.
inline double dashpot_factor(double kn, double relaxation_time, double eta, double a_ref)
{
  return 4.0 * kn * relaxation_time / (6.0 * 3.14159265358979323846 * eta * a_ref);
}

// The squeeze resistance of a pair inside a contact with LF_DEM's dashpot (a length, as
// Resistance's): the leading 1/xi coefficient of its X11A times dashpot_factor().
inline double dashpot_squeeze(const ResistanceCoeffs &c, double factor)
{
  return c.squeeze_i.c_inv * factor;
}

// The resistances at effective gap heff (> 0, already clamped): one log and
// one division for the laws with the symmetric gap, one of each per side for
// the stock law.
LUBECLM_ALWAYS_INLINE Resistance resistance(const ResistanceCoeffs &c, double heff)
{
  const double xi = heff * c.inv_scale_i;
  const double inv_i = 1.0 / xi, log_i = -std::log(xi);
  if (c.shared_gap) return resistance_shared_gap(c, xi, inv_i, log_i);
  Resistance r;
  r.squeeze_i = c.squeeze_i.at(xi, inv_i, log_i);
  r.shear_i = c.shear_i.at(xi, inv_i, log_i);
  r.pump_i = c.pump_i.at(xi, inv_i, log_i);
  r.sliding = c.sliding.at(xi, inv_i, log_i);
  r.tilt = c.tilt.at(xi, inv_i, log_i);
  const double xj = heff * c.inv_scale_j;
  const double inv_j = 1.0 / xj, log_j = -std::log(xj);
  r.squeeze_j = c.squeeze_j.at(xj, inv_j, log_j);
  r.shear_j = c.shear_j.at(xj, inv_j, log_j);
  r.pump_j = c.pump_j.at(xj, inv_j, log_j);
  return r;
}

inline Resistance resistance(double ai, double aj, double heff, ResistanceSet set, PumpForm pump)
{
  return resistance(resistance_coeffs(ai, aj, set, pump), heff);
}

/* ----------------------------------------------------------------------
   Forces and torques of one pair.
   n = (x_i - x_j)/r, vij = v_i - v_j (total velocities), wi, wj the spins;
   drag = 6 pi eta and spin = 8 pi eta in force units. ftan_i is the
   tangential part of the force on i.
------------------------------------------------------------------------- */

struct LubricationForces {
  double fi[3], fj[3], ti[3], tj[3], ftan_i[3];
};

// The squeeze mode of the pair resistance: the normal force on i (minus it on j) for the
// normal relative velocity vn = (v_i - v_j).n; x the squeeze resistance (force per velocity)
LUBECLM_ALWAYS_INLINE double squeeze_force(double x, double vn)
{
  return -x * vn;
}

// the Jeffrey-Onishi pair resistance (two tangential modes)
LUBECLM_ALWAYS_INLINE LubricationForces pair_forces_jo(const ResistanceCoeffs &c, const Resistance &r,
                                        const double n[3], const double vij[3],
                                        const double wi[3], const double wj[3], double drag)
{
  const double ai = c.ai, aj = c.aj, t = c.tilt_t, kappa = c.kappa;
  const double vn = dot3(vij, n);
  double wsum[3], wdiff[3];
  for (int k = 0; k < 3; k++) {
    wsum[k] = ai * wi[k] + aj * wj[k];
    wdiff[k] = kappa * (ai * wi[k] - aj * wj[k]);
  }
  double wsum_x_n[3], wdiff_x_n[3];
  cross3(wsum, n, wsum_x_n);
  cross3(wdiff, n, wdiff_x_n);
  // the modes' tractions: A = C_s s, B = C_e e
  const double cs = drag * r.sliding, ce = drag * r.tilt;
  const double fsq = squeeze_force(drag * r.squeeze_i, vn);
  double A[3], B[3];
  LubricationForces out;
  for (int k = 0; k < 3; k++) {
    const double vt = vij[k] - vn * n[k];
    A[k] = cs * (vt - wsum_x_n[k]);
    B[k] = ce * (t * vt - wdiff_x_n[k]);
    out.ftan_i[k] = -(A[k] + t * B[k]);
    out.fi[k] = fsq * n[k] + out.ftan_i[k];
    out.fj[k] = -out.fi[k];
  }
  double n_x_A[3], n_x_B[3];
  cross3(n, A, n_x_A);
  cross3(n, B, n_x_B);
  for (int k = 0; k < 3; k++) {
    out.ti[k] = ai * (n_x_A[k] + kappa * n_x_B[k]);
    out.tj[k] = aj * (n_x_A[k] - kappa * n_x_B[k]);
  }
  return out;
}

// The diagonal block of the pair resistance for one of its spheres (side_i: sphere i, else
// sphere j): the 6x6 matrix d(-F, -T)/d(v, omega) of that sphere with the other one still,
// added into block (lower triangle, rows v_x v_y v_z w_x w_y w_z: b[0]; b[1] b[2]; ...).
// It follows from writing pair_forces_jo() as its three modes, F = -J^T C J U with
//   squeeze  vn = +-n.v                       C = X (drag squeeze)
//   sliding  s  = +-P v + a n x w             C = C_s
//   tilt     e  = +-t P v +- kappa a n x w    C = C_e   (P = I - nn; + for i, - for j)
// so that vv = X nn + (C_s + t^2 C_e) P, vw = +-a (C_s +- t kappa C_e) [n x],
// ww = a^2 (C_s + kappa^2 C_e) P (tests/test_kernels.cpp checks it against pair_forces_jo).
// The preconditioner of the implicit step; coefficients in force per velocity (drag included).
inline void add_self_block_jo(const ResistanceCoeffs &c, double squeeze, double sliding,
                              double tilt, const double n[3], bool side_i, double block[21])
{
  const double sign = side_i ? 1.0 : -1.0, a = side_i ? c.ai : c.aj;
  const double t = c.tilt_t, kappa = c.kappa;
  const double tangential = sliding + t * t * tilt;
  const double coupling = sign * a * (sliding + sign * t * kappa * tilt);
  const double spin = a * a * (sliding + kappa * kappa * tilt);
  // [n x] as a matrix: w -> n x w
  const double nx[3][3] = {{0.0, -n[2], n[1]}, {n[2], 0.0, -n[0]}, {-n[1], n[0], 0.0}};
  double full[6][6];
  for (int r = 0; r < 3; r++)
    for (int k = 0; k < 3; k++) {
      const double p = (r == k ? 1.0 : 0.0) - n[r] * n[k];
      full[r][k] = squeeze * n[r] * n[k] + tangential * p;
      full[3 + r][3 + k] = spin * p;
      full[r][3 + k] = coupling * nx[r][k];
      full[3 + k][r] = full[r][3 + k];
    }
  int m = 0;
  for (int r = 0; r < 6; r++)
    for (int k = 0; k <= r; k++) block[m++] += full[r][k];
}

// The Seed law (shear on v_t only) and the StockPoly law (shear on the
// relative surface velocity): a per-sphere shear force with its lever-arm
// torque at the point of closest approach, and a pump torque on the
// tangential part of omega_i - omega_j.
LUBECLM_ALWAYS_INLINE LubricationForces pair_forces_pump(const ResistanceCoeffs &c, const Resistance &r,
                                          bool surface_velocity, const double n[3],
                                          const double vij[3], const double wi[3],
                                          const double wj[3], double drag, double spin)
{
  const double ai = c.ai, aj = c.aj;
  const double vn = dot3(vij, n);
  double wsum_x_n[3] = {0.0, 0.0, 0.0};
  if (surface_velocity) {
    const double wsum[3] = {ai * wi[0] + aj * wj[0], ai * wi[1] + aj * wj[1], ai * wi[2] + aj * wj[2]};
    cross3(wsum, n, wsum_x_n);
  }
  double wij[3];
  for (int k = 0; k < 3; k++) wij[k] = wi[k] - wj[k];
  const double wn = dot3(wij, n);
  const double shear_i = -drag * r.shear_i, squeeze_i = -drag * r.squeeze_i * vn;
  const double shear_j = drag * r.shear_j, squeeze_j = drag * r.squeeze_j * vn;
  double ftan_j[3];
  LubricationForces out;
  for (int k = 0; k < 3; k++) {
    const double vt = vij[k] - vn * n[k] - wsum_x_n[k];
    out.ftan_i[k] = shear_i * vt;
    ftan_j[k] = shear_j * vt;
    out.fi[k] = squeeze_i * n[k] + out.ftan_i[k];
    out.fj[k] = squeeze_j * n[k] + ftan_j[k];
  }
  // lever arms: -a_i n (on i), +a_j n (on j)
  double ni_x_f[3], nj_x_f[3];
  cross3(n, out.ftan_i, ni_x_f);
  cross3(n, ftan_j, nj_x_f);
  const double pump_i = -spin * ai * ai * ai * r.pump_i;
  const double pump_j = spin * aj * aj * aj * r.pump_j;
  for (int k = 0; k < 3; k++) {
    const double wt = wij[k] - wn * n[k];
    out.ti[k] = -ai * ni_x_f[k] + pump_i * wt;
    out.tj[k] = aj * nj_x_f[k] + pump_j * wt;
  }
  return out;
}

LUBECLM_ALWAYS_INLINE LubricationForces pair_forces(ResistanceSet law, const ResistanceCoeffs &c,
                                     const Resistance &r, const double n[3], const double vij[3],
                                     const double wi[3], const double wj[3], double drag,
                                     double spin)
{
  if (is_pair_resistance(law)) return pair_forces_jo(c, r, n, vij, wi, wj, drag);
  return pair_forces_pump(c, r, law == ResistanceSet::StockPoly, n, vij, wi, wj, drag, spin);
}

}    // namespace LubeCLM

#endif
