"""The Whipple bicycle by Gibbs-Appell against the benchmark (Meijaard, Papadopoulos, Ruina and Schwab 2007).

Independent references: the paper's published matrices, weave and capsize speeds and eigenvalues at
5 m/s (Proc. R. Soc. A 463, 1955-1982); the closed-form expressions the paper gives for the matrices'
entries, at a second parameter set; and SymPy's ``KanesMethod`` on the same inputs.
"""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from pendulum.symbolic import bicycle

# The paper's published values at the benchmark parameters.
PUBLISHED = {
    "M": [[80.81722, 2.31941332], [2.31941332, 0.29784188]],
    "C1": [[0.0, 33.86641391], [-0.85035641, 1.68540397]],
    "K0": [[-80.95, -2.59951685], [-2.59951685, -0.80329488]],
    "K2": [[0.0, 76.5973459], [0.0, 2.65431524]],
}
WEAVE_SPEED, CAPSIZE_SPEED = 4.292382, 6.024262  # m/s, to the six decimals copied (the weave one cut, not rounded)
EIGENVALUES_AT_5 = [-14.078390, -0.775342 - 4.464868j, -0.775342 + 4.464868j, -0.322866]  # 1/s

# A second bicycle, every parameter moved off the benchmark's, for the closed-form check.
OTHER = dict(bicycle.BENCHMARK, w=1.1, c=0.1, lam=0.35, g=9.7, rR=0.32, mR=2.5, IRxx=0.07, IRyy=0.13,
             xB=0.35, zB=-1.0, mB=70.0, IBxx=8.0, IByy=10.0, IBzz=3.1, IBxz=2.0,
             xH=0.95, zH=-0.75, mH=5.0, IHxx=0.07, IHyy=0.08, IHzz=0.009, IHxz=-0.006,
             rF=0.34, mF=2.8, IFxx=0.13, IFyy=0.25)


def closed_form(p):
    """The paper's closed-form ``M, C1, K0, K2`` (derived there by hand), in its notation."""
    sl, cl = math.sin(p["lam"]), math.cos(p["lam"])
    w, c = p["w"], p["c"]
    mT = p["mR"] + p["mB"] + p["mH"] + p["mF"]
    xT = (p["xB"] * p["mB"] + p["xH"] * p["mH"] + w * p["mF"]) / mT
    zT = (-p["rR"] * p["mR"] + p["zB"] * p["mB"] + p["zH"] * p["mH"] - p["rF"] * p["mF"]) / mT
    Txx = (p["IRxx"] + p["IBxx"] + p["IHxx"] + p["IFxx"] + p["mR"] * p["rR"] ** 2 + p["mB"] * p["zB"] ** 2
           + p["mH"] * p["zH"] ** 2 + p["mF"] * p["rF"] ** 2)
    Txz = p["IBxz"] + p["IHxz"] - p["mB"] * p["xB"] * p["zB"] - p["mH"] * p["xH"] * p["zH"] + p["mF"] * w * p["rF"]
    Tzz = (p["IRxx"] + p["IBzz"] + p["IHzz"] + p["IFxx"] + p["mB"] * p["xB"] ** 2 + p["mH"] * p["xH"] ** 2
           + p["mF"] * w ** 2)
    mA = p["mH"] + p["mF"]
    xA = (p["xH"] * p["mH"] + w * p["mF"]) / mA
    zA = (p["zH"] * p["mH"] - p["rF"] * p["mF"]) / mA
    IAxx = p["IHxx"] + p["IFxx"] + p["mH"] * (p["zH"] - zA) ** 2 + p["mF"] * (p["rF"] + zA) ** 2
    IAxz = p["IHxz"] - p["mH"] * (p["xH"] - xA) * (p["zH"] - zA) + p["mF"] * (w - xA) * (p["rF"] + zA)
    IAzz = p["IHzz"] + p["IFxx"] + p["mH"] * (p["xH"] - xA) ** 2 + p["mF"] * (w - xA) ** 2
    uA = (xA - w - c) * cl - zA * sl
    IAll = mA * uA ** 2 + IAxx * sl ** 2 + 2 * IAxz * sl * cl + IAzz * cl ** 2
    IAlx = -mA * uA * zA + IAxx * sl + IAxz * cl
    IAlz = mA * uA * xA + IAxz * sl + IAzz * cl
    mu = c / w * cl
    SR, SF = p["IRyy"] / p["rR"], p["IFyy"] / p["rF"]
    ST = SR + SF
    SA = mA * uA + mu * mT * xT
    M = [[Txx, IAlx + mu * Txz], [IAlx + mu * Txz, IAll + 2 * mu * IAlz + mu ** 2 * Tzz]]
    K0 = [[mT * zT, -SA], [-SA, -SA * sl]]
    K2 = [[0.0, (ST - mT * zT) * cl / w], [0.0, (SA + SF * sl) * cl / w]]
    C1 = [[0.0, mu * ST + SF * cl + Txz * cl / w - mu * mT * zT],
          [-(mu * ST + SF * cl), IAlz * cl / w + mu * (SA + Tzz * cl / w)]]
    return tuple(np.array(x) for x in (M, C1, K0, K2))


