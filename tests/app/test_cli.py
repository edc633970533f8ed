"""The command line: CSV on stdout, clear errors, documented options."""

import io as _io
from contextlib import redirect_stderr, redirect_stdout

import pandas as pd
import pytest

from cyclimb.app.cli import main


def run(argv):
    out, err = _io.StringIO(), _io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


def test_moments_writes_the_documented_csv():
    code, out, _ = run(["moments", "--rpm", "64", "--accel", "2", "--saddle", "75",
                        "--model", "consistent"])
    assert code == 0
    df = pd.read_csv(_io.StringIO(out))
    assert list(df.columns[:4]) == ["crank_angle_deg", "ankle_Nm", "knee_Nm", "hip_Nm"]
    assert len(df) == 72 and df.columns.str.endswith("_Nm").sum() == len(df.columns) - 1
    # components add up to the total
    s = (df["knee_torque_Nm"] + df["knee_vertical_Nm"] + df["knee_horizontal_Nm"]
         + df["knee_ankle_Nm"])
    assert (s - df["knee_Nm"]).abs().max() < 1e-3


@pytest.mark.parametrize("argv,message", [
    (["moments", "--saddle", "100"], "Reachable range under these options: 34.95-99.46 %"),
    (["moments", "--saddle", "100", "--saddle-definition", "vertical"],
     "Reachable range under these options: 14.83-82.89 %"),
    (["moments", "--rpm", "0"], "rpm=0 is outside the allowed range (0, 300] rpm"),
    (["moments", "--height", "2.5"], "H=2.5 is outside the allowed range [1.2, 2.2] m"),
    (["moments", "--model", "printed", "--foot-reference", "vertical"], "equations fix it"),
])
def test_bad_input_exits_2_with_one_line_and_no_output(argv, message):
    code, out, err = run(argv)
    assert code == 2 and out == ""
    assert message in err and err.count("\n") == 1


def test_reach_prints_the_range():
    code, out, _ = run(["reach", "--model", "printed"])
    assert code == 0 and "reachable saddle height: 21.78-103.14 %" in out


def test_reach_prints_the_default_reading_and_every_other():
    code, out, _ = run(["reach"])
    assert code == 0
    assert "saddle_definition=hip_to_pedal" in out and "surface of the pedal" in out
    assert "reachable saddle height: 34.95-99.46 %" in out
    rows = {line.split()[0]: line for line in out.splitlines() if line.startswith("  ")}
    assert set(rows) == {"vertical", "hypotenuse", "hip_to_pedal"}
    assert "14.83-82.89 %; closes at 1.00-82.89 %" in rows["vertical"]
    assert "23.71-84.93 %; closes at 18.49-84.93 %" in rows["hypotenuse"]
    assert "the linkage closes at: 23.71-99.46 %" in out
    code, out, _ = run(["reach", "--foot-reference", "horizontal"])
    assert "reachable saddle height: 34.95-72.06 %" in out


def test_help_documents_units_and_defaults(capsys):
    with pytest.raises(SystemExit):
        main(["moments", "--help"])
    text = capsys.readouterr().out
    for piece in ("[rpm]", "[m/s^2]", "[% of l_f+l_s+l_t]", "[N]", "default 64",
                  "consistent=vertical", "printed=fixed to horizontal"):
        assert piece in " ".join(text.split()), piece


def test_help_names_each_option_value_in_the_shared_words(capsys, monkeypatch):
    from cyclimb.model.params import OPTION_CHOICES
    from cyclimb.studies.option_words import OPTION_WORDS, VALUE_WORDS

    monkeypatch.setenv("COLUMNS", "1000")  # one line per option: no break inside a word
    with pytest.raises(SystemExit):
        main(["moments", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    for name, values in OPTION_CHOICES.items():
        assert f"{OPTION_WORDS[name]}:" in text, name
        for v in values:
            assert f"{v} = {VALUE_WORDS[name][v]}" in text, (name, v)
