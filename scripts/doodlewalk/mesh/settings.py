"""The mesh stage's settings (config section ``mesh``)."""

from dataclasses import dataclass


@dataclass(frozen=True)
class MeshSettings:
    """Settings of the triangulation, with units.

    Lengths given as fractions are fractions of the character's height (the
    longer side of its bounding box in the mask).

    working_size: the character's longer side after area-averaged reduction,
        in working pixels, for tracing the outline (it is never enlarged).
    min_area: outline pieces and holes enclosing less than this (fraction of
        the height squared) are dropped (specks, pinholes).
    simplify_tolerance: Douglas-Peucker tolerance (fraction of height).
    target_edge_length: the refined mesh's edge length (fraction of height).
    min_edge_length: shortest boundary spacing in thin parts (fraction of height).
    width_spacing: boundary spacing in a thin part as a multiple of its
        local width (1: about equilateral triangles across a limb).
    remesh_iterations: iterations of each isotropic remeshing pass.
    min_vertices, max_vertices: bounds on the mesh's vertex count; outside
        them the lengths are scaled and the mesh made again.
    """

    working_size: int = 768
    min_area: float = 0.0005
    simplify_tolerance: float = 0.002
    target_edge_length: float = 0.03
    min_edge_length: float = 0.008
    width_spacing: float = 0.5
    remesh_iterations: int = 6
    min_vertices: int = 32
    max_vertices: int = 4000

    def __post_init__(self):
        if self.working_size < 16:
            raise ValueError(f"mesh.working_size must be at least 16, got {self.working_size}")
        if not 0 < self.min_edge_length <= self.target_edge_length:
            raise ValueError("mesh.min_edge_length must be positive and at most mesh.target_edge_length")
        if self.simplify_tolerance < 0 or self.width_spacing <= 0 or self.min_area < 0:
            raise ValueError("mesh.simplify_tolerance and mesh.min_area must be >= 0, mesh.width_spacing > 0")
        if not 3 <= self.min_vertices <= self.max_vertices:
            raise ValueError("mesh.min_vertices must be at least 3 and at most mesh.max_vertices")
