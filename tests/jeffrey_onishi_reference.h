// SPDX-License-Identifier: GPL-2.0-only
// Jeffrey & Onishi's near-field resistance functions, written in their own
// notation (lambda = a_j/a_i, xi = 2h/(a_i+a_j)), independently of the kernel
// in src/PAIR_LUBE_CLM/lubrication_law.h (which uses a_i + a_j and a_i a_j):
//   X11A = g1/xi + g2 ln(1/xi) + g3 xi ln(1/xi),
//     g1 = 2 l^2/(1+l)^3, g2 = l(1+7l+l^2)/(5(1+l)^3), g3 = (1+18l-29l^2+18l^3+l^4)/(42(1+l)^3)
//   Y11A = g2 ln(1/xi) + g3 xi ln(1/xi),
//     g2 = 4l(2+l+2l^2)/(15(1+l)^3), g3 = 2(16-45l+58l^2-45l^3+16l^4)/(375(1+l)^3)
//   Y11C = g2 ln(1/xi) + g3 xi ln(1/xi),
//     g2 = 2l/(5(1+l)), g3 = (8+6l+33l^2)/(125(1+l))
// (J. Fluid Mech. 139 (1984) 261, eqs. 3.17-3.19, 4.13-4.15, 7.9-7.11).
//
// The rotational couplings, leading (log) terms only (JO 1984 sections 5-7;
// Kim & Karrila 1991 ch. 11; the same functions LF_DEM uses):
//   Y11B ~ -(1/5) l(4+l)/(1+l)^2 ln(1/xi)     prefactor 4 pi eta a_i^2
//   Y11C ~ (2/5) l/(1+l) ln(1/xi)             prefactor 8 pi eta a_i^3
//   Y12C ~ (4/5) l^2/(1+l)^4 ln(1/xi)         prefactor pi eta (a_i + a_j)^3
// Signs, with n = (x_i - x_j)/|x_i - x_j| (from j to i) and omega tangential:
//   force on i from the spin of i        F_i = 4 pi eta a_i^2 Y11B (n x omega_i)
//   torque on i from the spin of i       T_i = -8 pi eta a_i^3 Y11C omega_i
//   torque on j from the spin of i       T_j = -pi eta (a_i + a_j)^3 Y12C omega_i
// (a spinning sphere drags its partner's facing surface along: F_i opposes the
// velocity of its own facing surface, and both torques oppose omega_i).
#ifndef LUBECLM_TESTS_JEFFREY_ONISHI_REFERENCE_H
#define LUBECLM_TESTS_JEFFREY_ONISHI_REFERENCE_H

#include <cmath>

namespace JeffreyOnishiReference {

inline double X11A(double l, double xi)
{
  const double L = std::log(1.0 / xi), l1 = 1.0 + l;
  const double g1 = 2.0 * l * l / std::pow(l1, 3);
  const double g2 = l * (1.0 + 7.0 * l + l * l) / (5.0 * std::pow(l1, 3));
  const double g3 = (1.0 + 18.0 * l - 29.0 * l * l + 18.0 * std::pow(l, 3) + std::pow(l, 4)) /
      (42.0 * std::pow(l1, 3));
  return g1 / xi + g2 * L + g3 * xi * L;
}

inline double Y11A(double l, double xi)
{
  const double L = std::log(1.0 / xi), l1 = 1.0 + l;
  const double g2 = 4.0 * l * (2.0 + l + 2.0 * l * l) / (15.0 * std::pow(l1, 3));
  const double g3 = 2.0 *
      (16.0 - 45.0 * l + 58.0 * l * l - 45.0 * std::pow(l, 3) + 16.0 * std::pow(l, 4)) /
      (375.0 * std::pow(l1, 3));
  return g2 * L + g3 * xi * L;
}

inline double Y11C(double l, double xi)
{
  const double L = std::log(1.0 / xi), l1 = 1.0 + l;
  return 2.0 * l / (5.0 * l1) * L + (8.0 + 6.0 * l + 33.0 * l * l) / (125.0 * l1) * xi * L;
}

// leading (log) terms of the rotational couplings
inline double Y11B_log(double l, double xi)
{
  return -0.2 * l * (4.0 + l) / std::pow(1.0 + l, 2) * std::log(1.0 / xi);
}

inline double Y11C_log(double l, double xi)
{
  return 0.4 * l / (1.0 + l) * std::log(1.0 / xi);
}

inline double Y12C_log(double l, double xi)
{
  return 0.8 * l * l / std::pow(1.0 + l, 4) * std::log(1.0 / xi);
}

}    // namespace JeffreyOnishiReference

#endif
