"""Regenerate the numerical code shipped in ``pendulum/_generated/chain1.py`` ... ``chain5.py``.

Run ``python -m pendulum.symbolic.regenerate`` after changing the derivation's code
(mechanism, method, gibbs_appell or codegen; comments and docstrings do not count);
``tests/test_generated.py`` fails while the shipped modules are stale.
"""
from pendulum.generated import write_shipped

if __name__ == "__main__":
    print(f"wrote {', '.join(p.name for p in write_shipped())}")
