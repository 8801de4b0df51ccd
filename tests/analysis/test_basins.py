"""Regions of attraction (pendulum.analysis.basins): each start judged on its own nonlinear run.

Expected values come from symmetry (the plant is mirror-symmetric), from linear theory for small
starts, and from single runs at the package's tight default tolerances.
"""
import math

import numpy as np
import pytest
from scipy.linalg import expm

import pendulum as pd
from pendulum.analysis import basins, lqr

XD = lqr.PAPER_XD.copy()
MIRROR = np.diag([-1.0, -1, -1, -1, -1, -1])


@pytest.fixture(scope="module")
def K():
    """The default design (Q = I, R = 1) about the paper's Xd."""
    return lqr.lqr_gain(XD).K


# -- Regions of attraction ---------------------------------------------------

def _starts(tilts):
    y0 = np.repeat(XD[:, None], len(tilts), axis=1)
    y0[1:3] += np.asarray(tilts, dtype=float).T
    return y0


def test_target_and_small_starts_converge_large_ones_fall(K):
    # At Xd nothing moves (an equilibrium, zero force); 0.05 rad is the linear
    # regime of a stable closed loop; both bars horizontal (pi/2) is beyond
    # the pi/2 fall threshold from the start.
    b = basins.basin(_starts([(0, 0), (0.05, 0.05), (-0.05, 0.02), (1.6, 1.6)]), K, y_eq=XD, t_end=20.0)
    assert b.converged.tolist() == [True, True, True, False]
    assert b.fell.tolist() == [False, False, False, True]
    assert b.t_fell[3] == 0.0 and np.isnan(b.t_fell[:3]).all()
    # (sin(pi) = 1.2e-16 in floating point: a round-off push, damped by the loop)
    assert b.peak_force[0] < 1e-9 and np.isnan(b.peak_force[3])
    assert b.final_error[0] < 1e-9 and np.isnan(b.final_error[3])
    assert not b.undecided.any()


def test_mirror_symmetry(rng, K):
    # Mirroring about x = 1 flips every deviation from Xd and maps solutions to
    # solutions (the model is odd about Xd and so is the linear feedback): a
    # start and its mirror image share their fate and their peak force.
    dev = np.zeros((6, 12))
    dev[1:3] = rng.uniform(-0.7, 0.7, size=(2, 12))
    dev[0] = rng.uniform(-5, 5, size=12)
    y0 = np.hstack([XD[:, None] + dev, XD[:, None] + MIRROR @ dev])
    b = basins.basin(y0, K, y_eq=XD, t_end=30.0)
    assert b.converged[:12].any() and b.fell[:12].any()   # the sample straddles the edge
    assert np.array_equal(b.converged[:12], b.converged[12:])
    assert np.array_equal(b.fell[:12], b.fell[12:])
    ok = b.converged[:12]
    assert np.allclose(b.peak_force[:12][ok], b.peak_force[12:][ok], rtol=1e-6)


def test_batch_verdicts_match_tight_single_runs(K):
    # The batch's error control is the RMS over all 6 N components; starts near
    # the edge of the region, re-run one by one at 1e-10, must get the same verdict.
    offsets = np.linspace(-0.75, 0.75, 12)
    m = basins.attraction_map(K, offsets, offsets, y_eq=XD, t_end=30.0)
    conv = m.grid("converged")
    edge = np.zeros_like(conv)
    edge[1:] |= conv[1:] != conv[:-1]
    edge[:-1] |= conv[1:] != conv[:-1]
    idx = np.flatnonzero(edge.ravel())[::3][:5]
    assert 0 < m.basin.converged[idx].sum() < idx.size
    for i in idx:
        one = basins.basin(m.basin.y0[:, [i]], K, y_eq=XD, t_end=30.0, method="DOP853", rtol=1e-10,
                        atol=1e-10)
        assert one.converged[0] == m.basin.converged[i]
        if one.converged[0]:
            assert one.peak_force[0] == pytest.approx(m.basin.peak_force[i], rel=1e-4)


def test_fall_threshold_does_not_decide_the_verdict(K):
    # A start counted as fallen at pi/2 would not have recovered had it been
    # followed until a bar passed the hanging position (pi).
    offsets = np.linspace(-0.75, 0.75, 9)
    a = basins.attraction_map(K, offsets, offsets, y_eq=XD, t_end=30.0)
    b = basins.attraction_map(K, offsets, offsets, y_eq=XD, t_end=30.0, fall_angle=math.pi)
    assert a.basin.fell.sum() > 10
    assert np.array_equal(a.basin.converged, b.basin.converged)


def test_saturation_leaves_unsaturated_trajectories_alone(K):
    # A start whose unlimited trajectory never needs more than the limit follows
    # the same trajectory with the limit: same verdict, same peak force.
    offsets = np.linspace(-0.6, 0.6, 10)
    limit = 40.0
    free = basins.attraction_map(K, offsets, offsets, y_eq=XD, t_end=30.0).basin
    lim = basins.attraction_map(K, offsets, offsets, y_eq=XD, t_end=30.0, limit=limit).basin
    never = free.converged & (free.peak_force < 0.95 * limit)   # margin: peaks between samples
    assert never.sum() >= 5
    assert lim.converged[never].all()
    assert np.allclose(lim.peak_force[never], free.peak_force[never], rtol=1e-5)
    assert np.nanmax(lim.peak_force) <= limit
    assert (free.converged & ~lim.converged).any()   # the limit does cost some starts


