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
  # Weak ink counts only this close to strong ink (fraction of the working copy).
  weak_reach_fraction: 0.01
  # Closing radius joining strokes broken by crayon grain (fraction of the
  # working copy's longer side).
  stroke_close_fraction: 0.003
  # Outline gaps up to this size (fraction of the character's size) still
  # enclose their inside, so a not-quite-closed outline is filled, while the
  # space between two legs stays outside ...
  gap_fraction: 0.06
  # ... and two stroke ends pointing at each other are joined across gaps up
  # to this (a circle not quite closed).
  end_gap_fraction: 0.15
  # A gap closed only where limbs' sides nearly touch (not within this many
  # times the gap's scale of a stroke end) encloses paper, not an inside,
  # unless that space is coloured. 0: off (1.5 cuts the webs between a
  # spider's legs, but the freed legs cost one corpus spider its walk).
  end_closure_reach: 0
  # Grow the silhouette by this many pixels so a stroke's soft edge stays in.
  edge_margin_px: 2
  # Ink along the photo's border (a table, the paper's edge, a shadow's rim)
  # within this fraction of the shorter side is not drawing.
  border_band_fraction: 0.08
  # A table or floor around the page: where the paper's estimated whiteness is
  # below this share of its median along the border, with its rim of the
  # table's colour up to this far (fraction of the longer side).
  off_paper_ratio: 0.35
  off_paper_margin: 0.03
  # A pencil or eraser lying on the page and running off it: ink at the border
  # that is this many stroke half-widths thick, this solid, and reaches this far
  # (fraction of the shorter side) into the photo. Paper it encloses with the
  # border where the paper's estimate dips below this fraction of the estimate
  # on the paper around it is the object's own colour (a wide eraser).
  object_stroke_widths: 2.5
  object_min_solidity: 0.85
  object_min_length: 0.15
  object_paper_ratio: 0.8
  # Pieces this close (fraction of the character's size) are one character.
  join_fraction: 0.01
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
  # Refuse a photo whose median brightness (0-255) is below this: no paper.
  min_paper_brightness: 25
  # Refuse a page with this many shapes scoring within lookalike_score of
  # the best (handwriting: no character stands out).
  max_lookalikes: 6
  lookalike_score: 0.8
  # Margin around the character in sprite.png (fraction of its size).
  sprite_margin_fraction: 0.05
  # The sprite is a texture: its longer side is at most this (0: no cap).
  sprite_max_px: 1024
  # Refuse photos above this many megapixels before decoding them
  # (a 30000 x 30000 image or a decompression bomb), or below this side.
  max_megapixels: 64.0
  min_side_px: 64

skeleton:
  # The paper's Gaussian-blurred downsampling, to this size (the character's
  # longer side, in pixels; the paper gives none), then thinning.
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
  # A terminal branch shorter than this (fraction of the character's height)
  # and under half the longest way on from its junction is a side branch (a
  # toe, a foot's corner, a hair strand, a finger) and is pruned.
  side_branch_length: 0.1
  # Most bones (hard cap): a spider's eight long thin legs need about three
  # bones each to stay inside their strokes; over the cap, splits merge
  # before any limb is dropped.
  max_bones: 48
  # The character's height in the physical world (metres).
  character_height_m: 1.0

mesh:
  # The paper's method: the outline by marching squares (on the mask reduced so
  # the character's longer side is this many pixels), ...
  working_size: 768
  # ... specks and pinholes smaller than this (fraction of the height squared)
  # dropped, ...
  min_area: 0.0005
  # ... simplified by Douglas-Peucker (tolerance, fraction of the character's
  # height; tighter along thin limbs), ear clipping, then edge flips, splits
  # and smoothing (pymeshlab's isotropic remeshing) to this edge length ...
  simplify_tolerance: 0.002
  target_edge_length: 0.03
  # ... with shorter outline edges where the drawing is thin: its local width
  # times width_spacing (two rows of triangles across a limb), never below
  # min_edge_length.
  min_edge_length: 0.008
  width_spacing: 0.5
  remesh_iterations: 6
  # Bounds on the vertex count (outside them, the lengths are rescaled).
  min_vertices: 32
  max_vertices: 4000

# Five evolutions per drawing, as in the paper; each seed is its own job.
seeds: [1, 2, 3, 4, 5]

