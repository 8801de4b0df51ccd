"""Helpers shared by the exercise modules."""


def paper():
    """Table 1 (``pendulum.PAPER``), imported when a check runs, not when the module loads."""
    import pendulum as pd

    return pd.PAPER
