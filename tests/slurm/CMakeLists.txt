# Single-node Slurm test of the deploy/slurm scripts (label slurm).
