"""Generated modules ``chain1`` ... ``chain5``: the numerical code of the ``n``-bar model.

Written by ``python -m pendulum.regenerate``; do not edit them. :mod:`pendulum.generated`
imports one only while its ``KEY`` is current (otherwise it generates the code anew).
"""
