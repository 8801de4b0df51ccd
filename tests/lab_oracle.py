"""The sampled loop of a rig on a plant written in the tests, not the package's model (issue 31).

The plant is tests/oracles.py's cart with uniform bars by Lagrange's equations (written out by
hand, independent of the generated code), driven by the motor law of issue 31 typed here from
its formula, read through encoders rounded here, with the hold and the delay kept here, and
integrated by classical Runge-Kutta in steps of at most 2.5 ms (two a sample at least). The verdict's thresholds are the
issue's: over the last second angles within 0.01 rad of upright, the cart within 0.05 m of the
centre and slower than 0.1 m/s; the cart always inside the rail, the volts inside the limit.
"""
import math

import numpy as np

from oracles import chain_accelerations


def motor_force(motor, V, xdot):
    # issue 31: F = eta_g K_g eta_m K_t (V - K_g K_m xdot / r) / (R_m r)
    m = motor
    return m.eta_g * m.K_g * m.eta_m * m.K_t * (V - m.K_g * m.K_m * xdot / m.r) / (m.R_m * m.r)


def oracle_loop(controller, rig, tilt_deg, *, params=None, motor=None, duration=8.0, substeps=None):
    """The sampled loop on the oracle plant: (times, states, volts applied, volts commanded)."""
    p = rig.params if params is None else params
    mot = rig.motor if motor is None else motor
    n, d = p.n, p.n + 1
    y = np.zeros(2 * d)
    y[1:d] = math.pi + np.radians(tilt_deg)
    if substeps is None:
        substeps = max(2, math.ceil(rig.sample_time / 0.0025 - 1e-9))
    T, h = rig.sample_time, rig.sample_time / substeps
    steps = math.ceil(duration / T - 1e-9)
    queue = [0.0] * rig.delay_samples

    def f(y, V):
        F = motor_force(mot, V, y[d])
        return np.concatenate([y[d:], chain_accelerations(y, F, p.g, p.ma, p.m, p.l)])

    controller.reset()
    ys, applied, commanded = [y.copy()], [], []
    for _ in range(steps):
        counts = [round(y[0] / rig.cart_resolution)] + [round(g * rig.counts_per_rev / (2 * math.pi))
                                                         for g in y[1:d]]
        u = controller.step(counts)
        commanded.append(u)
        queue.append(u)
        V = queue.pop(0)
        applied.append(V)
        for _ in range(substeps):
            k1 = f(y, V)
            k2 = f(y + h / 2 * k1, V)
            k3 = f(y + h / 2 * k2, V)
            k4 = f(y + h * k3, V)
            y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        ys.append(y.copy())
        if abs(y[0]) > rig.rail or np.abs(y[1:d] - math.pi).max() > 1.0:
            break  # off the rail or fallen: the verdict below fails it
    return np.arange(len(ys)) * T, np.array(ys), np.array(applied), np.array(commanded)


def balance_failures(rig, t, ys, commanded, duration=8.0):
    """What fails of the verdict, as a list of reasons (empty: balanced)."""
    d = rig.n + 1
    if t[-1] < duration - 1e-9:
        return [f"lost at t = {t[-1]:.2f} s (fell or left the rail)"]
    last = t >= t[-1] - 1.0
    checks = {"off the rail": np.abs(ys[:, 0]).max() > rig.rail,
              "volts past the limit": np.abs(np.asarray(commanded)).max() > rig.voltage_limit,
              "an angle 0.01 rad or more from upright in the last second":
                  np.abs(ys[last, 1:d] - math.pi).max() >= 0.01,
              "the cart 0.05 m or more from the centre in the last second": np.abs(ys[last, 0]).max() >= 0.05,
              "the cart at 0.1 m/s or faster in the last second": np.abs(ys[last, d]).max() >= 0.1}
    return [why for why, failed in checks.items() if failed]
