"""The steps that write the tables the notebooks show: run through the step contract."""

import importlib
import json

import numpy as np
import pandas as pd
import pytest

from cyclimb.app import pipeline


def _run(step, tmp_path, settings, inputs, outputs) -> int:
    job = tmp_path / "job.json"
    job.write_text(json.dumps({"settings": settings, "input": inputs, "output": outputs}))
    return pipeline.main([step, f"@{job}"])


def _averages(path, offset):
    rows = [{"model": "m", "cadence_rpm": rpm, "accel_m_s2": 0.0, "saddle_pct": s,
             "friction_coeff": 0.0, "knee_mean_abs_Nm": rpm + s + offset}
            for rpm in (50.0, 64.0) for s in (72.0, 75.0)]
    pd.DataFrame(rows).to_csv(path, index=False)
    return str(path)


def test_uq_reference_writes_the_nominal_rider_of_each_model(tmp_path):
    samples = []
    for k, m in enumerate(("consistent", "printed")):
        arr = np.array([(True,), (k == 0,)], dtype=[("reachable_cad", bool)])
        np.save(tmp_path / f"{m}.npy", arr)
        samples.append(str(tmp_path / f"{m}.npy"))
    outputs = {"excluded": str(tmp_path / "excluded.csv"), "nominal": str(tmp_path / "n.csv")}
    settings = {"inputs": "uncertainty_inputs.csv", "models": ["consistent", "printed"],
                "conditions": {"claim_rpm": 64, "sobol_saddle_pct": 75,
                               "cadence_accel_m_s2": 0}}
    inputs = {"samples": samples, "averages": [_averages(tmp_path / "a.csv", 0.0),
                                               _averages(tmp_path / "b.csv", 100.0)]}
    assert _run("uq_reference", tmp_path, settings, inputs, outputs) == 0
    nominal = pd.read_csv(outputs["nominal"])
    assert list(nominal["knee_mean_abs_Nm"]) == [139.0, 239.0]
    excluded = pd.read_csv(outputs["excluded"])
    shares = excluded.groupby("model")["share_undefined_samples"].first()
    assert shares.to_dict() == {"consistent": 0.0, "printed": 0.5}


def test_uq_reference_with_an_unswept_condition_is_one_line_and_writes_nothing(tmp_path,
                                                                              capsys):
    np.save(tmp_path / "s.npy", np.array([(True,)], dtype=[("reachable_cad", bool)]))
    outputs = {"excluded": str(tmp_path / "excluded.csv"), "nominal": str(tmp_path / "n.csv")}
    settings = {"inputs": "uncertainty_inputs.csv", "models": ["printed"],
                "conditions": {"claim_rpm": 80, "sobol_saddle_pct": 75,
                               "cadence_accel_m_s2": 0}}
    inputs = {"samples": [str(tmp_path / "s.npy")],
              "averages": [_averages(tmp_path / "a.csv", 0.0)]}
    assert _run("uq_reference", tmp_path, settings, inputs, outputs) == 1
    assert "cadence_rpm=80" in capsys.readouterr().err
    assert not (tmp_path / "n.csv").exists() and not (tmp_path / "excluded.csv").exists()


@pytest.mark.parametrize("step", ["validation_tables", "claim_tables", "subject_tables",
                                  "uq_reference"])
def test_each_new_step_is_a_function_of_its_module(step):
    module = importlib.import_module(pipeline.module_of(step))
    assert callable(getattr(module, step))
