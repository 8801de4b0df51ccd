"""The generated numerical code: shipped modules current, cache safe, key stable, numbers right."""
import shutil
import subprocess
import sys

import numpy as np
import pytest
import sympy as sm

import pendulum.generated as gen
from pendulum.generated import SHIPPED, SHIPPED_NS, exact_key, key, load, write_shipped
from pendulum.symbolic import codegen
from pendulum.symbolic.gibbs_appell import equations_of_motion
from pendulum.symbolic.mechanism import cart_chain


@pytest.fixture
def nothing_shipped(tmp_path, monkeypatch):
    """An empty cache directory (returned) and no shipped modules."""
    cache = tmp_path / "cache"
    monkeypatch.setenv("PENDULUM_CACHE", str(cache))
    monkeypatch.setattr(gen, "SHIPPED", tmp_path / "shipped")
    return cache


def _random_args(fn, rng, size=None):
    return [rng.uniform(0.2, 2.0, size) for _ in range(fn.__code__.co_argcount)]


def _assert_same_functions(a, b, rng):
    """``a`` and ``b`` (name -> function) take the same arguments and give the same numbers."""
    assert list(a) == list(b)
    for name in a:
        nargs = a[name].__code__.co_argcount
        assert a[name].__code__.co_varnames[:nargs] == b[name].__code__.co_varnames[:nargs], name
        for _ in range(3):
            args = _random_args(a[name], rng)
            np.testing.assert_allclose(a[name](*args), b[name](*args), rtol=1e-12, atol=1e-12, err_msg=name)


def test_shipped_modules_are_current(tmp_path, rng):
    # If this fails, run `python -m pendulum.regenerate`.
    for n in SHIPPED_NS:
        text = (SHIPPED / f"chain{n}.py").read_text()
        assert gen._constant(text, "KEY") == key(n), \
            f"stale pendulum/_generated/chain{n}.py: run `python -m pendulum.regenerate`"
    # The shipped modules are what the derivation gives now: regenerate them elsewhere and compare
    # (numerically: the text could differ between SymPy versions).
    write_shipped(directory=tmp_path)
    for n in SHIPPED_NS:
        shipped, fresh = load(n), gen.GeneratedCode(n, gen._import_file(tmp_path / f"chain{n}.py", n))
        assert shipped.path == SHIPPED / f"chain{n}.py"
        assert (shipped.key, shipped.names, shipped.point_names) == (fresh.key, fresh.names, fresh.point_names)
        _assert_same_functions(shipped.math, fresh.math, rng)


def test_shipped_modules_layout():
    for n in SHIPPED_NS:
        path = SHIPPED / f"chain{n}.py"
        text = path.read_text()
        assert path.read_bytes().count(b"\r") == 0
        assert "python -m pendulum.regenerate" in text and "do not edit" in text
        code = load(n)
        assert code.n == n and code.path == path
        assert code.names == ("accelerations", "mass_matrix", "forcing", "energy", "power", "positions",
                              "jacobians")
        assert code.point_names == ("A", *[f"P{i}" for i in range(1, n + 1)], *[f"CM{i}" for i in range(1, n + 1)])
        for name, fn in code.math.items():
            # Plain defs of the module, whose only globals are the ones the NumPy copy rebinds.
            assert fn.__module__ == f"pendulum._generated.chain{n}" and fn.__name__ == name
            assert set(fn.__code__.co_names) <= set(codegen.GLOBALS) <= set(gen._NUMPY_GLOBALS)
            assert code.numpy[name].__code__ is fn.__code__


def test_import_pendulum_imports_no_sympy():
    script = ("import sys, numpy as np, pendulum as pd; pd.rhs(0.0, np.zeros(6), pd.PAPER)\n"
              "assert 'sympy' not in sys.modules, 'sympy imported'\n"
              "assert pd.model_for(2) and 'pendulum._generated.chain2' in sys.modules")
    subprocess.run([sys.executable, "-c", script], check=True)


def test_cache_round_trip(nothing_shipped, rng, monkeypatch):
    fresh = load(2, use_cache=False)      # neither reads nor writes the cache
    assert not nothing_shipped.exists()
    first = load(2)                       # generates and writes the cache
    monkeypatch.setattr(gen, "module_text", lambda n: pytest.fail("generated again"))
    again = load(2)                       # reads it
    assert [p.name for p in nothing_shipped.iterdir()] == [f"chain2-{key(2)}.py"]
    assert first.path == again.path == nothing_shipped / f"chain2-{key(2)}.py"
    assert fresh.key == first.key == again.key == key(2) != key(3)
    _assert_same_functions(fresh.math, again.math, rng)
    _assert_same_functions(fresh.numpy, again.numpy, rng)


