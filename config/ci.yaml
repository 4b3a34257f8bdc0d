# The smallest configuration, for CI and the end-to-end test (tests/workflow/test_workflow.py):
# two drawings, one seed, a tiny evolution. Keys not set here take the paper's
# settings from config/config.yaml.
drawings: study/drawings
select: [03_quadruped_marker, 13_stick_figure_marker]
seeds: [1]
evolution:
  population: 8
  generations: 3
  seconds: 2.0
