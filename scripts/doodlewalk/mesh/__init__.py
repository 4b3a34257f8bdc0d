"""The mesh stage: a drawing's silhouette becomes a textured triangle mesh (``mesh.obj``).

The paper's method (Lingens, Magnenat, Sumner, IDC 2020): the outline by
marching squares on the mask, simplified, triangulated by ear clipping, then
refined by edge flips, splits and smoothing. Here:

1. **Outline.** The character's bounding box of the mask is reduced so its
   longer side is ``working_size`` px (area averaging, so the reduced mask
   holds coverage fractions and the outline keeps sub-pixel precision; a
   4032 x 3024 mask costs a few milliseconds), padded, blurred by
   ``OUTLINE_BLUR`` working px (``BINARY_OUTLINE_BLUR`` when the mask is used
   at its own size, still binary; a binary mask's pixel staircase becomes a
   smooth edge, so the outline needs no corner at every step), and
   ``skimage.measure.find_contours`` traces it at coverage 0.5. Rings are
   sorted into outlines and holes by nesting; rings enclosing less than
   ``min_area`` (x height squared) are dropped (specks, pinholes).
2. **Simplification.** Douglas-Peucker with a tolerance of
   ``simplify_tolerance`` x the character's height, in pixels, but at most
   ``WIDTH_TOLERANCE`` of the drawing's local width where it is thin (IoU
   counts every stray pixel along both sides of a thin limb) and never below
   half a working pixel (the traced outline's own resolution). Where the
   simplified rings would cross (two legs a pixel apart), the tolerance is
   halved until they do not.
3. **Outline spacing.** Each outline edge is cut into pieces of the local
   spacing: the target length ``target_edge_length`` x height, shorter where
   the drawing is thin (its local width, twice the largest inscribed radius
   met walking inward from the outline, times ``width_spacing``) and where
   it bends (sqrt(8 R t) for a bend of radius R and tolerance t: the chord
   leaves the bend by t), never below ``min_edge_length`` x height. The
   spacing grows by at most ``GRADING`` per unit of arc length, so triangles
   grade smoothly from a thin leg into the body. Points closer than half the
   spacing (pixel-staircase corners) are merged when the outline stays
   within twice its tolerance. A leg thus gets triangles across its width,
   and two legs a gap apart stay two legs: the outline runs between them.
4. **Ear clipping** with holes: ``mapbox_earcut`` (the maintained port of
   Mapbox's earcut.js).
5. **Refinement.** (a) Lawson edge flips turn the ear-clipped polygon into its
   constrained Delaunay triangulation (outline edges never flip). (b)
   pymeshlab's isotropic explicit remeshing (VCG: edge splits to the target
   length, valence-improving flips, tangential smoothing, reprojection onto
   the flat input; boundary vertices stay on the outline) with collapses
   off: a collapse would undo the fine spacing of the thin parts, and
   pymeshlab's ``adaptive`` mode takes its size field from surface
   curvature, which a flat mesh does not have, so the size field is carried
   by the outline spacing instead. It runs ``REMESH_STEP`` iterations at a
   time; a result with a flipped or degenerate triangle (smoothing can push
   a vertex across a thin limb) is discarded and the previous one kept. (c)
   Delaunay flips again, then (d) a few rounds of longest-edge bisection of
   the triangles still under 20 degrees (each followed by flips): a sliver
   between a short outline edge and the limb's far side gets a vertex in
   the middle of the limb, which the remeshing, splitting only edges longer
   than 4/3 of its target, never adds; (e) Laplacian smoothing of the
   interior vertices (moves that would flip a triangle undone) with flips,
   which evens out the slivers the bisection's midpoints make inside. When
   the mesh has more than
   ``max_vertices`` (or fewer than ``min_vertices``) vertices, the lengths
   are scaled and the mesh made again.
6. **Texture coordinates** map the pixel frame to ``sprite.png`` with
   ``character.json``'s ``sprite_box`` and ``sprite_scale``.

Vertices are in the pixel frame of the mask (x right, y down, the origin at
the top-left corner of the top-left pixel, a pixel's centre at +0.5).
Triangles have positive signed area computed from pixel coordinates
(counter-clockwise in the OBJ's own coordinates; the world frame, y up,
mirrors them, see ``doodlewalk.formats.mesh_obj``).

Inputs: ``mask.png``, ``character.json`` (``sprite_box``, ``sprite_scale``) and ``sprite.png``;
outputs: ``mesh.obj`` and ``mesh.png`` (the mesh over the sprite, to look at). Modules:
``settings`` (:class:`MeshSettings`), ``geometry`` (areas, angles, crossings), ``outline``
(step 1), ``simplify`` (step 2), ``spacing`` (step 3), ``triangulate`` (step 4 and steps 1 to 5
together), ``refine`` (step 5), ``texture`` (step 6 and the checks of character.json),
``quality`` (IoU and angle statistics), ``overlay`` (``mesh.png``) and ``stage`` (the whole stage
on its inputs in memory).
"""
