# A look closer to phi_m (README.md: sweep_phi0.575.csv, sweep_phi0.575.png).
name: phi0.575
output: sweep_phi0.575.csv
hard_particle: false       # sweep_phi0.575.csv was made with kn 1e4 at every point (README.md, "Hard particles")
N: 300
phi: 0.575
seed: 12345
strain: 3
stress:
  - {value: 0.1, etar0: 40}
  - {value: 0.3, etar0: 200}
  - {value: 1, etar0: 1500}
rate: []
ranks: 1
