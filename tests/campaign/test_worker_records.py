"""The worker writes its job's record after its part; the dlc process writes only those a worker could not."""

import json

from dlcrunner.campaign.runner import CampaignOptions, run_campaign
from dlcrunner.campaign.tables import expand_tables

TABLE = (
    "dlc,wind_speed,seeds,duration,transient,event_time,event_size,controller,gearbox,analysis,probability\n"
    "1.2,8;10,1,4,1,2,0,baseline,2dof,fatigue,1.0\n"
)


def test_the_dlc_process_writes_no_record_its_worker_wrote(tmp_path, monkeypatch):
    from dlcrunner.io import campaign

    calls = []
    monkeypatch.setattr(campaign, "write_job_record", lambda path, record: calls.append(path))
    table = tmp_path / "table.csv"
    table.write_text(TABLE)
    jobs = expand_tables([table])
    options = CampaignOptions(turbine="windpact_1.5mw", overrides=(("rotor.model", "table"),))
    records = run_campaign(jobs, tmp_path / "out", options, n_workers=1)
    assert [record["status"] for record in records] == ["done", "done"]
    assert calls == []
    for record in records:
        on_disk = json.loads((tmp_path / "out" / "jobs" / f"{record['job_id']}.json").read_text())
        assert on_disk == {key: value for key, value in record.items() if key != "skipped"}
