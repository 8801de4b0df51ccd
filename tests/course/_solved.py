"""The answer a registered exercise's solution code produces, run outside its notebook (the tests' one way)."""
import numpy as np

import pendulum as pd
from pendulum.course import exercises


def answer(id_, **namespace):
    """Run exercise ``id_``'s solution with ``np``, ``pd`` and ``namespace`` defined; return its ``answer_NN_K``."""
    namespace = {"np": np, "pd": pd, **namespace}
    exec(exercises.REGISTRY[id_].solution, namespace)
    return namespace[exercises.answer_variable(id_)]
