#!/usr/bin/env bash
# The test command: sets the project up if needed (from nothing on a bare
# machine), then runs the whole test suite. Extra arguments go to pytest.
set -eo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
bash scripts/setup.sh
# shellcheck disable=SC1091
source scripts/env.sh
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
exec python -m pytest -q -p no:cacheprovider tests "$@"
