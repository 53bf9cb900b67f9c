# The validation study (doc/validation.rst, made by examples/flowcurve/make_study.sh validation):
# regime (a) at phi 0.55 and 0.57 in both limits (gdot/gdot_0 0.01 and 1), hard particles
# (the rule's kn and step), N = 1000, three packings, strain 5 averaged over 1-5; each knob
# varied alone around those defaults: the step (1/2, 1/4 of the point's; fix nve/sphere at
# 5e-5, below its limit 5.5e-5), kn (a factor 3.16 either side of the rule's), N (500 to
# 4000, one packing at 4000), h_max (0.05 to 0.5), h_min (1e-3, 1e-4), St (0.05 to 0.005).
# Cost: 34 core-hours by the cost model (study.py --config config/validation.yaml lists it);
# the measured core-hours go into doc/validation.rst's header.
study: validation
N: 1000
strain: 5.0
discard: 1.0
seeds: [1, 2, 3]
rates: {}
phis: {}
validation:
  phis: [0.55, 0.57]
  rates: [0.01, 1.0]
  dt: [0.5, 0.25]             # factors of the point's step
  explicit: [5.0e-5]          # fix nve/sphere at this step
  kn: [0.316, 3.16]           # factors of the hard-particle rule's kn
  N: [500, 2000, 4000]
  one_seed_above: 2000        # N 4000: the first packing only
  hmax: [0.1, 0.2, 0.5]
  hmin: [1.0e-4]
  St: [0.02, 0.005]
limit_phis: []
hmax: []
only: [validation]
ranks: 1
speed: 2.3                  # Matom-step/s of one core with fix nve/sphere/clm (N 5000: README, "Cost")
figures: figures_validation
regimes: results_regimes.csv   # the section on the three regimes (make_study.sh regimes first)
