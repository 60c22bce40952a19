# Source this file to use the built workspace: the venv's Python first on PATH, the catkin
# workspace's devel space sourced, HLP_REPO (this clone) and HLP_WORKSPACE (its catkin
# workspace, outside the clone: see tools/workspace_dir.sh) exported. Run tools/setup.sh
# (or make setup) first.
_hlp_repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
if ! _hlp_ws="$(bash "$_hlp_repo/tools/workspace_dir.sh" "$_hlp_repo")"; then
  echo "hybrid_local_planner: cannot tell where the catkin workspace of $_hlp_repo is (see above)" >&2
elif [ ! -f "$_hlp_ws/devel/setup.bash" ]; then
  echo "hybrid_local_planner is not built yet: run 'make setup' in $_hlp_repo" >&2
else
  # ROS's setup scripts read unset variables: relax nounset while sourcing them.
  case $- in *u*) _hlp_nounset=1; set +u ;; *) _hlp_nounset=0 ;; esac
  # shellcheck disable=SC1091
  source "$_hlp_ws/devel/setup.bash"
  [ "$_hlp_nounset" = 1 ] && set -u
  unset _hlp_nounset
  export PATH="$_hlp_repo/.venv/bin:$PATH"
  export HLP_REPO="$_hlp_repo"
  export HLP_WORKSPACE="$_hlp_ws"
fi
unset _hlp_repo _hlp_ws
