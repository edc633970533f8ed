"""Bad input to ``cyclimb moments`` and ``cyclimb reach``: exit 2, one line, no traceback.

Every case asserts the exit status, a single stderr line naming the input, no traceback and
nothing on stdout (so a pipe into a file gets no half-written table). The data-table cases
point ``CYCLIMB_DATA`` at a copy of ``data/`` with one cell or row spoiled. A few cases run
the installed ``cyclimb`` script, which must print no warning either.
"""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from cyclimb import io
from cyclimb.app.cli import main
from tests.app.capture import run_main

NUMERIC_FLAGS = ["--rpm", "--accel", "--saddle", "--mu", "--height", "--mass", "--force",
                 "--crank", "--hip-offset", "--angles"]
NEVER_VALID = ["1e308", "nan", "inf", "-inf", "abc", ""]


def run(argv):
    return run_main(main, argv)


def assert_rejected(argv, *words):
    code, out, err = run(argv)
    assert code == 2, (argv, code, err)
    assert out == "", out
    assert err.count("\n") == 1 and err.endswith("\n"), err
    assert "Traceback" not in err
    for w in words:
        assert w in err, (w, err)
    return err


@pytest.mark.parametrize("value", NEVER_VALID)
@pytest.mark.parametrize("flag", NUMERIC_FLAGS)
def test_every_numeric_flag_refuses_values_no_range_allows(flag, value):
    assert_rejected(["moments", flag, value])


@pytest.mark.parametrize("argv,words", [
    (["reach", "--angles", "0"], ["--angles", "n_angles=0", "[4, 3600]"]),
    (["reach", "--angles", "-1"], ["--angles", "n_angles=-1"]),
    (["reach", "--angles", "3"], ["--angles", "n_angles=3"]),
    (["reach", "--angles", "1.5"], ["--angles", "'1.5' is not an integer"]),
    (["moments", "--angles", "3"], ["--angles", "n_angles=3"]),
    (["moments", "--angles", "2000000"], ["--angles", "n_angles=2000000", "[4, 3600]"]),
    (["moments", "--angles", "3601"], ["--angles", "n_angles=3601"]),
    (["moments", "--saddle", "1e-300"], ["saddle_pct=1e-300", "below the crank circle",
                                         "34.95 %"]),  # hip_to_pedal: hypot(l_x, 2 l_c) / L
    (["moments", "--saddle", "14", "--saddle-definition", "vertical"],
     ["saddle_pct=14", "l_y > l_c", "14.83 %"]),  # vertical: l_c / L
    (["moments", "--saddle", "23", "--saddle-definition", "hypotenuse"],
     ["saddle_pct=23", "above 23.71 %"]),
    (["moments", "--saddle", "0"], ["saddle_pct=0", "(0, 200]"]),
    (["moments", "--saddle", "100"], ["Reachable range under these options: 34.95-99.46 %"]),
    (["moments", "--rpm", "0"], ["rpm=0 is outside the allowed range (0, 300] rpm"]),
    (["moments", "--height", "2.5"], ["H=2.5 is outside the allowed range [1.2, 2.2] m"]),
    (["moments", "--model", "printed", "--foot-reference", "vertical"], ["equations fix it"]),
    (["moments", "--model", "guessed"], ["--model", "invalid choice: 'guessed'"]),
    (["moments", "--knee-branch", "both"], ["--knee-branch", "invalid choice"]),
    (["moments", "--no-such-flag"], ["unrecognized arguments: --no-such-flag"]),
    (["reach", "--rpm", "64"], ["unrecognized arguments: --rpm 64"]),
    (["launch"], ["invalid choice: 'launch'"]),
    ([], ["the following arguments are required: command"]),
])
def test_edge_cases_exit_2_with_one_line(argv, words):
    assert_rejected(argv, *words)


