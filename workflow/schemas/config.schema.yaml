$schema: "https://json-schema.org/draft/2020-12/schema"
title: doodlewalk configuration
description: >
  Settings of the doodlewalk workflow (config/config.yaml holds the paper's
  settings). Every key has a default; a key that is not described here is an
  error that names it.
type: object
additionalProperties: false
properties:
  drawings:
    type: string
    description: >
      Folder of drawings. Every file directly in it whose name ends in .png,
      .jpg or .jpeg (any case) is a drawing; relative paths are relative to the
      working directory.
    default: study/drawings
  select:
    type: array
    items: {type: string, pattern: "^[a-z0-9][a-z0-9_-]*$"}
    uniqueItems: true
    description: Names of the drawings to process (their {drawing} wildcard); empty means all of them.
    default: []
  seeds:
    type: array
    items: {type: integer, minimum: 0}
    minItems: 1
    uniqueItems: true
    description: Random seeds; each is one evolution of each drawing, its own job (the paper ran five).
    default: [1, 2, 3, 4, 5]
  extraction:
    type: object
    additionalProperties: false
    description: Cutting the character out of the photo (doodlewalk.extraction).
    default: {}
    properties:
      working_size:
        type: integer
        minimum: 128
        maximum: 4096
        description: Longer side of the working copy the character is found on, in pixels.
        default: 1000
      paper_window:
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        description: >
          Size of the max filter that estimates the paper's colour under uneven
          light, as a fraction of the working copy's longer side.
        default: 0.03
      ink_sigma_high:
        type: number
        exclusiveMinimum: 0
        description: Strong-ink threshold, in standard deviations of the paper's ink strength above its mean.
        default: 8.0
      ink_sigma_low:
        type: number
        exclusiveMinimum: 0
        description: Weak-ink threshold (kept when touching strong ink), in the same standard deviations.
        default: 4.0
      ink_floor_high:
        type: number
        minimum: 0
        maximum: 1
        description: Lower bound of the strong-ink threshold, in ink strength (0 paper, 1 black).
        default: 0.12
      ink_floor_low:
        type: number
        minimum: 0
        maximum: 1
        description: Lower bound of the weak-ink threshold, in ink strength.
        default: 0.06
      weak_reach_fraction:
        type: number
        minimum: 0
        maximum: 0.2
        description: Weak ink (above the weak threshold only) is kept within this distance of strong ink, as a fraction of the working copy's longer side, so a broad soft shadow touching a stroke is not ink (0 turns the limit off).
        default: 0.01
      stroke_close_fraction:
        type: number
        minimum: 0
        maximum: 0.05
        description: Radius of the closing that joins strokes broken by crayon grain, as a fraction of the working copy's longer side.
        default: 0.003
      gap_fraction:
        type: number
        minimum: 0
        maximum: 0.5
        description: >
          Widest gap in an outline that still encloses its inside (the paper inside a
          body's outline belongs to the character even when the outline is not quite
          closed), as a fraction of the character's larger side; the inside must be
          at least as wide as the gap. Gaps are closed at growing scales up to this.
        default: 0.06
      end_gap_fraction:
        type: number
        minimum: 0
        maximum: 0.5
        description: Widest gap between two stroke ends that point at each other (a circle not quite closed) that is bridged, as a fraction of the character's larger side.
        default: 0.15
      end_closure_reach:
        type: number
        minimum: 0
        maximum: 10
        description: >
          An outline's gap lies at a stroke's end. A space the gap closing encloses (at a
          scale of g pixels, gaps up to 2 g) is the character's inside when it is still
          enclosed with the strokes fattened only within this many times g (plus the
          stroke's radius) of a stroke end, or when it is not the paper's colour; otherwise
          it is paper that limbs' sides enclose (a spider's knee by the next leg) and stays
          outside. 0 (the default) turns the rule off: at 1.5 the masks come closer to the
          truth, but an eight-legged spider whose legs it frees no longer evolves a periodic
          gait (study/MEASUREMENTS.md).
        default: 0
      edge_margin_px:
        type: integer
        minimum: 0
        maximum: 50
        description: The silhouette grows by this many full-resolution pixels, so a stroke's soft, anti-aliased edge stays in the sprite.
        default: 2
      border_band_fraction:
        type: number
        minimum: 0
        maximum: 0.5
        description: Ink lying mostly within this fraction of the shorter image side from the border, and running along a quarter of a side or more, is the photo's surroundings (a table, the paper's edge, a shadow's rim), not drawing.
        default: 0.08
      off_paper_ratio:
        type: number
        minimum: 0
        maximum: 1
        description: Where the paper's estimated whiteness is below this fraction of its median, and the region runs along the photo's border for a fifth of its shorter side, the photo shows a table or floor, not paper; its ink is not drawing.
        default: 0.35
      off_paper_margin:
        type: number
        minimum: 0
        maximum: 0.2
        description: Near that region, as far as this fraction of the working copy's longer side, pixels of the table's colour belong to the table (its rim where it meets the page).
        default: 0.03
      object_stroke_widths:
        type: number
        minimum: 0
        maximum: 20
        description: An object lying on the page and running off the border (a pencil, an eraser) is ink touching the border that survives an opening by this many of the drawing's stroke half-widths (0 turns this off).
        default: 2.5
      object_min_solidity:
        type: number
        minimum: 0
        maximum: 1
        description: Such an object's core fills at least this fraction of its convex hull (a bar, a block).
        default: 0.85
      object_min_length:
        type: number
        minimum: 0
        maximum: 1
        description: Such an object reaches at least this fraction of the photo's shorter side into the photo from the border it crosses (a shoe that the photo's edge cuts off does not).
        default: 0.15
      object_paper_ratio:
        type: number
        minimum: 0
        maximum: 1
        description: Paper that such ink encloses with the border, where the paper's estimated whiteness is below this fraction of the estimate on the paper around it, is the object's own colour (a block wider than the paper's estimation window, whose inside the estimate takes for paper) and counts as the object's (0 turns this off).
        default: 0.8
      join_fraction:
        type: number
        minimum: 0
        maximum: 0.3
        description: Pieces closer than this (fraction of the character's size) are one character.
        default: 0.01
      speck_fraction:
        type: number
        minimum: 0
        maximum: 1
        description: Pieces smaller than this fraction of the largest piece's area are specks and dropped.
        default: 0.01
      min_character_fraction:
        type: number
        minimum: 0
        maximum: 1
        description: A character whose larger side is below this fraction of the photo's longer side is refused as too small.
        default: 0.03
      min_character_px:
        type: integer
        minimum: 1
        description: A character whose larger side is below this many full-resolution pixels is refused as too small.
        default: 40
      max_ink_fraction:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: A page where more than this fraction of pixels differs from the paper has no clear character and is refused.
        default: 0.5
      max_paper_noise:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: A page whose paper varies more than this (standard deviation of its ink strength, 0 to 1) has no clear character and is refused.
        default: 0.08
      min_paper_brightness:
        type: integer
        minimum: 0
        maximum: 255
        description: A photo (without alpha) whose median brightness (its brightest channel, 0 to 255) is below this shows no paper (a black page, a photo taken in the dark) and is refused.
        default: 25
      max_lookalikes:
        type: integer
        minimum: 2
        description: A page where at least this many shapes score within lookalike_score of the best has no character that stands out (a page of handwriting) and is refused; fewer characters of a size are accepted (the first is taken).
        default: 6
      lookalike_score:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: A shape whose candidate score is at least this fraction of the best's is a look-alike of the character (see max_lookalikes).
        default: 0.8
      stroke_edge_ratio:
        type: number
        minimum: 0
        maximum: 1
        description: A pixel is ink only where its strength is at least this fraction of the strongest ink nearby (a stroke's edge), which drops the colour halo JPEG leaves around saturated strokes.
        default: 0.35
      sprite_margin_fraction:
        type: number
        minimum: 0
        maximum: 1
        description: Margin around the character in sprite.png, as a fraction of its larger side.
        default: 0.05
      sprite_max_px:
        type: integer
        minimum: 0
        description: The sprite's longer side is at most this many pixels (it is a texture; 0 keeps the photo's resolution). character.json's sprite_scale gives sprite pixels per mask pixel.
        default: 1024
      max_megapixels:
        type: number
        exclusiveMinimum: 0
        maximum: 400
        description: Photos with more pixels than this (millions) are refused before they are decoded.
        default: 64.0
      min_side_px:
        type: integer
        minimum: 1
        description: Photos narrower or lower than this many pixels are refused.
        default: 64
  skeleton:
    type: object
    additionalProperties: false
    description: Skeletonization of the mask (doodlewalk.skeleton). Lengths given as fractions are fractions of the character's height (the longer side of its bounding box).
    default: {}
    properties:
      working_size:
        type: integer
        minimum: 32
        maximum: 2048
        description: Longer side of the character's bounding box after Gaussian-blurred downsampling, in working pixels.
        default: 256
      blur_sigma:
        type: number
        minimum: 0
        description: Gaussian blur at the working size before re-thresholding at 0.5, in working pixels (0 turns it off).
        default: 1.0
      spur_ratio:
        type: number
        minimum: 0
        description: A terminal branch is a spur (pruned) when it protrudes beyond its junction's maximal disk by less than this times the disk's radius.
        default: 0.5
      cluster_radius:
        type: number
        minimum: 0
        maximum: 1
        description: Junctions joined by a branch shorter than this merge into one.
        default: 0.05
      min_bone_length:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: Shortest bone; shorter inner branches are contracted and shorter limbs pruned.
        default: 0.05
      max_bone_length:
        type: number
        exclusiveMinimum: 0
        maximum: 2
        description: Longer branches are split into equal bones.
        default: 0.25
      bend_tolerance:
        type: number
        minimum: 0
        maximum: 1
        description: A branch is split at its strongest bend when its path leaves the straight chord by more than this (Ramer-Douglas-Peucker tolerance).
        default: 0.03
      min_inside:
        type: number
        minimum: 0
        maximum: 1
        description: A bone's straight segment must lie inside the silhouette for at least this fraction of its length, else it is split.
        default: 0.97
      tip_margin:
        type: number
        minimum: 0
        description: Limb tips stop this far inside the outline, in working pixels.
        default: 1.0
      side_branch_length:
        type: number
        minimum: 0
        maximum: 1
        description: >
          A terminal branch reaching less than this (fraction of the character's
          height) and less than half as far as the longest way on from its
          junction is a side branch (a toe, a foot's corner, a hair strand, a
          finger) and is pruned; of a fork, the branch in line with the limb stays.
        default: 0.1
      max_bones:
        type: integer
        minimum: 1
        maximum: 64
        description: >
          Most bones in a skeleton (a hard cap). When there would be more, split
          points are dropped first (never one needed to keep a bone inside the
          silhouette) and limbs only when no split point can go.
        default: 48
      character_height_m:
        type: number
        exclusiveMinimum: 0
        maximum: 100
        description: The character's height in the physical world, in metres; sets the skeleton's pixels_per_metre.
        default: 1.0
  mesh:
    type: object
    additionalProperties: false
    description: Triangulation of the mask into mesh.obj (doodlewalk.mesh). Lengths given as fractions are fractions of the character's height (the longer side of its bounding box).
    default: {}
    properties:
      working_size:
        type: integer
        minimum: 16
        maximum: 4096
        description: The outline is traced by marching squares on the mask reduced (area averaging, never enlarged) so the character's longer side is this many working pixels.
        default: 768
      min_area:
        type: number
        minimum: 0
        maximum: 1
        description: Outline pieces and holes enclosing less than this fraction of the height squared are dropped (specks, pinholes).
        default: 0.0005
      simplify_tolerance:
        type: number
        minimum: 0
        maximum: 0.1
        description: Douglas-Peucker tolerance of the outline; where the drawing is thin, at most 5 % of its local width (and never below half a working pixel).
        default: 0.002
      target_edge_length:
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        description: Edge length of the refined mesh (isotropic remeshing's target).
        default: 0.03
      min_edge_length:
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        description: Shortest outline spacing, used where the drawing is thin (at most target_edge_length).
        default: 0.008
      width_spacing:
        type: number
        exclusiveMinimum: 0
        maximum: 10
        description: Outline spacing in a thin part as a multiple of its local width (0.5 gives about two rows of triangles across a limb).
        default: 0.5
      remesh_iterations:
        type: integer
        minimum: 0
        maximum: 100
        description: Iterations of pymeshlab's isotropic explicit remeshing (splits, flips, tangential smoothing); 0 keeps the constrained Delaunay triangulation of the outline.
        default: 6
      min_vertices:
        type: integer
        minimum: 3
        description: Fewest vertices of a mesh; below it the lengths are scaled down and the mesh made again.
        default: 32
      max_vertices:
        type: integer
        minimum: 3
        description: Most vertices of a mesh; above it the lengths are scaled up and the mesh made again.
        default: 4000
  physics:
    type: object
    additionalProperties: false
    description: The creature in Box2D (doodlewalk.physics); the same constants for every limb joint, as in the paper (the trunk's joints have their own span).
    default: {}
    properties:
      steps_per_second:
        type: integer
        minimum: 10
        maximum: 1000
        description: Physics steps per simulated second.
        default: 60
      gravity_m_s2:
        type: number
        minimum: 0
        description: Downward gravity, in m/s^2.
        default: 9.81
      velocity_iterations:
        type: integer
        minimum: 1
        description: Box2D velocity iterations per step (Box2D suggests 8; a creature's chain of light limbs on a heavy trunk needs about 50 to hold its pose, tests/benchmarks/bench_standing.py).
        default: 50
      position_iterations:
        type: integer
        minimum: 1
        description: Box2D position iterations per step.
        default: 3
      density_kg_m2:
        type: number
        exclusiveMinimum: 0
        description: Density of every part, in kg/m^2.
        default: 1.0
      friction:
        type: number
        minimum: 0
        description: Friction coefficient of the parts.
        default: 0.8
      ground_friction:
        type: number
        minimum: 0
        description: Friction coefficient of the ground.
        default: 0.8
      restitution:
        type: number
        minimum: 0
        maximum: 1
        description: Bounciness of the parts.
        default: 0.0
      min_part_m:
        type: number
        exclusiveMinimum: 0
        description: Smallest part length or width, in metres; thinner bones are thickened (Box2D cannot simulate slivers).
        default: 0.02
      min_inertia_fraction:
        type: number
        minimum: 0
        maximum: 1
        description: Each part's rotational inertia is raised to at least this fraction of the largest part's (masses and shapes unchanged), so Box2D's solver converges on skeletons with tiny tips; 0 turns it off.
        default: 0.1
      self_collision:
        type: boolean
        description: Whether parts of one creature collide with each other (bones sharing a joint never do).
        default: false
      joint_range_rad:
        type: number
        exclusiveMinimum: 0
        maximum: 3.2
        description: Joint limit each way from the drawn angle, in radians (the joint's angle span is twice this).
        default: 0.5
      trunk_joint_range_rad:
        type: number
        exclusiveMinimum: 0
        maximum: 3.2
        description: >
          Joint limit each way (radians) of a joint inside the trunk (its child bone on no limb,
          skeleton.json's kind "trunk"), so the body keeps its drawn shape while the limbs move.
        default: 0.1
      motor_max_speed_rad_s:
        type: number
        exclusiveMinimum: 0
        description: Motor speed at full controller output, in rad/s.
        default: 3.0
      motor_control:
        enum: [speed, angle]
        description: >
          What the network's outputs mean. speed (the paper's): desired joint speeds, times
          motor_max_speed_rad_s. angle (not in the paper): target joint angles, as a share of the
          joint's span, that each motor turns towards at angle_gain_per_s x the angle still to go,
          up to motor_max_speed_rad_s (an output of 0 holds the drawn pose).
        default: angle
      angle_gain_per_s:
        type: number
        exclusiveMinimum: 0
        description: With motor_control angle, the motor's speed per radian still to go (1/s).
        default: 10.0
      motor_torque:
        type: number
        exclusiveMinimum: 0
        description: Maximum motor torque as this times the creature's weight (N) times the child bone's length (m), so it is proportional to bone length.
        default: 1.0
      blob_gain:
        type: number
        exclusiveMinimum: 0
        description: A one-bone blob's virtual motor, torque per unit of angular-speed error (times weight and length).
        default: 5.0
  evolution:
    type: object
    additionalProperties: false
    description: Evolving the controller (doodlewalk.evolution).
    default: {}
    properties:
      optimizer:
        type: string
        description: GA (the paper's revonet set-up), CMA, DiagonalCMA, DE, TwoPointsDE, or any other nevergrad optimizer name.
        default: GA
      population:
        type: integer
        minimum: 2
        description: Individuals per generation.
        default: 100
      generations:
        type: integer
        minimum: 1
        description: Number of generations.
        default: 40
      seconds:
        type: number
        exclusiveMinimum: 0
        description: Simulated time per individual, in seconds.
        default: 15.0
      control_every:
        type: integer
        minimum: 1
        description: The network runs every this many physics steps.
        default: 1
      clock_hz:
        type: number
        minimum: 0
        description: Frequency of an extra clock input (sin, cos), in Hz; 0 turns it off (the paper's network has no clock).
        default: 1.0
      pose_weight:
        type: number
        minimum: 0
        description: k in the pose factor exp(-k D), where D is the mean pose deviation in radians.
        default: 0.5
      flip_limit_rad:
        type: number
        exclusiveMinimum: 0
        description: "A root turn beyond this (radians) from the drawn pose ends the run as a flip: the body has tipped over. 0.8 rad (46 degrees); at 90 degrees a figure lying on its side, propped on an arm (about 1.55 rad), never counted as flipped."
        default: 0.8
      max_direction_changes_per_s:
        type: number
        exclusiveMinimum: 0
        description: A joint reversing its rotation more often than this (per second, counter fading over 1 s) ends the run as jitter.
        default: 10.0
      direction_hysteresis_rad:
        type: number
        minimum: 0
        description: How far a joint must turn back (radians) for a reversal to count.
        default: 0.05
      max_speed_m_s:
        type: number
        exclusiveMinimum: 0
        description: Any point of a part faster than this (m/s; its speed plus its angular speed x half its length) ends the run as an exploit.
        default: 10.0
      max_rise_heights:
        type: number
        exclusiveMinimum: 0
        description: The root rising more than this many creature heights above its start ends the run as an exploit.
        default: 1.0
      touch_height_fraction:
        type: number
        minimum: 0
        maximum: 0.5
        description: >
          A carried part (the trunk, or a limb drawn ending in the top 40 % of the height:
          skeleton.json's role "carried") coming within this fraction of the creature's height of
          the ground ends the run as a touch: the body crawls, sits or lies instead of walking
          (BipedalWalker's rule, where the hull touching the ground ends the episode). Parts that
          touch the ground as drawn are exempt; 0 turns the rule off.
        default: 0.02
      min_stature_fraction:
        type: number
        minimum: 0
        maximum: 1
        description: >
          The top of the part drawn highest (a head, ears) sinking below this fraction of its
          drawn height ends the run as a crouch: the body squats or sits instead of standing
          tall. Checked with the touch rule; 0 turns it off; not for a one-bone blob.
        default: 0.75
      rhythm_floor:
        type: number
        minimum: 0
        maximum: 1
        description: >
          With a clock (clock_hz > 0), the fitness is multiplied by rhythm_floor + (1 -
          rhythm_floor) x rhythm, where rhythm in [0, 1] is 1 - (mean squared change of the joint
          angles and root turn over one clock period) / (twice their variance), counted after the
          first second: 1 for a gait that repeats with the clock, 0 for a motion unrelated to
          itself one period later or at rest. Not in the paper (a walk has a rhythm; distance alone
          does not ask for one); 1 leaves the paper's fitness.
        default: 1.0
      rest_seconds:
        type: number
        minimum: 0
        description: >
          At rest: the root having advanced less than rest_distance_fraction of the body's size
          (its drawn length or height, the larger) over the last rest_seconds, checked at each
          multiple of rest_seconds, ends the run as a rest, scored as it stands (distance times
          pose factor, no penalty): a body that stands, sways or creeps (0.15 in 3 s is 0.05
          body lengths a second, a fifth of a walk) has about the distance it will have, so the
          remaining steps are not simulated. Not in the paper; 0 turns it off.
        default: 3.0
      rest_distance_fraction:
        type: number
        minimum: 0
        maximum: 1
        description: The at-rest rule's distance, as a fraction of the body's size (see rest_seconds).
        default: 0.15
      lag_checks:
        type: integer
        minimum: 0
        description: >
          Lag checks, the median stopping rule of hyperparameter search (Golovin et al., Google
          Vizier, 2017) applied to runs: at lag_checks times spread evenly over the run (2: at a
          third and two thirds of it), a run whose root has advanced less (either way) than the
          previous generation's lag_quantile of the advance at that time ends there as a lag,
          scored like a fall (distance times pose factor times the share of the run it lived).
          Such a run would most likely have ranked in the generation's lower part, where it
          still counts in the tournaments; it is never the evolution's best (the best is always
          a run that was not cut short for lagging, so its replay is the run scored). The first
          generation has no thresholds. Not in the paper; 0 turns it off.
        default: 0
      lag_quantile:
        type: number
        minimum: 0
        maximum: 1
        description: >
          The lag checks' threshold: this quantile of the previous generation's advance at each
          check (0.5: its median).
        default: 0.5
      lag_warmup_generations:
        type: integer
        minimum: 0
        description: >
          The lag checks start after this many generations: before that no run is cut for
          lagging (the advance is still measured, for the thresholds), so a lineage that starts
          slow has time to learn before it must keep up.
        default: 0
      touch_every:
        type: integer
        minimum: 1
        description: The touch and crouch rules are checked every this many physics steps.
        default: 4
      check_every:
        type: integer
        minimum: 1
        description: All parts' speeds are read every this many steps (the root's every step).
        default: 15
      failure_score:
        type: number
        description: Fitness of a run ended by an exploit (speed or height), in metres.
        default: 0.0
      ga_tournament:
        type: integer
        minimum: 1
        description: GA tournament size.
        default: 3
      ga_elite:
        type: integer
        minimum: 0
        description: GA individuals kept unchanged each generation.
        default: 1
      ga_crossover_probability:
        type: number
        minimum: 0
        maximum: 1
        description: GA BLX-alpha crossover probability.
        default: 0.7
      ga_blx_alpha:
        type: number
        minimum: 0
        description: GA BLX alpha.
        default: 0.1
      ga_mutation_sigma:
        type: number
        minimum: 0
        description: GA Gaussian mutation sigma.
        default: 0.1
      ga_mutation_probability:
        type: [number, "null"]
        minimum: 0
        maximum: 1
        description: GA mutation probability per gene; null means 1/n for n genes.
        default: null
  motion:
    type: object
    additionalProperties: false
    description: Choosing the best seed and cutting its loop (doodlewalk.motion).
    default: {}
    properties:
      fps:
        type: number
        exclusiveMinimum: 0
        description: Frames per second of the recorded motion; must divide physics.steps_per_second (60, 30, 20, 15, 12, 10, ...).
        default: 30.0
      seconds:
        type: [number, "null"]
        exclusiveMinimum: 0
        description: Replay length in seconds; null replays for the evolution's seconds.
        default: null
      min_transient_s:
        type: number
        minimum: 0
        description: At least this much of the replay's start (seconds) is dropped before the loop, while the body settles from its drawn pose.
        default: 1.0
      max_transient_fraction:
        type: number
        minimum: 0
        maximum: 1
        description: The transient ends, and the periodic part begins, within this fraction of the replay; the loop may lie anywhere after it.
        default: 0.6
      transient_tolerance:
        type: number
        minimum: 0
        description: The periodic part starts where, for a whole period, every frame repeats one period later to within the motion's best repeat error plus this times its RMS amplitude.
        default: 0.05
      min_period_s:
        type: number
        exclusiveMinimum: 0
        description: Shortest period searched, in seconds.
        default: 0.25
      max_period_s:
        type: number
        exclusiveMinimum: 0
        description: Longest period searched, in seconds (also the longest loop of a motion that is not periodic).
        default: 4.0
      max_cycles:
        type: integer
        minimum: 1
        description: The loop holds at most this many periods.
        default: 3
      min_periodicity:
        type: number
        minimum: 0
        maximum: 1
        description: Below this periodicity a motion is not periodic; its loop is the stretch whose ends match best.
        default: 0.5
      min_motion_rad:
        type: number
        minimum: 0
        description: A pose whose RMS motion after the transient is below this (radians) is at rest (periodicity 0).
        default: 0.01
      aperiodic_loop_s:
        type: number
        exclusiveMinimum: 0
        description: The loop of a motion that is not periodic lasts at least this long (up to max_period_s), in seconds, when the replay is long enough; a short stretch of an irregular motion, looped, looks like a twitch.
        default: 2.0
      weight_distance:
        type: number
        minimum: 0
        description: "Exponent of the distance (body lengths) in the seed's score: distance^w_d x (f + (1 - f) periodicity)^w_p x pose^w_c, f = periodicity_floor."
        default: 1.0
      weight_periodicity:
        type: number
        minimum: 0
        description: Exponent of the periodicity in the seed's score.
        default: 1.0
      weight_pose:
        type: number
        minimum: 0
        description: Exponent of the pose consistency in the seed's score.
        default: 1.0
      periodicity_floor:
        type: number
        minimum: 0
        maximum: 1
        description: "The periodicity factor of a motion with no period: periodicity p counts as f + (1 - f) p in the score, so seeds whose motions never repeat still rank by distance and pose."
        default: 0.2
  skinning:
    type: object
    additionalProperties: false
    description: Skin weights of the mesh's vertices (doodlewalk.export.skinning), from the walking distance over the mesh's edges to each bone's drawn region.
    default: {}
    properties:
      sigma_fraction:
        type: number
        exclusiveMinimum: 0
        description: Sigma of the Gaussian kernel of the walking distance, as a fraction of the character's size (the longer side of the mesh's bounding box); larger blends neighbouring bones over a longer stretch.
        default: 0.03
      region_width_ratio:
        type: number
        exclusiveMinimum: 0
        description: A bone's region (distance 0) holds the vertices within this times half the bone's drawn width of its segment.
        default: 1.0
      max_influences:
        type: integer
        minimum: 1
        maximum: 4
        description: Most bones moving one vertex (the strongest are kept and renormalised; glTF's JOINTS_0 holds four).
        default: 4
  export:
    type: object
    additionalProperties: false
    description: The GLB file (doodlewalk.export).
    default: {}
    properties:
      alpha_mode:
        type: string
        enum: [MASK, BLEND]
        description: How the sprite's alpha is used. MASK cuts the drawing out at alpha_cutoff (no sorting problems where limbs overlap); BLEND keeps soft edges.
        default: MASK
      alpha_cutoff:
        type: number
        minimum: 0
        maximum: 1
        description: With alpha_mode MASK, texels whose alpha is below this are transparent.
        default: 0.5
      unlit:
        type: boolean
        description: Mark the material KHR_materials_unlit, so the drawing keeps its colours under any light (viewers without the extension fall back to a rough, non-metallic material).
        default: true
  preview:
    type: object
    additionalProperties: false
    description: The preview GIF and MP4 rendered from each character's GLB (doodlewalk.preview).
    default: {}
    properties:
      width_px:
        type: integer
        minimum: 64
        maximum: 3840
        multipleOf: 2
        description: Width of the preview's frames, in pixels (even, as H.264's yuv420p needs).
        default: 480
      height_px:
        type: integer
        minimum: 64
        maximum: 2160
        multipleOf: 2
        description: Height of the preview's frames, in pixels (even).
        default: 360
      fps:
        type: integer
        enum: [10, 20, 25, 50]
        description: Frames per second of the GIF and the MP4 (a divisor of 100, since a GIF's frame delays are whole centiseconds).
        default: 25
      loops:
        type: integer
        minimum: 1
        description: Loops of the walk played in a row, so the distance covered shows (fewer when they would last longer than max_seconds).
        default: 3
      max_seconds:
        type: number
        exclusiveMinimum: 0
        description: Longest preview, in seconds; at least one whole loop is always played.
        default: 12.0
      supersample:
        type: integer
        minimum: 1
        maximum: 4
        description: The frames are drawn at this many times their size and averaged down (anti-aliasing); 1 turns it off.
        default: 2
      margin_fraction:
        type: number
        minimum: 0
        maximum: 1
        description: Empty border around everything the character reaches during the preview, as a fraction of its larger extent.
        default: 0.08
      background:
        type: string
        pattern: "^#[0-9a-fA-F]{6}$"
        description: Colour of the page behind the character, as `#rrggbb`.
        default: "#f6f1e7"
      ground_colour:
        type: string
        pattern: "^#[0-9a-fA-F]{6}$"
        description: Colour of the ground line (world y = 0) and its scrolling hatch marks, as `#rrggbb`.
        default: "#6b6258"
      mp4_crf:
        type: integer
        minimum: 0
        maximum: 51
        description: H.264 constant rate factor of the MP4 (lower is better and larger; 18 to 23 look clean).
        default: 20
  study:
    type: object
    additionalProperties: false
    description: The study's tables and figures in results/study/ (workflow/rules/study.smk).
    default: {}
    properties:
      responses:
        type: string
        description: >
          Folder of questionnaire exports: every .csv file directly in it is a Google Forms
          export, one response per row (see study/responses/README.md); relative paths are
          relative to the working directory. No .csv file: no questionnaire figures.
        default: study/responses
      pipeline_drawing:
        type: string
        pattern: "^[a-z0-9][a-z0-9_-]*$"
        description: >
          The drawing shown stage by stage in the pipeline figure (Figure 1), by its {drawing}
          name; when it is not an accepted drawing of this run, the first accepted one is shown.
        default: 03_quadruped_marker
      strip_frames:
        type: integer
        minimum: 2
        maximum: 16
        description: Frames taken from a preview.gif for a film strip (Figures 1 and 8), evenly spread over the loop.
        default: 6
      form_url:
        type: string
        pattern: "^(https://[^\\s?#]+)?$"
        description: >
          The questionnaire's Google Form, its address up to "viewform" (from the form's
          pre-filled link, see study/responses/README.md). With form_drawing_field, every
          character on the gallery page links to the form with its drawing's name filled in.
          Empty: no link.
        default: ""
      form_drawing_field:
        type: string
        pattern: "^(entry\\.[0-9]+)?$"
        description: >
          The form's field for the drawing's name, as its pre-filled link names it
          (entry. followed by digits). Empty: no link.
        default: ""
