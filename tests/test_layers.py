"""The package's layers import only downward (CONTRIBUTING): read from the sources' import statements.

checks, parameters, symbolic (a leaf), generated, model, simulation, analysis (no matplotlib, viz or
course), viz, course (which nothing imports). Every ``import`` is found by the syntax tree, so one
inside a function counts as much as one at the top.
"""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "pendulum"
# The rank of each layer; a module may import only layers of lower or equal rank.
RANKS = {"checks": 0, "parameters": 1, "symbolic": 2, "generated": 3, "regenerate": 3, "_generated": 3, "iosystem": 5, "multibody": 5,
         "model": 4, "simulation": 5, "analysis": 6, "lab": 6, "viz": 7, "course": 8}


def _layer(dotted):
    parts = dotted.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "pendulum" else ("pendulum" if dotted == "pendulum" else None)


def _imports(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module


MODULES = sorted(p for p in ROOT.rglob("*.py") if "_generated" not in p.parts and p.name != "__init__.py"
                 or p.parent != ROOT and p.name == "__init__.py")


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_imports_run_downward(path):
    own = path.relative_to(ROOT).parts[0].removesuffix(".py")
    rank = RANKS[own]
    for name in _imports(path):
        layer = _layer(name)
        if layer == "pendulum":  # the package itself: its __init__ imports model and simulation
            assert rank >= RANKS["simulation"], f"{path.name} imports pendulum (above it)"
        elif layer is not None:
            assert RANKS[layer] <= rank, f"{path.relative_to(ROOT)} imports {name}, a layer above it"
            assert layer != "course" or own == "course", f"{path.relative_to(ROOT)} imports the course tooling"
        if own == "symbolic":  # a leaf: nothing of the package outside it, not even checks
            assert layer in (None, "symbolic"), f"{path.relative_to(ROOT)} imports {name}"
        if own == "analysis":
            assert not name.startswith("matplotlib"), f"{path.name} imports {name}"
