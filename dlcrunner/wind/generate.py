"""Turbulence boxes of a case: generated once per key, reused through the cache, else regenerated.

A box depends only on its key: the wind model, the grid (from the rotor, the duration and the
wind speed, :func:`dlcrunner.wind.box.box_grid`), the wind speed, σ_1, the seed and the model's
parameters (Mann: L, Γ; Kaimal: the length scales). Controller, gearbox and event variants of
one case share the key, so a campaign generates each box once: the first worker to need it
writes it to the campaign's cache folder (atomically, :mod:`dlcrunner.io.wind_cache`), the others
read it; those that need it while it is being made wait for it
(:func:`dlcrunner.io.wind_cache.claim_entry`) rather than make it too. A worker that cannot read
or write the cache generates the identical box from the key (same seed, same grid, same
arithmetic). The Mann stencil, which depends on (L, Γ, grid) only,
is kept in memory (the last two) and content-keyed on disk beside the boxes.

The cache folder is set for a block of work by :func:`box_cache` (the campaign runner sets
``OUTDIR/wind_cache`` around each job); without one, boxes are generated and not kept.
"""

from __future__ import annotations

import functools
import hashlib
import json
from collections import OrderedDict
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from pathlib import Path

from dlcrunner.wind.box import BoxGrid, TurbulenceBox, box_grid

__all__ = ["BOX_VERSION", "box_cache", "box_key", "box_key_fields", "cached_stencil", "generate_box", "generated_box"]

BOX_VERSION = 2
"""Bumped whenever a generator's output for a key changes (so old cached boxes are not served)."""

_CACHE_FOLDER: ContextVar[Path | None] = ContextVar("wind_box_cache", default=None)
_CACHE_LIMIT: ContextVar[int | None] = ContextVar("wind_box_cache_limit", default=None)
_STENCILS: OrderedDict[str, object] = OrderedDict()
_STENCILS_KEPT = 2


@contextmanager
def box_cache(folder: str | Path | None, size_limit: int | None = None) -> Iterator[None]:
    """Within the block, boxes (and Mann stencils) are read from and written to ``folder``.

    Parameters
    ----------
    folder : str or Path or None
        The cache folder; None keeps no box (each is made where it is needed) [-].
    size_limit : int, optional
        Largest size of the folder's entries: after each write the least recently used entries are
        removed down to it (:func:`dlcrunner.io.wind_cache.evict_entries`); None for no limit [B].
    """
    tokens = (_CACHE_FOLDER.set(Path(folder) if folder else None), _CACHE_LIMIT.set(size_limit))
    try:
        yield
    finally:
        _CACHE_FOLDER.reset(tokens[0])
        _CACHE_LIMIT.reset(tokens[1])


def content_key(fields: dict) -> str:
    """SHA-256 (24 hex digits) of ``fields`` as canonical JSON."""
    return hashlib.sha256(json.dumps(fields, sort_keys=True, default=float).encode()).hexdigest()[:24]


def _model_parameters(model: str, hub_height: float):
    if model == "mann":
        from dlcrunner.wind.mann import mann_parameters

        return mann_parameters(hub_height)
    if model == "kaimal":
        from dlcrunner.wind.kaimal_box import kaimal_parameters

        return kaimal_parameters(hub_height)
    raise ValueError(f"unknown box model {model!r}; allowed: 'mann', 'kaimal'")


def box_key_fields(
    model: str, grid: BoxGrid, wind_speed: float, sigma: float, seed: int, hub_height: float,
    kaimal_scaling: str = "spectrum", mann_high_frequency: bool = True,
) -> dict:  # fmt: skip
    """Everything a box depends on (a Kaimal box's scaling, a Mann box's high-frequency compensation)."""
    parameters = _model_parameters(model, hub_height)
    fields = {
        "model": model,
        "version": BOX_VERSION,
        "grid": grid._asdict(),
        "wind_speed": float(wind_speed),
        "sigma": float(sigma),
        "seed": int(seed),
        "parameters": parameters._asdict(),
    }
    if model == "kaimal":
        fields["kaimal_scaling"] = kaimal_scaling
    if model == "mann":
        fields["mann_high_frequency"] = bool(mann_high_frequency)
    return fields


def box_key(fields: dict) -> str:
    """The cache key of a box (:func:`box_key_fields`)."""
    return content_key(fields)


