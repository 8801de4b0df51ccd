"""Design exercises: the answer is a design, and the check runs it against a specification.

An exercise of kind ``"design"`` (:mod:`pendulum.course.exercises`) has no single right value. Its ``solve()``
returns a :class:`Specification`: a ``run(design)`` that builds and simulates the student's design and returns
what it measured, and the :class:`Requirement` each measurement must meet. Any design that meets every
requirement is correct; otherwise the verdict names each requirement it misses, in the words an engineer would
use (*too slow*, *saturates*, *leaves the rail*, *unstable*, *not accurate enough*), with the number measured
and the bound asked.

A design the run cannot build at all (a wrong shape, a negative weight) raises :class:`InvalidDesign` in
``run``; its message says what a design must be. A design whose closed loop cannot hold (no stabilising gain,
a fall in the simulation) makes ``run`` report ``unstable`` in its measurements (:data:`UNSTABLE`) with the
reason, and the other requirements are then not judged.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

__all__ = ["Requirement", "Specification", "Assessment", "InvalidDesign", "UNSTABLE", "failures", "settling_time"]

#: The measurement key by which ``run`` reports an unstable design: its value is the reason, a str.
UNSTABLE = "unstable"


class InvalidDesign(ValueError):
    """A design that cannot be built or run: the message says what a design must be."""


@dataclass(frozen=True)
class Requirement:
    """One line of a specification: a measurement of the design's run and its bound.

    Attributes
    ----------
    name : str
        What is measured, in words (``"settling time"``).
    measure : str
        The key of the measurement in what ``run`` returns.
    bound : float
        The limit.
    failure : str
        The diagnosis when the limit is missed (``"too slow"``).
    unit : str
        The measurement's unit, for the messages.
    at_most : bool
        ``True``: the measurement must be ``<= bound``; ``False``: ``>= bound``.
    """

    name: str
    measure: str
    bound: float
    failure: str
    unit: str = ""
    at_most: bool = True

    def met(self, value):
        """Whether ``value`` meets the bound (a NaN never does)."""
        value = float(value)
        if math.isnan(value):
            return False
        return value <= self.bound if self.at_most else value >= self.bound

    def describe(self):
        """``"settling time <= 2 s"``."""
        unit = f" {self.unit}" if self.unit else ""
        return f"{self.name} {'<=' if self.at_most else '>='} {self.bound:g}{unit}"

    def diagnose(self, value):
        """The verdict's words for a missed bound: ``"too slow (settling time 3.1 s, asked <= 2 s)"``."""
        unit = f" {self.unit}" if self.unit else ""
        shown = "beyond the run" if math.isinf(float(value)) else f"{float(value):.3g}{unit}"
        return f"{self.failure} ({self.name} {shown}, asked {'<=' if self.at_most else '>='} {self.bound:g}{unit})"


@dataclass(frozen=True)
class Assessment:
    """What a design's run measured, and what it fails (empty: the design meets the specification)."""

    measurements: dict
    failures: tuple

    @property
    def meets(self):
        return not self.failures


@dataclass(frozen=True)
class Specification:
    """What a design must meet.

    Attributes
    ----------
    task : str
        One line: what is designed, for what (the answer key prints it).
    answer : str
        What the student's answer is (``"(Q, R): ..."``), for the messages.
    run : callable
        ``run(design) -> dict`` of measurements (keys of the requirements; :data:`UNSTABLE` with a reason if the
        closed loop cannot hold). Raises :class:`InvalidDesign` for a design it cannot build. It must end in
        bounded time for any design.
    requirements : tuple of Requirement
    example : object
        One design that meets the specification (the exercise's own; the answer key prints it, the tests
        check it passes). Any other that meets it is as right.
    """

    task: str
    answer: str
    run: Callable[[object], dict]
    requirements: tuple = field(default=())
    example: object = None

    def describe(self):
        """The specification in one line: the task and every requirement."""
        return f"{self.task}: " + "; ".join(r.describe() for r in self.requirements)

    def assess(self, design):
        """Run ``design`` and judge it (:class:`Assessment`).

        Raises
        ------
        InvalidDesign
            If the design cannot be built (from ``run``).
        """
        measured = dict(self.run(design))
        if measured.get(UNSTABLE):
            return Assessment(measured, (f"unstable ({measured[UNSTABLE]})",))
        missed, unmeasured = [], []
        for requirement in self.requirements:
            if requirement.measure not in measured:
                raise KeyError(f"the run measured no {requirement.measure!r}")  # a course bug, not an answer
            value = measured[requirement.measure]
            if math.isnan(float(value)):
                # A run stopped early (over its budget) measures nothing else: say so rather than print "nan".
                unmeasured.append(f"{requirement.name} not measured: the run was stopped")
            elif not requirement.met(value):
                missed.append(requirement.diagnose(value))
        # What was not measured fails too, but only as the reason why when nothing measured fails.
        return Assessment(measured, tuple(missed) if missed else tuple(unmeasured))


def failures(specification, design):
    """What ``design`` fails of ``specification``, as the verdict's words (an empty list: it meets it).

    The checker of :mod:`pendulum.course.exercises` for kind ``"design"``.

    Raises
    ------
    InvalidDesign
        If the design cannot be built.
    TypeError
        If ``specification`` is not a :class:`Specification`.
    """
    if not isinstance(specification, Specification):
        raise TypeError(f"a design exercise's solve() must return a Specification, got {type(specification).__name__}")
    return list(specification.assess(design).failures)


def settling_time(t, deviation, band):
    """A run's settling time: the first time after which every row of ``deviation`` (shape ``(k, T)``) stays within its ``band``
    (``k`` bounds) to the end of ``t``; ``inf`` if it is outside at the end, ``t[0]`` if never outside.

    Parameters
    ----------
    t : array_like, shape (T,)
        The sample times, increasing.
    deviation : array_like, shape (k, T)
        Each quantity's distance from its target at those times.
    band : array_like, shape (k,)
        How far each may be and count as settled.

    Returns
    -------
    float
    """
    import numpy as np

    outside = np.any(np.abs(deviation) > np.asarray(band, dtype=float)[:, None], axis=0)
    if not outside.any():
        return float(t[0])
    last = int(np.nonzero(outside)[0].max())
    return math.inf if last == len(t) - 1 else float(t[last + 1])