def state_matrix(matrices, v, g):
    M, C1, K0, K2 = matrices
    Minv = np.linalg.inv(M)
    return np.block([[np.zeros((2, 2)), np.eye(2)], [-Minv @ (g * K0 + v ** 2 * K2), -v * Minv @ C1]])


def weave_and_capsize_speeds(matrices, g):
    def eig(v):
        return np.linalg.eigvals(state_matrix(matrices, v, g))

    def weave(v):  # the oscillatory pair's real part
        lam = eig(v)
        return max(lam[abs(lam.imag) > 1e-9].real)

    def capsize(v):  # the real eigenvalue nearest zero
        lam = eig(v)
        return max(lam[abs(lam.imag) <= 1e-9].real)

    return brentq(weave, 3.0, 5.0, xtol=1e-12), brentq(capsize, 5.0, 7.0, xtol=1e-12)


def assert_significant(actual, expected, digits=8):
    """Each entry to ``digits`` significant digits of the published one (zeros: to 1e-12 of the largest)."""
    actual, expected = np.asarray(actual), np.asarray(expected)
    scale = np.abs(expected).max()
    for a, e in zip(actual.ravel(), expected.ravel()):
        tol = 0.5 * 10.0 ** (math.floor(math.log10(abs(e))) - digits + 1) if e else 1e-12 * scale
        assert abs(a - e) <= tol, (a, e, tol)


def test_the_closed_form_reproduces_the_published_matrices():
    # checks the transcription of the closed form, which the second parameter set relies on
    for name, value in zip(("M", "C1", "K0", "K2"), closed_form(bicycle.BENCHMARK)):
        assert_significant(value, PUBLISHED[name])


@pytest.mark.parametrize("bad, message", [
    ({"wheelbase": 1.0}, "unknown names \\['wheelbase'\\]"),
    ({"mB": None}, "missing \\['mB'\\]"),
    ({"mR": 0.0}, "'mR'"),
    ({"rF": -0.35}, "'rF'"),
    ({"IBxx": -1.0}, "'IBxx'"),
    ({"lam": 2.0}, "lam"),
    ({"zB": float("nan")}, "zB"),
])
def test_bad_parameters_are_named(bad, message):
    par = dict(bicycle.BENCHMARK)
    for k, v in bad.items():
        if v is None:
            del par[k]
        else:
            par[k] = v
    with pytest.raises(ValueError, match=message):
        bicycle.benchmark_matrices(par)


def test_parameters_must_be_a_dict_and_the_route_known():
    with pytest.raises(TypeError, match="par must be a dict"):
        bicycle.benchmark_matrices([1.02, 0.08])
    with pytest.raises(ValueError, match="route must be one of"):
        bicycle.benchmark_matrices(route="lagrange")


@pytest.fixture(scope="module")
def derived():
    """The benchmark bicycle's matrices by Gibbs-Appell (both routes) and by Kane, from one set of inputs."""
    model = bicycle.whipple()
    return {route: bicycle.linear_coefficients(model, *bicycle.equations_of_motion(model, route))
            for route in bicycle.DERIVATIONS}


@pytest.mark.slow
def test_gibbs_appell_gives_the_published_matrices(derived):
    for name, value in zip(("M", "C1", "K0", "K2"), derived["partial"]):
        assert_significant(value, PUBLISHED[name])


@pytest.mark.slow
@pytest.mark.parametrize("other", ["gibbs", "kane"])
def test_gibbs_appell_agrees_with_the_gibbs_function_and_kane(derived, other):
    for ga, ref in zip(derived["partial"], derived[other]):
        np.testing.assert_allclose(ga, ref, rtol=1e-11, atol=1e-11 * np.abs(ref).max())


@pytest.mark.slow
def test_weave_and_capsize_speeds_and_eigenvalues(derived):
    matrices = derived["partial"]
    g = bicycle.BENCHMARK["g"]
    weave, capsize = weave_and_capsize_speeds(matrices, g)
    assert abs(weave - WEAVE_SPEED) < 1e-6 and abs(capsize - CAPSIZE_SPEED) < 1e-6, (weave, capsize)
    eig = np.linalg.eigvals(state_matrix(matrices, 5.0, g))
    eig = eig[np.lexsort((eig.imag, eig.real))]
    np.testing.assert_allclose(eig, EIGENVALUES_AT_5, atol=1e-6)
    # self-stable between the two speeds, and only there (the paper's stable speed range)
    for v, stable in ((weave - 0.05, False), (0.5 * (weave + capsize), True), (capsize + 0.05, False)):
        assert (np.linalg.eigvals(state_matrix(matrices, v, g)).real.max() < 0) == stable, v


@pytest.mark.slow
def test_another_bicycle_matches_the_closed_form():
    for value, expected in zip(bicycle.benchmark_matrices(OTHER), closed_form(OTHER)):
        np.testing.assert_allclose(value, expected, rtol=1e-10, atol=1e-12 * np.abs(expected).max())
