"""The skeletonization's settings (the ``skeleton`` section of the config)."""

from dataclasses import dataclass


@dataclass(frozen=True)
class SkeletonSettings:
    """Settings of the skeletonization, with units.

    Lengths given as fractions are fractions of the character's height (the
    longer side of its bounding box, so that a lying character is treated
    like a standing one).

    working_size: longer side of the character's bounding box after
        downsampling, in working pixels.
    blur_sigma: Gaussian blur at the working size before re-thresholding at
        0.5, in working pixels (0 turns it off).
    spur_ratio: a terminal branch is a spur (pruned) when it protrudes beyond
        its junction's maximal disk by less than this times the disk's radius
        (dimensionless).
    cluster_radius: junctions joined by a branch shorter than this merge into
        one (fraction of character height).
    min_bone_length: shortest bone; shorter inner branches are contracted and
        shorter limbs pruned (fraction of character height).
    max_bone_length: longer branches are split into equal bones (fraction of
        character height).
    bend_tolerance: a branch is split at its strongest bend when the path
        leaves the straight chord by more than this (Ramer-Douglas-Peucker
        tolerance, fraction of character height).
    min_inside: a bone's straight segment must lie inside the silhouette for
        at least this fraction of its length, else it is split (0..1).
    tip_margin: limb tips stop this far inside the outline (working pixels).
    side_branch_length: a terminal branch shorter than this and less than half
        as long as the longest way on from its junction is a side branch (a
        toe, a foot's corner, a hair strand, a finger) and is pruned, the one
        in line with the limb last (fraction of character height).
    max_bones: most bones in a skeleton (count).
    character_height_m: the character's height in the physical world, metres;
        sets pixels_per_metre.
    """

    working_size: int = 256
    blur_sigma: float = 1.0
    spur_ratio: float = 0.5
    cluster_radius: float = 0.05
    min_bone_length: float = 0.05
    max_bone_length: float = 0.25
    bend_tolerance: float = 0.03
    min_inside: float = 0.97
    tip_margin: float = 1.0
    side_branch_length: float = 0.1
    max_bones: int = 48
    character_height_m: float = 1.0

    def __post_init__(self):
        if self.working_size < 32:
            raise ValueError(f"working_size must be at least 32 px, got {self.working_size}")
        if not 0 < self.min_bone_length < self.max_bone_length:
            raise ValueError("need 0 < min_bone_length < max_bone_length")
        if self.max_bones < 1 or self.character_height_m <= 0 or not 0 < self.min_inside <= 1:
            raise ValueError("need max_bones >= 1, character_height_m > 0 and 0 < min_inside <= 1")
