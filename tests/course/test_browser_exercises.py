"""A student in JupyterLab, in a real (headless Chromium) browser (issue 16).

Opens a copy of notebook 03 in JupyterLab 4 served on localhost, types a wrong
answer into exercise 03.1's answer cell, runs all cells from the Run menu, and
reads the check's output: "not yet" (the student's own answer reached the check).
Then sets the answer back to None and runs all again: "no answer yet". Finally
Shift+Enter from the answer cell runs the answer and then the check. Screenshots
of each step go to ``$PENDULUM_SCREENSHOTS`` (default: the test's tmp folder).

Needs JupyterLab and selenium (not dependencies of the package: ``pip install
jupyterlab selenium``) and Debian's ``chromium`` and ``chromium-driver``; skipped
without them. No network is used: the server listens on 127.0.0.1 only.
"""
import os
import shutil
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOK = "03-free-and-damped-motion.ipynb"

pytest.importorskip("jupyterlab")
pytest.importorskip("selenium.webdriver")
import lab_browser  # noqa: E402

if not (Path(lab_browser.CHROMIUM).exists() and Path(lab_browser.CHROMEDRIVER).exists()):
    pytest.skip("needs Debian's chromium and chromium-driver", allow_module_level=True)

from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

pytestmark = pytest.mark.slow  # a JupyterLab server and Chromium: about 30 s


@pytest.fixture
def lab(tmp_path):
    """JupyterLab on a copy of the notebook (autosave must not touch notebooks/), stopped afterwards."""
    root = tmp_path / "root"
    root.mkdir()
    shutil.copy2(ROOT / "notebooks" / NOTEBOOK, root / NOTEBOOK)
    try:
        with lab_browser.lab(root, tmp_path) as (base, token):
            yield f"{base}/lab/tree/{NOTEBOOK}?token={token}", root
    except RuntimeError as exc:  # the server did not start: say why, as a failure
        pytest.fail(str(exc))


@pytest.fixture
def browser(tmp_path):
    with lab_browser.chromium(tmp_path / "chromium") as driver:
        yield driver


# JavaScript on the page, through the app JupyterLab exposes (expose_app_in_browser): the open
# notebook, its cells' sources, outputs and the kernel's status. Typing and running are done
# as a student does them: keys into the cell's editor, the Run menu, Shift+Enter.
_PANEL = "const panel = window.jupyterapp.shell.currentWidget;"
_CELL_INDEX = _PANEL + """
const cells = panel.content.widgets;
for (let i = 0; i < cells.length; i++) {
  if (cells[i].model.sharedModel.getSource().startsWith(arguments[0])) { return i; }
}
return -1;"""
# A cell's outputs and execution count read from its model, not from the page: JupyterLab 4 renders only
# the cells near the view, so a cell's node can be empty for a while after it has run (issue 27: on a slow
# machine the verdict was read back empty).
_OUTPUT = _PANEL + """
const outputs = panel.content.widgets[arguments[0]].model.outputs.toJSON();
const text = o => o.text !== undefined ? [].concat(o.text).join('')
                : (o.data && o.data['text/plain'] !== undefined ? [].concat(o.data['text/plain']).join('') : '');
return outputs.map(text).join('');"""
_OUTPUT_TYPES = _PANEL + """
return panel.content.widgets[arguments[0]].model.outputs.toJSON().map(o => o.output_type);"""
_COUNT = _PANEL + "return panel.content.widgets[arguments[0]].model.executionCount;"
# Before a run the test clears the check cell's outputs (the run clears them too): the verdict that then
# appears can only be the new one. (Its execution count cannot tell: Run All in a fresh kernel gives the
# cell the same count as the stored one.)
_CLEAR = _PANEL + "panel.content.widgets[arguments[0]].model.outputs.clear(); return true;"
_IDLE = _PANEL + """
if (!panel || !panel.sessionContext || !panel.sessionContext.session) { return false; }
const kernel = panel.sessionContext.session.kernel;
const running = panel.content.widgets.some(c => c.model.executionState === 'running' ||
                                                (c.promptNode && c.promptNode.innerText.includes('*')));
return kernel !== null && kernel.status === 'idle' && !running;"""
_SCROLL = _PANEL + """
panel.content.activeCellIndex = arguments[0];
panel.content.scrollToItem(arguments[0], 'center');
panel.content.widgets[arguments[0]].node.scrollIntoView({block: 'center'});"""


def _wait_idle(driver, timeout=240):
    time.sleep(1.0)
    WebDriverWait(driver, timeout, poll_frequency=0.5).until(lambda d: d.execute_script(_IDLE))


