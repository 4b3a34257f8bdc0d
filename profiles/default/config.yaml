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

# While every core is busy, Snakemake re-selects jobs each time its submission
# rate limit's timespan passes (default 100 jobs per 1 s): each pass resets the
# params and resources of every ready job and stats all their inputs, which in
# a full run kept the main process at about 30 % of a core, taken from the
# evolutions on a 2-core machine. A finished job triggers a selection at once,
# so a long timespan delays nothing; it only stops the polling.
max-jobs-per-timespan: "1000/60s"
