# A CI-size sweep (tests/workflow): one stress and one rate point of N = 300, strain 0.1.
# The hard-particle rule is on (the default): stress 2 runs at kn 4.2e5, rate 1 at kn 1.1e6
# and dt 9.7e-5.
name: ci
output: sweep_ci.csv
N: 300
phi: 0.56
seed: 12345
strain: 0.1
stress:
  - {value: 2}
rate: [1]
ranks: 1
