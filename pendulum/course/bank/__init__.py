"""The exercises of the series, one module per notebook: ``nbNN.py`` holds notebook ``NN``'s.

Every module named ``nbNN`` here is imported (in the order of the names) when
:mod:`pendulum.course.exercises` is, and registers its exercises with
``pendulum.course.exercises.exercise``; a new notebook's exercises go in a new file,
without touching this one or the others.
"""
import importlib
import pkgutil
import re

#: The exercise modules, in order.
MODULES = sorted(m.name for m in pkgutil.iter_modules(__path__) if re.fullmatch(r"nb\d\d", m.name))

for _name in MODULES:
    importlib.import_module(f"{__name__}.{_name}")
