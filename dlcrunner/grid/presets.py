"""Named power-system parameter sets (``grid.preset``): one registry for templates, tables and ``--set``.

Each preset gives every frequency-model key of the ``[grid]`` section except the nominal frequency
``f0`` and the system base ``S_base``, which stay the template's (the plant's share of the system
is set by ``S_base`` and ``plant.n_turbines`` together). ``--set grid.preset=NAME`` or a table
column ``grid.preset`` applies the set before any other override; overriding one of its keys
afterwards makes the grid ``custom``.

Values are per unit on the system base: ``M = 2H`` [s], ``D`` [pu/pu], governor ``Kp = 1/R``
[pu/pu] and ``Ki`` [pu/(pu s)], governor/steam-chest lag ``tau_t`` [s], reheat high-pressure
fraction ``F_H`` [-], reheat time constant ``T_R`` [s], mechanical power gain ``K_m`` [-].
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType

__all__ = ["CUSTOM", "GRID_PRESETS", "GRID_PRESET_KEYS", "PRIME_MOVERS", "GridPreset"]

PRIME_MOVERS = ("first_order", "reheat")
"""Prime-mover models of the frequency model (:mod:`dlcrunner.grid.frequency`)."""

CUSTOM = "custom"
"""``grid.preset`` of a grid whose values are not (or no longer) a named set."""


@dataclass(frozen=True)
class GridPreset:
    """One named set of frequency-model parameters and where it comes from."""

    name: str
    values: MappingProxyType = field(repr=False)  # grid key -> value
    source: str


def _preset(name: str, source: str, **values) -> GridPreset:
    return GridPreset(name, MappingProxyType(dict(values)), source)


GRID_PRESETS: MappingProxyType[str, GridPreset] = MappingProxyType(
    {
        p.name: p
        for p in (
            _preset(
                "anderson_mirheydar",
                "P. M. Anderson, M. Mirheydar, 'A low-order system frequency response model', IEEE Trans. "
                "Power Systems 5(3), 720-729, 1990: base case H 4 s (M 8 s), D 1, R 5 % (Kp 20), reheat "
                "F_H 0.3, T_R 8 s, K_m 0.95. Added (chosen): a lumped governor and steam-chest lag tau_t "
                "0.5 s, and automatic generation control as the governor integral Ki 0.1 (time constant "
                "(D + K_m Kp)/Ki = 200 s: AGC acts over minutes). An 8 % loss reaches its nadir about 2 s "
                "after the event. The bundled templates' grid.",
                prime_mover="reheat",
                M=8.0,
                D=1.0,
                Kp=20.0,
                Ki=0.1,
                tau_t=0.5,
                F_H=0.3,
                T_R=8.0,
                K_m=0.95,
            ),
            _preset(
                "weak_interconnection",
                "The Anderson & Mirheydar structure with a smaller share of governor-responsive "
                "generation (K_m 0.5) and a slower reheat (T_R 10 s), as in systems where many units run "
                "at their limits or are not on droop; illustrative values (chosen), not a specific "
                "system: an 8 % loss reaches its nadir about 3.4 s after the event, 1.5 times deeper.",
                prime_mover="reheat",
                M=8.0,
                D=1.0,
                Kp=20.0,
                Ki=0.1,
                tau_t=0.5,
                F_H=0.3,
                T_R=10.0,
                K_m=0.5,
            ),
            _preset(
                "island",
                "A small island system, illustrative (chosen), not a specific system: low inertia M 5 s "
                "(H 2.5 s), R 5 % (Kp 20) on reheat units with less governed capacity (K_m 0.8, F_H "
                "0.3, T_R 6 s, tau_t 0.3 s), AGC Ki 0.2: an 8 % loss reaches a deeper nadir sooner, "
                "about 1.5 s after the event.",
                prime_mover="reheat",
                M=5.0,
                D=1.0,
                Kp=20.0,
                Ki=0.2,
                tau_t=0.3,
                F_H=0.3,
                T_R=6.0,
                K_m=0.8,
            ),
            _preset(
                "fast_first_order",
                "dlcrunner's grid before 0.2 (the study's Fig. 2 structure with a fast first-order prime "
                "mover tau_t 0.5 s and a PI governor Kp 20, Ki 2 that restores the frequency within "
                "seconds): an 8 % loss bottoms out after about 1 s; kept for comparison.",
                prime_mover="first_order",
                M=8.0,
                D=1.0,
                Kp=20.0,
                Ki=2.0,
                tau_t=0.5,
                F_H=0.3,
                T_R=8.0,
                K_m=1.0,
            ),
        )
    }
)
"""Named grid sets, in the order docs list them."""

GRID_PRESET_KEYS = ("prime_mover", "M", "D", "Kp", "Ki", "tau_t", "F_H", "T_R", "K_m")
"""The ``[grid]`` keys a preset sets."""
