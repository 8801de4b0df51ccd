"""Cells for notebook 08's optional triple section: a list of (cell_type, source), for the notebook's owner
to insert (before ``## Summary``). Not part of the package. They use the notebook's first cell's imports
(``np``, ``pd``, ``HTML``, ``animate``, ``animation_html``)."""

CELLS = [
    ("markdown", """\
## The triple (optional)

Three of Table 1's bars (`pd.paper_bars(3)`) swing up by the same method: Glück, Eder and Kugi (2013) did it on
hardware with the same feed-forward plus time-varying LQR structure. The triple needs more than the default limits, a
2.5 m rail and 160 N. Its cold plan is too slow for this notebook (`benchmarks/swing_up.py --n3` times it), so the
package stores it: `stored_plans.stored_plan("triple")` rebuilds the plan and its gains from a file that
`python -m pendulum.analysis.stored_plans triple` writes from a cold `pd.swing_up`, and a test (`tests/analysis/test_swingup.py`)
plans it cold and checks that the two agree."""),
    ("code", """\
from pendulum.analysis.stored_plans import stored_plan

plan3 = stored_plan("triple")
bars3 = plan3.params
print(f"triple: duration {plan3.duration:.2f} s; largest |x| = {np.abs(plan3.y[0]).max():.2f} m of the "
      f"{plan3.rail:.1f} m rail; largest |Fk| = {np.abs(plan3.force).max():.1f} N of {plan3.force_limit:.0f} N")"""),
    ("markdown", """\
Its controller on a plant with every mass 5 % heavier, from hanging at rest, to $T + 6$ s:"""),
    ("code", """\
heavy3 = bars3.replace(ma=1.05 * bars3.ma, m=[1.05 * v for v in bars3.m])
ctl3, ctl3_free = plan3.controller(), plan3.controller(limit=False)
T3_END = plan3.duration + 6.0
swing3 = pd.simulate(np.zeros(8), (0, T3_END), heavy3, pd.Loads(Fk=ctl3), rtol=1e-7, atol=1e-7, dense_output=True)
late3 = np.linspace(plan3.duration + 5.0, T3_END, 101)
Y3 = swing3.sol(late3)
F3 = np.array([ctl3_free(t, y) for t, y in zip(swing3.t, swing3.y.T)])
print(f"from T + 5 s on: largest |gamma - pi| = {np.abs(Y3[1:4] - np.pi).max():.0e} rad, "
      f"largest speed = {np.abs(Y3[4:]).max():.0e}")
print(f"whole run: largest |x| = {np.abs(swing3.y[0]).max():.2f} m, largest |Fk| asked = {np.abs(F3).max():.1f} N")"""),
    ("code", """\
# Caught: upright within 1e-3 rad and at rest from T + 5 s on, within the rail, and the force asked at
# the solver's steps within the limit (the actuator did not saturate there).
assert np.abs(Y3[1:4] - np.pi).max() < 1e-3 and np.abs(Y3[4:]).max() < 1e-3
assert np.abs(swing3.y[0]).max() <= plan3.rail and np.abs(F3).max() <= plan3.force_limit"""),
    ("code", """\
# NBVAL_IGNORE_OUTPUT
anim3 = animate(swing3, heavy3, fps=5, dpi=45, duration=plan3.duration + 0.2, title="the triple, masses +5 %")
HTML(animation_html(anim3))"""),
]
