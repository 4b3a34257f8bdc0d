# doodlewalk's commands. Each target sets up .venv from requirements.lock when
# it is missing or older than the lock file.
#   make reproduce   the paper's setting: every drawing, five seeds (snakemake -j2)
#   make demo        a small configuration that finishes in a few minutes
#   make test        formatting, lint, dry-run and the test suite
#   make report      results/report.html: the study's figures and tables, captioned
#   make lock        re-resolve pyproject.toml's ranges into requirements.lock

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
JOBS ?= 2

.PHONY: setup reproduce demo test report benchmark lock clean

setup: $(STAMP)

$(STAMP): requirements.lock
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	touch $(STAMP)

reproduce: $(STAMP)
	$(BIN)/snakemake -j$(JOBS)

demo: $(STAMP)
	$(BIN)/snakemake -j$(JOBS) --configfile config/demo.yaml

report: $(STAMP)
	$(BIN)/snakemake --report results/report.html

test: $(STAMP)
	$(BIN)/snakefmt --check Snakefile workflow/rules/
	$(BIN)/snakemake --lint
	$(BIN)/snakemake -n --quiet rules
	$(BIN)/python -m pytest

benchmark: $(STAMP)
	$(BIN)/python tests/benchmarks/bench_extraction.py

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
