name: pendulum
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - numpy>=1.26
  - scipy>=1.11
  - sympy>=1.13
  - control>=0.10.1
  - matplotlib>=3.8
  - ipywidgets>=8
  - jupyter
  - jupyterlab
  - ipykernel
  - nbconvert>=7
  - nbclient
  - nbformat
  - jupyter-server-mathjax
  - pytest>=8
  - hypothesis>=6.100
  - nbval>=0.11
  - pip
