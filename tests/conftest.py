import numpy as np
import pytest
from hypothesis import settings

# Property tests run the generated model thousands of times; keep CI fast and
# free of flaky deadlines on a loaded 2-core machine.
settings.register_profile("ci", max_examples=60, deadline=None)
settings.load_profile("ci")


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)


def pytest_collection_modifyitems(config, items):
    # Each notebook under nbval takes 5-25 s: they belong to the full run, not to `pytest -m "not slow"`.
    slow = pytest.mark.slow
    for item in items:
        if item.path.suffix == ".ipynb":
            item.add_marker(slow)
