// SPDX-License-Identifier: GPL-2.0-only
// Spheres at reproducible random positions with IDs that do not depend on
// the number of MPI ranks: create_atoms random numbers the atoms rank by
// rank, so runs on 1 and 2 ranks would give the same position different IDs
// (and different velocities from 'velocity ... loop all').
#ifndef LUBECLM_TESTS_RANDOM_SPHERES_H
#define LUBECLM_TESTS_RANDOM_SPHERES_H

#include <random>
#include <string>

// create_atoms commands for n atoms of type 1, uniform in the box [0, edge)^3
inline std::string random_spheres(int n, double edge, unsigned seed)
{
  std::mt19937 generator(seed);    // its sequence is fixed by the standard
  auto coordinate = [&] { return edge * (generator() / 4294967296.0); };
  std::string commands;
  for (int i = 0; i < n; i++) {
    const double x = coordinate(), y = coordinate(), z = coordinate();
    commands += "create_atoms 1 single " + std::to_string(x) + " " + std::to_string(y) + " " +
        std::to_string(z) + " units box\n";
  }
  return commands;
}

#endif
