#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""The rules that make a point of a study a run to trust, shared by the studies
(../flowcurve/study.py, ../flowcurve/lfdem_comparison.py, ../stress_control/sweep.py), the
benchmarks (bench/timestep_scan.py), tests/long/long_run.py and the tests:

  explicit step   fix nve/sphere is stable only below 0.5 m/(6 pi eta_f a_sq(h_min)) of the
                  stiffest pair (pair lubricate/clm's check_timestep, with the Jeffrey-Onishi
                  squeeze coefficient at the gap floor): a study point past it is refused
  contact step    0.2 sqrt(m/kn), the only limit of fix nve/sphere/clm
  hard particles  kn per run from the expected shear stress sigma_xy, so that the largest
                  overlap stays below 1 % of d_ij: largest overlap / d_ij = c sigma_xy d / kn
                  in the hard-particle limit, c = OVERLAP_PER_STRESS (measured, below), so
                  kn = max(the set's kn, c sigma_xy d / 0.01); the step follows kn
  sampling        an odd stride for a series sampled on a fixed line stride, and the stride a
                  series file records in its header (examples/shear/in.measure)

The spheres are those of every input here: diameters 1 and 1.4, density 1, gap floor
h_min = 0.001 d_ij, d_ij = d_i d_j/(d_i + d_j). Standard library only.

    run_rules.py [--eta 1] [--sigma 165 --kn 1e5 --dt 2e-4]
"""
import argparse
import math
import re

DIAMETERS = (1.0, 1.4)
DENSITY = 1.0
HMIN = 0.001                 # gap floor h_min / d_ij (pair_style ... hmin 0.001)
EXPLICIT_FRACTION = 0.5      # PairLubricateCLM::DENSE_LUBE_FRACTION: the warning's fraction
CONTACT_FRACTION = 0.2       # dt <= 0.2 sqrt(m/kn): ~30 steps per contact period

# The hard-particle rule. c: largest overlap/d_ij times kn/(sigma_xy d), measured on the
# committed studies made with the sets' kn: over the 60 points of regimes (a) and (b) of
# ../flowcurve/results_fit.csv and results_reduced.csv whose largest overlap is at most 2 %
# (where it scales as 1/kn: ../flowcurve/lfdem_comparison.csv, kn 1e4, 1e5, 1e6 at one stress,
# c = 49, 58, 58) c is 96 (median) and 192 (largest); c = 200 covers them all.
OVERLAP_PER_STRESS = 200.0
HARD_OVERLAP = 0.01          # the rule's target: largest overlap below 1 % of d_ij
FLAG_OVERLAP = 0.02          # a point above 2 % is flagged (CSV column overlap_flag, figures)
FLAG_LABEL = "largest overlap > 2 % $d_{ij}$ (flagged)"


def sphere_mass(d, density=DENSITY):
    return density * math.pi / 6.0 * d ** 3


def reduced_mass(di, dj, density=DENSITY):
    mi, mj = sphere_mass(di, density), sphere_mass(dj, density)
    return mi * mj / (mi + mj)


def squeeze_coefficient(ai, aj, hmin=HMIN):
    """a_sq(h_min): the Jeffrey-Onishi squeeze coefficient a_i X11A at the gap floor, as
    lubrication_law.h's JeffreyOnishi::squeeze (s = a_i + a_j, p = a_i a_j, the symmetric gap
    xi = 2 h/s) evaluated at h = hmin d_ij: c_inv/xi + (c_log + c_xlog xi) ln(1/xi)."""
    s, p = ai + aj, ai * aj
    xi = hmin * (2.0 * p / s) * 2.0 / s
    c_inv = 2.0 * p * p / s ** 3
    c_log = p * (s * s + 5.0 * p) / (5.0 * s ** 3)
    c_xlog = (s ** 4 + 14.0 * p * s * s - 63.0 * p * p) / (42.0 * s ** 3)
    return c_inv / xi + (c_log + c_xlog * xi) * math.log(1.0 / xi)


def lubrication_time(eta_f, diameters=DIAMETERS, hmin=HMIN, density=DENSITY):
    """The smallest m/(6 pi eta_f a_sq(h_min)) over the type pairs, m their reduced mass: what
    pair lubricate/clm prints as "m/(6 pi eta a_sq(h_min))" in its settings line."""
    return min(reduced_mass(di, dj, density) /
               (6.0 * math.pi * eta_f * squeeze_coefficient(di / 2.0, dj / 2.0, hmin))
               for k, di in enumerate(diameters) for dj in diameters[k:])


def explicit_squeeze_limit(eta_f, diameters=DIAMETERS, hmin=HMIN, density=DENSITY):
    """The largest dt at which fix nve/sphere integrates the squeeze of touching pairs stably
    (5.5e-5 for eta_f = 1): past it the fluid stress alternates from step to step."""
    return EXPLICIT_FRACTION * lubrication_time(eta_f, diameters, hmin, density)


def contact_limit(kn, diameters=DIAMETERS, density=DENSITY):
    """0.2 sqrt(m/kn) for the lightest pair (two small spheres, m = pi/12)."""
    m = min(reduced_mass(di, dj, density) for k, di in enumerate(diameters) for dj in diameters[k:])
    return CONTACT_FRACTION * math.sqrt(m / kn)


def refuse_unstable_explicit(name, integrate, dt, eta_f):
    """A study point that integrates explicitly (fix nve/sphere) past the squeeze limit is an
    error of its config, not a warning in a log: raise ValueError saying what to change."""
    limit = explicit_squeeze_limit(eta_f)
    if integrate == "nve/sphere" and dt > limit:
        raise ValueError(
            f"point {name}: fix nve/sphere at dt {dt:g} is past the explicit squeeze limit "
            f"{limit:.3g} = 0.5 m/(6 pi eta_f a_sq(h_min)) (eta_f {eta_f:g}); its stresses would "
            f"alternate from step to step. Use fix nve/sphere/clm or dt <= {limit:.2g}")


def _significant(x, up):
    """x rounded to 2 significant digits, up or down."""
    exponent = math.floor(math.log10(x)) - 1
    q = x / 10.0 ** exponent
    return float(f"{math.ceil(q - 1e-9) if up else math.floor(q + 1e-9)}e{exponent}")


def round_significant(x):
    """x rounded to 2 significant digits (the validation study's kn factors)."""
    return float(f"{x:.2g}")


def hard_particle_kn(sigma_xy, kn_set, d=1.0):
    """kn (kt = 2/7 kn) that keeps the largest overlap near HARD_OVERLAP d_ij at the expected
    shear stress: c sigma_xy d / HARD_OVERLAP rounded up to 2 significant digits, never softer
    than the set's kn."""
    return max(kn_set, _significant(OVERLAP_PER_STRESS * sigma_xy * d / HARD_OVERLAP, up=True))


def hard_particle_step(dt_regime, kn):
    """The step that follows kn with the implicit lubrication: min(the regime's dt,
    0.2 sqrt(m/kn) rounded down to 2 significant digits)."""
    return min(dt_regime, _significant(contact_limit(kn), up=False))


def overlap_flag(max_overlap):
    """1 when the largest overlap / d_ij is above FLAG_OVERLAP: the hard-particle limit is not
    held at that point (NaN, an overlap not measured, is not flagged)."""
    return int(max_overlap > FLAG_OVERLAP)


def odd_stride(n, most):
    """The largest odd divisor of n not above most (at least 1): samples on it never fall on
    steps of one parity only, and n steps hold a whole number of them."""
    return max(k for k in range(1, max(1, most) + 1, 2) if n % k == 0)


SAMPLING = re.compile(r"ave/time Nevery (\d+) Nrepeat (\d+) Nfreq (\d+)")


def series_sampling(path):
    """(Nevery, Nrepeat, Nfreq) of a time series from the line the inputs print before its fix
    ave/time ("# fix series: ave/time Nevery 5 Nrepeat 200 Nfreq 1000"), or None for a file
    written before that line."""
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            m = SAMPLING.search(line)
            if m:
                return tuple(int(g) for g in m.groups())
    return None


def sample_stride(path):
    """Nevery of a time series file (NaN where it is not recorded)."""
    sampling = series_sampling(path)
    return sampling[0] if sampling else math.nan


def describe_sampling(sampling):
    """series_sampling()'s answer in words, for the analysis scripts' output."""
    if sampling is None:
        return "sampling stride not recorded (a series written before the inputs printed it)"
    nevery, nrepeat, nfreq = sampling
    every = "every step" if nevery == 1 else f"every {nevery} steps"
    return (f"samples {every}, each line the mean of {nrepeat} over {nfreq} steps"
            f"{'' if nevery % 2 else ' (EVEN stride: may alias a step-to-step alternation)'}")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--eta", type=float, default=1.0, help="fluid viscosity eta_f (default 1)")
    ap.add_argument("--sigma", type=float, help="expected shear stress sigma_xy: the rule's kn, dt")
    ap.add_argument("--kn", type=float, default=1.0e5, help="the set's kn (default 1e5)")
    ap.add_argument("--dt", type=float, default=2.0e-4, help="the regime's dt (default 2e-4)")
    args = ap.parse_args()
    print(f"m/(6 pi eta a_sq(h_min)) = {lubrication_time(args.eta):.4g}, explicit squeeze limit "
          f"{explicit_squeeze_limit(args.eta):.4g}, contact limit at kn {args.kn:g}: "
          f"{contact_limit(args.kn):.4g}")
    if args.sigma is not None:
        kn = hard_particle_kn(args.sigma, args.kn)
        print(f"hard-particle rule at sigma_xy {args.sigma:g}: kn {kn:g}, kt {2.0 / 7.0 * kn:.6g}, "
              f"dt {hard_particle_step(args.dt, kn):g} (fix nve/sphere/clm)")


if __name__ == "__main__":
    main()
