# doodlewalk on a SLURM cluster (Snakemake 9 with snakemake-executor-plugin-slurm):
#   snakemake --profile config/profiles/slurm
# Run it on the cluster's login node, from the checkout, which must be on a file
# system the compute nodes share (every job reads and writes results/ there, and
# runs this checkout's .venv/bin/python).
#
# Set your cluster's partition and account below, or give them on the command
# line, which replaces this whole default-resources list:
#   snakemake --profile config/profiles/slurm \
#       --default-resources slurm_partition=short slurm_account=mylab
# Every rule sets its own threads, mem_mb and runtime (workflow/rules/*.smk);
# the rules never name a partition or an account.

executor: slurm
# At most this many SLURM jobs queued or running at once (the paper's setting
# has 38 drawings x 5 seeds = 190 evolutions).
jobs: 100
default-resources:
  slurm_partition: SET_YOUR_PARTITION
  slurm_account: SET_YOUR_ACCOUNT
# Seconds to wait for a job's outputs to appear on the shared file system.
latency-wait: 60
# A job that fails (a pre-empted node, a full disk) is submitted once more.
retries: 1
# A job killed mid-way leaves no finished-looking output (artifacts are written
# atomically); its rerun starts it again.
rerun-incomplete: true
# A drawing that fails does not stop the others.
keep-going: true
# No rule is local: every job, the find_character checkpoint included, is a
# SLURM job; Snakemake itself runs on the login node and needs one core there.
local-cores: 1
# Job states: the plugin asks sacct (SLURM's accounting database) by default.
# On a cluster without slurmdbd, ask squeue instead (needs MinJobAge >= 120 s
# in slurm.conf, so finished jobs stay visible):
# slurm-status-command: squeue
# SLURM's own log of each job goes to .snakemake/slurm_logs/ (kept when it fails).
