"""One reachable range: ``cyclimb reach``, ``cyclimb moments --saddle``, ``--help`` and the
pipeline's config check state and enforce the same saddle heights for the same options.

Every combination of every option, for both models, is checked at 12 crank angles (the range
depends on the angle grid; both commands take the same ``--angles``); the default options
also at the default 72 angles that ``--help`` and the config check use.
"""

import itertools
import re

import pytest

from cyclimb.app import config_check
from cyclimb.app.cli import main
from cyclimb.app.config_schema import ConfigError
from cyclimb.model import usable_saddle
from cyclimb.model.params import MODELS, OPTION_CHOICES, PRINTED_FIXED, Options
from tests.app.capture import run_main


def _combinations():
    for model in MODELS:
        names = [n for n in OPTION_CHOICES if not (model == "printed" and n in PRINTED_FIXED)]
        for values in itertools.product(*(OPTION_CHOICES[n] for n in names)):
            yield model, dict(zip(names, values, strict=True))


COMBINATIONS = list(_combinations())
GEOMETRY = {"consistent": ("saddle_definition", "foot_reference", "knee_branch",
                           "anthropometry", "com_location"),
            "printed": ("saddle_definition", "knee_branch", "quadratic_constant",
                        "anthropometry")}
"""Options that can move the range (segment lengths, closure condition); the combinations
over these run in the default suite, every combination of every option with ``slow``."""


def _marks(model, chosen):
    others = {n: v for n, v in chosen.items() if n not in GEOMETRY[model]}
    first = all(OPTION_CHOICES[n][0] == v for n, v in others.items())
    return () if first else (pytest.mark.slow,)


def _argv(model, chosen, angles):
    flags = [f"--{n.replace('_', '-')}={v}" for n, v in chosen.items()]
    return ["--model", model, "--angles", str(angles), *flags]


def _reach_line(out):
    return re.search(r"^reachable saddle height: (.*?) \(", out, re.M).group(1)


def test_every_combination_is_covered():
    assert len(COMBINATIONS) == 2**7 * 3 + 3 * 2**3  # consistent: all 8 options; printed: 4


@pytest.mark.parametrize("model,chosen", [
    pytest.param(m, c, id="-".join([m, *c.values()]), marks=_marks(m, c))
    for m, c in COMBINATIONS])
def test_reach_and_moments_agree(model, chosen):
    usable = usable_saddle(model, Options(**chosen).resolve(model), n_angles=12)
    argv = _argv(model, chosen, 12)
    code, out, err = run_main(main, ["reach", *argv])
    assert code == 0, err
    assert _reach_line(out) == str(usable)
    assert usable.intervals, "the Table 4.1 rider reaches some height under every option"
    lo, hi = usable.intervals[0][0], usable.intervals[-1][1]
    for outside in (lo - 0.05, hi + 0.05):
        code, out, err = run_main(main, ["moments", *argv, "--saddle", f"{outside:.4f}"])
        assert code == 2 and out == ""
        assert f"Reachable range under these options: {usable}" in err, err
    code, out, err = run_main(main, ["moments", *argv, "--saddle", f"{(lo + hi) / 2:.4f}"])
    assert code == 0 and len(out.splitlines()) == 13, err


@pytest.mark.parametrize("model", MODELS)
def test_help_and_config_check_state_the_default_range(model, capsys):
    usable = usable_saddle(model, Options().resolve(model))
    with pytest.raises(SystemExit):
        main(["moments", "--help"])
    assert f"{model} {usable}" in " ".join(capsys.readouterr().out.split())
    code, out, _ = run_main(main, ["reach", "--model", model])
    assert code == 0 and _reach_line(out) == str(usable)
    reach = config_check._Reach(72)
    assert reach.range(model, Options().resolve(model)) == usable
    config = {"models": [model], "figures": {"saddle_pct": 75.0},
              "sweep": {"saddle_pct": [round(usable.intervals[-1][1] + 0.1, 1)]}}
    with pytest.raises(ConfigError, match=re.escape(f"{model}: {usable}")):
        config_check._check_saddle_heights(config, reach)
    config["sweep"]["saddle_pct"] = [round(usable.intervals[0][0] - 0.1, 1)]
    with pytest.raises(ConfigError, match=re.escape(f"{model}: {usable}")):
        config_check._check_saddle_heights(config, reach)
    config["sweep"]["saddle_pct"] = [round(sum(usable.intervals[0]) / 2, 1)]
    config_check._check_saddle_heights(config, reach)
