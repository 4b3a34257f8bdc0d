$schema: "https://json-schema.org/draft/2020-12/schema"
$id: "doodlewalk/motion.schema.yaml"
title: doodlewalk motion
description: >
  The chosen motion of one drawing (results/{drawing}/motion.json), written by the
  choose_motion rule (scripts/choose_motion.py) and read by the export and preview stages.
  Positions are in the world frame: metres, x right, y up, ground at y = 0; world =
  ((x_px - origin_px[0]) / pixels_per_metre, (origin_px[1] - y_px) / pixels_per_metre) for a
  pixel (x_px, y_px) of the mask / skeleton frame. Frame 0 is the pose as drawn, standing on
  the ground. A bone's proximal joint in frame f is positions_m[f][b] - 0.5 * length_m[b] *
  (cos a, sin a), a = angles_rad[f][b], length_m = skeleton.bones[b].length / pixels_per_metre.
  Array shapes (F frames, B bones) are checked by doodlewalk.formats.motion_json.check.
type: object
additionalProperties: false
required: [format, drawing, chosen_seed, choice, seeds, fps, bones, time_s, positions_m, angles_rad, loop,
           pixels_per_metre, origin_px, ground_y_px]
$defs:
  point:
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number}
properties:
  format:
    description: Format name and version of this file.
    const: doodlewalk.motion/1
  drawing:
    description: The drawing's name (the {drawing} wildcard).
    type: string
    pattern: "^[a-z0-9][a-z0-9_-]*$"
  chosen_seed:
    description: The seed whose genome was chosen and replayed; one of seeds[].seed.
    type: integer
    minimum: 0
  choice:
    description: How the seed was chosen.
    type: object
    additionalProperties: false
    required: [score, reason]
    properties:
      score: {type: string, minLength: 1, description: The score's formula in words, with its weights.}
      reason: {type: string, minLength: 1, description: "Why this seed: its measures, the runner-up's, and the loop."}
  seeds:
    description: Every seed of the drawing, in seed order, with its measures.
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [seed, fitness, distance_m, periodicity, pose_consistency, score, cause, end_time_s]
      properties:
        seed: {type: integer, minimum: 0, description: The evolution's seed.}
        fitness: {type: number, description: The evolution's best fitness (m).}
        distance_m:
          type: number
          description: >
            Signed horizontal displacement of the centre of mass over the replay, to its early
            end if it has one (m, + is to the right).
        periodicity: {type: number, minimum: 0, maximum: 1, description: Peak normalised autocorrelation of the pose after the transient.}
        pose_consistency: {type: number, minimum: 0, maximum: 1, description: The fitness's pose factor exp(-k D) over the replay.}
        score: {type: number, minimum: 0, description: The choice's score (see choice.score).}
        cause:
          description: >
            How the run ended by the evolution's rules: completed, or an early end (flip: the root
            turned too far; jitter: a joint reversed too often; speed, height: an exploit of the
            physics; touch: a carried part, such as the trunk or the head, touched the ground;
            crouch: the part drawn highest sank below evolution.min_stature_fraction of its height;
            rest: the body stayed put for evolution.rest_seconds; lag: the body had advanced less than
            the previous generation's runs at a lag check, never the chosen run's end).
          enum: [completed, flip, jitter, speed, height, touch, crouch, rest, lag]
        end_time_s: {type: number, minimum: 0, description: When the run ended by those rules (s); the replay's length if completed.}
  fps:
    description: Frames per second of the frame arrays (divides the physics' steps per second).
    type: number
    exclusiveMinimum: 0
  bones:
    description: Number of bones B (the skeleton's, in its order).
    type: integer
    minimum: 1
  time_s:
    description: >
      Time of each frame (s), from 0, of the chosen genome's replay (F frames). The replay
      stops where the evolution's run of that genome ended (the chosen seed's end_time_s): every
      frame is one that the evolution scored, and the loop lies among them.
    type: array
    minItems: 1
    items: {type: number, minimum: 0}
  positions_m:
    description: Per frame, per bone, the bone's midpoint in the world frame (m).
    type: array
    minItems: 1
    items:
      type: array
      items: {$ref: "#/$defs/point"}
  angles_rad:
    description: >
      Per frame, per bone, the bone's direction (proximal joint to distal joint),
      counter-clockwise in the world frame (rad); continuous in time, not wrapped.
    type: array
    minItems: 1
    items:
      type: array
      items: {type: number}
  loop:
    description: >
      The loop: frames start_frame .. end_frame - 1 played over and over; frame end_frame
      (the frame after the loop) matches start_frame, so the seam does not jump. The root
      advances distance_m per loop (root motion).
    type: object
    additionalProperties: false
    required: [start_frame, end_frame, period_frames, cycles, period_s, distance_m, seam_error]
    properties:
      start_frame: {type: integer, minimum: 0, description: First frame of the loop.}
      end_frame: {type: integer, minimum: 1, description: One past the last frame of the loop (exclusive).}
      period_frames: {type: number, exclusiveMinimum: 0, description: "The loop's length per cycle, in frames: (end_frame - start_frame) / cycles."}
      cycles: {type: integer, minimum: 1, description: Whole periods of the motion in the loop (1 for a motion that is not periodic).}
      period_s: {type: number, exclusiveMinimum: 0, description: period_frames / fps (s).}
      distance_m: {type: number, description: "The root bone's horizontal advance over the loop: x at end_frame minus x at start_frame (m)."}
      seam_error:
        type: number
        minimum: 0
        description: >
          RMS over the pose coordinates (joint angles and root turn in rad, root height in
          creature heights) of the difference between frame end_frame and start_frame, with
          their velocities divided by 2 pi / period_s.
  pixels_per_metre: {type: number, exclusiveMinimum: 0, description: The skeleton's pixels per metre.}
  origin_px:
    description: The pixel (x, y) of the mask frame at world (0, 0).
    $ref: "#/$defs/point"
  ground_y_px: {type: number, description: The ground's row in the mask frame (pixels, y down).}
