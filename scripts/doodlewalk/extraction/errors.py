"""The extraction stage's refusal: a photo that holds no usable character."""


class RefusedDrawing(ValueError):
    """A photo that decodes but holds no character doodlewalk can animate (the message says why)."""
