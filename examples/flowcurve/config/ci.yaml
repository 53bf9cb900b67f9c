# A CI-size study (tests/workflow): five tiny points through every rule, seconds each.
# N = 300, strain 0.04 (averages over 0.02-0.04); regimes (a) at its two limits, (b) and (c)
# at one rate each, and the 2D constraint at the short setting of its reference log. The
# hard-particle rule is on (the default): (b) at rate 1 runs at kn 1.8e8, dt 7.6e-6 (the
# inertial bound from its rate 0.01).
study: ci
N: 300
strain: 0.04
discard: 0.02
seeds: [1]
rates:
  a: [0.01, 1.0]
  b: [1.0]
  c: [1.0e-4]
phis:
  a: [0.50]
  b: [0.50]
  c: [0.50]
limit_phis: []
hmax: []
only: [a, b, c, constraint2d]
constraint2d: {t1: 0.002, t2: 0.004, strain: 0.006, nout: 100}
ranks: 1
speed: 3.0
figures: figures_ci
constraint2d_figure: figures_ci/stress_vs_time.png