def cached_stencil(parameters, grid: BoxGrid, folder: Path | None = None, high_frequency: bool = True):
    """The Mann stencil of ``(parameters, grid)``: from memory, else ``folder``, else built (and kept).

    A stencil larger than :data:`dlcrunner.wind.mann.STORED_STENCIL_BYTES` (a long box's) is not kept:
    it is built block by block as its box is made (:func:`dlcrunner.wind.mann.lazy_stencil`).
    """
    from dlcrunner.io.wind_cache import STENCIL_FOLDER, read_stencil, write_stencil
    from dlcrunner.wind.mann import STORED_STENCIL_BYTES, lazy_stencil, mann_stencil, stencil_bytes, stencil_key_fields

    if stencil_bytes(grid) > STORED_STENCIL_BYTES:
        return lazy_stencil(parameters, grid, high_frequency)
    key = content_key(stencil_key_fields(parameters, grid, high_frequency))
    if key in _STENCILS:
        _STENCILS.move_to_end(key)
        return _STENCILS[key]
    build = functools.partial(mann_stencil, parameters, grid, high_frequency)
    if folder:
        stencil = _read_or_make(folder, STENCIL_FOLDER, key, read_stencil, build, write_stencil)
    else:
        stencil = build()
    _STENCILS[key] = stencil
    while len(_STENCILS) > _STENCILS_KEPT:
        _STENCILS.popitem(last=False)
    return stencil


def generate_box(
    model: str,
    grid: BoxGrid,
    wind_speed: float,
    sigma: float,
    seed: int,
    hub_height: float,
    stencil_folder: Path | None = None,
    kaimal_scaling: str = "spectrum",
    mann_high_frequency: bool = True,
) -> TurbulenceBox:
    """Generate the box of a key (no box cache; the Mann stencil is cached).

    Parameters
    ----------
    model : str
        ``"mann"`` or ``"kaimal"`` [-].
    grid : BoxGrid
        Points and spacings [m].
    wind_speed, sigma : float
        V and σ_1 [m/s].
    seed : int
        Turbulence seed [-].
    hub_height : float
        Sets Λ1 and so the model's length scales [m].
    stencil_folder : Path, optional
        Where Mann stencils are kept on disk [-].
    kaimal_scaling : str
        A Kaimal box's amplitudes, ``wind.kaimal_scaling`` (:func:`dlcrunner.wind.kaimal_box.kaimal_box`) [-].
    mann_high_frequency : bool
        A Mann box's high-frequency compensation, ``wind.mann_high_frequency``
        (:func:`dlcrunner.wind.mann.mann_stencil`) [-].
    """
    parameters = _model_parameters(model, hub_height)
    if model == "mann":
        from dlcrunner.wind.mann import mann_box

        stencil = cached_stencil(parameters, grid, stencil_folder, mann_high_frequency)
        return mann_box(stencil, sigma, seed, wind_speed)
    from dlcrunner.wind.kaimal_box import kaimal_box

    return kaimal_box(grid, parameters, wind_speed, sigma, seed, kaimal_scaling)


def generated_box(model: str, turbine, case, cache_dir: str | Path | None = None) -> TurbulenceBox:
    """The box of ``case`` on ``turbine`` with ``model``: cached under ``cache_dir`` (or :func:`box_cache`'s)."""
    from dlcrunner.io.wind_cache import BOX_FOLDER, read_box_entry, write_box_entry
    from dlcrunner.wind.turbulence import turbulence_sigma

    grid = box_grid(turbine.rotor.tip_radius, case.duration, case.wind_speed)
    sigma = turbulence_sigma(turbine, case)
    hub_height = turbine.rotor.hub_height
    options = {"kaimal_scaling": turbine.wind.kaimal_scaling, "mann_high_frequency": turbine.wind.mann_high_frequency}
    fields = box_key_fields(model, grid, case.wind_speed, sigma, case.seed, hub_height, **options)
    key = box_key(fields)
    folder = Path(cache_dir) if cache_dir else _CACHE_FOLDER.get()
    arguments = (model, grid, case.wind_speed, sigma, case.seed, hub_height, folder)
    make = functools.partial(generate_box, *arguments, **options)
    if folder is None:
        return make()
    keep = functools.partial(write_box_entry, fields=fields)
    return _read_or_make(folder, BOX_FOLDER, key, read_box_entry, make, keep)


def _read_or_make(folder: Path, kind: str, key: str, read, make, write):
    """The cache entry ``key`` of ``kind``: ``read(folder, key)``, else ``make()``, kept by ``write(folder, key, it)``.

    The variants of a case start together on the workers: the first to miss the entry claims it
    (:func:`dlcrunner.io.wind_cache.claim_entry`) and makes it, the others wait for its file and read
    it; it is read again inside the claim, since its holder may have made it meanwhile.
    """
    from dlcrunner.io.wind_cache import claim_entry

    entry = read(folder, key)
    if entry is not None:
        return entry
    with claim_entry(folder, kind, key):
        entry = read(folder, key)
        if entry is None:
            entry = make()
            if write(folder, key, entry) and _CACHE_LIMIT.get() is not None:
                from dlcrunner.io.wind_cache import entry_path, evict_entries

                evict_entries(folder, _CACHE_LIMIT.get(), keep=entry_path(folder, kind, key))
    return entry
