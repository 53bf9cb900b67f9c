# The S-curve at phi = 0.57 (README.md, "The S-curve at N = 1000"): N = 1000, three
# packings, the viscous set of the flow-curve study (kn 1e5, St ~ 0.05), seven imposed
# stresses from below the onset (sigma_xy/P* ~ 0.06 at this phi) to the frictional branch,
# every run to a real strain of 10 (averages over strain 5-10).
#   snakemake -s examples/stress_control/Snakefile -d examples/stress_control -j 2 \
#             --rerun-triggers mtime --configfile examples/stress_control/config/scurve_phi0.57.yaml
name: scurve_phi0.57
output: scurve_phi0.57.csv
N: 1000
phi: 0.57
seeds: [1, 2, 3]
kn: 1.0e5
min_strain: 10
dt: 2.0e-4                 # fix nve/sphere/clm: both limits unchanged from explicit 2e-5 (bench/timestep_scan.py)
strain: 30                 # caps the steps: strain 30 at rate0 = 0.05
# 10 and 30: eta_r of the first N = 1000 runs (4200 and 5000-16000 over strain 0.5-2.3 at
# the old guesses 1800 and 2000, whose gdot then fell to 0.4x and 0.15x rate0: 5x the steps)
stress:                    # etar0: expected eta_r, sets F_CL so that gdot ~ rate0 (St ~ 0.05)
  - {value: 0.03, etar0: 29}
  - {value: 0.1, etar0: 30}
  - {value: 0.3, etar0: 85}
  - {value: 1, etar0: 280}
  - {value: 3, etar0: 830}
  - {value: 10, etar0: 4200}
  - {value: 30, etar0: 13000}
rate: []
ranks: 1
flowcurve: ../flowcurve/results_fit.csv
params: ../model/dem_fit.params
