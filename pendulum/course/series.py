"""The notebooks of the series: finding, reading and executing them (shared by the course builds)."""
from __future__ import annotations

from pathlib import Path

__all__ = ["SERIES_GLOB", "DEFAULT_SOURCE", "CourseError", "series", "cell_tags", "read_notebook",
           "kernel_config", "execute_notebook"]

#: The notebooks of the series, in a source folder.
SERIES_GLOB = "[0-9][0-9]-*.ipynb"

#: Where the commands read by default (relative to the working directory).
DEFAULT_SOURCE = Path("notebooks")


class CourseError(RuntimeError):
    """A notebook of the series could not be read, executed or rendered."""


def series(source=DEFAULT_SOURCE):
    """The notebooks of the series in ``source``, sorted by name.

    Parameters
    ----------
    source : path-like
        A folder holding ``NN-name.ipynb`` files.

    Returns
    -------
    list of Path

    Raises
    ------
    ValueError
        If ``source`` is not a folder.
    """
    source = Path(source)
    if not source.is_dir():
        raise ValueError(f"source must be a folder holding {SERIES_GLOB} notebooks, got {str(source)!r}")
    return sorted(source.glob(SERIES_GLOB))


def cell_tags(cell):
    return cell.get("metadata", {}).get("tags", []) or []


def read_notebook(path):
    import nbformat

    try:
        return nbformat.read(str(path), as_version=4)
    except Exception as exc:
        raise CourseError(f"{path}: not a readable notebook ({exc})") from None


def kernel_config():
    """The kernel manager's configuration for the kernels the course starts (a traitlets ``Config``).

    jupyter_client provisions CurveZMQ keys for a kernel whose kernelspec declares
    support (ipykernel 7's does) when ``transport_encryption`` is ``"auto"``: the
    kernel's messages are encrypted, and ipykernel 7 does not warn that it runs
    over TCP without encryption. Empty where jupyter_client has no such option or
    pyzmq no CurveZMQ (the kernel then runs as before).
    """
    import zmq
    from jupyter_client.manager import KernelManager
    from traitlets.config import Config

    if zmq.has("curve") and "transport_encryption" in KernelManager.class_trait_names():
        return Config({"KernelManager": {"transport_encryption": "auto"}})
    return Config()


def execute_notebook(nb, cwd, *, timeout=600, kernel_name=None):
    """Execute ``nb`` in place in a fresh kernel started in folder ``cwd``.

    Parameters
    ----------
    nb : NotebookNode
    cwd : path-like
        The kernel's working directory (the notebook's own folder, so that
        relative paths mean what they mean when the notebook is opened).
    timeout : float
        Seconds one cell may take.
    kernel_name : str, optional
        Default: the notebook's kernelspec, else ``python3``.

    Returns
    -------
    NotebookNode
        ``nb``, executed.

    Raises
    ------
    CourseError
        If a cell raises or times out (the message names the cell).
    """
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError

    name = kernel_name or nb.metadata.get("kernelspec", {}).get("name") or "python3"
    client = NotebookClient(nb, timeout=timeout, kernel_name=name, config=kernel_config(),
                            resources={"metadata": {"path": str(cwd)}})
    try:
        client.execute()
    except (CellExecutionError, CellTimeoutError) as exc:
        raise CourseError(str(exc)) from None
    except Exception as exc:  # no such kernel, the kernel died, ...: say which, no traceback
        raise CourseError(f"the kernel {name!r} failed: {type(exc).__name__}: {exc}") from None
    return nb


