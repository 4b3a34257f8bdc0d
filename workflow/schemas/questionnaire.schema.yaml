$schema: "https://json-schema.org/draft/2020-12/schema"
title: doodlewalk questionnaire row
description: >
  One row of a Google Forms export of the study's questionnaire (study/responses/*.csv), as a
  mapping from column header to cell text. The headers are the question texts of
  scripts/doodlewalk/study/questionnaire.py (QUESTIONS); a test checks the two agree. The drawing's
  existence is checked by doodlewalk.study.responses (rule check_responses), which knows the drawings folder.
  A row that does not follow this schema is reported with its file and line and left out.
type: object
additionalProperties: false
required:
  - Timestamp
  - Participant
  - Drawing
  - "How satisfied are you with how your drawing moves?"
  - "Seeing my drawing move makes me want to draw and animate more characters."
  - "Seeing my drawing move gives me new ideas for drawings."
  - "I like my character better moving than as a still drawing."
  - "Which emotions did you feel when you saw your drawing move? (up to three)"
properties:
  Timestamp:
    type: string
    description: When the form was sent, as Google Forms exports it (2019/06/12 10:14:32 AM GMT+2).
    pattern: "^\\d{4}/\\d{2}/\\d{2} \\d{1,2}:\\d{2}:\\d{2}( [AP]M)?( GMT[+-]\\d{1,2}(:\\d{2})?)?$"
    default: ""
  Participant:
    type: string
    description: The participant's code (one child may have drawn several characters).
    minLength: 1
    default: ""
  Drawing:
    type: string
    description: The drawing this response is about, by its {drawing} name in the drawings folder.
    pattern: "^[a-z0-9][a-z0-9_-]*$"
    default: ""
  "How satisfied are you with how your drawing moves?":
    description: Satisfaction with the animation (question 1).
    enum: [Very satisfied, Satisfied, Neutral, Dissatisfied, Very dissatisfied]
    default: Neutral
  "Seeing my drawing move makes me want to draw and animate more characters.":
    description: Question 2.
    enum: &agreement [Strongly agree, Agree, Neutral, Disagree, Strongly disagree]
    default: Neutral
  "Seeing my drawing move gives me new ideas for drawings.":
    description: Question 3.
    enum: *agreement
    default: Neutral
  "I like my character better moving than as a still drawing.":
    description: Question 4.
    enum: *agreement
    default: Neutral
  "Which emotions did you feel when you saw your drawing move? (up to three)":
    type: string
    description: Up to three emotions in the child's words, separated by commas (may be empty).
    pattern: "^[^,]*(,[^,]*){0,2}$"
    default: ""
  "Comments (optional)":
    type: string
    description: Free comments; may be empty or absent.
    default: ""
