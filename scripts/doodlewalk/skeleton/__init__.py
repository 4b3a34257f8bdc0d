"""Skeletonization: a drawing's silhouette becomes a tree of rigid bones.

Input: the character's silhouette (``mask.png``, full resolution); for the overlay also the
extraction's sprite (``sprite.png``) and its crop in mask pixels (``sprite_box`` of
``character.json``). Output: the skeleton document (``skeleton.json``, format
``doodlewalk.skeleton/1``: joints, bones as a tree rooted at ``root_bone``, each bone's part,
limb or trunk, and role, support or carried, from :mod:`~doodlewalk.skeleton.body_parts`) and
``skeleton.png``, the skeleton drawn over the drawing (:mod:`~doodlewalk.skeleton.overlay`).
:func:`doodlewalk.skeleton.skeletonize.skeletonize` is the whole stage, mask to document.

Modules, in the order of the steps below: ``settings``
(:class:`~doodlewalk.skeleton.settings.SkeletonSettings`), ``silhouette`` (1), ``graph`` (the
pixel graph's class), ``thinning`` (2), ``clustering`` (3, 6), ``cycles`` (4), ``spurs`` (5),
``tips`` (7), ``inside`` (keeping bones inside the silhouette), ``bones`` (8, 9), ``document``
(10), ``body_parts``, ``skeletonize`` (all of it), ``overlay`` (``skeleton.png``).

The paper's method (Lingens, Magnenat, Sumner, IDC 2020): downsample the
silhouette, thin it to a one-pixel skeleton, find line ends and junctions with
hit-and-miss transforms and trace the pixel graph into branches; every branch
becomes a bone. Made robust here:

1. **Working size.** The character's bounding box is scaled so that its longer
   side is ``working_size`` px: a Gaussian pyramid (``cv2.pyrDown``: a 5x5
   Gaussian blur before each halving, against aliasing), an area-averaging
   resize to the exact size, a Gaussian blur of ``blur_sigma`` working px to
   round off the outline's jaggies, and a re-threshold at 0.5. The skeleton
   must be one tree covering the whole silhouette: parts of the mask less than
   ``BRIDGE_GAP`` apart (a pencil neck the extraction broke off by two pixels)
   are first bridged at full resolution, farther parts dropped; and where the
   blur or the downsampling erased a thin connection (a 3 px neck beside a
   round head), the working parts are joined again along the cheapest path
   through the pixels the silhouette covers. A thin connection in the mask
   stays a connection in the skeleton.
2. **Thinning and the pixel graph.** ``skimage.morphology.skeletonize``. A
   skeleton pixel's neighbours are its 8 neighbours, except that a diagonal
   neighbour also reachable through a shared 4-neighbour is not counted (so a
   staircase is a line, not a chain of false junctions). Line ends (one such
   neighbour) and junctions (three or more) are found by hit-and-miss
   transforms, as in the paper, with kernels derived from that rule (8 for
   line ends, 16 for T, Y and X junctions), so they select exactly the pixels
   a neighbour count would (tested on all 256 neighbourhoods). Adjacent
   junction pixels form one junction. Branches are traced between them.
3. **Clustering.** Junctions joined by a branch shorter than
   ``cluster_radius`` (x character height) are merged into one, placed at the
   skeleton pixel nearest their centroid.
4. **Cycles** (holes in the silhouette) are cut so the result is a tree: the
   branches kept are a maximum spanning tree weighted by each branch's median
   thickness (distance transform), so every cycle loses its *thinnest* branch
   (the weakest link: a hand touching a hip, two feet touching). The branch is
   not deleted but cut at its thinnest pixel (of an evenly thick branch, next
   to its thinner junction), so the material on both sides stays covered; a
   stub this leaves is pruned in step 5 when shorter than a side branch.
5. **Spurs.** A terminal branch's *protrusion* is how far it reaches beyond
   the maximal disk at its junction (its path length outside that disk plus
   the disk radius at its end). It is pruned when the protrusion is below
   ``spur_ratio`` x the junction's radius or the branch (extended to the
   outline) is shorter than ``min_bone_length``: a blob's bumps do not become
   limbs, a leg that sticks out does. The least protrusive spur is pruned
   first, then the graph is updated and the test repeated.
6. **Short inner branches** (between junctions, shorter than
   ``min_bone_length``) are contracted, like step 3.
7. **Tips.** The skeleton ends about one limb-radius before the outline; every
   end is extended along its branch's last direction up to the outline (less
   ``tip_margin`` working px) so limbs get bones to their tips.
8. **Bones.** Each branch's pixel path is split where it bends most
   (Ramer-Douglas-Peucker with tolerance ``bend_tolerance`` x character
   height, only where both pieces stay at least ``min_bone_length`` long), so a
   bent knee gets a joint *on* the path at the bend (the paper split straight
   lines, and its knee joints could lie outside the body); pieces still longer
   than ``max_bone_length`` are split into equal pieces along the path. A
   bone whose straight segment is inside the full-resolution silhouette for
   less than ``min_inside`` of its length is split at the path point farthest
   from its chord, until it is inside; one that no split brings inside (its
   path came from the working copy, where a thin stroke is blurred into its
   surroundings) gets the path inside the full-resolution silhouette along its
   middle, once, and is split along that, and short bones those splits leave
   are merged again where they stay inside. With more than ``max_bones`` bones
   the splitting is relaxed, then the least protrusive limbs are dropped; splits
   made to stay inside that take it over the cap are merged back, the
   straightest first, where the merged bone stays inside.
9. **A blob without limbs** (a skeleton that is a point) still gets a bone:
   the principal axis of the silhouette through its centroid, from outline to
   outline.
10. **Root and orientation.** The root bone is the bone whose segment passes
    nearest the silhouette's centre of mass (the body, not a limb); bones are
    oriented proximal -> distal breadth-first from it and get their parent.
    Width is twice the median distance transform along the bone's pixel path.

All coordinates in the output are pixels of the full-resolution mask, x to the
right, y down, origin at the top-left corner of the top-left pixel (a pixel's
centre is at +0.5).
"""
