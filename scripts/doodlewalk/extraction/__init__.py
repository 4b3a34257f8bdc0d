"""Extraction: cut the character out of a photographed drawing.

Input: a photo (a file named .png, .jpg or .jpeg, its content whatever it is). Outputs:
``character.json`` (the checkpoint's record: the photo accepted, with the character's box, the
sprite's crop and the other candidates, or refused with a reason), and for an accepted photo
``mask.png`` (the silhouette at the photo's full resolution) and ``sprite.png`` (the character
cut out of the photo, RGBA, its longer side capped).

The paper (Lingens et al. 2020) models the background as one grayscale
Gaussian and keeps the pixels far from it. doodlewalk keeps that model but
makes it work on real phone photos:

1. Work on a copy whose longer side is ``working_size`` pixels (JPEGs are
   decoded at reduced DCT scale), so a 12-megapixel photo costs little.
2. Flatten uneven lighting: estimate the paper's whiteness at every pixel with
   a large max filter (ink is less white than paper), smoothed, and divide by it.
3. Ink strength of a pixel is ``1 - whiteness / paper's whiteness``, where
   whiteness is the minimum over R, G, B of the pixel divided by the paper's
   colour balance: gray pencil, black marker and yellow crayon (whose blue
   channel is low) all stand out, which plain gray does not give for yellow.
4. Model the paper's ink strength as a Gaussian (robust mean and spread: median
   and MAD) and keep pixels far from it, with hysteresis (weak pixels are kept
   when they touch strong ones), so faint strokes survive without speckle.
5. Close small gaps in strokes, then fill what the outline encloses, tolerating
   gaps up to ``gap_fraction`` of the character's size: the paper inside a
   body's outline belongs to the character even when the outline is not quite
   closed, while the space between two legs stays outside (fill_enclosed). With
   ``end_closure_reach`` set (off by default: see the setting), a space closed
   only where two strokes' sides nearly touch (a spider's knee by the next leg,
   a hand by the head) is the paper between limbs and stays outside too, unless
   it is coloured (a pale crayon fill) or large (a body whose outline an object
   broke open): an outline's gap lies at a stroke's end
   (``gaps.paper_between_sides``).
6. Group pieces that lie close together (a head drawn apart from its neck),
   drop specks, score the groups (filled area, less for shapes that run along
   the photo's border such as a paper edge or a shadow) and keep the best as
   the character; the others are recorded as candidates.

The upright photo's pixel frame (EXIF orientation applied) is the frame of
every artifact. A photo whose alpha channel hides pixels is judged (``segment.judge_alpha``):
steps 1-6 also run on the picture shown over white paper, and the alpha is the character's
outline (instead of steps 2-5, with no edge margin) only when that picture holds no character
of its own or one the alpha matches (IoU >= 0.5). An alpha that isolates a larger region
holding the drawing (a page pasted on a transparent canvas, a frame), or does not match it, is
ignored; ``character.json`` says which and why (``alpha``).

Modules: ``photo`` (decoding a stranger's photo safely), ``settings`` (ExtractionSettings,
RefusedDrawing), ``ink`` (steps 1-4, and the photo's surroundings), ``gaps`` (step 5),
``candidates`` (step 6), ``morphology`` (shared mask operations), ``segment`` (steps 1-6 on the
working copy), ``sprite`` (full-resolution mask and sprite), ``extract`` (the stage on one photo:
record, mask, sprite), ``baselines`` (the paper's and AnimatedDrawings' methods, for the benchmark).
"""