def _editor(driver, index):
    """The cell's CodeMirror editor, once JupyterLab has rendered it (cells off screen are not)."""
    driver.execute_script(_SCROLL, index)
    return WebDriverWait(driver, 30, poll_frequency=0.3).until(lambda d: d.execute_script(
        _PANEL + "return panel.content.widgets[arguments[0]].node.querySelector('.cm-content');", index))


def _type_answer(driver, index, text):
    editor = _editor(driver, index)
    editor.click()
    editor.send_keys(Keys.CONTROL, "a")
    editor.send_keys(Keys.DELETE)
    editor.send_keys(text)
    WebDriverWait(driver, 10).until(lambda d: d.execute_script(
        _PANEL + "return panel.content.widgets[arguments[0]].model.sharedModel.getSource();", index) == text)


def _run_all_from_the_menu(driver):
    menu = [e for e in driver.find_elements(By.CSS_SELECTOR, ".lm-MenuBar-itemLabel") if e.text == "Run"]
    menu[0].click()
    item = WebDriverWait(driver, 10).until(lambda d: [
        e for e in d.find_elements(By.CSS_SELECTOR, ".lm-Menu-itemLabel") if e.text == "Run All Cells"])
    item[0].click()


def _check_output(driver, index, screenshot, timeout=240):
    """The check cell's verdict, once the cell has run again and printed it, and the kernel is idle.

    The outputs were cleared before the run (``_CLEAR``): the wait ends only when the cell has an
    execution count and an output again, so a slow kernel or a late render cannot make the test read
    the cell before its new verdict.
    """
    WebDriverWait(driver, timeout, poll_frequency=0.5).until(
        lambda d: d.execute_script(_COUNT, index) is not None and d.execute_script(_OUTPUT, index))
    _wait_idle(driver, timeout)
    driver.execute_script(_SCROLL, index)
    time.sleep(0.5)
    driver.save_screenshot(str(screenshot))
    return driver.execute_script(_OUTPUT, index)


def test_a_student_in_jupyterlab(lab, browser, tmp_path):
    url, root = lab
    committed = (ROOT / "notebooks" / NOTEBOOK).read_bytes()
    shots = Path(os.environ.get("PENDULUM_SCREENSHOTS", tmp_path / "screenshots"))
    shots.mkdir(parents=True, exist_ok=True)
    browser.get(url)
    WebDriverWait(browser, 120).until(lambda d: d.execute_script(
        "return !!(window.jupyterapp && window.jupyterapp.shell.currentWidget"
        " && window.jupyterapp.shell.currentWidget.content);"))
    _wait_idle(browser, 120)
    answer = browser.execute_script(_CELL_INDEX, "answer_03_1 = ")
    check = browser.execute_script(_CELL_INDEX, "import pendulum.course.exercises\n\npendulum.course.exercises.check(\"03.1\"")
    assert answer > 0 and check == answer + 1, (answer, check)
    later = browser.execute_script(_CELL_INDEX, "import pendulum.course.exercises\n\npendulum.course.exercises.check(\"03.3\"")

    # 1. A wrong answer, then Run All: the check sees the student's value.
    _type_answer(browser, answer, "answer_03_1 = 5  # a wrong answer [J]")
    browser.execute_script(_CLEAR, check)
    _run_all_from_the_menu(browser)
    text = _check_output(browser, check, shots / "1-wrong-answer-run-all.png")
    assert text.startswith("[03.1] not yet"), text
    # The verdict once, printed (a stream), with no Out[...] value after it.
    assert text.count("[03.1]") == 1 and browser.execute_script(_OUTPUT_TYPES, check) == ["stream"], text
    assert browser.execute_script(_OUTPUT, later).startswith("[03.3] no answer yet")

    # 2. No answer, then Run All: "no answer yet".
    _type_answer(browser, answer, "answer_03_1 = None  # your answer [J]")
    browser.execute_script(_CLEAR, check)
    _run_all_from_the_menu(browser)
    text = _check_output(browser, check, shots / "2-no-answer-run-all.png")
    assert text.startswith("[03.1] no answer yet"), text

    # 3. Shift+Enter from the answer cell runs the answer, then the check right below it.
    _type_answer(browser, answer, "answer_03_1 = -9.0  # another wrong answer [J]")
    browser.execute_script(_CLEAR, check)
    _editor(browser, answer).send_keys(Keys.SHIFT, Keys.ENTER)
    _wait_idle(browser, 60)
    browser.switch_to.active_element.send_keys(Keys.SHIFT, Keys.ENTER)
    text = _check_output(browser, check, shots / "3-shift-enter.png", timeout=60)
    assert text.startswith("[03.1] not yet") and "-9 J" in text, text
    # The committed notebook was not touched (the server worked on a copy).
    assert (ROOT / "notebooks" / NOTEBOOK).read_bytes() == committed
