"""JSON-schema validators, loaded without the slow optional "iri" format checker.

jsonschema imports ``rfc3987_syntax`` when it is installed (the environment has it through
``jsonschema[format-nongpl]``, which jupyter-events requires); rfc3987-syntax 1.1.0
compiles 38 lark grammars at import, about 1 s (python-jsonschema/jsonschema#1392,
#1521), paid by every Snakemake start because the Snakefile validates the config. The
project's schemas check no ``format`` (a `draft202012` validator checks formats only when
given a format checker), so that module is kept from loading while jsonschema is first
imported; afterwards ``import rfc3987_syntax`` works as usual. nbformat (papermill,
jupytext) imports jsonschema too, so the notebook steps load them the same way
(:mod:`cyclimb.app.notebook_engine`).
"""

from __future__ import annotations

import sys
from collections.abc import Mapping

__all__ = ["draft202012", "import_jsonschema"]


def import_jsonschema():
    """``import jsonschema`` without its optional rfc3987-syntax checker; returns the module.

    Call it before anything imports nbformat (papermill, jupytext), which imports
    jsonschema: the first import decides.
    """
    if "jsonschema" in sys.modules or "rfc3987_syntax" in sys.modules:
        import jsonschema

        return jsonschema
    sys.modules["rfc3987_syntax"] = None  # "import rfc3987_syntax" raises ImportError
    try:
        import jsonschema
    finally:
        del sys.modules["rfc3987_syntax"]
    return jsonschema


def draft202012(schema: Mapping):
    """A ``jsonschema.Draft202012Validator`` for ``schema`` (no format checking)."""
    return import_jsonschema().Draft202012Validator(schema)
