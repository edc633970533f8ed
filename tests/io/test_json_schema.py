"""The JSON-schema validator loader: validates, and leaves rfc3987_syntax importable."""

import subprocess
import sys

import pytest

SCRIPT = """
import importlib.util, sys, time
from cyclimb.io import json_schema
v = json_schema.draft202012({"type": "object", "properties": {"n": {"type": "integer"}}})
assert v.is_valid({"n": 1}) and not v.is_valid({"n": "one"})
assert "rfc3987_syntax" not in sys.modules  # jsonschema was imported without it
if importlib.util.find_spec("rfc3987_syntax") is not None:
    import rfc3987_syntax  # and it still imports for anyone who wants it
print("ok")
"""


@pytest.mark.subprocess
def test_validator_validates_and_rfc3987_stays_importable():
    # a fresh interpreter: in this one jsonschema may have been imported already
    out = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "ok"
