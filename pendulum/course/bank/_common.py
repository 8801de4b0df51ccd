"""Helpers shared by the exercise modules."""


def paper():
    """Table 1 (``pendulum.PAPER``), imported when a check runs, not when the module loads."""
    import pendulum as pd

    return pd.PAPER


_COUNT = {6: "six", 8: "eight"}


def lqr_weights(design, answer, n, states, q_max, r_range):
    """``(Q, R)`` from a student's design answer: Q ``n`` weights (its diagonal) or a square matrix, R a number.

    Parameters
    ----------
    design : object
        The student's answer, a pair ``(Q, R)``.
    answer : str
        The answer's variable name, for the messages (``"answer_06_4"``).
    n : int
        The number of states, Q's size.
    states : str
        The states' names in order, for the messages (``"x, gamma1, ..."``).
    q_max : float
        The largest weight the check runs (a bounded run).
    r_range : tuple of float
        The allowed ``(low, high)`` of R.

    Returns
    -------
    Q : ndarray, shape (n, n)
    R : float

    Raises
    ------
    InvalidDesign
        If the design is not such a pair, Q is not symmetric positive semi-definite within ``q_max`` or R is
        outside ``r_range``.
    """
    import math

    import numpy as np

    from pendulum.course.design import InvalidDesign

    matrix = f"{'an' if n in (8, 11, 18) else 'a'} {n} x {n} matrix"
    shape = f"{_COUNT.get(n, n)} weights or {matrix}"
    try:
        Q, R = design
    except (TypeError, ValueError):
        raise InvalidDesign(f"{answer} must be a pair (Q, R): Q {_COUNT.get(n, n)} weights ({states}) or {matrix}, R a "
                            f"number > 0") from None
    try:
        Q = np.array(Q, dtype=float)
        R = float(R)
    except (TypeError, ValueError):
        raise InvalidDesign(f"Q must be numbers ({shape}) and R one number") from None
    if Q.shape == (n,):
        Q = np.diag(Q)
    if Q.shape != (n, n):
        raise InvalidDesign(f"Q must be {shape}, got shape {Q.shape}")
    if not np.all(np.isfinite(Q)):
        raise InvalidDesign("Q must be finite and symmetric")
    scale = max(1.0, np.abs(Q).max())
    if not np.allclose(Q, Q.T, rtol=0, atol=1e-12 * scale):
        raise InvalidDesign("Q must be finite and symmetric")
    if np.linalg.eigvalsh(Q).min() < -1e-12 * scale or np.abs(Q).max() > q_max:
        raise InvalidDesign(f"Q must be positive semi-definite with entries up to {q_max:g} (weights in [0, "
                            f"{q_max:g}])")
    if not (math.isfinite(R) and r_range[0] <= R <= r_range[1]):
        raise InvalidDesign(f"R must be a number in [{r_range[0]:g}, {r_range[1]:g}], got {R!r}")
    return Q, R


def lqr_recovery(Q, R, Xd, params, start, horizon, samples):
    """The LQR loop of ``(Q, R)`` about ``Xd`` on the nonlinear model from ``start``, for a design exercise.

    Returns
    -------
    (t, y, K) : the samples, the states there (``y[:, k]`` at ``t[k]``) and the gain, or
    dict
        ``{UNSTABLE: reason}`` (:data:`pendulum.course.design.UNSTABLE`) if no stabilising gain exists, the run
        fails, or a bar falls past the horizontal.
    """
    import numpy as np

    import pendulum as pd
    from pendulum.analysis import lqr
    from pendulum.course.design import UNSTABLE

    try:
        K = pd.lqr_gain(Xd, params, Q=Q, R=R).K
    except ValueError:
        # pendulum.analysis.lqr refuses a Q that leaves a mode unweighted which the plant does not damp.
        return {UNSTABLE: "the Riccati equation has no stabilising solution for this Q and R: every mode that "
                          "can drift must be weighted, the cart's position too (q_x > 0)"}
    t = np.linspace(0.0, horizon, samples)
    try:
        y = pd.simulate(start, (0.0, horizon), params, lqr.feedback_loads(K, Xd), t_eval=t, rtol=1e-8,
                        atol=1e-10, time_limit=30.0).y
    except pd.IntegrationError as exc:
        return {UNSTABLE: f"the closed loop could not be simulated ({exc})"}
    tilt = np.abs(y[1:params.n + 1] - np.pi).max()
    if tilt > np.pi / 2:
        return {UNSTABLE: f"a bar falls past the horizontal ({np.degrees(tilt):.0f} degrees from upright)"}
    return t, y, K
