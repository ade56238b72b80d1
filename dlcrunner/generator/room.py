"""The generator room's kernel contract: one set of step/output functions for every model.

The time loop calls these with the one :class:`~dlcrunner.generator.record.GeneratorModel` record;
each branches on its ``kind`` (see :mod:`dlcrunner.generator.record` for why one record).

Multirate coupling (study Sec. II: a non-iterative co-simulation): the mechanical side steps at
``solver.time_step``; the generator takes ``solver.electrical_substeps`` electrical steps inside it
with the generator speed and the grid frequency of the step's start held, and returns the mean
electromagnetic torque over them (trapezoidal over the electrical steps) to the drivetrain.
Speed and torque are exchanged once per mechanical step, without iteration.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from dlcrunner import status
from dlcrunner.generator.dfig import dfig_initial_state, flux_step, linear_maps, store_outputs
from dlcrunner.generator.record import (
    COPPER_LOSS,
    CURRENT_RD,
    CURRENT_RQ,
    DFIG,
    FLUX_RD,
    FLUX_RQ,
    GENERATOR_STATE_SIZE,
    GENERATOR_TORQUE,
    INTEGRAL_D,
    INTEGRAL_Q,
    OUTPUT_SIZE,
    REACTIVE_POWER,
    ROTOR_POWER,
    ROTOR_VOLTAGE,
    SLIP,
    START,
    STATOR_CURRENT,
    STATOR_POWER,
    VOLTAGE_RD,
    VOLTAGE_RQ,
    GeneratorModel,
)
from dlcrunner.generator.rotor_side_converter import current_references, rotor_voltage
from dlcrunner.generator.torque_lag import step_torque_lag, torque_lag_power

__all__ = [
    "electrical_power",
    "generator_initial_state",
    "generator_status",
    "generator_torque_of",
    "step_generator",
    "write_generator_channels",
]


def generator_initial_state(generator: GeneratorModel, torque: float, generator_speed: float) -> np.ndarray:
    """Generator state in steady operation, every output filled, at the nominal grid frequency.

    Parameters
    ----------
    generator : GeneratorModel
        Parameters [SI].
    torque : float
        Electromagnetic torque [N m] (HSS).
    generator_speed : float
        Generator speed [rad/s].

    Raises
    ------
    ValueError
        When the DFIG cannot hold that operation within its converter's limits.
    """
    state = np.zeros(GENERATOR_STATE_SIZE)
    if generator.kind == DFIG:
        dfig_initial_state(generator, torque, generator_speed, state)
    else:
        state[GENERATOR_TORQUE] = torque
        state[SLIP] = 1.0 - generator.pole_pairs * generator_speed / generator.nominal_frequency
        state[STATOR_POWER] = torque_lag_power(torque, generator_speed, generator)
        state[START : START + OUTPUT_SIZE] = state[:OUTPUT_SIZE]
    return state


@njit(cache=True, inline="always")
def generator_torque_of(state):
    """Electromagnetic torque [N m] (HSS) of the generator ``state``."""
    return state[GENERATOR_TORQUE]


@njit(cache=True, inline="always")
def electrical_power(state, generator_speed, generator):
    """Electrical power [W] the turbine delivers to the grid at the start of the step.

    Torque lag: ``η T ω_g``. DFIG: stator plus rotor power, the rotor's through the ideal converter,
    less the losses other than copper (:func:`other_losses`).

    Parameters
    ----------
    state : numpy.ndarray
        Generator state [SI].
    generator_speed : float
        Generator speed [rad/s].
    generator : GeneratorModel
        Parameters [SI].
    """
    if generator.kind == DFIG:
        return state[STATOR_POWER] + state[ROTOR_POWER] - other_losses(state, generator_speed, generator)
    return torque_lag_power(state[GENERATOR_TORQUE], generator_speed, generator)


@njit(cache=True, inline="always")
def other_losses(state, generator_speed, generator):
    """The DFIG's losses besides its copper losses [W]: iron, friction and converter, lumped.

    Parameters
    ----------
    state : numpy.ndarray
        Generator state (torque and copper losses) [SI].
    generator_speed : float
        Generator speed [rad/s].
    generator : GeneratorModel
        Parameters (``efficiency`` η) [SI].

    Notes
    -----
    ``P_o = max((1 − η) T_em ω_g − P_cu, 0)``: the template's efficiency η is the whole
    generator's, shaft to grid, as the torque lag applies it (``P = η T ω_g``); the machine model
    resolves its copper losses ``P_cu`` itself and ``P_o`` is the rest. In steady state
    ``P_s + P_r = T_em ω_g − P_cu`` (ideal converter), so the delivered ``P_s + P_r − P_o`` is
    ``η T_em ω_g``, the torque lag's power, wherever the copper losses stay below the total
    (everywhere above a few per cent of rated power). OpenFAST's ServoDyn applies ``GenEff`` the
    same way, to the generator's mechanical power, which is where the template's 94.4 % of the
    NREL 5 MW comes from (Jonkman et al. 2009, NREL/TP-500-38060, Table 1-1: 5 MW electrical
    for 5.297 MW mechanical).
    """
    return max((1.0 - generator.efficiency) * state[GENERATOR_TORQUE] * generator_speed - state[COPPER_LOSS], 0.0)


@njit(cache=True, inline="always")
def _step_dfig(state, demand, generator_speed, deviation, g):
    """Electrical steps of the DFIG over one mechanical step; returns the mean torque [N m].

    Parameters as :func:`step_generator` (``g`` the record).

    Notes
    -----
    Per electrical step h: stator flux and rotor current from the rotor flux (affine maps,
    :func:`dlcrunner.generator.dfig.linear_maps`); the converter's current reference for ``demand``
    and its PI voltage, held over h; the exact exponential step of the rotor flux
    (:func:`dlcrunner.generator.dfig.flux_step`). Speed and frequency are held over the mechanical
    step, so both are computed once per mechanical step. The torque ``1.5 p (L_m/L_s) Im(λ_s* i_r)``
    of each electrical step's ends gives the trapezoidal mean; the outputs are stored at the end.
    """
    omega_s = g.nominal_frequency * (1.0 + deviation)
    omega_r = g.pole_pairs * generator_speed
    slip_frequency = omega_s - omega_r
    decay, gain, stator_forcing = flux_step(omega_s, omega_r, g.step, g)
    s0, s1, r0, r1 = linear_maps(omega_s, g)
    torque_gain = 1.5 * g.pole_pairs * g.magnetizing_inductance / g.stator_inductance
    flux_r = state[FLUX_RD] + 1j * state[FLUX_RQ]
    integral = state[INTEGRAL_D] + 1j * state[INTEGRAL_Q]
    v_r = state[VOLTAGE_RD] + 1j * state[VOLTAGE_RQ]
    total = 0.0
    first = 0.0
    for n in range(g.substeps):
        flux_s = s0 + s1 * flux_r
        i_r = r0 + r1 * flux_r
        torque = torque_gain * (flux_s.real * i_r.imag - flux_s.imag * i_r.real)
        total += torque
        if n == 0:
            first = torque
        reference = current_references(demand, flux_s, g)
        v_r, integral = rotor_voltage(integral, reference, i_r, flux_r, slip_frequency, g)
        flux_r = decay * flux_r + gain * (v_r + stator_forcing)
    state[INTEGRAL_D] = integral.real
    state[INTEGRAL_Q] = integral.imag
    state[VOLTAGE_RD] = v_r.real
    state[VOLTAGE_RQ] = v_r.imag
    store_outputs(state, flux_r, v_r, omega_s, slip_frequency / omega_s, g)
    return (total + 0.5 * (state[GENERATOR_TORQUE] - first)) / g.substeps


@njit(cache=True, inline="always")
def step_generator(state, demand, generator_speed, deviation, generator):
    """Advance the generator over one mechanical step; return the step's mean torque [N m] for the drivetrain.

    Parameters
    ----------
    state : numpy.ndarray, shape (GENERATOR_STATE_SIZE,)
        Generator state, updated in place [SI].
    demand : float
        Torque reference from the controller (torque law plus support) [N m] (HSS).
    generator_speed : float
        Generator speed, held over the step [rad/s].
    deviation : float
        Grid frequency deviation Δω [pu], held over the step: the stator frequency is ω0 (1 + Δω).
    generator : GeneratorModel
        Parameters [SI].
    """
    # the slip of this step's speed and frequency, with the outputs at its start (the channels' sample)
    state[SLIP] = 1.0 - generator.pole_pairs * generator_speed / (generator.nominal_frequency * (1.0 + deviation))
    if generator.kind != DFIG:  # the lag's power is its torque at this speed: what the kernel sends to the grid
        state[STATOR_POWER] = torque_lag_power(state[GENERATOR_TORQUE], generator_speed, generator)
    for i in range(OUTPUT_SIZE):
        state[START + i] = state[i]
    if generator.kind == DFIG:
        return _step_dfig(state, demand, generator_speed, deviation, generator)
    return step_torque_lag(state, demand, generator)


@njit(cache=True, inline="always")
def generator_status(state, generator):
    """``status.OK``, ``NOT_FINITE`` (torque or flux not finite) or ``SLIP_LIMIT`` (DFIG beyond ``max_slip``).

    Parameters
    ----------
    state : numpy.ndarray
        Generator state [SI].
    generator : GeneratorModel
        Parameters [SI].
    """
    if not (math.isfinite(state[GENERATOR_TORQUE]) and math.isfinite(state[FLUX_RD]) and math.isfinite(state[FLUX_RQ])):
        return status.NOT_FINITE
    if generator.kind == DFIG and abs(state[SLIP]) > generator.max_slip:
        return status.SLIP_LIMIT
    return status.OK


@njit(cache=True, inline="always")
def write_generator_channels(row, channels, state, power):
    """Write the generator's channels (SI) at the start of the step into one output ``row``.

    Parameters
    ----------
    row : numpy.ndarray
        Output row [SI].
    channels : ChannelLayout
        Column of each channel [-].
    state : numpy.ndarray
        Generator state (its start-of-step copy of the outputs is read) [SI].
    power : float
        Electrical power delivered to the grid [W].

    Notes
    -----
    The torque lag has no machine inside: its stator power is the whole power, its rotor power,
    reactive power, currents and rotor voltage are written as 0.
    """
    row[channels.gen_torque] = state[START + GENERATOR_TORQUE]
    row[channels.power_electric] = power
    row[channels.stator_power] = state[START + STATOR_POWER]
    row[channels.rotor_power] = state[START + ROTOR_POWER]
    row[channels.reactive_power] = state[START + REACTIVE_POWER]
    row[channels.slip] = state[START + SLIP]
    row[channels.rotor_current_d] = state[START + CURRENT_RD]
    row[channels.rotor_current_q] = state[START + CURRENT_RQ]
    row[channels.stator_current] = state[START + STATOR_CURRENT]
    row[channels.rotor_voltage] = state[START + ROTOR_VOLTAGE]
    row[channels.copper_loss] = state[START + COPPER_LOSS]
