"""Section 9's headline and margins: each near mode once, no 69 118 % margin."""

from dlcrunner.report.sections.modes import margin_text, near_harmonics_reading


def test_a_mode_near_a_harmonic_on_every_drivetrain_is_named_once():
    near = [(mode, "6P", gearbox) for gearbox in ("rigid", "2dof", "4dof") for mode in ("edge", "flap")]
    near.append(("drivetrain 1st torsion", "6P", "2dof"))
    text = near_harmonics_reading(20, near, 3)
    assert text.count("edge near 6P") == 1 and "edge near 6P (every drivetrain)" in text
    assert "drivetrain 1st torsion near 6P (2dof)" in text
    assert "3 come within 10 %" in text


def test_a_margin_far_above_the_harmonic_is_a_ratio_not_a_percentage():
    assert margin_text(0.185, "1P") == "18.5"
    # a gearbox mode at 1400 Hz against 6P at 2.02 Hz: 69 118 % would say nothing
    assert margin_text(1400.0 / 2.0226 - 1.0, "6P") == "f = 692 × 6P"
