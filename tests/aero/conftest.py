"""Shared fixtures of the aerodynamics tests: the rotors of the two turbine templates.

The templates are read with ``tomllib`` directly (the template loader is not under test here).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from dlcrunner.aero import BladeAerodynamics, blade_aerodynamics

TEMPLATES = Path(__file__).resolve().parents[2] / "dlcrunner" / "templates"


def load_template(name: str) -> dict:
    with (TEMPLATES / f"{name}.toml").open("rb") as stream:
        return tomllib.load(stream)


def template_blade(template: dict) -> BladeAerodynamics:
    rotor = template["rotor"]
    blade = template["blade"]
    return blade_aerodynamics(
        blade["span"],
        blade["chord"],
        blade["twist"],
        blade["airfoil"],
        template["airfoils"],
        rotor["n_blades"],
        rotor["tip_radius"],
        rotor["hub_radius"],
    )


@pytest.fixture(scope="session")
def nrel_5mw_template() -> dict:
    return load_template("nrel_5mw")


@pytest.fixture(scope="session")
def windpact_template() -> dict:
    return load_template("windpact_1.5mw")


@pytest.fixture(scope="session")
def nrel_5mw_blade(nrel_5mw_template) -> BladeAerodynamics:
    return template_blade(nrel_5mw_template)


@pytest.fixture(scope="session")
def windpact_blade(windpact_template) -> BladeAerodynamics:
    return template_blade(windpact_template)
