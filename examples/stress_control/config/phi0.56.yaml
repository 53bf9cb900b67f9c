# The sweep of README.md (sweep.csv, sweep.png): phi = 0.56, N = 300, 11 stress and 5
# rate points. The middle of the S (0.3-1.3) with the eta_r measured by a first pass as
# etar0 and strain 3; the others with the rough guess of sweep.py and strain 2.5.
#   snakemake -s examples/stress_control/Snakefile -d examples/stress_control \
#             --configfile examples/stress_control/config/phi0.56.yaml -j 2
name: phi0.56
output: sweep.csv          # the CSV (its PNG and provenance beside it)
hard_particle: false       # sweep.csv was made with kn 1e4 at every point (README.md, "Hard particles")
N: 300
phi: 0.56
seed: 12345
strain: 2.5                # default strain of a point (at rate0 = 0.05)
stress:                    # imposed sigma_xy/P*; etar0: expected eta_r (sets F_CL, hence the rate)
  - {value: 0.05}
  - {value: 0.1}
  - {value: 0.2}
  - {value: 0.3, etar0: 75, strain: 3}
  - {value: 0.4, etar0: 150, strain: 3}
  - {value: 0.5, etar0: 230, strain: 3}
  - {value: 0.8, etar0: 380, strain: 3}
  - {value: 1.3, etar0: 620, strain: 3}
  - {value: 2}
  - {value: 4}
  - {value: 10}
rate: [0.01, 0.03, 0.1, 0.3, 1]    # imposed gdot/gdot_0
ranks: 1
