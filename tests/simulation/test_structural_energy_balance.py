"""Energy balance of the whole aeroelastic turbine (per-blade BEM, flexible blades, tower modes, gearbox).

Two statements, on a 100 s turbulent run of the NREL 5 MW at 11 m/s (Mann box, 12 % TI):

* **every room's integrator balances exactly**: for each room, the change of its stored energy
  equals the work of every load it receives minus its dissipation, step by step, to rounding
  (exact zero-order-hold integrals for drivetrain and tower, Newmark's identity for the
  blades); summed over the rooms, the aerodynamic work the rooms receive, the weight's work and
  the internal exchanges equal generator work + dissipation + ΔE. Leaving out any one exchange
  (the drivetrain's roll reaction on the tower, the blades' inertia on the hub, the tower top's
  motion on the blades, the centrifugal stiffening) leaves a residual orders of magnitude above
  the rounding tolerance;
* **the air's work on the moving structure** (element forces × the element velocities the
  rotor sees) = generator work + dissipation + Δ(kinetic + strain + gravity potential), the
  cross kinetic energy of blades and tower top included, up to (a) the error of the loads
  exchanged once per step and held over it, which vanishes with the step, and (b) three
  one-way couplings of the reduced model whose power is quantified here: the drivetrain does not
  see the nacelle's roll rate, the rotor sees the tower top's rotation at the hub and along each
  element but not the apex's vertical motion, and the rotor does not pay for the centrifugal
  stiffening of the blade modes.
"""

import numpy as np
import pytest
from energy_bookkeeping import INTERNAL, ledger, recorded_run

from dlcrunner.channels import CHANNEL_LAYOUT
from dlcrunner.config import SimulationCase
from dlcrunner.io.templates import load_turbine
from dlcrunner.simulation.recording import record_layout
from dlcrunner.simulation.setup import kernel_inputs
from dlcrunner.structure.tower import tower_top_motion

CASE = {"wind_speed": 11.0, "ti": 0.12, "seed": 3, "duration": 100.0, "event_size": 0.0}
ROUNDING = 1e-10  # of the aero work: float64 sums of 10^4 steps of terms ~1e-4 of it, with margin


def recorded(gearbox="2dof", time_step=0.01, overrides=()):
    turbine = load_turbine(
        "nrel_5mw",
        [("plant.n_turbines", 0), ("solver.time_step", time_step), ("solver.output_step", time_step), *overrides],
    )
    inputs = kernel_inputs(turbine, SimulationCase.from_dict({**CASE, "gearbox": gearbox}))
    output, record = recorded_run(inputs)
    return turbine, inputs, output, record


@pytest.fixture(scope="module")
def run_2dof():
    return recorded("2dof")


def test_the_record_holds_the_states_the_channels_were_written_from(run_2dof):
    _, inputs, output, record = run_2dof
    state, models = inputs.initial_state, inputs.models
    layout = record_layout(state.drivetrain.shape[1], state.tower.shape[1], state.blades.shape[1], models.rotor.n_loads)
    x, tower = record[:, layout.drivetrain], record[:, layout.tower]
    np.testing.assert_array_equal(x[:, models.drivetrain.rotor_speed_index], output[:, CHANNEL_LAYOUT.rotor_speed])
    top = np.array([tower_top_motion(s, models.tower) for s in tower])
    np.testing.assert_array_equal(top[:, 0], output[:, CHANNEL_LAYOUT.tower_top_fa_displacement])
    np.testing.assert_array_equal(record[:, layout.azimuth], output[:, CHANNEL_LAYOUT.azimuth])


SMALL_EXCHANGES = {"tower_from_blade_yaw": 1e2}
"""Exchanges whose work is small in this run, and their floor in multiples of the rounding: the blades' yaw
moment on the roll is sin τ of it on a roll of microradians, 12–43 J over the 100 s (260–900 × the rounding)."""
ROOM_BALANCE_CASES = [("rigid", "beam"), ("2dof", "beam"), ("4dof", "beam"), ("2dof", "polynomial")]
"""(gearbox, tower.mode_shapes): with ElastoDyn's polynomial tower shapes the tower's M and K are full 2 × 2."""
TOWER_DISSIPATION = {"beam": 2e3, "polynomial": 1.2e3}
"""The tower's dissipation over the 100 s must exceed [J] (the run moved it)."""


