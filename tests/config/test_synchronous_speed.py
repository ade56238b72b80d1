"""grid.f0 and generator.pole_pairs fix the generator's synchronous speed 2π f0/p, the base of the support torque
and of the turbine's own inertia constant: a grid frequency that puts rated speed beyond the generator's slip range
is refused (issue 23: grid.f0=1000 ran, 1800 rpm at slip 0.94, and changed the relative nadir)."""

import pytest

from dlcrunner.errors import InputError
from dlcrunner.io.templates import load_turbine


@pytest.mark.parametrize("f0", [45.0, 89.6, 1000.0])
def test_a_grid_frequency_beyond_the_generator_slip_range_is_refused(f0):
    # windpact: 1800.03 rpm rated, 2 pole pairs, max slip 0.33: f0 = 2 × 1800.03/60/(1 ± 0.33) = 45.11 … 89.55 Hz
    with pytest.raises(InputError) as error:
        load_turbine("windpact_1.5mw", [("grid.f0", f0)])
    message = str(error.value)
    assert "grid.f0" in message and f"{f0!r} Hz" in message and "from 45.11 to 89.55 Hz" in message


@pytest.mark.parametrize("f0", [45.2, 50.0, 60.0, 89.5])
def test_a_grid_frequency_within_the_slip_range_is_accepted(f0):
    assert load_turbine("windpact_1.5mw", [("grid.f0", f0)]).grid.f0 == f0
