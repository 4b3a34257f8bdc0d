"""doodlewalk's shared concepts: artifact formats, photo decoding, drawing discovery.

Stage scripts live beside this package in ``scripts/`` and import it.
"""