def test_reach_states_the_physical_lower_bound():
    code, out, err = run(["reach"])
    assert code == 0 and err == ""
    assert "reachable saddle height: 34.95-99.46 %" in out  # consistent default: hip_to_pedal
    assert "physical lower bound: 34.95 %" in out


def test_moments_accepts_the_bounds_of_the_range():
    code, out, _ = run(["moments", "--angles", "4"])
    assert code == 0 and len(out.splitlines()) == 5
    code, out, _ = run(["moments", "--angles", "3600", "--saddle", "75"])
    assert code == 0 and len(out.splitlines()) == 3601


# ------------------------------------------------------------------------ data tables
@pytest.fixture
def data_copy(tmp_path, monkeypatch):
    """A copy of data/ that CYCLIMB_DATA points at, with the table caches cleared."""
    dest = tmp_path / "data"
    shutil.copytree(io.data_dir(), dest)
    monkeypatch.setenv("CYCLIMB_DATA", str(dest))
    caches = (io.table4_1, io.drillis_contini, io.anthropometry_table)
    for c in caches:
        c.cache_clear()
    yield dest
    for c in caches:
        c.cache_clear()


def spoil(path: Path, old: str, new: str):
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))


@pytest.mark.parametrize("command", ["moments", "reach"])
@pytest.mark.parametrize("name,old,new,words", [
    ("table4_1_parameters.csv", "l_x,0.212", "l_x,nan",
     ["table4_1_parameters.csv line 5 (l_x)", "value='nan'", "finite"]),
    ("table4_1_parameters.csv", "l_c,0.170", "l_c,", ["line 4 (l_c)", "value=''"]),
    ("table4_1_parameters.csv", "l_x,0.212", "l_x,5", ["table4_1_parameters.csv", "l_x=5",
                                                      "[-1, 1] m"]),
    ("table4_1_parameters.csv", "hip_offset_horizontal,l_x,0.212,m,Table 4.1 row 4,"
     "hip to crank axis; sign as in eq. 3.17a (hip at +l_x)\n", "",
     ["table4_1_parameters.csv", "no row for symbol(s) l_x"]),
    ("table4_1_parameters.csv", "rider_mass,M_R", "rider_mass,H",
     ["table4_1_parameters.csv line 3", "symbol 'H' appears twice"]),
    ("drillis_contini_lengths.csv", "thigh,0.245", "thigh,abc",
     ["drillis_contini_lengths.csv line 2 (thigh)", "length_fraction_of_height='abc'"]),
    ("drillis_contini_lengths.csv", "shank,0.246", "shank,1.5", ["line 3 (shank)", "(0, 1]"]),
    ("anthropometry.csv", "winter2009,shank,0.0465", "winter2009,shank,",
     ["anthropometry.csv line 3 (shank)", "mass_fraction=''"]),
    ("anthropometry.csv", "winter2009,thigh,0.100,0.433", "winter2009,thigh,0.100,-inf",
     ["anthropometry.csv line 4 (thigh)", "com_fraction_from_proximal='-inf'"]),
])
def test_bad_data_table_names_file_line_and_value(data_copy, command, name, old, new, words):
    spoil(data_copy / name, old, new)
    assert_rejected([command], *words)


@pytest.mark.parametrize("name,content,words", [
    ("anthropometry.csv", "", ["anthropometry.csv: not a readable CSV table"]),
    ("anthropometry.csv", 'a,b\n"x,1\n', ["anthropometry.csv: not a readable CSV table"]),
    ("drillis_contini_lengths.csv", None, ["drillis_contini_lengths.csv not found"]),
    ("table4_1_parameters.csv", None, ["table4_1_parameters.csv not found"]),
])
def test_missing_or_unreadable_data_table(data_copy, name, content, words):
    if content is None:
        (data_copy / name).unlink()
    else:
        (data_copy / name).write_text(content)
    assert_rejected(["moments"], *words)


# ------------------------------------------------------------------ the installed script
def _script():
    path = Path(sys.executable).parent / "cyclimb"
    if not path.exists():
        pytest.skip("the cyclimb script is not installed in this environment")
    return path