def test_small_start_peak_force_matches_linear_theory(K):
    # 1e-3 from Xd the closed loop is linear: F(t) = -K exp((A - BK) t) dy0,
    # whose largest |F| on the same 20 ms samples is the basin's peak force.
    dy0 = np.array([0.0, 1e-3, -2e-3, 0.0, 0.0, 0.0])
    b = basins.basin((XD + dy0)[:, None], K, y_eq=XD, t_end=10.0)
    w, V = np.linalg.eig(lqr.closed_loop_matrix(K))
    ts = np.arange(501) * 0.02
    Y = np.real(V @ (np.exp(np.outer(w, ts)) * np.linalg.solve(V, dy0)[:, None]))
    F = -(K @ Y)[0]
    assert b.peak_force[0] == pytest.approx(np.abs(F).max(), rel=1e-4)
    assert b.max_tilt[0] == pytest.approx(np.abs(Y[1:3]).max(), rel=1e-4)


def test_attraction_map_layout(K):
    rows, cols = np.array([-0.1, 0.0, 0.1]), np.array([0.0, 0.2])
    m = basins.attraction_map(K, rows, cols, ("x", "gamma2"), y_eq=XD, t_end=1.0)
    assert m.grid("converged").shape == (3, 2)
    # Row-major: start (i, j) has x offset rows[i] and gamma2 offset cols[j].
    y0 = m.basin.y0.reshape(6, 3, 2)
    assert np.allclose(y0[0] - XD[0], rows[:, None] + 0 * cols)
    assert np.allclose(y0[2] - XD[2], cols[None, :] + 0 * rows[:, None])
    assert np.allclose(y0[[1, 3, 4, 5]], XD[[1, 3, 4, 5], None, None])
    # The verdicts against another method, linear theory: max |expm((A - BK) t_end) dy0|
    # per start. Every prediction is 0 (Xd itself) or at least 10 times tol = 1e-2, so
    # no verdict is borderline, and the fraction is checked against an independent count.
    pred = np.abs(expm(lqr.closed_loop_matrix(K) * 1.0) @ (m.basin.y0 - XD[:, None])).max(axis=0)
    assert np.all((pred == 0) | (pred > 10 * 1e-2))
    assert np.array_equal(m.basin.converged, pred < 1e-2)
    assert m.converged_fraction == pytest.approx(np.mean(pred < 1e-2))
    # A pure cart offset stays in the linear regime: same final error to the batch's tolerance.
    x_only = np.flatnonzero((m.basin.y0[2] == XD[2]) & (m.basin.y0[0] != XD[0]))
    assert x_only.size == 2
    assert m.basin.final_error[x_only] == pytest.approx(pred[x_only], rel=1e-5)


@pytest.mark.parametrize("kwargs, match", [
    (dict(t_end=0.0), "t_end must be > 0"),
    (dict(tol=-1.0), "tol must be > 0"),
    (dict(fall_angle=4.0), r"fall_angle must be in \(0, pi\]"),
    (dict(fall_angle=0.0), "fall_angle must be > 0"),
    (dict(chunk=0.1), "chunk must be a pair"),
    (dict(chunk=(1.0, 0.5)), r"chunk must have chunk\[1\] >= chunk\[0\]"),
    (dict(chunk=(0.0, 1.0)), r"chunk\[0\] must be > 0"),
    (dict(force_dt=0.0), "force_dt must be > 0"),
    (dict(limit=0.0), "limit must be > 0"),
])
def test_basin_rejects_bad_input(kwargs, match, K):
    with pytest.raises(ValueError, match=match):
        basins.basin(_starts([(0.0, 0.0)]), K, **kwargs)


def test_bad_grids_and_states(K):
    with pytest.raises(ValueError, match=r"y0 must have shape \(6, N\)"):
        basins.basin(XD, K)
    with pytest.raises(ValueError, match="y0 must be finite"):
        basins.basin(np.full((6, 1), np.nan), K)
    with pytest.raises(ValueError, match="names must be two different names"):
        basins.attraction_map(K, [0.0], [0.0], ("gamma1", "gamma1"))
    with pytest.raises(ValueError, match=r"names must be names among \(.x., .gamma1."):
        basins.attraction_map(K, [0.0], [0.0], ("gamma1", "theta"))
    with pytest.raises(ValueError, match="rows must be a non-empty 1-D array"):
        basins.attraction_map(K, [], [0.0])
    with pytest.raises(ValueError, match="error must be > -1"):
        lqr.with_mass_error(pd.PAPER, -1.0)


def test_basin_and_map_for_three_bars():
    # Three bars: the same classification as for two. A small lean is recovered (the linear closed loop
    # is stable: its slowest pole is about -1.85 1/s, notebook 07); a top bar tilted half a radian takes
    # a first force of about 2000 N the cart cannot turn into recovery, so it falls (beyond pi/2 from upright).
    p3 = pd.paper_bars(3)
    y_eq = pd.upright(3, x=1.0)
    K = pd.lqr_gain(y_eq, p3, Q=np.diag([1000.0, 100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0])).K
    y0 = np.repeat(y_eq[:, None], 2, axis=1)
    y0[1, 0] += 0.02
    y0[3, 1] += 0.5
    b = basins.basin(y0, K, p3, y_eq=y_eq, t_end=10.0)
    assert b.converged.tolist() == [True, False] and b.fell.tolist() == [False, True]
    m = basins.attraction_map(K, [0.0], [-0.02, 0.0, 0.02], ("gamma1", "gamma3"), p3, y_eq=y_eq, t_end=10.0)
    assert m.grid("converged").all()
    with pytest.raises(ValueError, match="gamma3"):
        basins.attraction_map(K, [0.0], [0.0], ("gamma1", "gamma3"), pd.PAPER, t_end=1.0)
