"""One part of a template: its TOML tables and its lines of the ``[meta] provenance`` text."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class TemplatePart:
    """TOML tables of one part of a template and what the provenance text says about them.

    The provenance text lists, part after part, the values taken directly from the source
    files (``taken``), the derived or chosen ones with their rule (``derived``), the results of
    the aerodynamic check (``checks``) and remarks on the source data (``notes``).
    """

    tables: list[tuple[str, dict[str, object]]] = field(default_factory=list)
    taken: list[str] = field(default_factory=list)
    derived: list[str] = field(default_factory=list)
    checks: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