@pytest.mark.parametrize(("gearbox", "mode_shapes"), ROOM_BALANCE_CASES)
def test_every_room_balances_its_energy_to_rounding(gearbox, mode_shapes, run_2dof):
    if (gearbox, mode_shapes) == ("2dof", "beam"):
        _, inputs, output, record = run_2dof
    else:
        _, inputs, output, record = recorded(gearbox, overrides=[("tower.mode_shapes", mode_shapes)])
    book = ledger(inputs, output, record)
    assert book.transition_error < 1e-9  # the states are the rooms' exact steps of the recorded loads
    tolerance = ROUNDING * book.aero
    for residual in book.room_residuals:
        assert abs(residual) < tolerance
    assert abs(book.residual()) < tolerance
    # the run exercised every exchange: each is far above the rounding, so dropping one fails
    for name in INTERNAL:
        assert abs(book.residual(drop=(name,))) > SMALL_EXCHANGES.get(name, 1e3) * tolerance, name
    assert book.drivetrain_from_roll_gross > 1e3 * tolerance  # the nacelle's roll turned the drivetrain
    # the structure really moved and dissipated; the rooms' damping power at the samples, integrated
    # by the trapezoid, is the integrators' exact dissipation to second order in the step
    # (J over 100 s; the tower's is smaller since the rotor sees the top's rotation: more aerodynamic
    # damping, and since the flap modes are coupled to its tilt: 2.8 kJ; 1.7 kJ with ElastoDyn's shapes, whose
    # damping is the tower alone's ratio, 0.35 % of the 1st modes with the top mass, docs/tower-damping.md)
    assert book.dissipation_tower > TOWER_DISSIPATION[mode_shapes] and book.dissipation_blades > 1e4
    for exact, sampled in zip((book.dissipation_tower, book.dissipation_blades), book.dissipation_sampled, strict=True):
        assert sampled == pytest.approx(exact, rel=3e-3)


def test_the_blade_tower_exchange_conserves_their_cross_kinetic_energy(run_2dof):
    # the tower's work from the blades' impulse, the blades' from the interface's and the change of
    # their cross kinetic energy sum to the coupling's turn with the azimuth (the rotor's share, which
    # the reduced model does not pay, summed per step: first order in the step). Since the elements
    # take the inflow normal to the bent blade (aero.blade_rotor) and the modes are twisted, of 7.5 kJ
    # exchanged: 1.96 J at 10 ms, 0.67 J at 5 ms (the coning alone: +0.20, −0.13 J of 7.4 kJ; before
    # both, 0.77, 0.14 J of 6.3 kJ)
    books = [ledger(*run_2dof[1:]), ledger(*recorded("2dof", time_step=0.005)[1:])]
    left = [b.tower_from_blade_inertia + b.blades_from_tower_motion + b.kinetic_coupling - b.kinetic_coupling_turn
            for b in books]  # fmt: skip
    exchanged = abs(books[0].tower_from_blade_inertia)
    assert exchanged > 1e3
    assert abs(left[0]) < 5e-4 * exchanged  # a missing exchange term would leave kJ
    assert abs(left[1]) < 0.5 * abs(left[0])  # and it vanishes with the step
    assert abs(books[0].kinetic_coupling_turn) < 0.1 * exchanged


def test_the_blade_rotor_exchange_conserves_their_cross_kinetic_energy(run_2dof):
    # the twisted flap modes' in-plane inertia against the rotation (structure.blade_tower): the
    # drivetrain's work from the blades' torque, the blades' from the rotor speed's change and the
    # change of their cross kinetic energy Ω Σ T_j q̇_bj sum to what the nacelle's roll adds to the
    # rotor speed, which the flap modes do not see (241 J of 67.2 kJ exchanged at 10 ms), and the
    # rules' O(Δt²) difference: 3.1 J at 10 ms, 0.7 J at 5 ms
    books = [ledger(*run_2dof[1:]), ledger(*recorded("2dof", time_step=0.005)[1:])]
    left = [b.drivetrain_from_blade_rotation + b.blades_from_rotation + b.rotation_kinetic_coupling
            - b.rotation_from_roll for b in books]  # fmt: skip
    exchanged = abs(books[0].drivetrain_from_blade_rotation)
    assert exchanged > 1e4
    assert abs(left[0]) < 1e-4 * exchanged
    assert abs(left[0]) > 2.0 * abs(left[1])  # and it vanishes with the step
    assert abs(books[0].rotation_from_roll) < 0.01 * exchanged


