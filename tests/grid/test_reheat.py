"""The reheat prime mover (Anderson & Mirheydar 1990): closed form against independently written state equations."""

import numpy as np
import pytest
from scipy import integrate

from dlcrunner.grid import nadir
from dlcrunner.grid.frequency import frequency_model_matrices, step_response
from dlcrunner.grid.presets import GRID_PRESETS

REHEAT = {"M": 8.0, "D": 1.0, "Kp": 20.0, "tau_t": 0.5, "F_H": 0.3, "T_R": 8.0, "K_m": 0.95}


def reheat_equations(t, x, M, D, Kp, Ki, tau_t, F_H, T_R, K_m, event_size):
    """The SFR loop written out by hand: swing, PI governor, steam chest, reheater."""
    dw, z, y, r = x
    mechanical = K_m * (F_H * y + (1.0 - F_H) * r)
    governor = -(Kp * dw + z)
    return [
        (mechanical - event_size - D * dw) / M,
        Ki * dw,
        (governor - y) / tau_t,
        (y - r) / T_R,
    ]


@pytest.mark.parametrize("Ki", [0.0, 0.1])
def test_closed_form_matches_numerical_integration(Ki):
    times = np.linspace(0.0, 60.0, 601)
    solution = integrate.solve_ivp(
        reheat_equations,
        (0.0, times[-1]),
        np.zeros(4),
        t_eval=times,
        args=(*REHEAT.values(),)[:3] + (Ki,) + tuple(REHEAT.values())[3:] + (0.08,),
        rtol=1e-11,
        atol=1e-13,
        method="LSODA",
    )
    closed = step_response(
        REHEAT["M"], REHEAT["D"], REHEAT["Kp"], Ki, REHEAT["tau_t"], 0.08, prime_mover="reheat",
        F_H=REHEAT["F_H"], T_R=REHEAT["T_R"], K_m=REHEAT["K_m"],
    ).deviation(times)  # fmt: skip
    np.testing.assert_allclose(closed, solution.y[0], atol=1e-8)


def test_state_matrix_is_the_hand_written_equations():
    a, b = frequency_model_matrices(
        REHEAT["M"], REHEAT["D"], REHEAT["Kp"], 0.1, REHEAT["tau_t"], prime_mover="reheat",
        F_H=REHEAT["F_H"], T_R=REHEAT["T_R"], K_m=REHEAT["K_m"],
    )  # fmt: skip
    rng = np.random.default_rng(1)
    for _ in range(5):
        x = rng.normal(size=4)
        u = rng.normal()
        expected = reheat_equations(0.0, x, *(*REHEAT.values(),)[:3], 0.1, *tuple(REHEAT.values())[3:], -u)
        np.testing.assert_allclose(a @ x + b * u, expected, rtol=1e-12, atol=1e-14)


def test_unit_fraction_reheat_is_the_first_order_prime_mover():
    # F_H = 1: the whole power at once, the reheater drops out
    first = step_response(8.0, 1.0, 20.0, 2.0, 0.5, 0.08)
    reheat = step_response(8.0, 1.0, 20.0, 2.0, 0.5, 0.08, prime_mover="reheat", F_H=1.0, T_R=8.0)
    times = np.linspace(0.0, 30.0, 301)
    np.testing.assert_allclose(reheat.deviation(times), first.deviation(times), atol=1e-10)


def test_reheat_delays_and_deepens_the_nadir():
    fast_time, fast_value = nadir(step_response(8.0, 1.0, 20.0, 0.1, 0.5, 0.08))
    time, value = nadir(step_response(8.0, 1.0, 20.0, 0.1, 0.5, 0.08, prime_mover="reheat", F_H=0.3, T_R=8.0))
    assert time > 1.5 * fast_time
    assert value < 1.5 * fast_value  # deeper (more negative)


@pytest.mark.parametrize(
    ("preset", "nadir_time", "nadir_hz"),
    [
        ("anderson_mirheydar", 2.08, -0.521),
        ("weak_interconnection", 3.42, -0.780),
        ("island", 1.52, -0.583),
        ("fast_first_order", 0.95, -0.260),
    ],
)
def test_preset_nadirs_are_those_documented(preset, nadir_time, nadir_hz):
    v = dict(GRID_PRESETS[preset].values)
    pm = v.pop("prime_mover")
    response = step_response(v["M"], v["D"], v["Kp"], v["Ki"], v["tau_t"], 0.08, prime_mover=pm,
                             F_H=v["F_H"], T_R=v["T_R"], K_m=v["K_m"])  # fmt: skip
    time, value = nadir(response)
    assert time == pytest.approx(nadir_time, abs=0.01)
    assert 50.0 * value == pytest.approx(nadir_hz, abs=0.001)
