"""Strict construction of frozen dataclasses from plain dictionaries.

Each field declares its unit, a description and its allowed range through :func:`parameter`.
:func:`from_dict` rejects unknown keys (naming the bad one and listing the allowed ones),
missing keys, wrong types and out-of-range values, always naming the source and the dotted key,
as FLORIS does for its inputs. :func:`to_dict` gives back plain, serialisable data, so a worker can
receive a case as a dictionary and rebuild the objects.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
import typing
from collections.abc import Mapping
from typing import Any, TypeVar

from dlcrunner.errors import InputError

T = TypeVar("T")

_MISSING = dataclasses.MISSING


def parameter(
    unit: str,
    description: str,
    *,
    default: Any = _MISSING,
    default_factory: Any = _MISSING,
    minimum: float | None = None,
    maximum: float | None = None,
    exclusive_minimum: bool = False,
    choices: tuple[str, ...] | None = None,
    length: int | None = None,
) -> Any:
    """Declare a dataclass field with its unit, description and allowed values.

    Parameters
    ----------
    unit : str
        Unit of the value, e.g. ``"m/s"``; ``"-"`` for dimensionless [-].
    description : str
        One-line meaning of the value [-].
    default : object, optional
        Default value; omit for a required key [-].
    default_factory : callable, optional
        Builds the default of a field whose value is not hashable (a read-only mapping) [-].
    minimum, maximum : float, optional
        Inclusive bounds (``minimum`` exclusive when ``exclusive_minimum``), applied to every
        element of a list value [same unit as the value].
    exclusive_minimum : bool
        Whether ``minimum`` itself is forbidden [-].
    choices : tuple of str, optional
        Allowed values of a string field [-].
    length : int, optional
        Required number of elements of a list field [-].
    """
    metadata = {
        "unit": unit,
        "description": description,
        "minimum": minimum,
        "maximum": maximum,
        "exclusive_minimum": exclusive_minimum,
        "choices": choices,
        "length": length,
    }
    if default_factory is not _MISSING:
        return dataclasses.field(default_factory=default_factory, metadata=metadata)
    if default is _MISSING:
        return dataclasses.field(metadata=metadata)
    return dataclasses.field(default=default, metadata=metadata)


TABLE_OF = "table of "
"""Start of the type name of a table-valued key (a mapping, e.g. channel → exponents)."""


def _type_name(tp: Any) -> str:
    origin = typing.get_origin(tp)
    if origin is dict:
        return f"{TABLE_OF}{_type_name(typing.get_args(tp)[1])}"
    if origin is tuple:
        return f"list of {_type_name(typing.get_args(tp)[0])}"
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        return f"{_type_name(args[0])} (optional)"
    if dataclasses.is_dataclass(tp):
        return "table"
    return {float: "number", int: "integer", bool: "true/false", str: "string"}.get(tp, str(tp))


def _convert_scalar(tp: type, value: Any, where: str, source: str) -> Any:
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(source, where, f"expected a number, got {value!r}")
        value = float(value)
        if not math.isfinite(value):
            raise InputError(source, where, f"expected a finite number, got {value!r}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                return int(value)
            raise InputError(source, where, f"expected an integer, got {value!r}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise InputError(source, where, f"expected true or false, got {value!r}")
        return value
    if tp is str:
        if not isinstance(value, str):
            raise InputError(source, where, f"expected a string, got {value!r}")
        return value
    raise TypeError(f"unsupported field type {tp!r}")  # a programming error, not user input


def _check_range(value: Any, meta: Mapping[str, Any], where: str, source: str) -> None:
    choices = meta.get("choices")
    if choices is not None and value not in choices:
        raise InputError(source, where, f"{value!r} is not allowed; allowed: {', '.join(map(repr, choices))}")
    if not isinstance(value, int | float) or isinstance(value, bool):
        return
    unit = meta.get("unit", "")
    unit_text = f" {unit}" if unit and unit != "-" else ""
    low, high = meta.get("minimum"), meta.get("maximum")
    if low is not None:
        if meta.get("exclusive_minimum") and value <= low:
            raise InputError(source, where, f"{value!r} is out of range; must be > {low}{unit_text}")
        if value < low:
            raise InputError(source, where, f"{value!r} is out of range; must be >= {low}{unit_text}")
    if high is not None and value > high:
        raise InputError(source, where, f"{value!r} is out of range; must be <= {high}{unit_text}")


def _convert(tp: Any, value: Any, meta: Mapping[str, Any], where: str, source: str) -> Any:
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if value is None:
            return None
        return _convert(args[0], value, meta, where, source)
    if origin is tuple:
        element_type = typing.get_args(tp)[0]
        if not isinstance(value, list | tuple):
            raise InputError(source, where, f"expected a list, got {value!r}")
        length = meta.get("length")
        if length is not None and len(value) != length:
            raise InputError(source, where, f"expected a list of {length} values, got {len(value)}")
        converted = []
        for index, item in enumerate(value):
            item_where = f"{where}[{index}]"
            item = _convert(element_type, item, {}, item_where, source)
            _check_range(item, meta, item_where, source)
            converted.append(item)
        return tuple(converted)
    if origin is dict:
        value_type = typing.get_args(tp)[1]
        if not isinstance(value, Mapping):
            raise InputError(source, where, f"expected a table, got {value!r}")
        item_meta = {k: meta.get(k) for k in ("minimum", "maximum", "exclusive_minimum")}
        return types.MappingProxyType(
            {
                str(name): _convert(value_type, item, item_meta, f"{where}.{name}", source)
                for name, item in value.items()
            }
        )
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, Mapping):
            raise InputError(source, where, f"expected a table, got {value!r}")
        return from_dict(tp, value, source=source, prefix=where)
    converted = _convert_scalar(tp, value, where, source)
    _check_range(converted, meta, where, source)
    return converted


def from_dict(cls: type[T], data: Mapping[str, Any], *, source: str, prefix: str = "") -> T:
    """Build the frozen dataclass ``cls`` from ``data``, validating every key.

    Parameters
    ----------
    cls : type
        A dataclass whose fields were declared with :func:`parameter` [-].
    data : Mapping
        Plain data, e.g. a parsed TOML table [-].
    source : str
        Name of the input for error messages (a file path, ``"--set"``) [-].
    prefix : str
        Dotted key of ``data`` inside the whole input, for error messages [-].

    Returns
    -------
    object
        An instance of ``cls``. After field conversion, its ``validate()`` method (if any) is
        called; it returns ``(key, message)`` pairs for cross-field errors.

    Raises
    ------
    InputError
        Unknown, missing, mistyped or out-of-range key, naming ``source`` and the dotted key.
    """
    hints = field_types(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    for key in data:
        if key not in fields:
            where = f"{prefix}.{key}" if prefix else str(key)
            allowed = ", ".join(sorted(fields))
            raise InputError(source, where, f"unknown key; allowed keys here: {allowed}")
    values = {}
    for name, field in fields.items():
        where = f"{prefix}.{name}" if prefix else name
        if name not in data:
            if field.default is _MISSING and field.default_factory is _MISSING:
                meta = field.metadata
                unit = meta.get("unit", "")
                raise InputError(
                    source,
                    where,
                    f"missing key ({_type_name(hints[name])}"
                    + (f" [{unit}]" if unit else "")
                    + (f": {meta['description']}" if meta.get("description") else "")
                    + ")",
                )
            continue
        values[name] = _convert(hints[name], data[name], field.metadata, where, source)
    instance = cls(**values)
    validate = getattr(instance, "validate", None)
    if validate is not None:
        for key, message in validate():
            raise InputError(source, f"{prefix}.{key}" if prefix else key, message)
    return instance


@functools.cache
def field_types(cls: type) -> dict[str, Any]:
    """The resolved type of each field of the dataclass ``cls`` (``typing.get_type_hints``), once per class.

    The annotations are strings (``from __future__ import annotations``), evaluated anew by every
    ``get_type_hints`` call: 0.14 ms of each ``SimulationCase.from_dict``, which a table of 10 000 jobs
    makes twice a job (expanding it, checking its cases), 2.7 s of the `dlc` process's CPU. A class's
    hints do not change, so they are evaluated once; callers only read the dict.
    """
    return typing.get_type_hints(cls)


def to_dict(instance: Any) -> Any:
    """Turn a dataclass (recursively) into plain dicts, lists and scalars for TOML/JSON."""
    if dataclasses.is_dataclass(instance):
        return {
            f.name: to_dict(getattr(instance, f.name))
            for f in dataclasses.fields(instance)
            if getattr(instance, f.name) is not None
        }
    if isinstance(instance, Mapping):
        return {key: to_dict(value) for key, value in instance.items()}
    if isinstance(instance, tuple | list):
        return [to_dict(value) for value in instance]
    return instance


def describe(cls: type) -> list[tuple[str, str, str, str]]:
    """List ``(dotted key, type, unit, description)`` of every field of ``cls``, recursively."""
    rows = []
    hints = field_types(cls)
    for field in dataclasses.fields(cls):
        tp = hints[field.name]
        if dataclasses.is_dataclass(tp):
            for key, type_name, unit, text in describe(tp):
                rows.append((f"{field.name}.{key}", type_name, unit, text))
            continue
        rows.append(
            (
                field.name,
                _type_name(tp),
                field.metadata.get("unit", ""),
                field.metadata.get("description", ""),
            )
        )
        entry = typing.get_args(tp)[1] if typing.get_origin(tp) is dict else None
        if entry is not None and dataclasses.is_dataclass(entry):  # a table of tables, e.g. one per channel
            rows += [(f"{field.name}.<channel>.{key}", *rest) for key, *rest in describe(entry)]
    return rows


def field_rows(cls: type, instance: Any = None, prefix: str = "", full: bool = False) -> list[dict[str, Any]]:
    """Every field of ``cls``, recursively, as rows for ``dlc keys``.

    Parameters
    ----------
    cls : type
        A dataclass declared with :func:`parameter` [-].
    instance : object, optional
        A validated instance whose values fill the ``value`` column [-].
    prefix : str
        Dotted key of ``cls`` inside the whole template [-].
    full : bool
        ``value`` and ``default`` as the whole plain data (:func:`to_dict`: lists, tables, None)
        for JSON and CSV, instead of a few characters for reading (``[17 values]``) [-].

    Returns
    -------
    list of dict
        ``key, type, unit, value, default, allowed, description`` per field; ``default`` is
        ``"required"`` for a key without one, ``allowed`` the range or the choices.
    """
    rows = []
    hints = field_types(cls)
    for field in dataclasses.fields(cls):
        tp = hints[field.name]
        key = f"{prefix}{field.name}"
        value = getattr(instance, field.name) if instance is not None else None
        if dataclasses.is_dataclass(tp):
            rows.extend(field_rows(tp, value, prefix=f"{key}.", full=full))
            continue
        meta = field.metadata
        entry = typing.get_args(tp)[1] if typing.get_origin(tp) is dict else None
        if field.default is not dataclasses.MISSING:
            default = field.default
        elif field.default_factory is not dataclasses.MISSING:
            default = field.default_factory()
        else:
            default = "required"
        shown = to_dict if full else _short
        rows.append(
            {
                "key": key,
                "type": _type_name(tp),
                "unit": meta.get("unit", ""),
                "value": shown(value) if instance is not None else "",
                "default": shown(default),
                "allowed": _allowed(meta),
                "description": meta.get("description", ""),
            }
        )
        if entry is not None and dataclasses.is_dataclass(entry):  # a table of tables, e.g. one per channel
            rows.extend(field_rows(entry, None, prefix=f"{key}.<channel>.", full=full))
    return rows


def _short(value: Any) -> str:
    """A value in a few characters: scalars as they are, long lists and tables by their size."""
    if isinstance(value, tuple | list) and len(value) > 4:
        return f"[{len(value)} values]"
    if isinstance(value, Mapping):
        return f"{{{len(value)} entries}}"
    if value is None:
        return "none"
    text = str(list(value)) if isinstance(value, tuple) else str(value)
    first_line = text.splitlines()[0] if text else text
    return first_line if len(first_line) <= 40 and first_line == text else first_line[:37] + "..."


def _allowed(meta: Mapping[str, Any]) -> str:
    """The range or the choices of a field, as text (``> 0``, ``0 .. 1``, ``a | b``)."""
    if meta.get("choices"):
        return " | ".join(meta["choices"])
    low, high = meta.get("minimum"), meta.get("maximum")
    if low is not None and high is not None:
        return f"{'(' if meta.get('exclusive_minimum') else '['}{low:g} .. {high:g}]"
    if low is not None:
        return f"{'>' if meta.get('exclusive_minimum') else '>='} {low:g}"
    if high is not None:
        return f"<= {high:g}"
    return ""
