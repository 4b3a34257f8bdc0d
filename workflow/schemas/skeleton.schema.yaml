$schema: "https://json-schema.org/draft/2020-12/schema"
$id: "doodlewalk/skeleton.schema.yaml"
title: doodlewalk skeleton
description: >
  The skeleton of one drawing (results/{drawing}/skeleton.json), written by the
  skeletonize_drawing rule and read by the physics stage and everything after it.
  Coordinates are pixels in the frame of results/{drawing}/mask.png: x to the
  right, y downwards, origin at the top-left corner of the top-left pixel.
  Bones form a tree rooted at `root_bone`.
type: object
additionalProperties: false
required: [format, drawing, image, pixels_per_metre, character_height_m, joints, bones, root_bone]
properties:
  format:
    description: Format name and version of this file.
    const: doodlewalk.skeleton/1
    default: doodlewalk.skeleton/1
  drawing:
    description: The drawing's name (the {drawing} wildcard).
    type: string
    pattern: "^[a-z0-9][a-z0-9_-]*$"
  image:
    description: Size of the mask the skeleton was computed from, in pixels.
    type: object
    additionalProperties: false
    required: [width, height]
    properties:
      width: {type: integer, minimum: 1, description: Mask width in pixels.}
      height: {type: integer, minimum: 1, description: Mask height in pixels.}
  pixels_per_metre:
    description: >
      Scale from pixels to metres: the character's silhouette height in pixels
      divided by character_height_m.
    type: number
    exclusiveMinimum: 0
  character_height_m:
    description: The height the character is given in the physical world, in metres (from the config).
    type: number
    exclusiveMinimum: 0
    default: 1.0
  joints:
    description: Skeleton nodes (line ends, junctions and split points), in pixels.
    type: array
    minItems: 2
    items:
      type: object
      additionalProperties: false
      required: [id, x, y, degree]
      properties:
        id: {type: integer, minimum: 0, description: Index of the joint in this list.}
        x: {type: number, description: Column in pixels.}
        y: {type: number, description: Row in pixels (downwards).}
        degree: {type: integer, minimum: 1, description: Number of bones meeting here (1 is a limb tip).}
  bones:
    description: >
      Rigid parts. `joints` is [proximal, distal]: the proximal joint is shared with
      the parent bone (for the root bone, joints[0] is the one nearer the
      silhouette's centre).
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, joints, parent, length, width]
      properties:
        id: {type: integer, minimum: 0, description: Index of the bone in this list.}
        joints:
          description: Ids of the proximal and distal joint.
          type: array
          items: {type: integer, minimum: 0}
          minItems: 2
          maxItems: 2
        parent:
          description: Id of the parent bone, null for the root bone.
          type: [integer, "null"]
          minimum: 0
        length: {type: number, exclusiveMinimum: 0, description: Distance between the two joints in pixels.}
        part:
          description: >
            What the bone is part of: a limb (a chain of bones from a tip through joints of degree 2
            up to the first junction) or the trunk (on no limb). Joints inside the trunk get
            physics.trunk_joint_range_rad.
          enum: [limb, trunk]
        role:
          description: >
            support: may stand on the ground (legs, hanging arms, a bug's side legs, a snake's
            body); carried: the trunk and the limbs drawn ending in the top 40 % of the height
            (head, raised arms, ears), which the evolution's touch rule keeps off the ground.
            Written by the skeleton stage; a user may edit it. When absent it is derived the same way.
          enum: [support, carried]
        width:
          type: number
          exclusiveMinimum: 0
          description: >
            Thickness of the drawing along the bone in pixels: twice the median of the
            distance transform sampled along the bone's pixel path.
  root_bone:
    description: Id of the root bone (the one nearest the silhouette's centre of mass).
    type: integer
    minimum: 0
