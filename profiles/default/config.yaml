# doodlewalk's workflow profile: Snakemake reads profiles/default/ beside the
# Snakefile on every run (unless given --workflow-profile none), so these are
# the defaults of `snakemake` in this repository, whatever the executor.
# Cluster settings live in config/profiles/<name>/ (given with --profile).

# A run that was killed (SIGKILL, a pre-empted node, a power cut) leaves its
# running jobs' outputs marked incomplete; the next run redoes those jobs
# instead of stopping with IncompleteFilesException. Every output is written
# atomically, so an incomplete mark never sits on a file that looks finished,
# and an evolution resumes from its checkpoint.
rerun-incomplete: true