def test_unwritable_cache_still_works(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("PENDULUM_CACHE", str(blocker / "sub"))
    monkeypatch.setattr(gen, "SHIPPED", tmp_path / "shipped")
    code = load(1)
    assert code.path.exists() and blocker not in code.path.parents
    assert len(code.math["accelerations"](*[0.5] * 15)) == 2


def _trap(flag, key_line):
    # A module that leaves a mark (and fails) if it is ever executed.
    return (f'{key_line}\nKEY = "0"\nNAMES = ()\nPOINTS = ()\n'
            f'open({str(flag)!r}, "w").close()\nraise SystemExit("executed")\n')


def test_cache_never_executes_a_wrong_key_or_foreign_files(nothing_shipped, tmp_path):
    flag = tmp_path / "executed"
    nothing_shipped.mkdir()
    target = nothing_shipped / f"chain1-{key(1)}.py"
    target.write_text(_trap(flag, 'KEY = "0123456789abcdef0123"\nEXACT_KEY = "0123456789abcdef0123"'))
    for name in ("chain1.py", "evil.py", "__init__.py", f"chain1-{key(1)}.pyc", "chain1.json"):
        (nothing_shipped / name).write_text(_trap(flag, f'KEY = "{key(1)}"'))  # right key, wrong name
    (nothing_shipped / f"chain1-{key(1)}.bad").write_bytes(b"\xff\xfe not utf-8")
    code = load(1)
    assert not flag.exists()
    assert code.path == target and code.key == key(1)
    assert gen._constant(target.read_text(), "KEY") == key(1)   # the wrong file was replaced
    assert not list(nothing_shipped.glob("*.tmp"))


def test_stale_shipped_module_is_not_used(tmp_path, monkeypatch):
    flag = tmp_path / "executed"
    shipped = tmp_path / "shipped"
    shipped.mkdir()
    (shipped / "chain1.py").write_text(_trap(flag, 'KEY = "0123456789abcdef0123"'))
    monkeypatch.setattr(gen, "SHIPPED", shipped)
    monkeypatch.setenv("PENDULUM_CACHE", str(tmp_path / "cache"))
    code = load(1)
    assert not flag.exists() and code.path.parent == tmp_path / "cache"


@pytest.fixture
def derivation_copy(tmp_path, monkeypatch):
    """A copy of the derivation's files that the key is computed from."""
    root = tmp_path / "pkg"
    for name in gen._DERIVATION:
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(gen._ROOT / name, root / name)
    monkeypatch.setattr(gen, "_ROOT", root)
    return root


def test_key_ignores_docstrings_comments_and_line_ends(derivation_copy):
    before, before_exact = key(2), exact_key(2)
    assert before == gen.key(2) and before_exact != before
    path = derivation_copy / "symbolic" / "codegen.py"
    text = path.read_text()
    text = text.replace('"""Turn SymPy expressions', '"""Turn (reworded) SymPy expressions', 1)
    text = text.replace('    """Lines solving ``M a = f``', '    """Lines (reworded) solving ``M a = f``', 1)
    text = text.replace("\ndef model_module(", "\n# a new comment\n\ndef model_module(", 1)
    path.write_bytes(text.replace("\n", "\r\n").encode())
    gibbs = derivation_copy / "symbolic" / "gibbs_appell.py"
    gibbs.write_bytes(gibbs.read_bytes().replace(b"\n", b"\r\n"))
    assert exact_key(2) != before_exact
    assert key(2) == before


def test_key_changes_with_the_code(derivation_copy):
    before = key(2)
    path = derivation_copy / "symbolic" / "codegen.py"
    path.write_text(path.read_text().replace("if exp == 2:", "if exp == 3:", 1))
    assert key(2) != before
    assert key(1) != key(2)


def _lambdified(n):
    """M and f of the n-bar model by SymPy's own lambdify (the slow, obvious route)."""
    mech = cart_chain(n)
    M, f = equations_of_motion(n)
    qs, us = sm.symbols(f"q0:{n + 1}"), sm.symbols(f"u0:{n + 1}")
    rep = dict(zip(mech.qd, us)) | dict(zip(mech.q, qs))
    args = [*qs, *us, *mech.inputs, *mech.params]
    return (sm.lambdify(args, M.xreplace(rep), "numpy"), sm.lambdify(args, f.xreplace(rep), "numpy"),
            len(mech.inputs), len(mech.params))


@pytest.mark.parametrize("n", [1, 2, 3])
def test_generated_matches_lambdify(n, rng):
    M_ref, f_ref, n_inputs, n_params = _lambdified(n)
    fns = load(n).math
    d = n + 1
    for _ in range(20):
        q, u = rng.uniform(-np.pi, np.pi, d), rng.uniform(-3, 3, d)
        loads, params = rng.uniform(-5, 5, n_inputs), rng.uniform(0.2, 3.0, n_params)
        args = [*q, *u, *loads, *params]
        M = np.array(M_ref(*args), dtype=float)
        f = np.array(f_ref(*args), dtype=float).ravel()
        np.testing.assert_allclose(np.reshape(fns["mass_matrix"](*q, *params), (d, d)), M, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(fns["forcing"](*args), f, rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(fns["accelerations"](*args), np.linalg.solve(M, f), rtol=1e-8, atol=1e-8)


@pytest.mark.parametrize("n", [1, 2, 3])
def test_numpy_and_math_backends_agree(n, rng):
    code = load(n)
    for name in code.names:
        args = _random_args(code.math[name], rng, size=5)
        batch = np.broadcast_arrays(*code.numpy[name](*args), np.empty(5))[:-1]
        single = np.array([code.math[name](*[a[k] for a in args]) for k in range(5)]).T
        np.testing.assert_allclose(batch, single, rtol=1e-13, atol=1e-13, err_msg=name)


def test_a_long_derivation_is_announced_with_its_expected_time():
    # Every n the package derives on first use (6..MAX_BARS) has an expected time, shown before
    # the derivation starts and as a bar while it runs; above MAX_BARS nothing starts.
    import io

    from pendulum import generated

    assert set(generated.DERIVATION_SECONDS) == set(range(generated.SHIPPED_NS[-1] + 1, generated.MAX_BARS + 1))
    out = io.StringIO()
    with generated._Progress(7, generated.DERIVATION_SECONDS[7], out):
        pass
    text = out.getvalue()
    assert text.startswith("pendulum: the 7-bar model is derived with SymPy on first use, about 30 s")
    assert text.rstrip().endswith("0 s of about 30 s") and "[" in text
    with pytest.raises(ValueError, match="MAX_BARS = 10"):
        generated.load(generated.MAX_BARS + 1)
