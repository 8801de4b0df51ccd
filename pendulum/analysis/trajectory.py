"""The paper's circle trajectories for the inverse-dynamics exercise (eq. 23, Figures 5-6).

Eq. (23) prescribes

    gamma1(t) = pi/2 + arcsin(R/l1 sin(omega t)),
    x(t)      = C1 + R cos(omega t) - l1 cos(gamma1(t) - pi/2),

with ``gamma2`` held constant. With the package convention
``B = A + l1 (sin gamma1, -cos gamma1)`` (paper Table 2) this gives
``B = (C1 + R cos(omega t), R sin(omega t))``: it is the *joint B* that runs on
the circle of radius ``R`` centred ``(C1, 0)``. The end effector
``E = B + l2 (sin gamma2, -cos gamma2)`` is ``B`` shifted by a constant vector,
so it runs on a circle of the same radius centred
``(C1 + l2 sin gamma2, -l2 cos gamma2)``: for ``gamma2 = pi/4`` that is
``(C1 + sqrt2/2, -sqrt2/2)``, for ``gamma2 = 3 pi/4`` ``(C1 + sqrt2/2, +sqrt2/2)``,
the opposite signs of ``y`` to the centres the paper states (erratum
``circle-centres`` in :mod:`pendulum.symbolic.errata`).

The paper does not give ``omega``; :class:`CircleTrajectory` takes it as an
argument (default 1 rad/s, the reading of "the angle in the red circle varies
with time (t)" as angle = t).

The time derivatives are taken by SymPy once (:func:`circle_expressions`) and
turned into functions of ``t`` (cached), never by finite differences.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from pendulum.parameters import PAPER, Parameters, check_finite_number

__all__ = ["circle_expressions", "CircleTrajectory", "SIMULATION_1", "SIMULATION_2"]

#: The paper's two cases: bar 2 at a constant inclination gamma2.
SIMULATION_1 = math.pi / 4
SIMULATION_2 = 3 * math.pi / 4


@lru_cache(maxsize=None)
def circle_expressions():
    """Eq. (23) and its first two time derivatives, as SymPy expressions.

    Returns
    -------
    dict
        ``"symbols"``: ``(t, omega, R, l1, C1)``; ``"x"`` and ``"gamma1"``:
        lists ``[value, first derivative, second derivative]``.
    """
    import sympy as sm

    t, omega = sm.symbols("t omega", real=True)
    R, l1 = sm.symbols("R l_1", positive=True)
    C1 = sm.Symbol("C_1", real=True)
    gamma1 = sm.pi / 2 + sm.asin(R / l1 * sm.sin(omega * t))
    x = C1 + R * sm.cos(omega * t) - l1 * sm.cos(gamma1 - sm.pi / 2)
    return {
        "symbols": (t, omega, R, l1, C1),
        "x": [x, x.diff(t), x.diff(t, 2)],
        "gamma1": [gamma1, gamma1.diff(t), gamma1.diff(t, 2)],
    }


@lru_cache(maxsize=None)
def _circle_function(backend):
    """``f(t, omega, R, l1, C1) -> (x, gamma1, xd, gamma1d, xdd, gamma1dd)``, generated once."""
    import sympy as sm

    e = circle_expressions()
    outputs = [e["x"][0], e["gamma1"][0], e["x"][1], e["gamma1"][1], e["x"][2], e["gamma1"][2]]
    return sm.lambdify(e["symbols"], outputs, modules=backend, cse=True)


class CircleTrajectory:
    """The motion of eq. (23): joint B on a circle, bar 2 at a constant angle.

    Parameters
    ----------
    gamma2 : float
        Constant absolute angle of bar 2 [rad] (paper: ``pi/4`` in simulation 1,
        ``3 pi/4`` in simulation 2).
    omega : float, optional
        Angular speed on the circle [rad/s], ``> 0``; the paper does not state it.
    radius : float, optional
        Circle radius ``R`` [m], ``0 < R < l1`` (``R >= l1`` would need bar 1
        vertical, where ``arcsin`` in eq. 23 has an infinite derivative).
    c1 : float, optional
        ``C1`` of eq. (23): x of the centre of the joint's circle [m].
    params : Parameters, optional
        Supplies ``l1`` and ``l2`` (default the paper's Table 1).
    """

    def __init__(self, gamma2, omega=1.0, radius=0.5, c1=1.0, params=PAPER):
        if not isinstance(params, Parameters):
            raise ValueError(f"params must be a Parameters object, got {type(params).__name__}")
        self.gamma2 = check_finite_number("gamma2", gamma2)
        self.omega = check_finite_number("omega", omega, low=0, strict=True)
        self.radius = check_finite_number("radius", radius, low=0, strict=True)
        if not self.radius < params.l1:
            raise ValueError(f"radius must be < l1 = {params.l1:g} m (0 < radius < l1), got {radius!r}")
        self.c1 = check_finite_number("c1", c1)
        self.params = params
        self._args = (self.omega, self.radius, params.l1, self.c1)
        self._math = _circle_function("math")
        self._numpy = _circle_function("numpy")

    @property
    def period(self):
        """Time of one revolution, ``2 pi / omega`` [s]."""
        return 2 * math.pi / self.omega

    @property
    def joint_centre(self):
        """Centre of the circle of joint B, ``(C1, 0)`` (eq. 23)."""
        return np.array([self.c1, 0.0])

    @property
    def effector_centre(self):
        """Centre of the circle of the end effector, ``(C1 + l2 sin gamma2, -l2 cos gamma2)``."""
        l2 = self.params.l2
        return np.array([self.c1 + l2 * math.sin(self.gamma2), -l2 * math.cos(self.gamma2)])

    def values(self, t):
        """The six numbers ``x, gamma1, xd, gamma1d, xdd, gamma1dd`` at one time (floats, fast)."""
        return self._math(t, *self._args)

    def __call__(self, t):
        """``q, qd, qdd`` at time(s) ``t``.

        Parameters
        ----------
        t : float or array_like, shape (N,)

        Returns
        -------
        q, qd, qdd : ndarray, shape (3,) or (3, N)
        """
        if np.ndim(t) == 0:
            x, g1, xd, g1d, xdd, g1dd = self._math(float(t), *self._args)
            return (np.array([x, g1, self.gamma2]), np.array([xd, g1d, 0.0]),
                    np.array([xdd, g1dd, 0.0]))
        t = np.asarray(t, dtype=float)
        if t.ndim != 1:
            raise ValueError(f"t must be a number or a 1-D array, got shape {t.shape}")
        x, g1, xd, g1d, xdd, g1dd = np.broadcast_arrays(*self._numpy(t, *self._args))
        zero = np.zeros_like(t)
        return (np.array([x, g1, zero + self.gamma2]), np.array([xd, g1d, zero]),
                np.array([xdd, g1dd, zero]))

    def state(self, t):
        """Reference state ``[x, gamma1, gamma2, xd, gamma1d, gamma2d]``, shape (6,) or (6, N)."""
        q, qd, _ = self(t)
        return np.concatenate([q, qd])

    def effector(self, t):
        """Where the end effector should be: ``centre + R (cos omega t, sin omega t)``."""
        wt = self.omega * np.asarray(t, dtype=float)
        return self.effector_centre.reshape((2,) + (1,) * wt.ndim) + self.radius * np.array([np.cos(wt), np.sin(wt)])

    def check(self, t):
        """Largest departures from the intended geometry over the times ``t``.

        The positions come from the mechanism's own kinematics
        (:func:`pendulum.positions`), not from eq. (23), so this checks eq. (23).

        Returns
        -------
        dict
            ``"joint_radius"``: max ``| |B - (C1, 0)| - R |`` [m];
            ``"effector_radius"``: max ``| |E - effector_centre| - R |`` [m];
            ``"effector_point"``: max ``|E - effector(t)|`` [m];
            ``"gamma2"``: max ``|gamma2(t) - gamma2|`` [rad] (the bar's angle
            read from the positions of B and E).
        """
        from pendulum.dynamics import positions

        t = np.atleast_1d(np.asarray(t, dtype=float))
        q, _, _ = self(t)
        pts = positions(q, self.params)
        B, E = pts["P1"], pts["P2"]
        rB = np.hypot(*(B - self.joint_centre[:, None]))
        rE = np.hypot(*(E - self.effector_centre[:, None]))
        # gamma2 from the drawn bar: E - B = l2 (sin g2, -cos g2).
        dx, dy = E - B
        g2 = np.arctan2(dx, -dy)
        dg = np.angle(np.exp(1j * (g2 - self.gamma2)))
        return {
            "joint_radius": float(np.max(np.abs(rB - self.radius))),
            "effector_radius": float(np.max(np.abs(rE - self.radius))),
            "effector_point": float(np.max(np.hypot(*(E - self.effector(t))))),
            "gamma2": float(np.max(np.abs(dg))),
        }

    def reach(self, t):
        """How stretched the arm is: ``|E - A| / (l1 + l2)`` and the angle between the bars.

        Full extension (the paper's near-singular configuration) is
        ``|E - A| = l1 + l2``, ``gamma1 = gamma2``.

        Returns
        -------
        ratio : ndarray, shape (N,)
            ``|E - A| / (l1 + l2)``, 1 at full extension.
        angle : ndarray, shape (N,)
            ``|gamma1 - gamma2|`` [rad], 0 at full extension.
        """
        from pendulum.dynamics import positions

        t = np.atleast_1d(np.asarray(t, dtype=float))
        q, _, _ = self(t)
        pts = positions(q, self.params)
        ratio = np.hypot(*(pts["P2"] - pts["A"])) / (self.params.l1 + self.params.l2)
        return ratio, np.abs(q[1] - q[2])
