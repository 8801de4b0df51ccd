"""Time the triple cells in a fresh kernel, after notebook 08's import cell: python scratch/time_cells.py [--warm]

With --warm, a second setup cell first runs ``pd.lqr_gain`` (as notebook 08's section 1 does), so that
python-control and SciPy's modules are imported before the triple's cells, as they are in place."""
import sys
import time
from datetime import datetime
from pathlib import Path

import nbformat
from nbclient import NotebookClient

sys.path.insert(0, str(Path(__file__).parent))
from triple_cells import CELLS  # noqa: E402

root = Path(__file__).resolve().parents[1]
nb08 = nbformat.read(root / "notebooks/08-swing-up.ipynb", 4)
setup = next(c for c in nb08.cells if c.cell_type == "code")
warm = ["_ = pd.lqr_gain(pd.upright(), p)"] if "--warm" in sys.argv else []
nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(s) for s in [setup.source, *warm]] + [
    nbformat.v4.new_markdown_cell(s) if k == "markdown" else nbformat.v4.new_code_cell(s) for k, s in CELLS])
# The baseline of benchmarks/swing_up.py (one 20 s simulate of the paper's free motion), in the same kernel.
nb.cells.append(nbformat.v4.new_code_cell("_ = pd.simulate(np.array([0.0, 2.0, 1.0, 0, 0, 0]), (0, 20), p)"))
t0 = time.perf_counter()
NotebookClient(nb, timeout=120, kernel_name="python3", record_timing=True,
               resources={"metadata": {"path": str(root / "notebooks")}}).execute()
wall = time.perf_counter() - t0


def took(c):
    e = c.metadata["execution"]
    parse = lambda s: datetime.fromisoformat(s.replace("Z", "+00:00"))
    return (parse(e["shell.execute_reply"]) - parse(e["iopub.execute_input"])).total_seconds()


times = [took(c) for c in nb.cells if c.cell_type == "code"]
k = 1 + len(warm)
base = times.pop()
print(f"setup cells {sum(times[:k]):.2f} s; triple cells {sum(times[k:]):.2f} s ({', '.join(f'{t:.2f}' for t in times[k:])}) "
      f"= {sum(times[k:]) / base:.1f} baselines of {base:.2f} s; "
      f"whole run with kernel start {wall:.1f} s")
for c in nb.cells[k:-1]:
    if c.cell_type == "code":
        for o in c.outputs:
            if o.output_type == "stream":
                print(o.text, end="")
            elif o.output_type == "error":
                print("ERROR", o.ename, o.evalue)
            elif o.output_type in ("execute_result", "display_data"):
                print(f"[{o.output_type}: {len(str(o.data))} chars]")
nbformat.write(nb, "/tmp/triple/cells.ipynb")
