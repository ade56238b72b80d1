"""Load-case tables: expansion, ranges, seeds and job identity."""

import hashlib
import math

import pytest

from dlcrunner.campaign import Job, expand_tables, jobs_frame, read_table, turbulence_seed
from dlcrunner.config import SimulationCase
from dlcrunner.errors import InputError
from dlcrunner.wind import normal_turbulence_sigma

HEADER = "dlc,wind_speed,seeds,duration,analysis"


def write(tmp_path, text, name="table.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def jobs_of(tmp_path, text, name="table.csv"):
    return read_table(write(tmp_path, text, name))


def test_row_expands_to_the_product_of_its_lists(tmp_path):
    jobs = jobs_of(
        tmp_path, "dlc,wind_speed,seeds,duration,analysis,controller\n1.2,4;6;8,2,600,fatigue,baseline;inertial\n"
    )
    assert len(jobs) == 3 * 2 * 2


def test_every_list_column_multiplies_the_job_count(tmp_path):
    text = (
        "dlc,wind_speed,seeds,duration,analysis,ti,event_size,controller,gearbox,grid.M\n"
        "1.2,8;10,3,200,ultimate,0.1;0.2,0;0.04;0.08,baseline;droop,rigid;2dof;4dof,8;10\n"
    )
    assert len(jobs_of(tmp_path, text)) == 2 * 3 * 2 * 3 * 2 * 3 * 2


def test_range_of_whole_numbers_includes_the_stop(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,4:2:24,1,600,fatigue\n")
    assert [job.case["wind_speed"] for job in jobs] == [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]


def test_range_with_a_fractional_step_is_exact(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,7.5:2.5:15,1,600,fatigue\n")
    assert [job.case["wind_speed"] for job in jobs] == [7.5, 10.0, 12.5, 15.0]


def test_range_stop_within_tolerance_is_included(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,4:2:23.9999999999,1,600,fatigue\n")
    assert jobs[-1].case["wind_speed"] == 24.0 and len(jobs) == 11


def test_range_stop_off_the_grid_is_not_reached(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,4:3:12,1,600,fatigue\n")
    assert [job.case["wind_speed"] for job in jobs] == [4.0, 7.0, 10.0]


def test_list_may_mix_values_and_ranges(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,3;4:2:8;25,1,600,fatigue\n")
    assert [job.case["wind_speed"] for job in jobs] == [3.0, 4.0, 6.0, 8.0, 25.0]


def test_defaults_of_optional_columns(tmp_path):
    (job,) = jobs_of(tmp_path, f"{HEADER}\n1.2,8,1,600,fatigue\n")
    assert job.case["ti"] is None and job.case["event_size"] == 0.0 and job.case["event_time"] == 60.0
    assert (job.case["controller"], job.case["gearbox"]) == ("baseline", "2dof")
    assert (job.transient, job.psf, job.probability, job.events_per_year) == (0.0, 1.0, 1.0, False)
    assert (job.description, job.turbulence_class, job.overrides) == ("", None, ())


def test_case_is_accepted_by_simulation_case(tmp_path):
    text = "dlc,wind_speed,seeds,duration,analysis,ti,event_size\n1.2,8,1,600,fatigue,0.1,0.08\n"
    (job,) = jobs_of(tmp_path, text)
    assert SimulationCase.from_dict(job.case).to_dict() == {key: value for key, value in job.case.items()}


def test_turbulence_class_gives_the_ntm_intensity(tmp_path):
    jobs = jobs_of(tmp_path, "dlc,wind_speed,seeds,duration,analysis,turbulence_class\n1.2,6;18,1,600,fatigue,B\n")
    assert [job.case["ti"] for job in jobs] == [
        normal_turbulence_sigma(6.0, "B") / 6.0,
        normal_turbulence_sigma(18.0, "B") / 18.0,
    ]
    assert all(job.turbulence_class == "B" for job in jobs)


def test_probability_in_events_per_year(tmp_path):
    (job,) = jobs_of(tmp_path, f"{HEADER},probability\n1.2,8,1,600,ultimate,2/year\n")
    assert (job.probability, job.events_per_year) == (2.0, True)


def test_probability_as_share_of_the_lifetime(tmp_path):
    (job,) = jobs_of(tmp_path, f"{HEADER},probability\n1.2,8,1,600,fatigue,0.975\n")
    assert (job.probability, job.events_per_year) == (0.975, False)


def test_template_key_column_is_parsed_like_set_and_sorted(tmp_path):
    text = (
        "dlc,wind_speed,seeds,duration,analysis,grid.M,control.inertial.H_wt,control.constant_power_region3\n"
        "1.2,8,1,600,ultimate,10,4.5,false\n"
    )
    (job,) = jobs_of(tmp_path, text)
    assert job.overrides == (
        ("control.constant_power_region3", False),
        ("control.inertial.H_wt", 4.5),
        ("grid.M", 10.0),
    )


def test_integer_and_float_of_a_number_key_are_the_same_job(tmp_path):
    first = jobs_of(tmp_path, f"{HEADER},grid.M\n1.2,8,1,600,ultimate,10\n", "a.csv")
    second = jobs_of(tmp_path, f"{HEADER},grid.M\n1.2,8,1,600,ultimate,10.0\n", "b.csv")
    assert first[0].job_id == second[0].job_id


def test_empty_template_key_cell_means_not_set(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER},grid.M\n1.2,8,1,600,ultimate,\n1.2,8,1,600,ultimate,10\n")
    assert [job.overrides for job in jobs] == [(), (("grid.M", 10.0),)]


def test_template_key_list_expands(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER},control.inertial.H_wt\n1.2,8,1,600,ultimate,2;4;6\n")
    assert [job.overrides for job in jobs] == [(("control.inertial.H_wt", value),) for value in (2.0, 4.0, 6.0)]


def test_readable_job_name(tmp_path):
    text = (
        "dlc,wind_speed,seeds,duration,analysis,event_size,controller,gearbox\n"
        "1.2-FS,7.5,3,200,ultimate,0.08,inertial,4dof\n"
    )
    assert jobs_of(tmp_path, text)[2].name == "dlc1.2-FS_ws07.5_s03_ev0.08_inertial_4dof"


def test_job_name_shows_template_keys(tmp_path):
    (job,) = jobs_of(tmp_path, f"{HEADER},control.inertial.H_wt\n1.2,8,1,600,ultimate,6\n")
    assert job.name.endswith("_control.inertial.H_wt=6")


def test_job_name_writes_huge_and_tiny_values_with_an_exponent(tmp_path):
    # issue 23: control.inertial.H_wt=1e300 put a 301-digit number in the job name; 2e-9 read 0
    header = f"{HEADER},generator.apparent_power,control.max_torque_rate"
    (job,) = jobs_of(tmp_path, f"{header}\n1.2,8,1,600,ultimate,1.5e12,2e-9\n")
    assert job.name.endswith("_control.max_torque_rate=2e-09_generator.apparent_power=1.5e+12"), job.name


def test_comment_and_blank_lines_are_ignored(tmp_path):
    text = (
        "# a campaign\n"
        "\n"
        f"{HEADER}\n"
        "# first family\n"
        "1.2,8,1,600,fatigue\n"
        "   \n"
        ",,,,\n"
        "  # indented comment, with, commas\n"
        "1.3,10,2,600,ultimate\n"
    )
    jobs = jobs_of(tmp_path, text)
    assert [(job.dlc, job.source) for job in jobs] == [
        ("1.2", f"{tmp_path / 'table.csv'}:5"),
        ("1.3", f"{tmp_path / 'table.csv'}:9"),
        ("1.3", f"{tmp_path / 'table.csv'}:9"),
    ]


def test_quoted_description_may_hold_commas(tmp_path):
    (job,) = jobs_of(tmp_path, 'dlc,description,wind_speed,seeds,duration,analysis\n1.2,"a, b",8,1,600,fatigue\n')
    assert job.description == "a, b"


# Seeds ---------------------------------------------------------------------------------------


def test_turbulence_seed_follows_the_documented_hash():
    digest = hashlib.sha256(b"1.2|7.500000").digest()
    assert turbulence_seed("1.2", 7.5, 3) == ((int.from_bytes(digest[:8], "big") >> 1) + 3) % 2**63


def test_seed_indices_run_from_1_to_seeds_and_give_the_documented_seeds(tmp_path):
    # issue 23: indices starting at 0 were found only by an unrelated tolerance
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,7.5,3,600,fatigue\n")
    assert [job.seed_index for job in jobs] == [1, 2, 3]
    assert [job.name.split("_")[2] for job in jobs] == ["s01", "s02", "s03"]
    base = int.from_bytes(hashlib.sha256(b"1.2|7.500000").digest()[:8], "big") >> 1
    assert [job.case["seed"] for job in jobs] == [(base + index) % 2**63 for index in (1, 2, 3)]


def test_the_seeds_of_one_case_never_collide():
    # a 31-bit hash per seed index made some of 100 000 seeds of a case always collide
    seeds = [turbulence_seed("1.2", 8.0, index) for index in range(1, 100_001)]
    assert len(set(seeds)) == len(seeds)
    assert all(0 <= seed < 2**63 for seed in seeds)


def test_turbulence_seed_ignores_wind_speed_below_a_micrometre_per_second():
    assert turbulence_seed("1.2", 7.5, 1) == turbulence_seed("1.2", 7.5 + 1e-9, 1)


def test_families_have_independent_seeds():
    assert turbulence_seed("1.2", 8.0, 1) != turbulence_seed("1.2-FS", 8.0, 1)


ROWS = [
    "1.2,4;8,2,600,fatigue,baseline;inertial",
    "1.2-FS,6;8,2,200,ultimate,droop",
    "1.3,8:2:12,3,600,ultimate,baseline",
]


def seeds_by_job_id(jobs):
    return {job.job_id: job.case["seed"] for job in jobs}


def test_seeds_do_not_depend_on_row_order(tmp_path):
    header = "dlc,wind_speed,seeds,duration,analysis,controller\n"
    forward = jobs_of(tmp_path, header + "\n".join(ROWS) + "\n", "forward.csv")
    backward = jobs_of(tmp_path, header + "\n".join(reversed(ROWS)) + "\n", "backward.csv")
    assert seeds_by_job_id(forward) == seeds_by_job_id(backward)


def test_seeds_do_not_depend_on_other_rows(tmp_path):
    header = "dlc,wind_speed,seeds,duration,analysis,controller\n"
    alone = jobs_of(tmp_path, header + ROWS[1] + "\n", "alone.csv")
    together = seeds_by_job_id(jobs_of(tmp_path, header + "\n".join(ROWS) + "\n", "together.csv"))
    assert all(together[job_id] == seed for job_id, seed in seeds_by_job_id(alone).items())


def test_different_wind_speeds_get_different_seeds(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,3:0.5:25,1,600,fatigue\n")
    assert len({job.case["seed"] for job in jobs}) == len(jobs) == 45


def test_seed_indices_get_different_seeds(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,8,6,600,fatigue\n")
    assert len({job.case["seed"] for job in jobs}) == 6


def test_variants_within_a_row_share_the_seed(tmp_path):
    text = (
        "dlc,wind_speed,seeds,duration,analysis,ti,event_size,controller,gearbox,control.inertial.H_wt\n"
        "1.2-FS,7.5,2,200,ultimate,0.1;0.15,0;0.08,baseline;inertial,2dof;4dof,4;6\n"
    )
    jobs = jobs_of(tmp_path, text)
    by_index = {}
    for job in jobs:
        by_index.setdefault(job.seed_index, set()).add(job.case["seed"])
    assert by_index == {index: {turbulence_seed("1.2-FS", 7.5, index)} for index in (1, 2)}


# Job identity --------------------------------------------------------------------------------


def test_job_id_is_stable_across_runs(tmp_path):
    text = (
        "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis\n"
        "1.2-FS,7.5,1,60,5,20,0.08,inertial,2dof,ultimate\n"
    )
    # recorded once; a change means every stored result of a campaign loses its identity
    assert jobs_of(tmp_path, text)[0].job_id == "8edd22a481f7"


def test_job_id_ignores_description_file_and_row(tmp_path):
    first = jobs_of(tmp_path, "dlc,description,wind_speed,seeds,duration,analysis\n1.2,one,8,1,600,fatigue\n", "a.csv")
    second = jobs_of(
        tmp_path,
        "# moved down\n\ndlc,description,wind_speed,seeds,duration,analysis\n1.2,two,8,1,600,fatigue\n",
        "b.csv",
    )
    assert first[0].job_id == second[0].job_id and first[0].source != second[0].source


@pytest.mark.parametrize(
    "changed",
    [
        "1.2,8,1,600,fatigue,,0",  # another transient
        "1.2,8,1,600,fatigue,9,5",  # another template value
        "1.2,8,1,610,fatigue,8,5",  # another duration
    ],
)
def test_job_id_differs_for_different_simulations(tmp_path, changed):
    header = f"{HEADER},grid.M,transient\n"
    reference = jobs_of(tmp_path, header + "1.2,8,1,600,fatigue,8,5\n", "reference.csv")[0]
    assert jobs_of(tmp_path, header + changed + "\n", "changed.csv")[0].job_id != reference.job_id


def test_job_ids_are_unique_within_a_row(tmp_path):
    text = (
        "dlc,wind_speed,seeds,duration,analysis,event_size,controller,gearbox\n"
        "1.2,4:2:24,6,600,ultimate,0;0.08,baseline;inertial,rigid;4dof\n"
    )
    jobs = jobs_of(tmp_path, text)
    assert len({job.job_id for job in jobs}) == len(jobs) == 11 * 6 * 2 * 2 * 2


def test_job_id_is_twelve_hex_characters(tmp_path):
    (job,) = jobs_of(tmp_path, f"{HEADER}\n1.2,8,1,600,fatigue\n")
    assert len(job.job_id) == 12 and int(job.job_id, 16) >= 0


def test_same_simulation_in_two_rows_names_both_rows(tmp_path):
    path = write(tmp_path, f"{HEADER},description\n1.2,8,1,600,fatigue,a\n1.2,6;8,1,600,fatigue,b\n")
    with pytest.raises(InputError) as error:
        read_table(path)
    assert f"{path}:2" in str(error.value) and f"{path}:3" in str(error.value)


def test_same_simulation_in_two_files_names_both_rows(tmp_path):
    first = write(tmp_path, f"{HEADER}\n1.2,8,1,600,fatigue\n", "first.csv")
    second = write(tmp_path, f"# comment\n{HEADER}\n1.2,8,1,600,ultimate\n", "second.csv")
    with pytest.raises(InputError) as error:
        expand_tables([first, second])
    assert f"{first}:2" in str(error.value) and f"{second}:3" in str(error.value)


def test_expand_tables_keeps_file_then_row_order(tmp_path):
    first = write(tmp_path, f"{HEADER}\n1.3,8,1,600,fatigue\n1.2,8,1,600,fatigue\n", "first.csv")
    second = write(tmp_path, f"{HEADER}\n1.1,8,1,600,fatigue\n", "second.csv")
    assert [job.dlc for job in expand_tables([first, second])] == ["1.3", "1.2", "1.1"]


def test_job_is_hashable_by_its_id(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER}\n1.2,8;10,1,600,fatigue\n")
    assert len(set(jobs)) == 2 and isinstance(jobs[0], Job)


# Job matrix ----------------------------------------------------------------------------------


def test_jobs_frame_has_one_row_per_job_and_the_documented_columns(tmp_path):
    jobs = jobs_of(tmp_path, f"{HEADER},grid.M\n1.2,8;10,1,600,fatigue,\n1.2-FS,8,1,600,ultimate,10\n")
    frame = jobs_frame(jobs)
    expected = [
        "job_id", "name", "dlc", "wind_speed", "seed", "ti", "event_size", "event_time", "controller",
        "gearbox", "duration", "transient", "analysis", "psf", "probability", "events_per_year", "grid.M",
    ]  # fmt: skip
    assert set(expected) <= set(frame.columns) and len(frame) == 3
    assert list(frame["job_id"]) == [job.job_id for job in jobs]


def test_jobs_frame_leaves_unset_template_keys_nan(tmp_path):
    frame = jobs_frame(jobs_of(tmp_path, f"{HEADER},grid.M\n1.2,8,1,600,fatigue,\n1.2-FS,8,1,600,ultimate,10\n"))
    assert math.isnan(frame["grid.M"][0]) and frame["grid.M"][1] == 10.0


def test_jobs_frame_shows_the_template_class_as_nan_ti(tmp_path):
    frame = jobs_frame(jobs_of(tmp_path, f"{HEADER},ti\n1.2,8,1,600,fatigue,\n1.2,8,1,600,fatigue,0.1\n"))
    assert math.isnan(frame["ti"][0]) and frame["ti"][1] == 0.1


def test_job_survives_pickling_for_the_workers(tmp_path):
    import pickle

    (job,) = jobs_of(tmp_path, f"{HEADER},grid.M\n1.2,8,1,600,fatigue,10\n")
    assert pickle.loads(pickle.dumps(job)) == job
