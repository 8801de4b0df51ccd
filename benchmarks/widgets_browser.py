"""Slider move to new image, in a real browser: the explorers of notebooks 03, 05 and 06 in
JupyterLab 4 and headless Chromium, beside a baseline slider timed in the same run.

A move is one key press on a slider's handle (an arrow key: one step; Home/End/PageUp/PageDown:
a large move). Its time is measured by the page's own clock (``performance.now()``): from the
keydown to the explorer's ``<img>`` getting its new ``src`` (a MutationObserver set up before
the press), and further to the new image decoded (``img.decode()``) and the next frame painted
(``requestAnimationFrame``). The baseline is a trivial ``ipywidgets.IntSlider`` whose callback
only sets a ``Label``: the kernel and websocket round trip without any drawing. Then, in the
kernel, the same moves are made by setting the slider's value, timing the explorer's redraw
(simulation, Agg draw, PNG encode) and the PNG's size, to split the round trip into kernel
time and the rest (message, transfer, browser). The kernel also stamps (wall clock) when each press's new
value arrives and when its handling, the new image sent, is over, with the kernel's CPU time: with the
page's clock this splits every press into to the kernel, in it, and back (and an "in kernel" well above
its CPU time says the kernel waited for a core: a loaded machine).

    python benchmarks/widgets_browser.py                 # screenshots to /tmp/browser-shots/
    python benchmarks/widgets_browser.py --steps 20 --shots DIR
    python benchmarks/widgets_browser.py --width 1366 --height 768   # a laptop screen: do the cells fit?
    python benchmarks/widgets_browser.py --old path/to/old_widgets.py
        # also 06's explorer from an older widgets module, in the same notebook: before/after in one run

Needs JupyterLab, selenium, Debian's chromium and chromium-driver (see tests/lab_browser.py).
"""
import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import lab_browser as _lab  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = "widgets_browser.ipynb"

# name: (the notebook cell's expression, the slider moved (index among the explorer's sliders))
EXPLORERS = {
    "baseline (Label)": (None, 0),
    "free_motion (03), b1": ("pendulum.viz.widgets.free_motion_explorer()", 0),
    "circle_speed (05), omega": ("pendulum.viz.widgets.circle_speed_explorer()", 0),
    "lqr (06), tilt": ("pendulum.viz.widgets.lqr_explorer()", 4),
}
BASELINE_CELL = """\
import ipywidgets
_base_slider = ipywidgets.IntSlider(value=50, min=0, max=100, description="baseline", continuous_update=False)
_base_label = ipywidgets.Label("50")
def _base_update(change):
    _base_label.value = str(change["new"])
_base_slider.observe(_base_update, names="value")
ipywidgets.VBox([_base_slider, _base_label])"""
LARGE = ["END", "HOME", "PAGE_UP", "PAGE_UP"]

_PANEL = "const panel = window.jupyterapp.shell.currentWidget;"
_IDLE = _PANEL + """
if (!panel || !panel.sessionContext || !panel.sessionContext.session) { return false; }
const kernel = panel.sessionContext.session.kernel;
const running = panel.content.widgets.some(c => c.promptNode && c.promptNode.innerText.includes('*'));
return kernel !== null && kernel.status === 'idle' && !running;"""
_OUTPUT_NODE = _PANEL + "return panel.content.widgets[arguments[0]].outputArea.node;"
_SCROLL = _PANEL + """
panel.content.activeCellIndex = arguments[0];
panel.content.scrollToItem(arguments[0], 'start');
panel.content.widgets[arguments[0]].node.scrollIntoView({block: 'start'});"""
# Arm the watchers on a cell's output: the keydown on its n-th slider handle, the change of its
# <img> src (or, for the baseline, of its Label's text), then decode and paint.
_ARM = _PANEL + """
const out = panel.content.widgets[arguments[0]].outputArea.node;
const handle = out.querySelectorAll('.noUi-handle')[arguments[1]];
const target = out.querySelector('img.widget-image') || out.querySelector('.widget-vbox > .widget-label');
const rec = window._rec = {t0: null, src: null, decoded: null, painted: null, origin: performance.timeOrigin};
if (window._obs) { window._obs.disconnect(); }
if (!handle._timed) {
  handle.addEventListener('keydown', () => { if (window._rec.t0 === null) { window._rec.t0 = performance.now(); } },
                          {capture: true});
  handle._timed = true;
}
window._obs = new MutationObserver(() => {
  if (rec.src !== null || rec.t0 === null) { return; }
  rec.src = performance.now();
  window._obs.disconnect();
  const done = () => { rec.decoded = performance.now();
                       requestAnimationFrame(() => { rec.painted = performance.now(); }); };
  if (target.tagName === 'IMG') { target.decode().then(done, done); } else { done(); }
});
if (target.tagName === 'IMG') {
  window._obs.observe(target, {attributes: true, attributeFilter: ['src']});
} else {
  window._obs.observe(target, {childList: true, subtree: true, characterData: true});
}
handle.focus();
return true;"""
_RESULT = "return window._rec;"


