# A small demonstration (`make demo`): four drawings of different shapes, two
# seeds, a short evolution; a few minutes on two cores. Keys not set here take
# the paper's settings from config/config.yaml. The lag checks (off in the
# paper's setting: a full run with them walked one drawing fewer) are on here: with them all
# four walk, without them three (study/MEASUREMENTS.md, "The demo").
drawings: study/drawings
select: [02_person_marker, 14_quadruped_crayon, 20_blob_limbs_marker, 39_bug8_crayon]
seeds: [1, 2]
evolution:
  population: 50
  generations: 20
  seconds: 10.0
  lag_checks: 2
