# One software environment for every rule, for users who run with
# `--software-deployment-method conda`; `make` installs the same lock file into
# .venv without conda.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../requirements.lock
