# The S-curve at phi = 0.57 (README.md, "The S-curve at N = 1000"): N = 1000, three
# packings, the viscous set of the flow-curve study (kn 1e5, St ~ 0.05), seven imposed
# stresses from below the onset (sigma_xy/P* ~ 0.06 at this phi) to the frictional branch,
# every run to a real strain of 10 (averages over strain 5-10).
#   snakemake -s examples/stress_control/Snakefile -d examples/stress_control -j 2 \
#             --rerun-triggers mtime --configfile examples/stress_control/config/scurve_phi0.57.yaml
name: scurve_phi0.57
output: scurve_phi0.57.csv
hard_particle: false       # scurve_phi0.57.csv was made with kn 1e5 at every point (README.md, "Hard particles")
N: 1000
phi: 0.57
seeds: [1, 2, 3]
kn: 1.0e5
min_strain: 10
dt: 2.0e-4                 # fix nve/sphere/clm: both limits unchanged from explicit 2e-5 (bench/timestep_scan.py)
strain: 40                 # caps the steps (4e6): strain 40 at rate0 = 0.05, so that gdot down to rate0/4 reaches strain 10 (30 left sigma_xy/P* = 3, seed 1, at phi 0.57 at 9.7)
# 10: eta_r of the first N = 1000 run (4200 at the old guess 1800, whose gdot then fell to
# 0.4x rate0); 30: eta_r ~ 3300 of the frictional branch at imposed rate (results_fit.csv,
# phi 0.57, rate 0.03-1), so that gdot ~ rate0 and St ~ 0.05 (see README.md, "First runs")
stress:                    # etar0: expected eta_r, sets F_CL so that gdot ~ rate0 (St ~ 0.05)
  - {value: 0.03, etar0: 29}
  - {value: 0.1, etar0: 30}
  - {value: 0.3, etar0: 85}
  - {value: 1, etar0: 280}
  - {value: 3, etar0: 830}
  - {value: 10, etar0: 4200}
  - {value: 30, etar0: 3300}     # 13000 gave eta_r 453 at St 1.4 (inertial, not this curve); the viscous branch has ~3300
rate: []
ranks: 1
flowcurve: ../flowcurve/results_fit.csv
params: ../model/dem_fit.params
