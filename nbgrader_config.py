"""nbgrader's configuration for grading the series (README, *Grading with nbgrader*).

nbgrader reads this file from the folder it runs in: run its commands in the repository's root. The course
directory is build/nbgrader (source/, release/, submitted/, autograded/, feedback/, gradebook.db); set
CourseDirectory.root to keep it elsewhere.
"""
import os

from pendulum.course.series import kernel_config

c = get_config()  # noqa: F821 (nbgrader's config loader defines it)

c.CourseDirectory.root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "build", "nbgrader")

# The instructor copy puts each solution after the student's `answer_NN_K = None` line, between
# ### BEGIN SOLUTION and ### END SOLUTION; with an empty stub, removing it leaves the student copy's
# answer cell (nbgrader's default stub, `raise NotImplementedError()`, would stop Run All at the first
# exercise).
c.ClearSolutions.code_stub = {"python": ""}

# A cell may take as long as in `python -m pendulum.course student --execute` (nbgrader's default: 30 s).
c.Execute.timeout = 600

# The kernels nbgrader starts get CurveZMQ keys, as the course's own do: ipykernel 7 then does not warn that it
# runs over TCP without encryption.
c.merge(kernel_config())