physics:
  # 60 steps per second under normal gravity (Box2D's recommended rate; the
  # paper, on another engine, gives none).
  steps_per_second: 60
  gravity_m_s2: 9.81
  # Box2D's solver iterations per step. Box2D suggests 8 velocity iterations,
  # but on a chain of light limbs jointed to a heavy trunk they do not converge:
  # the joints sag though every motor holds, and 18 of 31 limbed corpus
  # drawings fell over from their drawn pose; with 50, 6 fall (those drawn off
  # balance), for 25 % more time per step (tests/benchmarks/bench_standing.py).
  velocity_iterations: 50
  position_iterations: 3
  density_kg_m2: 1.0
  friction: 0.8
  ground_friction: 0.8
  restitution: 0.0
  # Bones thinner or shorter than this (metres) are thickened.
  min_part_m: 0.02
  # Rotational inertia of every part at least this fraction of the largest part's
  # (Box2D's solver diverges on tiny tips jointed to a heavy body).
  min_inertia_fraction: 0.1
  # Parts of one creature do not collide (drawn limbs overlap at joints).
  self_collision: false
  # Revolute joints: angle span of +-0.5 rad around the drawn pose, a motor whose
  # maximum torque is motor_torque x weight x bone length (proportional to the
  # bone's length, as in the paper), and a maximum speed. Slow motors and a
  # modest span make drawings walk and crawl rather than flail (measured on the
  # corpus by tests/benchmarks/bench_motion_quality.py).
  joint_range_rad: 0.5
  # Joints inside the trunk (bones on no limb; not in the paper) get their own span,
  # so the body keeps its drawn shape while the limbs move.
  trunk_joint_range_rad: 0.1
  motor_max_speed_rad_s: 3.0
  # The network's outputs: desired joint speeds (speed, the paper's), or target
  # joint angles that each motor turns towards at angle_gain_per_s x the angle
  # still to go (angle, not in the paper).
  motor_control: angle
  angle_gain_per_s: 10.0
  motor_torque: 1.0
  # A one-bone blob rolls on a virtual motor of this gain.
  blob_gain: 5.0

evolution:
  # The paper: population 100, 40 generations, 15 s of simulation each, and its
  # genetic algorithm (revonet 0.2's set-up, the ga_* keys below): on six corpus
  # drawings x 3 seeds it beat CMA-ES and TwoPointsDE at generations 10, 20 and 40
  # (tests/benchmarks/bench_optimizers.py), and its update costs ~2 ms a generation.
  optimizer: GA
  population: 100
  generations: 40
  seconds: 15.0
  control_every: 1
  # Extra clock input (Hz); 0: none, as the paper's network has none.
  clock_hz: 1.0
  # Fitness = |horizontal distance| x exp(-pose_weight x D), D the mean pose
  # deviation (root turn + mean joint angle, radians) over the run.
  pose_weight: 0.5
  # Early ends: the body flips; a joint reverses too often (the paper's guard
  # against exploiting the physics engine); implausible speed or height.
  # A flip is a root turn over 0.8 rad (46 degrees): tipped over. At 90 degrees
  # a figure lying on its side propped on an arm (~1.55 rad) never counted, and
  # people and stick figures evolved to fall over and crawl.
  flip_limit_rad: 0.8
  max_direction_changes_per_s: 10.0
  direction_hysteresis_rad: 0.05
  max_speed_m_s: 10.0
  max_rise_heights: 1.0
  # Not in the paper (BipedalWalker's rule): a carried part (trunk, head, raised
  # arms: skeleton.json's roles) within this fraction of the height of the ground
  # ends the run as a touch, scored like a flip; checked every touch_every steps.
  touch_height_fraction: 0.02
  # Not in the paper: the top of the part drawn highest sinking below this share
  # of its drawn height ends the run as a crouch (0: off).
  min_stature_fraction: 0.75
  # Not in the paper: with a clock, the fitness is scaled by rhythm_floor +
  # (1 - rhythm_floor) x rhythm (how closely the pose repeats one clock period
  # later); 1 leaves the paper's fitness.
  rhythm_floor: 1.0
  # Not in the paper: the root advancing less than rest_distance_fraction of the
  # body's size over rest_seconds (0.05 body lengths/s: no walk) ends the run at
  # rest, scored as it stands. On 14 drawings x 2 seeds (population 50, 20
  # generations) it simulated 14 % fewer creature-steps than 2 s / 0.02 with as
  # many walking (8/13); 2 s / 0.10 walked fewer (6/13). study/MEASUREMENTS.md.
  rest_seconds: 3.0
  rest_distance_fraction: 0.15
  # Not in the paper: at lag_checks times spread evenly over the run (2: at 5 s
  # and 10 s), a run whose root has advanced less than the previous generation's
  # lag_quantile of the advance at that time ends as a lag, scored as far as it
  # got (0: off). A full run with 2 checks at the 0.75 quantile simulated 42 %
  # fewer creature-steps, but one walker fewer in each class (26/31 limbed walk
  # against 27/31), so it is off (study/MEASUREMENTS.md, Lag checks).
  lag_checks: 0
  lag_quantile: 0.5
  # No run is cut for lagging in this many first generations (a full run with
  # 10 and the 0.75 quantile: 22/31 limbed walk, so 0; study/MEASUREMENTS.md).
  lag_warmup_generations: 0
  touch_every: 4
  check_every: 15
  failure_score: 0.0
  # The paper's genetic algorithm (revonet 0.2), used when optimizer is GA.
  ga_tournament: 3
  ga_elite: 1
  ga_crossover_probability: 0.7
  ga_blx_alpha: 0.1
  ga_mutation_sigma: 0.1
  ga_mutation_probability: null

