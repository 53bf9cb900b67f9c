# The seed's three flow-curve regimes (its Figs. 2a-c) with hard particles (the hard-particle
# rule: kn per point from its expected stress, the largest overlap near 1 % d_ij; README.md,
# "Hard particles"), fix nve/sphere/clm, N = 1000, three packings, strain 5 averaged over 1-5:
# (a) through F_CL at St 0.05, (b) past St 1 to St 100, (c) past St 300 to St 1e4, where the
# frictional branch is reached (f >= 0.95) and eta_r ~ gdot is looked for.
#   examples/flowcurve/make_study.sh regimes
study: regimes
N: 1000
strain: 5.0
discard: 1.0
seeds: [1, 2, 3]
rates:
  a: [0.01, 0.03, 0.1, 0.3, 1.0]
  b: [0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0]                     # St 0.1-100
  c: [3.0e-6, 1.0e-5, 3.0e-5, 1.0e-4, 3.0e-4, 1.0e-3]            # St 30-1e4
phis:
  a: [0.50, 0.55, 0.57]
  b: [0.50, 0.55, 0.57]
  c: [0.50, 0.55, 0.57]
limit_phis: []
hmax: []
only: [a, b, c]
ranks: 1
speed: 2.3                  # Matom-step/s of one core with fix nve/sphere/clm (N 5000: README, "Cost")
figures: figures_regimes
