# Slurm settings of `make sweep SCHEDULER=slurm` and `make fsi CASE=... SCHEDULER=slurm`
# (tools/sweep/slurm_submit.py). Every key is optional; unknown keys are errors. The Makefile
# variables SLURM_PARTITION, SLURM_ACCOUNT, SLURM_QOS (every job), SLURM_TIME, SLURM_CPUS (the
# FSI jobs), SLURM_MEM (every job) and SLURM_SIGNAL_MARGIN_S override this file;
# SLURM_CONFIG=other.yaml replaces it.

partition: ""            # empty: the cluster's default partition
account: ""              # empty: the user's default account
qos: ""                  # empty: the default QOS
# The FSI job asks for SIGUSR1 this long before its time limit; fsirun then writes a checkpoint
# and the job requeues itself. Slurm checks time limits every 30 s or so and may send the signal
# up to a minute early, so a few minutes here lose little of a 4 h leg. Must be below fsi.time
# and leave time for one step and a checkpoint (seconds on the paper grid).
signal_margin_s: 300
# A run that would need more legs than this stops as failed instead of requeueing for ever.
max_legs: 100
extra_sbatch_args: []    # more sbatch options for every job, e.g. ["--constraint=skylake"]

# Per stage: time limit (Slurm's formats: minutes, MM:SS, HH:MM:SS, D-HH:MM:SS), cores and
# memory (Slurm's --mem: number with K/M/G/T). The FSI job's cores are its OpenMP threads; every
# leg of a run gets the same count, so the resumed run is bit-identical to an uninterrupted one.
stages:
  vessel: {time: "00:30:00", cpus: 1, mem: 4G}
  valve: {time: "02:00:00", cpus: 1, mem: 4G}
  fsi: {time: "04:00:00", cpus: 1, mem: 16G}
  metrics: {time: "01:00:00", cpus: 1, mem: 8G}
  report: {time: "00:30:00", cpus: 1, mem: 4G}
