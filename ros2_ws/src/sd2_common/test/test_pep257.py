"""pep257 on this package through the pinned ament linter, with the project's settings.

The 'ament' convention, and multi-line docstrings whose summary sits on the
first line (D212 style, so D213 is off).
"""
from pathlib import Path

import pytest
from ament_pep257.main import main

PACKAGE = Path(__file__).resolve().parents[1]


@pytest.mark.linter
def test_pep257():
    # "--" ends the options: --add-ignore takes several values and would swallow the paths.
    rc = main(argv=["--add-ignore", "D213", "--", str(PACKAGE)])
    assert rc == 0, "pep257 errors (see the output above)"
