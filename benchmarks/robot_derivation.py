"""Cost of deriving the two-wheeled robot (notebook 09): GibbsAppellMethod by both routes against KanesMethod.

Run: ``python benchmarks/robot_derivation.py``. The robot's bodies, loads and kinematic equations
(``pendulum.symbolic.robot.two_wheeled_robot``) are built once and not timed; before each derivation
SymPy's cache is cleared, so each starts cold. Only constructing the method and forming the equations
is timed, best of three. The times depend on the machine and its load: compare rows of one run only.
"""

import sympy.physics.mechanics as me

from _timing import best_cold

from pendulum.symbolic import GibbsAppellMethod
from pendulum.symbolic.robot import two_wheeled_robot



def main(repeat=3):
    rb = two_wheeled_robot()
    routes = {
        "GibbsAppellMethod, partial velocities": lambda: GibbsAppellMethod(
            rb.N, rb.q, rb.u, rb.kd_eqs, bodies=rb.bodies, loads=rb.loads).form_equations("partial"),
        "GibbsAppellMethod, S differentiated": lambda: GibbsAppellMethod(
            rb.N, rb.q, rb.u, rb.kd_eqs, bodies=rb.bodies, loads=rb.loads).form_equations("gibbs"),
        "KanesMethod": lambda: me.KanesMethod(rb.N, rb.q, rb.u, rb.kd_eqs).kanes_equations(rb.bodies, rb.loads),
    }
    print(f"the two-wheeled robot (6 coordinates, 3 quasi-velocities), best of {repeat} from a cold cache:")
    for name, derive in routes.items():
        print(f"  {name:40s} {1000 * best_cold(derive, repeat):7.0f} ms")


if __name__ == "__main__":
    main()
