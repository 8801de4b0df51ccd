# conda (classrooms) and Binder: Python from conda-forge, every package at the version of
# requirements/lock.txt, the set the stored notebook outputs were made and tested with (README,
# "Tested versions"). The package itself: `pip install --no-deps -e .` (postBuild does it on Binder).
name: pendulum
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r requirements/lock.txt
