"""Regenerate the equations' generated source shipped in ``pendulum/_generated``.

Run ``python -m pendulum.symbolic.regenerate`` after changing the derivation
(mechanism, gibbs_appell, codegen or model); ``tests/test_model.py`` fails
while the shipped copy is stale.
"""
from pendulum.generated import SHIPPED, write_shipped_sources

if __name__ == "__main__":
    write_shipped_sources()
    print(f"wrote {sorted(p.name for p in SHIPPED.glob('chain*.json'))}")
