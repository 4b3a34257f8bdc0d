"""The preview stage: each character's walk rendered from its GLB, and one page showing them all.

Inputs and outputs:

- ``results/{drawing}/{drawing}.glb`` -> ``preview.gif`` (one loop, looping forever) and
  ``preview.mp4`` (``loops`` loops) beside it (:func:`doodlewalk.preview.render.render_preview`);
- every drawing's ``character.json`` -> ``results/drawings.tsv``, each drawing's verdict
  (:mod:`doodlewalk.preview.drawings_table`);
- ``results/drawings.tsv`` and the drawings' folders (``motion.json``, the preview, the files)
  -> ``results/index.html`` (:func:`doodlewalk.preview.gallery.build_gallery`).

The preview is drawn from the file itself, so it shows exactly what a game engine or a 3-D tool
will get: the GLB is read as standard glTF 2.0 (positions, texture coordinates, joints and
weights, inverse bind matrices, the node hierarchy, the animation's samplers and the embedded
texture; :mod:`~doodlewalk.preview.gltf_scene`), the skinned mesh is evaluated by linear blend
skinning at every frame's time (:mod:`~doodlewalk.preview.animation`,
:mod:`~doodlewalk.preview.scene`), and its textured triangles are rasterised in software (numpy
and OpenCV; :mod:`~doodlewalk.preview.raster`) with the texture's alpha onto a paper-coloured
page, the ground line (world y = 0) drawn under the character. The frames are encoded by
:mod:`~doodlewalk.preview.encode`.

**Camera.** An orthographic camera looks at the XY plane (the GLB's world, metres, y up) and
tracks the character at the loop's mean speed (``loop distance / period``), while the ground,
with pencil hatch marks on it, scrolls by (:mod:`~doodlewalk.preview.camera`). A fixed camera
framing a few loops would shrink a character that travels far to a fraction of the frame;
tracking at constant speed keeps it as large as the frame allows whatever the distance, the
marks scrolling by show how far and how fast it goes, and the surge and lag of each step (the
root's motion relative to its mean) stay visible, which following the root exactly would hide.

**Loops.** The GLB's animation covers one loop of the walk with root motion (the root's
translation advances ``loop_distance_m`` per loop, ``asset.extras``); the preview plays loops
in a row with the root advanced by the loop's distance each time, as a player that loops the
clip with root motion does. Between the clip's last key and its end (``period_s``) the pose is
interpolated back to the first key, so the seam is smooth. After one loop the character, the
camera and the hatch marks (their spacing divides the loop's distance) are where they started,
so the GIF holds exactly one loop (the viewer repeats it forever, and it stays small) and the
MP4 ``loops`` loops (a video player plays it once; :mod:`~doodlewalk.preview.frames`).

Units: world positions in metres, times in seconds, angles in radians (quaternions x, y, z, w
as in glTF), image coordinates in pixels (x right, y down).

Settings: :class:`doodlewalk.preview.settings.PreviewSettings` (the config's ``preview:``
section).
"""