@pytest.mark.subprocess
@pytest.mark.parametrize("argv", [
    ["reach"], ["reach", "--model", "printed"], ["reach", "--hip-offset", "0"],
    ["reach", "--angles", "4"],
    ["reach", "--model", "printed", "--quadratic-constant", "eq3.39"],
    ["reach", "--saddle-definition", "hypotenuse", "--hip-offset", "1"],
    ["moments", "--saddle", "80", "--rpm", "130", "--accel", "5"],
])
def test_installed_script_prints_no_warning(argv):
    proc = subprocess.run([str(_script()), *argv], capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr


@pytest.mark.subprocess
def test_installed_script_bad_input_is_one_line():
    proc = subprocess.run([str(_script()), "moments", "--angles", "2000000"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and "n_angles=2000000" in proc.stderr


@pytest.mark.parametrize("old,new,words", [
    ("thesis_cadence_recreation,thesis,recreation,cadence_rpm,64,",
     "thesis_cadence_recreation,thesis,recreation,cadence_rpm,abc,",
     ["bikefit_rules.csv line 2 (thesis_cadence_recreation)", "low='abc'"]),
    ("thesis_cadence_recreation,thesis,recreation,cadence_rpm,64,64,",
     "thesis_cadence_recreation,thesis,recreation,cadence_rpm,64,inf,",
     ["bikefit_rules.csv line 2", "high='inf'"]),
])
def test_fit_names_a_bad_bikefit_rule(data_copy, old, new, words):
    spoil(data_copy / "bikefit_rules.csv", old, new)
    assert_rejected(["fit", "--height", "1.8", "--mass", "80"], *words)


# ------------------------------------------------------------------ where output goes
class _FullStream:
    """A standard output on a full disk: every write fails with ENOSPC."""

    def write(self, text):
        raise OSError(28, "No space left on device")

    def flush(self):
        pass


@pytest.mark.parametrize("argv", [["moments"], ["reach"], ["moments", "--help"],
                                  ["fit", "--height", "1.8", "--mass", "80"]])
def test_full_stdout_is_one_line_exit_1(argv, monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdout", _FullStream())
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 1
    assert err == f"cyclimb {argv[0]}: error: cannot write to standard output: No space left " \
                  f"on device\n"


@pytest.mark.parametrize("target,words", [
    ("/dev/null", ["--plot cannot write /dev/null: it exists and is a device"]),
    ("{tmp}", ["it exists and is a folder"]),
    ("{tmp}/no/such/fit.png", ["folder", "no/such does not exist"]),
])
def test_fit_plot_refuses_what_is_not_a_file(tmp_path, target, words):
    target = target.format(tmp=tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    code, out, err = run(["fit", "--height", "1.8", "--mass", "80", "--plot", target])
    assert code == 2 and "Traceback" not in err and err.count("\n") == 1, err
    for w in words:
        assert w in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == before
    assert Path("/dev/null").is_char_device()


@pytest.mark.subprocess
def test_installed_script_on_a_full_stdout():
    script = Path(sys.executable).parent / "cyclimb"
    with open("/dev/full", "w") as full:
        proc = subprocess.run([str(script), "reach"], stdout=full, stderr=subprocess.PIPE,
                              text=True, timeout=120)
    assert proc.returncode == 1, proc.stderr
    assert proc.stderr == ("cyclimb reach: error: cannot write to standard output: No space "
                           "left on device\n")


@pytest.mark.subprocess
def test_installed_script_with_stdout_closed():
    script = Path(sys.executable).parent / "cyclimb"
    proc = subprocess.run(["sh", "-c", f"'{script}' reach >&-"], stderr=subprocess.PIPE,
                          text=True, timeout=120)
    assert proc.returncode == 1
    assert proc.stderr == "cyclimb reach: error: cannot write to standard output: it is closed\n"
