"""The non-dominated set and a trial's figures of ``dlc tune`` against hand and brute-force computations."""

import itertools

import numpy as np
import pandas as pd
import pytest

from dlcrunner.post.pareto import non_dominated, trial_figures


def brute_force(benefits, costs):
    """Row i is kept unless some j is >= in every benefit, <= in every cost and differs somewhere."""
    keep = []
    for i in range(len(benefits)):
        dominated = False
        for j in range(len(benefits)):
            ge = all(benefits[j][k] >= benefits[i][k] for k in range(benefits.shape[1]))
            le = all(costs[j][k] <= costs[i][k] for k in range(costs.shape[1]))
            differs = any(benefits[j] != benefits[i]) or any(costs[j] != costs[i])
            dominated |= ge and le and differs
        keep.append(not dominated)
    return np.array(keep)


def test_a_hand_made_front():
    benefits = np.array([[1.0], [2.0], [2.0], [0.5]])
    costs = np.array([[1.0], [3.0], [2.0], [1.0]])
    # row 1 is dominated by row 2 (same benefit, lower cost); row 3 by row 0 (lower benefit, same cost)
    assert non_dominated(benefits, costs).tolist() == [True, False, True, False]


@pytest.mark.parametrize("seed", range(5))
def test_random_sets_agree_with_brute_force(seed):
    rng = np.random.default_rng(seed)
    benefits = rng.integers(0, 4, size=(60, 2)).astype(float)  # small integers: ties and duplicates occur
    costs = rng.integers(0, 4, size=(60, 2)).astype(float)
    np.testing.assert_array_equal(non_dominated(benefits, costs), brute_force(benefits, costs))


def test_trial_figures_by_hand():
    pairs = pd.DataFrame(
        {"job_id": ["s1", "s2"], "baseline_job_id": ["b1", "b2"], "delta_nadir": [0.02, 0.04],
         "delta_rocof_500ms": [0.1, 0.3], "extra_energy": [5.0, 7.0], "rotor_speed_dip": [-0.2, -0.4]}
    )  # fmt: skip
    maxima = {("s1", "lss_torque"): 420.0, ("b1", "lss_torque"): 400.0, ("s2", "lss_torque"): 330.0,
              ("b2", "lss_torque"): 300.0, ("s1", "tower_top_side_moment"): 110.0,
              ("b1", "tower_top_side_moment"): 100.0, ("s2", "tower_top_side_moment"): 90.0,
              ("b2", "tower_top_side_moment"): 100.0}  # fmt: skip
    stats = pd.DataFrame([{"job_id": j, "channel": c, "max": v} for (j, c), v in maxima.items()])
    kpi = pd.DataFrame({"job_id": ["s1", "s2", "b1", "b2"], "min_rotor_speed": [12.0, 11.5, 12.4, 12.0]})
    limits = {"min_rotor_speed": 11.0, "max_torque": 400.0, "max_load_increase": 5.0}
    figures = trial_figures(pairs, stats, kpi, limits)
    expected = {
        "benefit.nadir_lift": 0.03, "benefit.rocof_500ms": 0.2, "benefit.energy_to_nadir": 6.0,
        "cost.lss_torque_max": 25.0, "cost.tower_top_side_moment_max": 0.0, "cost.rotor_speed_dip": 0.3,
        "constraint.min_rotor_speed": 11.0 - 11.5, "constraint.max_torque": 420.0 - 400.0,
        "constraint.max_load_increase": (20 / 400 + 30 / 300) / 2 * 100 - 5.0,  # LSS 7.5 % > tower 0 %
    }  # fmt: skip
    assert figures.keys() == expected.keys()
    for key, value in expected.items():
        assert figures[key] == pytest.approx(value, abs=1e-12), key


def test_ties_are_all_kept():
    benefits = np.array([[1.0, 1.0]] * 3)
    costs = np.array([[2.0]] * 3)
    assert non_dominated(benefits, costs).all()
    assert list(itertools.compress(range(3), non_dominated(benefits, costs))) == [0, 1, 2]
