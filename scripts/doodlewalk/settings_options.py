"""A stage's settings dataclass as command-line options (``--min-area 0.0005``), for the stage scripts' ``main``."""

import argparse
import dataclasses


def add_settings_options(parser: argparse.ArgumentParser, settings_class: type) -> None:
    """One option per field of ``settings_class``, typed and defaulted by the field's default.

    A field whose default is None (``motion.seconds``: "take it from elsewhere") takes a number.
    """
    defaults = settings_class()
    for field in dataclasses.fields(settings_class):
        default = getattr(defaults, field.name)
        kind = float if default is None else type(default)
        parser.add_argument("--" + field.name.replace("_", "-"), type=kind, default=default, help=f"default {default}")


def settings_from_options(args: argparse.Namespace, settings_class: type):
    """The ``settings_class`` instance the parsed options describe."""
    return settings_class(**{field.name: getattr(args, field.name) for field in dataclasses.fields(settings_class)})