OLD = "lqr (06) before, tilt"
OLD_CELL = """\
import importlib.util
_spec = importlib.util.spec_from_file_location("pendulum._old_widgets", {path!r})
_old_widgets = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_old_widgets)"""


def _var(k):
    return f"_box_{k}"


# In the kernel: when each moved slider's new value arrives from the browser (``set_state``) and when its
# handling, the new image sent included, is over [s, epoch]: with the page's clock (performance.timeOrigin
# + now, the same wall clock on one machine) this splits a press into to the kernel, in it, and back.
STAMP_CELL = """\
import time as _time
_stamps = {}
def _stamp(name, slider):
    log = _stamps.setdefault(name, [])
    set_state = slider.set_state
    def stamped(state):
        start, cpu = _time.time(), _time.process_time()
        set_state(state)
        log.append((start, _time.time(), _time.process_time() - cpu))
    slider.set_state = stamped"""


def _notebook(path, old=None):
    cells = [nbformat.v4.new_code_cell("import pendulum.viz.widgets"), nbformat.v4.new_code_cell(BASELINE_CELL)]
    cells[0].source += "\n" + STAMP_CELL
    cells[1].source = cells[1].source.replace("\nipywidgets.VBox", f"\n_stamp({next(iter(EXPLORERS))!r}, _base_slider)"
                                                                  "\nipywidgets.VBox")
    for k, (name, (expr, i)) in enumerate(EXPLORERS.items()):
        if expr:
            if name == OLD:
                cells[0].source += "\n" + OLD_CELL.format(path=str(old))
            cells.append(nbformat.v4.new_code_cell(
                # Two lines, as in the notebooks (the fit below counts the code's height).
                f"{_var(k)} = {expr}; _stamp({name!r}, {_var(k)}.children[0].children[{i}])\n{_var(k)}"))
    nb = nbformat.v4.new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)


def _wait(driver, cond, timeout, poll=0.05):
    from selenium.webdriver.support.ui import WebDriverWait

    return WebDriverWait(driver, timeout, poll_frequency=poll).until(cond)


def _press(driver, cell, slider, key):
    """One key press on the slider; returns (to src, to decoded, to painted) [ms] and the keydown's and
    the new src's wall-clock times [ms, epoch], or None if nothing changed."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    driver.execute_script(_ARM, cell, slider)
    ActionChains(driver).send_keys(getattr(Keys, key)).perform()
    try:
        rec = _wait(driver, lambda d: (r := d.execute_script(_RESULT)) and r["painted"] is not None and r, 10)
    except Exception:
        return None
    return (rec["src"] - rec["t0"], rec["decoded"] - rec["t0"], rec["painted"] - rec["t0"],
            rec["origin"] + rec["t0"], rec["origin"] + rec["src"])


def _kernel_cell(steps):
    """Code that times, in the kernel, the explorers' redraws for the same moves (value set by the kernel)."""
    boxes = ", ".join(f"({name!r}, {_var(k)}, {i})" for k, (name, (expr, i)) in enumerate(EXPLORERS.items()) if expr)
    return f"""\
import json, time
_kt = {{}}
for _name, _box, _i in [{boxes}]:
    _s = _box.children[0].children[_i]
    _start = _s.value
    _vals = [_start + k * _s.step for k in range(1, {steps // 2} + 1)]
    _vals += _vals[-2::-1] + [_start]
    _vals += [_s.max, _s.min, _start]
    _t = []
    for _v in _vals:
        _c = time.perf_counter()
        _s.value = _v
        _t.append((1e3 * (time.perf_counter() - _c), len(_box.image.value)))
    _kt[_name] = _t
print(json.dumps({{"redraw": _kt, "stamps": _stamps}}))"""


