"""The generated numerical code of the ``n``-bar model: shipped, cached on disk, or generated now.

:func:`pendulum.symbolic.codegen.model_sources` writes the source (SymPy); this
module finds it without SymPy when it can, and compiles it.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np

_DERIVATION_FILES = ("symbolic/mechanism.py", "symbolic/gibbs_appell.py", "symbolic/codegen.py", "generated.py")


def _cache_key(n):
    """Hash of everything the generated code depends on: the derivation's own
    source files and ``n``. A change to any of them makes a new key, so a stale
    entry is never used. (The SymPy version is left out on purpose: code that
    one version generated is correct whichever version runs it.)"""
    h = hashlib.sha256(f"n={n}".encode())
    here = Path(__file__).parent
    for name in _DERIVATION_FILES:
        h.update((here / name).read_bytes())
    return h.hexdigest()[:20]


def cache_dir():
    """Where generated sources are kept: ``$PENDULUM_CACHE`` or ``~/.cache/pendulum``."""
    return Path(os.environ.get("PENDULUM_CACHE", Path.home() / ".cache" / "pendulum"))


#: Generated sources shipped with the package (``python -m pendulum.symbolic.regenerate``
#: rewrites them), so that a fresh install does not need SymPy to start.
SHIPPED = Path(__file__).parent / "_generated"


def _cache_file(n):
    return f"chain{n}-{_cache_key(n)}.json"


def _cached_sources(n, use_cache=True):
    """Generated sources for ``n`` bars: shipped, else from the disk cache, else derived.

    Deriving and generating takes about a second for ``n = 2`` (SymPy); reading
    a cached copy a millisecond. An unwritable cache directory only costs speed.
    """
    path = cache_dir() / _cache_file(n)
    if use_cache:
        for candidate in (SHIPPED / _cache_file(n), path):
            try:
                data = json.loads(candidate.read_text())
                return data["sources"], data["points"]
            except (OSError, ValueError, KeyError):
                pass
    sources, points = _model_sources(n)
    if use_cache:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(json.dumps({"sources": sources, "points": points}))
            os.replace(tmp, path)
        except OSError:
            pass
    return sources, points


_NAMESPACES = {
    "math": {"sin": math.sin, "cos": math.cos, "tan": math.tan, "pi": math.pi},
    "numpy": {"sin": np.sin, "cos": np.cos, "tan": np.tan, "pi": np.pi},
}


def compile_source(source, name, backend="math"):
    """Compile generated ``source`` and return the function ``name``.

    ``backend="math"``: Python floats (fastest for one state); ``"numpy"``:
    arrays (a batch of states).
    """
    namespace = dict(_NAMESPACES[backend])
    exec(compile(source, f"<pendulum generated {name}>", "exec"), namespace)
    return namespace[name]


class _Compiled(dict):
    """Generated functions, each compiled on first use (most sessions need few)."""

    def __init__(self, sources, backend):
        super().__init__()
        self.sources, self.backend = sources, backend

    def __missing__(self, name):
        fn = self[name] = compile_source(self.sources[name], name, self.backend)
        return fn




def _model_sources(n):
    from pendulum.symbolic.codegen import model_sources

    return model_sources(n)


def write_shipped_sources(ns=(1, 2, 3, 4, 5)):
    """Regenerate the sources shipped in ``pendulum/_generated`` (run
    ``python -m pendulum.symbolic.regenerate`` after changing the derivation; a test
    fails while they are stale)."""
    SHIPPED.mkdir(exist_ok=True)
    for old in SHIPPED.glob("chain*.json"):
        old.unlink()
    for n in ns:
        sources, points = _model_sources(n)
        (SHIPPED / _cache_file(n)).write_text(json.dumps({"sources": sources, "points": points}, indent=1) + "\n")



class GeneratedCode:
    """The generated functions of the ``n``-bar model.

    Attributes
    ----------
    n : int
    math : mapping
        Function name -> function on Python floats (fastest for one state).
    numpy : mapping
        Function name -> the same function on NumPy arrays (a batch of states).
    names : tuple of str
        The function names (``accelerations``, ``mass_matrix``, ``forcing``,
        ``energy``, ``power``, ``positions``, ``jacobians``).
    point_names : tuple of str
        The points ``positions`` returns, in order.
    """

    def __init__(self, n, sources, point_names):
        self.n = n
        self.sources = sources
        self.names = tuple(sources)
        self.point_names = tuple(point_names)
        self.math = _Compiled(sources, "math")
        self.numpy = _Compiled(sources, "numpy")


def load(n, use_cache=True):
    """The generated code of the ``n``-bar model: shipped, else cached on disk, else generated (SymPy).

    Returns
    -------
    GeneratedCode
    """
    sources, points = _cached_sources(n, use_cache)
    return GeneratedCode(n, sources, points)
