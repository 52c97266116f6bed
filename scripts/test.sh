#!/usr/bin/env bash
# The test command: sets the project up if needed (from nothing on a bare
# machine), then runs the tests.
#   bash scripts/test.sh           everything, as CI runs it (.ci/run)
#   bash scripts/test.sh --fast    the unit tier: no node processes, no long simulations, no linters
# Both run tests/ and every package's test/ (what `colcon test` runs per package).
# Extra arguments go to pytest (markers: pytest.ini).
set -eo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
args=()
if [ "${1:-}" = "--fast" ]; then
  shift
  args=(-m "not graph and not slow and not linter")
fi
# shellcheck disable=SC1091
source scripts/env.sh
exec python -m pytest -q -p no:cacheprovider "${args[@]}" tests ros2_ws/src/*/test "$@"
