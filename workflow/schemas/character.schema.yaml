$schema: "https://json-schema.org/draft/2020-12/schema"
$id: "doodlewalk/character.schema.yaml"
title: doodlewalk character record
description: >
  Whether a photo holds a character (results/{drawing}/character.json), written by the
  find_character checkpoint and read by the workflow (which drawings go on), the
  skeleton and mesh stages (the sprite's crop) and the drawings table. An accepted
  record says where the character is and how it was found; a refused one says why.
  Pixel coordinates are those of the photo after its EXIF orientation.
type: object
required: [status, source]
properties:
  status:
    enum: [accepted, refused]
  reason:
    description: Why the photo was refused (null when accepted).
    type: [string, "null"]
  source:
    description: The photo's file name in the drawings folder.
    type: string
  source_sha256:
    description: >
      The SHA-256 of the photo's bytes when it was judged. The workflow passes it to the
      checkpoint as a parameter, so a photo whose content changes is judged again whatever its
      modification time (Snakemake's params rerun trigger).
    type: string
    pattern: "^[0-9a-f]{64}$"
  source_folder:
    description: >
      The drawings folder the photo was in: relative to the workflow's working directory when
      inside it, else absolute. A results folder whose record names the run's drawings folder
      but whose photo is gone from it is pruned.
    type: string
  settings:
    description: The extraction settings used (config section `extraction`).
    type: object
  file_format: {type: string}
  mode: {type: string}
  exif_orientation: {type: integer}
  alpha_used: {type: boolean}
  alpha:
    description: >
      Whether the photo has an alpha channel that hides pixels, whether it was used as the
      character's outline, and why: it is used when the picture shown over white holds no
      character of its own or one that matches it (IoU >= 0.5); an alpha region that holds a
      smaller drawn character (a page, a frame) or does not match it is ignored.
    type: object
    required: [present, used, reason]
    properties:
      present: {type: boolean}
      used: {type: boolean}
      reason: {type: string}
  image:
    type: object
    required: [width, height]
    properties:
      width: {type: integer, minimum: 1}
      height: {type: integer, minimum: 1}
  character:
    type: object
    required: [area_px, bbox]
    properties:
      area_px: {type: integer, minimum: 1}
      bbox: {$ref: "#/$defs/box"}
  candidates:
    description: The candidate regions ranked, the chosen one marked.
    type: array
    items:
      type: object
      required: [area_px, bbox, chosen, score]
      properties:
        area_px: {type: integer}
        bbox: {$ref: "#/$defs/box"}
        chosen: {type: boolean}
        score: {type: number}
  sprite_box:
    description: The sprite's crop (x0, y0, x1, y1) in mask pixels.
    $ref: "#/$defs/box"
  sprite_scale:
    description: Sprite pixels per mask pixel (at most 1).
    type: number
    exclusiveMinimum: 0
    maximum: 1
  stats:
    description: The background model and thresholds measured on the photo.
    type: object
if:
  properties: {status: {const: accepted}}
then:
  required: [sprite_box, sprite_scale]
  properties: {reason: {type: "null"}}
else:
  required: [reason]
  properties: {reason: {type: string, minLength: 1}}
$defs:
  box:
    type: array
    items: {type: integer}
    minItems: 4
    maxItems: 4
