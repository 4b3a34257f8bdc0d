# A small demonstration: a few drawings of different shapes, finishing in a
# few minutes on two cores. Run with `make demo`. Keys not set here take the
# defaults of workflow/schemas/config.schema.yaml (the paper's settings).
drawings: study/drawings
select: []
