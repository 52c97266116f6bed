# Source me:  source scripts/env.sh
# Sets up the project if needed (idempotent, fast when nothing changed), then
# activates .venv and the colcon workspace so that `python scripts/...` and every
# node executable (ros2_ws/install/<pkg>/lib/<pkg>/<exe>) work.
_sd2_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if ! bash "$_sd2_root/scripts/setup.sh" --quiet; then
  echo "[env] setup failed" >&2; return 1 2>/dev/null || exit 1
fi
# shellcheck disable=SC1091
source "$_sd2_root/.venv/bin/activate"
# colcon's setup script; it rebuilds AMENT_PREFIX_PATH from the workspace only,
# so the venv prefix (where the wheels' share/<pkg> lives) is appended after it.
_sd2_nounset=0; case $- in *u*) _sd2_nounset=1; set +u;; esac
# shellcheck disable=SC1091
source "$_sd2_root/ros2_ws/install/setup.bash"
[ "$_sd2_nounset" = 1 ] && set -u
export AMENT_PREFIX_PATH="${AMENT_PREFIX_PATH:+$AMENT_PREFIX_PATH:}$VIRTUAL_ENV"
export CMAKE_PREFIX_PATH="${CMAKE_PREFIX_PATH:+$CMAKE_PREFIX_PATH:}$VIRTUAL_ENV"
_sd2_pyver=$("$VIRTUAL_ENV/bin/python" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")' 2>/dev/null)
_sd2_libs="$VIRTUAL_ENV/lib"
for _d in "$VIRTUAL_ENV"/lib/python"$_sd2_pyver"/site-packages/ros_*.libs; do [ -d "$_d" ] && _sd2_libs="$_sd2_libs:$_d"; done
case ":${LD_LIBRARY_PATH:-}:" in *":$VIRTUAL_ENV/lib:"*) ;; *) export LD_LIBRARY_PATH="$_sd2_libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}";; esac
# The wheels' bootstrapper would otherwise re-execute every python once to set the above.
export _ROS_WHEELS_BOOTSTRAP_COMPLETE=1
# DDS traffic stays on this machine unless the user says otherwise.
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export SD2_ROOT="$_sd2_root"
unset _sd2_root _sd2_pyver _sd2_libs _d _sd2_nounset
