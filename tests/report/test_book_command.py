"""The Jupyter Book child process loads jsonschema without the rfc3987-syntax grammars."""

from __future__ import annotations

import subprocess
import sys

import pytest

from cyclimb.report import book


@pytest.mark.subprocess
def test_book_child_checks_its_config_without_compiling_the_iri_grammars():
    head, sep, tail = book.BOOK_MAIN.rpartition("main()")
    assert sep and not tail.strip()
    # what the build does first: load the book's configuration module and check a config
    probe = head + (
        "import sys; from jupyter_book.config import validate_yaml; "
        "validate_yaml({'title': 'x'}, raise_on_errors=True); "
        "print('rfc3987_syntax' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"
    with pytest.raises(subprocess.CalledProcessError):  # the check still rejects a bad one
        subprocess.run([sys.executable, "-c", head + (
            "from jupyter_book.config import validate_yaml; "
            "validate_yaml({'title': 1}, raise_on_errors=True)")], capture_output=True,
            check=True)
