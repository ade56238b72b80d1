"""The converter of the public turbine data into dlcrunner templates (``tools/convert_turbine_data.py``).

One module per part of a template: :mod:`.rotor` (rotor, blade, airfoils, tower),
:mod:`.drivetrain`, :mod:`.generator`, :mod:`.control` (control, frequency support, wind, grid,
plant, solver) with :mod:`.aerodynamics` for the steady BEM figures; :mod:`.sources` reads the
files, :mod:`.constants` holds the values that are not in them, :mod:`.template` puts the parts
together and :mod:`dlcrunner.io.toml_text` writes the TOML.
"""
