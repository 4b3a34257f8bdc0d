# doodlewalk's commands. Each target sets up .venv from requirements.lock when
# it is missing or older than the lock file.
#   make reproduce   the paper's setting: every drawing, five seeds (snakemake -j2)
#   make demo        a small configuration that finishes in a few minutes
#   make animate DRAWINGS=path   the characters of your own folder of photos (no study)
#   make test        formatting, lint, dry-run and the test suite (on both cores, a file per worker)
#   make test-fast   the unit tests on both cores (the inner loop, under two minutes)
#   make report      results/report.html: the study's figures and tables, captioned
#   make measure     make reproduce under /usr/bin/time -v (wall time, largest process's peak memory)
#   make reference   copy the study's figures and tables of a finished run into study/reference/
#   make lock        re-resolve pyproject.toml's ranges into requirements.lock

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
JOBS ?= 2

.PHONY: setup reproduce measure demo animate test test-fast report reference benchmark lock clean

setup: $(STAMP)

$(STAMP): requirements.lock
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	touch $(STAMP)

reproduce: $(STAMP)
	$(BIN)/snakemake -j$(JOBS)

demo: $(STAMP)
	$(BIN)/snakemake -j$(JOBS) --configfile config/demo.yaml

# A folder of your own photos: every character (results/<name>/, results/index.html), no study.
animate: $(STAMP)
	@test -n "$(DRAWINGS)" || { echo "usage: make animate DRAWINGS=path/to/photos"; exit 2; }
	$(BIN)/snakemake -j$(JOBS) --config drawings="$(abspath $(DRAWINGS))" -- characters

# Wall time of the whole run, and the peak resident memory of its largest single process
# (GNU time reports the largest child, not the sum of jobs running at once: the per-job peaks
# are in results/study/timings.md).
measure: $(STAMP)
	mkdir -p results
	/usr/bin/time -v -o results/reproduce_time.txt $(BIN)/snakemake -j$(JOBS)
	grep -E "Elapsed|Maximum resident" results/reproduce_time.txt

# The figures and tables of a finished run, with the commit and date they came from.
reference:
	test -f results/study/timings.md || { echo "run 'make reproduce' first"; exit 1; }
	mkdir -p study/reference
	cp results/study/*.png results/study/*.md results/study/*.csv study/reference/
	# The previews of Figure 8's example drawings (named in its log).
	for name in $$(sed -n 's/.*INFO plot_satisfaction_examples: [A-Za-z ]*: \([a-z0-9][a-z0-9_-]*\) (.*/\1/p' \
	    logs/plot_satisfaction_examples/plot_satisfaction_examples.log 2>/dev/null); do \
	  cp results/$$name/preview.gif study/reference/$$name.gif; done
	{ echo "commit: $$(git rev-parse HEAD)$$(git diff --quiet -- . ':!study/reference' || echo ' (with uncommitted changes)')"; \
	  echo "date: $$(date -u +%Y-%m-%dT%H:%MZ)"; \
	  echo "config: config/config.yaml"; \
	  test -f results/reproduce_time.txt && grep -E "Elapsed|Maximum resident" results/reproduce_time.txt; \
	  true; } > study/reference/PROVENANCE.txt
	cat study/reference/PROVENANCE.txt

report: $(STAMP)
	$(BIN)/snakemake --report results/report.html

test: $(STAMP)
	$(BIN)/snakefmt --check Snakefile workflow/rules/
	$(BIN)/snakemake --lint
	$(BIN)/snakemake -n --quiet rules
	$(BIN)/python -m pytest -n 2 --dist loadfile

test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow" -n 2 --dist loadfile tests/unit tests/project

benchmark: $(STAMP)
	PYTHONPATH=scripts $(BIN)/python tests/benchmarks/bench_extraction.py

lock:
	rm -rf .lock-venv
	$(PYTHON) -m venv .lock-venv
	.lock-venv/bin/python -m pip install --quiet ".[dev]"
	{ echo "# Exact versions for Python 3.11 on Linux x86_64, installed by 'make' into .venv."; \
	  echo "# Ranges live in pyproject.toml; regenerate with 'make lock'."; \
	  .lock-venv/bin/python -m pip freeze --exclude doodlewalk; } > requirements.lock
	rm -rf .lock-venv

clean:
	rm -rf results logs benchmarks .snakemake
