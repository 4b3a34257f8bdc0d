"""The export stage: a drawing's walking character becomes one glTF 2.0 binary file (GLB).

Inputs: ``mesh.obj`` (the triangulated drawing, pixel frame), ``skeleton.json``,
``motion.json`` (the chosen walk and its loop) and ``sprite.png`` (the texture).
Output: ``results/{drawing}/{drawing}.glb`` holding, in the world frame (metres,
x right, y up, ground at y = 0, z = 0):

* one mesh: POSITION at the rest pose (the drawing as drawn, standing on the
  ground), NORMAL (0, 0, 1), TEXCOORD_0 into the sprite, JOINTS_0/WEIGHTS_0 from
  :mod:`doodlewalk.export.skinning` (walking-distance skin weights, at most four bones);
* one material with the sprite embedded as PNG (alpha mask or blend, double
  sided, unlit: a drawing looks the same under any light);
* one skin: a node ``bone_<id>`` per bone, parented as in the skeleton, origin
  at the bone's proximal joint with +x along the bone, with the rest pose's
  inverse bind matrices;
* one animation ``walk``: LINEAR rotations of every bone and the root bone's
  translation over exactly motion.json's loop: times 0 .. (end - start) / fps,
  a key per loop frame and a closing key with the first frame's pose advanced by
  the loop's distance (a glTF clip ends at its last key). The root's x is
  relative to the loop's first frame (root motion): each play of the loop starts
  where the drawing stands and advances ``loop.distance_m``.

The same inputs give the same bytes (no timestamps, fixed layout).

Modules: ``settings`` (:class:`SkinningSettings`, :class:`ExportSettings`), ``skinning`` (the
skin weights), ``inputs`` (what the export checks of motion.json, the mesh and the sprite),
``rest_pose`` (pixels to world, the bones at rest, inverse bind matrices), ``animation`` (the
loop's keyframes) and ``gltf`` (the document, and :func:`export_character`: checked inputs to
the GLB's bytes). The GLB file itself is read and written by :mod:`doodlewalk.formats.glb`.
"""
