"""What the study's figures share: matplotlib's pyplot on the Agg backend (no display needed)."""


def pyplot():
    """``matplotlib.pyplot``, after choosing the Agg backend (figures are only written to files)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
