"""The step contract's runner: ``python -m cyclimb.app.pipeline STEP JOB``.

A job is one JSON object of settings, named inputs and named outputs; a job that is not one,
or a step that does not exist, is refused with one line before any work.
"""

import json

import pandas as pd
import pytest

from cyclimb.app import pipeline


@pytest.mark.parametrize("job,words", [
    ("[1, 2]", "the job is not a JSON object"),
    ("{settings: 1}", "the job is not JSON"),
    ('{"settings": [1]}', "the job's settings is not a JSON object"),
    ('{"inputs": {}}', "unknown keys ['inputs']"),
])
def test_a_bad_job_is_one_line(job, words, capsys, tmp_path):
    assert pipeline.main(["segments", job]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: segments: ") and words in err
    assert list(tmp_path.iterdir()) == []


def test_a_step_writes_its_named_outputs(tmp_path):
    out = tmp_path / "segments.csv"
    job = {"output": {"segments": str(out)}}
    assert pipeline.main(["segments", json.dumps(job)]) == 0
    table = pd.read_csv(out)
    # foot, shank and thigh under each anthropometric table, with positive masses
    assert set(table["segment"]) == {"foot", "shank", "thigh"}
    assert (table["mass_kg"] > 0).all() and len(table) % 3 == 0


def test_threads_reach_the_settings(monkeypatch):
    seen = {}
    monkeypatch.setattr(pipeline, "run", lambda step, s, i, o: seen.update(s))
    assert pipeline.main(["uq_sobol", "{}", "--threads", "3"]) == 0
    assert seen == {"threads": 3}


def test_every_step_names_a_function_of_its_module():
    import importlib

    for step in pipeline.STEPS:
        assert callable(getattr(importlib.import_module(pipeline.module_of(step)), step)), step
    with pytest.raises(ValueError, match="no step 'nope'"):
        pipeline.module_of("nope")