def physical_residual(book):
    """Air's work on the moving structure − (generator + dissipation + Δ(kinetic + strain + gravity)) [J]."""
    coupling = book.kinetic_coupling + book.roll_kinetic_coupling + book.rotation_kinetic_coupling
    stored = book.stored + coupling + book.gravity_potential - book.gravity_tower
    return book.aero_rotor_view - (book.generator + book.dissipation + stored)


def one_way(book):
    """The reduced model's one-way couplings [J].

    What the tower's rotation receives from the rotor's loads beyond what the rotor sees of it (the
    apex's vertical motion under the tilted thrust, the coned elements' tilt arm), the roll reaction's
    work beyond the rotor's torque on the roll rate (the drivetrain does not see the nacelle's roll),
    the centrifugal stiffening and the deflected blades' centrifugal tilt moment on the tower,
    which the rotor does not pay for, the blades' inertial and centrifugal yaw moment, which the
    tilt turns into roll on the tower and which the flap modes do not see, the deflected blades'
    weight offset on the tower's tilt (the flap modes do not see the weight turn with the tilt),
    and the roll's share of the rotor speed's change, which the twisted flap modes do not see.
    """
    rotation = book.aero_tower_rotation - book.aero_rotor_view_rotation
    roll = book.tower_from_roll + book.drivetrain_from_roll + book.roll_kinetic_coupling - book.aero_rotor_view_roll
    roll += book.rotation_from_roll  # the roll's share of the rotor speed, which the twisted flap modes do not see
    blades = book.tower_from_blade_centrifugal + book.tower_from_blade_yaw + book.tower_from_blade_weight
    return rotation - roll - book.centrifugal - blades


@pytest.mark.slow
def test_the_airs_work_on_the_structure_closes_the_physical_balance(run_2dof):
    turbine, inputs, output, record = run_2dof
    coarse = ledger(inputs, output, record)
    fine = ledger(*recorded("2dof", time_step=0.005)[1:])
    for book in (coarse, fine):
        assert abs(physical_residual(book)) < 5e-5 * book.aero_rotor_view
        # the one-way couplings are small beside the structure's own damping; the aero loads' work
        # through the top's rotation is 0.33 of it with the skewed wake's tilt moment (0.30 without,
        # aero.skewed_wake = none), and the rotor's view of that rotation matches it within 3 %
        damping = book.dissipation_tower + book.dissipation_blades
        for name, share in (("aero_tower_rotation", 0.4), ("tower_from_roll", 0.3), ("centrifugal", 0.3)):
            assert abs(getattr(book, name)) < share * damping, name
    # what is left besides the one-way couplings is the loads exchanged once per step and held: it
    # vanishes with the step. Without the skewed wake 9.8, 6.1, 3.3 kJ at 10, 5, 2.5 ms; the skew's
    # induction, held over the step as well, adds −6.6, −3.3, −1.7 kJ, also first order, so the sum
    # (3.2, 2.8, 1.7 kJ) cancels and its ratio says little: each part is checked on its own
    unskewed = [ledger(*recorded("2dof", step, [("aero.skewed_wake", "none")])[1:]) for step in (0.01, 0.005)]
    hold = [physical_residual(book) - one_way(book) for book in unskewed]
    assert hold[0] / hold[1] > 1.4
    skew = [physical_residual(a) - one_way(a) - h for a, h in zip((coarse, fine), hold, strict=True)]
    assert skew[0] / skew[1] > 1.4
    # the weight's work is conservative: on the edge modes (at the end of each Newmark step) and,
    # through the deflected blades' moment, on the rotor, it is the potential's drop
    for book in (coarse, fine):
        gravity = book.gravity_edges + book.gravity_rotor + book.gravity_potential
        assert abs(gravity) < 1e-3 * abs(book.gravity_edges)
    # electrical + generator loss: the channel's η T ω_g against the drivetrain's exchanged torque
    for book in (coarse, fine):
        assert book.electrical / turbine.generator.efficiency == pytest.approx(book.generator, rel=1e-6)
