"""Run a command-line ``main`` in this process and capture what it says."""

import contextlib
import io


def run_main(main, argv):
    """``main(argv)`` with stdout and stderr captured: ``(exit code, stdout, stderr)``; an
    argparse error (``SystemExit``) gives its code like any other exit."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse errors
            code = exc.code
    return code, out.getvalue(), err.getvalue()