motion:
  # Frames per second of motion.json (divides the 60 physics steps per second);
  # null seconds replays for the evolution's 15 s.
  fps: 30.0
  seconds: null
  # The loop starts after at least 1 s (the body settles from its drawn pose),
  # where the motion begins to repeat (found within the first 60 % of the replay).
  min_transient_s: 1.0
  max_transient_fraction: 0.6
  transient_tolerance: 0.05
  # Periods searched, and at most 3 of them in the loop.
  min_period_s: 0.25
  max_period_s: 4.0
  max_cycles: 3
  # Below periodicity 0.5 a motion is not periodic; under 0.01 rad RMS it is at rest.
  min_periodicity: 0.5
  min_motion_rad: 0.01
  # A motion that is not periodic loops over its best-matching 2 to 4 s.
  aperiodic_loop_s: 2.0
  # The seed with the highest distance^1 x (0.2 + 0.8 periodicity)^1 x pose^1
  # wins (a seed ended by the speed, height or jitter rule ranks last); a motion
  # that never repeats keeps 0.2 of the periodicity factor, so it still ranks.
  weight_distance: 1.0
  weight_periodicity: 1.0
  weight_pose: 1.0
  periodicity_floor: 0.2

skinning:
  # Each vertex follows at most four bones, weighted by a Gaussian of its walking
  # distance over the mesh to each bone (two legs drawn close together stay apart);
  # sigma is 3 % of the character's size.
  sigma_fraction: 0.03
  region_width_ratio: 1.0
  max_influences: 4

export:
  # The GLB's material: the sprite cut out at alpha 0.5, double-sided, unlit.
  alpha_mode: MASK
  alpha_cutoff: 0.5
  unlit: true

preview:
  # Frames of 480 x 360 pixels (even sides, for H.264) at 25 frames per second
  # (a GIF's delays are whole centiseconds), drawn at twice the size and
  # averaged down (anti-aliasing).
  width_px: 480
  height_px: 360
  fps: 25
  supersample: 2
  # Three loops of the walk in a row, so the distance covered shows, but never
  # more than 12 s (at least one loop).
  loops: 3
  max_seconds: 12.0
  # Border around everything the character reaches (fraction of its extent).
  margin_fraction: 0.08
  # A light paper page and a pencil-grey ground line with hatch marks.
  background: "#f6f1e7"
  ground_colour: "#6b6258"
  # H.264 quality of the MP4 (lower: better and larger).
  mp4_crf: 20

study:
  # Folder of the questionnaire's Google Forms exports (*.csv); the shipped
  # set is reconstructed from the paper's figures (study/responses/README.md).
  responses: study/responses
  # The drawing shown stage by stage in the pipeline figure (Figure 1).
  pipeline_drawing: 03_quadruped_marker
  # Frames per film strip (Figures 1 and 8).
  strip_frames: 6
  # The questionnaire's Google Form (study/responses/README.md, "Collecting new
  # answers"): its address up to viewform and the drawing's field (entry.N).
  # With both, every character on results/index.html links to the form with its
  # drawing's name filled in.
  form_url: ""
  form_drawing_field: ""
