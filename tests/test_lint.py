"""flake8 and pep257 through the pinned ament linters, on scripts/ and tests/.

Each package lints itself (ros2_ws/src/<pkg>/test/test_flake8.py and
test_pep257.py, what `colcon test` runs) with the same settings.

The configuration is ament's (ament_flake8.ini, the 'ament' pep257 convention)
with two choices that match this code base: lines up to 120 characters, and
multi-line docstrings whose summary sits on the first line (D212 style, so
D213 is off; ament turns off D212 instead: the two are mutually exclusive).
"""
from pathlib import Path

import pytest
from ament_flake8.main import main_with_errors as flake8_main
from ament_pep257.main import main as pep257_main

ROOT = Path(__file__).resolve().parents[1]
PATHS = [str(ROOT / "scripts"), str(ROOT / "tests")]
LINE_LENGTH = "120"


@pytest.mark.linter
def test_flake8():
    rc, errors = flake8_main(argv=["--linelength", LINE_LENGTH, *PATHS])
    assert rc == 0, f"{len(errors)} flake8 errors:\n" + "\n".join(errors)


@pytest.mark.linter
def test_pep257():
    # "--" ends the options: --add-ignore takes several values and would swallow the paths.
    rc = pep257_main(argv=["--add-ignore", "D213", "--", *PATHS])
    assert rc == 0, "pep257 errors (see the output above)"
