"""flake8 on this package through the pinned ament linter, with the project's settings (120 columns)."""
from pathlib import Path

import pytest
from ament_flake8.main import main_with_errors

PACKAGE = Path(__file__).resolve().parents[1]


@pytest.mark.linter
def test_flake8():
    rc, errors = main_with_errors(argv=["--linelength", "120", str(PACKAGE)])
    assert rc == 0, f"{len(errors)} flake8 errors:\n" + "\n".join(errors)