def _stats(ms):
    ms = [m for m in ms if m is not None]
    return (statistics.median(ms), max(ms), len(ms)) if ms else (float("nan"), float("nan"), 0)


def _split(presses, stamps):
    """Each press's (to kernel, in kernel, back, the kernel's CPU time) [ms]: from the kernel's stamp that falls
    between its keydown and src. In kernel much longer than its CPU time: the kernel waited for a core."""
    out = []
    for r in presses:
        if r is None:
            continue
        down, src = r[3], r[4]
        inside = [(a * 1e3, b * 1e3, c * 1e3) for a, b, c in stamps if down <= a * 1e3 <= src]
        if inside:
            a, b, c = inside[-1]
            out.append((a - down, b - a, src - b, c))
    return out


def _median4(rows):
    return tuple(statistics.median(r[k] for r in rows) for k in range(4))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20, help="arrow-key steps per explorer (half up, half down)")
    ap.add_argument("--shots", default="/tmp/browser-shots", help="folder for the screenshots")
    ap.add_argument("--width", type=int, default=1400)
    ap.add_argument("--height", type=int, default=1000)
    ap.add_argument("--old", help="path of an older pendulum/viz/widgets.py: its LQR explorer is timed too")
    args = ap.parse_args(argv)
    if args.old:
        EXPLORERS[OLD] = ("_old_widgets.lqr_explorer()", 4)
    shots = Path(args.shots)
    shots.mkdir(parents=True, exist_ok=True)

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        root = tmp / "root"
        root.mkdir()
        _notebook(root / NOTEBOOK, args.old)
        with _lab.lab(root, tmp) as (base, token), _lab.chromium(tmp / "chromium", args.width, args.height) as driver:
            driver.get(f"{base}/lab/tree/{NOTEBOOK}?token={token}")
            _wait(driver, lambda d: d.execute_script(
                "return !!(window.jupyterapp && window.jupyterapp.shell.currentWidget &&"
                " window.jupyterapp.shell.currentWidget.sessionContext);"), 120, 0.5)
            _wait(driver, lambda d: d.execute_script(_IDLE), 120, 0.5)
            driver.execute_script("window.jupyterapp.commands.execute('notebook:run-all-cells');")
            time.sleep(2)
            _wait(driver, lambda d: d.execute_script(_IDLE), 240, 0.5)
            print("notebook ran", file=sys.stderr, flush=True)
            results = {}
            for cell, (name, (_, slider)) in enumerate(EXPLORERS.items(), start=1):
                driver.execute_script(_SCROLL, cell)
                _wait(driver, lambda d: d.execute_script(
                    _PANEL + "return panel.content.widgets[arguments[0]].outputArea.node"
                             ".querySelectorAll('.noUi-handle').length;", cell), 60, 0.3)
                time.sleep(1.0)
                keys = ["ARROW_RIGHT"] * (args.steps // 2) + ["ARROW_LEFT"] * (args.steps - args.steps // 2)
                rows = {"steps": [], "large": []}
                for kind, seq in (("steps", keys), ("large", LARGE)):
                    for key in seq:
                        rows[kind].append(_press(driver, cell, slider, key))
                        print(name, key, rows[kind][-1], file=sys.stderr, flush=True)
                        time.sleep(0.3)  # the kernel idle again before the next press
                results[name] = rows
                driver.execute_script(_SCROLL, cell)
                time.sleep(0.5)
                driver.save_screenshot(str(shots / f"{cell}-{name.split()[0]}.png"))
                size = driver.execute_script(
                    _PANEL + """const img = panel.content.widgets[arguments[0]].outputArea.node.querySelector('img.widget-image');
                    const s = panel.content.widgets[arguments[0]].outputArea.node.querySelector('.widget-slider');
                    const cellTop = panel.content.widgets[arguments[0]].node.getBoundingClientRect().top;
                    const view = panel.content.node.getBoundingClientRect();
                    return img ? [img.naturalWidth, img.naturalHeight, img.clientWidth, img.clientHeight,
                                  s ? s.clientWidth : null, img.getBoundingClientRect().bottom, window.innerHeight,
                                  window.devicePixelRatio, img.getBoundingClientRect().bottom - cellTop,
                                  view.bottom - view.top] : null;""", cell)
                rows["image"] = size
            # the kernel's share, for the same moves, in the same kernel
            driver.execute_script(
                _PANEL + "panel.content.model.sharedModel.insertCell(panel.content.widgets.length, "
                         "{cell_type: 'code', source: arguments[0]});", _kernel_cell(args.steps))
            last = len(EXPLORERS) + 1
            driver.execute_script(_PANEL + "panel.content.activeCellIndex = arguments[0];", last)
            driver.execute_script("window.jupyterapp.commands.execute('notebook:run-cell');")
            out = _wait(driver, lambda d: d.execute_script(
                _PANEL + "const c = panel.content.widgets[arguments[0]]; return c.outputArea && "
                         "c.outputArea.node.innerText.trim().startsWith('{') ? c.outputArea.node.innerText : null;",
                last), 240, 0.5)
            kernel = json.loads(out)
            stamps, kernel = kernel["stamps"], kernel["redraw"]

    print(f"Key press to new image, headless Chromium {args.width}x{args.height}, JupyterLab 4 [ms, page clock]")
    print(f"{'':26s} {'steps: median':>13s} {'worst':>6s} {'n':>3s} | {'large: median':>13s} {'worst':>6s} | "
          f"{'decoded+painted worst':>21s} | {'kernel redraw median/worst':>26s} {'PNG kB':>7s}")
    for name, rows in results.items():
        s_med, s_max, n = _stats([r and r[0] for r in rows["steps"]])
        l_med, l_max, _ = _stats([r and r[0] for r in rows["large"]])
        p_max = _stats([r and r[2] for r in rows["steps"] + rows["large"]])[1]
        k = kernel.get(name)
        ktxt = (f"{statistics.median(t for t, _ in k):8.0f} / {max(t for t, _ in k):5.0f} "
                f"{statistics.median(b for _, b in k) / 1e3:7.0f}") if k else ""
        print(f"{name:26s} {s_med:13.0f} {s_max:6.0f} {n:3d} | {l_med:13.0f} {l_max:6.0f} | {p_max:21.0f} | {ktxt:>26s}")
    print("Where a press's time goes [ms, median / worst press]: keydown to the kernel's set_state, "
          "in the kernel (redraw, image sent; its CPU time), kernel to the new src")
    for name, rows in results.items():
        split = _split(rows["steps"] + rows["large"], stamps.get(name, []))
        if split:
            (a, b, c, cpu), worst = _median4(split), max(split, key=lambda r: sum(r[:3]))
            print(f"{name:26s} to kernel {a:4.0f}, in kernel {b:4.0f} (CPU {cpu:4.0f}), back {c:4.0f} | worst press "
                  f"{sum(worst[:3]):4.0f} = {worst[0]:.0f} + {worst[1]:.0f} (CPU {worst[3]:.0f}) + {worst[2]:.0f}")
    for name, rows in results.items():
        if rows.get("image"):
            nw, nh, cw, ch, sw, bottom, wh, dpr, cell_h, view_h = rows["image"]
            # "Fits": the cell, code to the image's bottom, within the notebook's visible area.
            print(f"{name}: image {nw}x{nh} shown {cw}x{ch} (dpr {dpr}), slider {sw} px, image bottom {bottom:.0f} "
                  f"of window {wh}; cell from its code to the image's bottom {cell_h:.0f} px in a notebook view "
                  f"{view_h:.0f} px high: {'fits' if cell_h <= view_h else 'does NOT fit'}")
    print("raw:", json.dumps({"presses": results, "stamps": stamps}))


if __name__ == "__main__":
    main()
