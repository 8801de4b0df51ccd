"""Course tooling: the exercises, the student and instructor copies, the lint and the book.

Nothing else in the package imports this subpackage; the notebooks do
(``import pendulum.course.exercises``), and ``python -m pendulum.course``
runs its command line (:mod:`pendulum.course.cli`).
"""
