#!/bin/bash
# One large sheared suspension over several nodes (in.large, README.md of this folder).
# Submit from examples/large after scripts/build.sh:   sbatch job.slurm
# Change the size with   sbatch --export=ALL,N=1000000,STRAIN=2 job.slurm
# and the shape of the allocation on the command line (sbatch -N 16 ...) or below.
#SBATCH --job-name=clm-large
#SBATCH --partition=compute
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32         # MPI ranks per node
#SBATCH --cpus-per-task=2            # OpenMP threads per rank (lubricate/clm/omp)
#SBATCH --time=04:00:00
#SBATCH --output=large.%j.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
repo=${REPO:-$(cd ../.. && pwd)}
N=${N:-1000000}                      # spheres; ~20000-30000 per rank keeps Comm small
STRAIN=${STRAIN:-1}
PX=${PX:-*} PY=${PY:-*} PZ=${PZ:-*}  # processors grid (* = LAMMPS chooses)
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1} OMP_PROC_BIND=close OMP_PLACES=cores
threads=(-sf omp -pk omp "$OMP_NUM_THREADS")
[ "$OMP_NUM_THREADS" -gt 1 ] || threads=()
echo "clm-large: N = $N on $SLURM_NTASKS ranks x $OMP_NUM_THREADS threads, grid $PX $PY $PZ"
# Open MPI from the distribution: srun with PMIx (or PMI2). Where srun cannot start the
# ranks, use:  mpirun -np "$SLURM_NTASKS" --map-by "ppr:$SLURM_NTASKS_PER_NODE:node:pe=$OMP_NUM_THREADS" ...
srun --mpi="${SRUN_MPI:-pmix}" --cpus-per-task="$OMP_NUM_THREADS" --cpu-bind=cores \
  "$repo/build/lmp" -in in.large -log "log.large.${SLURM_JOB_ID:-0}" -screen none \
  -var plugin "$repo/build/lubricateclmplugin.so" -var packing "$repo/examples/shear/in.packing" \
  -var N "$N" -var strain "$STRAIN" -var px "$PX" -var py "$PY" -var pz "$PZ" "${threads[@]}"
