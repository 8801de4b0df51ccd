"""``python -m pendulum.course``: the course's command line (:mod:`pendulum.course.cli`)."""
import sys

from pendulum.course.cli import main

sys.exit(main())
