# The paper's size (examples/flowcurve/README.md, "Full size"): N = 5000, strain 10
# (window 2-10), 20 realizations; 1362 runs, about 845 core-hours at 3 Matom-step/s.
# Meant for a cluster: examples/flowcurve/README.md, "On a Slurm cluster".
study: full
N: 5000
strain: 10.0
discard: 2.0
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
rates:
  a: [0.01, 0.03, 0.1, 0.3, 1.0]
  b: [0.01, 0.03, 0.1, 0.3, 1.0]
  c: [3.0e-6, 1.0e-5, 3.0e-5, 1.0e-4]
phis:
  a: [0.45, 0.50, 0.53, 0.55, 0.56, 0.57, 0.58]
  b: [0.50, 0.55, 0.57]
  c: [0.50, 0.55, 0.57]
limit_phis: [0.59, 0.60]
hmax: [0.5]
only: [a, b, c, hmax, constraint2d]
hard_particle: true       # kn per point from its expected stress (README.md, "Hard particles")
ranks: 1
speed: 3.0
figures: "."
constraint2d_figure: ../constraint2d/stress_vs_time.png
