"""Course tooling: the exercises, the student and instructor copies, the lint and the book.

Nothing else in the package imports this subpackage; the notebooks do
(``import pendulum.course.exercises``), and ``python -m pendulum.course``
runs its command line (:mod:`pendulum.course.cli`). Its modules:

* :mod:`~pendulum.course.exercises`: the engine (``check``, ``solution``);
  the exercises themselves are in :mod:`pendulum.course.bank`, one file per notebook;
* :mod:`~pendulum.course.expressions`: how an expression answer is compared (kinematic
  equations, names, random points over every branch);
* :mod:`~pendulum.course.copies`: the student and instructor copies;
* :mod:`~pendulum.course.grading`: nbgrader's metadata of the exercise cells;
* :mod:`~pendulum.course.lint`: the exercise cells' convention;
* :mod:`~pendulum.course.book`: the book (the static site);
* :mod:`~pendulum.course.series`: reading and running the series;
* :mod:`~pendulum.course.cli`: the command line.
"""
