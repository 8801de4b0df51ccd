"""One pattern for every mechanism (pendulum.symbolic.description): a factory returns a Description and
MultibodyModel.of(description, **values) is its numerical model, values by name."""
import numpy as np
import pytest

import pendulum as pd
from pendulum.multibody import MultibodyModel
from pendulum.symbolic.description import DERIVATIONS, Description, check_route
from pendulum.symbolic.furuta import furuta_pendulum
from pendulum.symbolic.mechanism import cart_chain
from pendulum.symbolic.method import ROUTES
from pendulum.symbolic.robot import two_wheeled_robot


def test_every_factory_returns_a_description():
    from pendulum.symbolic.bicycle import whipple

    for description in (cart_chain(2), two_wheeled_robot(), whipple(), furuta_pendulum()):
        assert isinstance(description, Description)
        assert set(description.method_inputs()) == {"frame", "q_ind", "u_ind", "kd_eqs", "u_dependent",
                                                    "velocity_constraints", "bodies", "loads"}


def test_one_set_of_route_names():
    assert DERIVATIONS == ROUTES + ("kane",) == ("partial", "gibbs", "kane")
    with pytest.raises(ValueError, match="route must be one of 'partial', 'gibbs', 'kane', got 'eq1'"):
        check_route("eq1")


@pytest.mark.parametrize("n", [1, 2])
def test_the_cart_chain_through_its_description_is_the_generated_model(n):
    # Two code paths: the generated straight-line code of pendulum.model, and lambdify of the
    # description's GibbsAppellMethod in MultibodyModel; the same numbers at a random state and loads.
    p = pd.Parameters(g=9.81, ma=1.1, m=[0.3, 0.2][:n], l=[0.5, 0.4][:n], k=[0.1, 0.05][:n], b=[0.02, 0.01][:n])
    values = {"g": p.g, "m_a": p.ma}
    for name in ("m", "l", "k", "b"):
        values |= {f"{name}_{i + 1}": v for i, v in enumerate(getattr(p, name))}
    model = MultibodyModel.of(cart_chain(n), **values)
    rng = np.random.default_rng(3)
    y, r = rng.normal(size=2 * (n + 1)), rng.normal(size=n + 4)
    loads = pd.Loads(Fk=r[0], M=tuple(r[1:n + 1]), Me=r[n + 1], Fex=r[n + 2], Fey=r[n + 3])
    np.testing.assert_allclose(model.rhs(0.0, y, r), pd.rhs(0.0, y, p, loads), rtol=1e-12, atol=1e-12)


def test_the_robot_through_its_description():
    rb = two_wheeled_robot()
    model = MultibodyModel.of(rb, m_b=5.0)
    direct = MultibodyModel(rb.method, rb.values(m_b=5.0), inputs=rb.inputs, outputs={"energy": rb.energy})
    y = np.array([0.1, -0.2, 0.3, 0.2, 0.5, -0.4, 0.4, -0.3, 0.6])
    np.testing.assert_array_equal(model.rhs(0.0, y, [0.1, -0.2]), direct.rhs(0.0, y, [0.1, -0.2]))
    assert model.output("energy", y) == direct.output("energy", y)
