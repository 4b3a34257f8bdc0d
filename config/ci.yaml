# The smallest configuration, for CI and the end-to-end test: two drawings.
drawings: study/drawings
select: []
