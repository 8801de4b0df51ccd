"""Independent references the tests compare the package with (not part of the package)."""
import math

import numpy as np


def textbook_cart_pole_accelerations(gamma, gammadot, Fk, g, mc, mp, l, lib=math):
    """``(xddot, gammaddot)`` of the textbook cart-pole, in this package's convention.

    The equations are those of Barto, Sutton and Anderson (1983) as corrected by
    Florian (2007, "Correct equations for the dynamics of the cart-pole
    system"), without friction, for a uniform pole of half-length ``h = l/2``
    and angle ``theta`` from the upward vertical, positive clockwise:

    ``theta'' = (g sin th + cos th (-F - mp h th'^2 sin th)/(mc + mp)) / (h (4/3 - mp cos^2 th/(mc + mp)))``,
    ``x'' = (F + mp h (th'^2 sin th - th'' cos th)) / (mc + mp)``.

    The package's ``gamma`` is measured from the downward vertical,
    counter-clockwise, so ``theta = pi - gamma`` (both put the pole's centre at
    ``x + h sin``), ``theta' = -gamma'`` and ``gamma'' = -theta''``.

    Parameters
    ----------
    gamma, gammadot : float or array or sympy expression
    Fk : force on the cart [N]
    g, mc, mp, l : gravity, cart mass, pole mass, pole length (full length)
    lib : module, optional
        Where ``sin`` and ``cos`` come from: ``math`` (default), ``numpy`` for
        arrays, ``sympy`` for symbols.

    Returns
    -------
    xddot, gammaddot
    """
    h = l / 2
    th = lib.pi - gamma
    thd = -gammadot
    s, c = lib.sin(th), lib.cos(th)
    total = mc + mp
    # Exact 4/3 for SymPy (``Rational``), a float for math and numpy.
    four_thirds = lib.Rational(4, 3) if hasattr(lib, "Rational") else 4 / 3
    temp = (Fk + mp * h * thd**2 * s) / total
    thdd = (g * s - c * temp) / (h * (four_thirds - mp * c**2 / total))
    xdd = temp - mp * h * thdd * c / total
    return xdd, -thdd


def textbook_cart_pole_rhs(t, y, params, Fk=0.0):
    """``dy/dt`` of the textbook cart-pole, state ``[x, gamma, xdot, gammadot]``.

    Parameters
    ----------
    t : float
    y : array_like, shape (4,)
    params : pendulum.Parameters
        One bar; its spring and damper must be zero (the textbook has none).
    Fk : float or callable ``(t, y)``

    Returns
    -------
    ndarray, shape (4,)
    """
    if params.n != 1:
        raise ValueError(f"params must describe one bar (n = 1) for the cart-pole, got n = {params.n}")
    if params.k[0] or params.b[0]:
        raise ValueError("the textbook cart-pole has no joint spring or damper: k1 and b1 must be 0")
    y = np.asarray(y, dtype=float)
    if y.shape != (4,):
        raise ValueError(f"y must have shape (4,), got {y.shape}")
    F = Fk(t, y) if callable(Fk) else Fk
    xdd, gdd = textbook_cart_pole_accelerations(y[1], y[3], F, params.g, params.ma,
                                                params.m[0], params.l[0])
    return np.array([y[2], y[3], xdd, gdd])




def chain_accelerations(y, Fk, g, ma, m, l):
    """``qddot`` of a cart with ``n`` uniform bars, by Lagrange's equations written out by hand.

    Absolute angles from the downward vertical, the centre of bar ``j`` at
    ``P_{j-1} + (l_j / 2) (sin gamma_j, -cos gamma_j)``, ``P_0`` the cart. With
    ``a_j = l_j (m_j / 2 + sum_{i > j} m_i)`` and ``c_jk = l_j l_k (m_k / 2 + sum_{i > k} m_i)``
    (``j < k``), ``c_jj = l_j^2 (m_j / 3 + sum_{i > j} m_i)``:

    ``(ma + sum m) x'' + sum_j a_j (cos g_j g_j'' - sin g_j g_j'^2) = Fk``,
    ``a_j cos g_j x'' + sum_k c_jk (cos(g_j - g_k) g_k'' + sin(g_j - g_k) g_k'^2) + g a_j sin g_j = 0``.
    No springs, dampers or joint torques. Not the package's code.
    """
    m = np.asarray(m, dtype=float)
    l = np.asarray(l, dtype=float)
    n = m.size
    q, qd = np.asarray(y[:n + 1], dtype=float), np.asarray(y[n + 1:], dtype=float)
    gam, gd = q[1:], qd[1:]
    beyond = np.array([m[j + 1:].sum() for j in range(n)])
    a = l * (m / 2 + beyond)
    c = np.empty((n, n))
    for j in range(n):
        for k in range(n):
            lo, hi = min(j, k), max(j, k)
            c[j, k] = l[j] ** 2 * (m[j] / 3 + beyond[j]) if j == k else l[lo] * l[hi] * (m[hi] / 2 + beyond[hi])
    M = np.zeros((n + 1, n + 1))
    M[0, 0] = ma + m.sum()
    M[0, 1:] = M[1:, 0] = a * np.cos(gam)
    diff = gam[:, None] - gam[None, :]
    M[1:, 1:] = c * np.cos(diff)
    rhs = np.empty(n + 1)
    rhs[0] = Fk + np.sum(a * np.sin(gam) * gd ** 2)
    rhs[1:] = -(c * np.sin(diff)) @ gd ** 2 - g * a * np.sin(gam)
    return np.linalg.solve(M, rhs)


def chain_rhs(t, y, params, Fk=0.0):
    """``dy/dt`` of :func:`chain_accelerations` for a :class:`pendulum.Parameters` (``Fk`` a number
    or ``Fk(t, y)``)."""
    F = Fk(t, y) if callable(Fk) else Fk
    n = len(params.m)
    return np.concatenate([y[n + 1:], chain_accelerations(y, F, params.g, params.ma, params.m, params.l)])
