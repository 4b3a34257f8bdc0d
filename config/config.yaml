# doodlewalk: the paper's settings (Lingens, Magnenat, Sumner, IDC 2020).
# Every key is described, with its default and bounds, in
# workflow/schemas/config.schema.yaml; a key not described there is an error.

# Folder of drawings: every .png, .jpg or .jpeg file in it is one drawing.
# The default holds the study's generated stand-ins for the paper's 38 drawings.
drawings: study/drawings
# Process only these drawings (their {drawing} names); empty: all of them.
select: []

extraction:
  # The character is found on a copy whose longer side is this many pixels.
  working_size: 1000
  # Max filter that estimates the paper's colour under uneven light
  # (fraction of the working copy's longer side).
  paper_window: 0.03
  # The paper's ink strength is modelled as a Gaussian (the paper's
  # background model, in colour): strong ink lies this many standard
  # deviations above its mean, weak ink (kept when it touches strong ink) ...
  ink_sigma_high: 8.0
  ink_sigma_low: 4.0
  # ... and never below these ink strengths (0 paper, 1 black).
  ink_floor_high: 0.12
  ink_floor_low: 0.06
  # A stroke ends where it falls below this fraction of its nearby peak.
  stroke_edge_ratio: 0.35
  # Closing radius joining strokes broken by crayon grain (fraction of the
  # working copy's longer side).
  stroke_close_fraction: 0.003
  # Outline gaps up to this size (fraction of the character's size) are
  # bridged from the stroke's end, so the inside of a not-quite-closed outline
  # belongs to the character.
  gap_fraction: 0.06
  # Passages narrower than twice this do not let the outside in when filling.
  leak_fraction: 0.008
  # Grow the silhouette by this fraction so a stroke's soft edge stays in.
  edge_margin_fraction: 0.005
  # Pieces this close (fraction of the character's size) are one character.
  join_fraction: 0.03
  # Pieces smaller than this fraction of the largest piece are specks.
  speck_fraction: 0.01
  # Refuse characters smaller than this fraction of the photo's longer side,
  # or than this many pixels.
  min_character_fraction: 0.03
  min_character_px: 40
  # Refuse a page where more than this fraction differs from the paper.
  max_ink_fraction: 0.5
  # Refuse a page whose paper varies more than this (pure noise).
  max_paper_noise: 0.08
  # Margin around the character in sprite.png (fraction of its size).
  sprite_margin_fraction: 0.05
  # Refuse photos above this many megapixels before decoding them
  # (a 30000 x 30000 image or a decompression bomb), or below this side.
  max_megapixels: 64.0
  min_side_px: 64

skeleton:
  # As in the paper: Gaussian-blurred downsampling to this size (the
  # character's longer side, in pixels), then thinning.
  working_size: 256
  blur_sigma: 1.0
  # Terminal branches protruding less than this times the local radius are
  # spurs, and are pruned.
  spur_ratio: 0.5
  # Small bones are clustered: junctions closer than this merge
  # (fractions here are of the character's height).
  cluster_radius: 0.05
  # Bones shorter than this are merged; longer than this are split.
  min_bone_length: 0.05
  max_bone_length: 0.25
  # Split a branch at its strongest bend when it leaves its chord by more.
  bend_tolerance: 0.03
  # Every bone lies inside the silhouette for at least this fraction.
  min_inside: 0.97
  # Limb tips stop this far inside the outline (working pixels).
  tip_margin: 1.0
  max_bones: 24
  # The character's height in the physical world (metres).
  character_height_m: 1.0
