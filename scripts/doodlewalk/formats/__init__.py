"""The artifacts' formats, one module per file kind; the lowest layer (imports no other doodlewalk module).

``files`` (atomic writes, JSON, PNG, schemas), ``character_json``, ``mask_png``, ``sprite_png``, ``skeleton_json``,
``genome_npz``, ``motion_json``, ``mesh_obj`` and ``glb``: each reads, writes and validates one
artifact, against its schema in ``workflow/schemas/`` where it has one.
"""
