"""Names of the tower's shape functions and their template keys, importable without numpy (the schema lists them).

:func:`dlcrunner.structure.tower_shapes.tower_shapes` builds the generalised coordinates of each
name here.
"""

from __future__ import annotations

__all__ = [
    "DEFAULT_TOWER_MODE_SHAPES",
    "ELASTODYN_SHAPE_NAMES",
    "SHAPE_KEYS",
    "SHAPE_SUM_TOLERANCE",
    "TOWER_MODE_SHAPES",
]

TOWER_MODE_SHAPES = {
    "beam": "the clamped beam's own first two modes per direction, with the top mass and gravity",
    "polynomial": "ElastoDyn's assumed polynomial shapes tower.fore_aft_shape_1 … side_side_shape_2 (full 2 × 2 M, K)",
}
"""Values of ``tower.mode_shapes``, one line each, for the schema, the documentation and errors."""

DEFAULT_TOWER_MODE_SHAPES = "beam"
"""The shapes a template without ``tower.mode_shapes`` gets."""

SHAPE_KEYS = {
    "fore_aft": ("fore_aft_shape_1", "fore_aft_shape_2"),
    "side_side": ("side_side_shape_1", "side_side_shape_2"),
}
"""The ``[tower]`` keys of the polynomial shapes per direction: ElastoDyn's ``TwFAM1Sh``, ``TwFAM2Sh``;
``TwSSM1Sh``, ``TwSSM2Sh`` (the coefficients of ξ² … ξ⁶)."""

ELASTODYN_SHAPE_NAMES = {
    "fore_aft_shape_1": "TwFAM1Sh",
    "fore_aft_shape_2": "TwFAM2Sh",
    "side_side_shape_1": "TwSSM1Sh",
    "side_side_shape_2": "TwSSM2Sh",
}
"""ElastoDyn's tower-file name of each shape key (its entries ``<name>(2)`` … ``<name>(6)``)."""

SHAPE_SUM_TOLERANCE = 0.0015
"""ElastoDyn's tolerance on the sum of a shape's coefficients, its top displacement's distance from 1 [-]."""
