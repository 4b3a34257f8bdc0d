# A small demonstration (`make demo`): four drawings of different shapes, two
# seeds, a short evolution; a few minutes on two cores. Keys not set here take
# the paper's settings from config/config.yaml.
drawings: study/drawings
select: [02_person_marker, 14_quadruped_crayon, 20_blob_limbs_marker, 39_bug8_crayon]
seeds: [1, 2]
evolution:
  population: 50
  generations: 20
  seconds: 10.0
