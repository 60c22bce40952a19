# Source this file to use the built workspace: the venv's Python first on PATH, the catkin
# workspace's devel space sourced. Run tools/setup.sh (or make setup) first.
_hlp_repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ ! -f "$_hlp_repo/.ws/devel/setup.bash" ]; then
  echo "hybrid_local_planner is not built yet: run 'make setup' in $_hlp_repo" >&2
else
  # ROS's setup scripts read unset variables: relax nounset while sourcing them.
  case $- in *u*) _hlp_nounset=1; set +u ;; *) _hlp_nounset=0 ;; esac
  # shellcheck disable=SC1091
  source "$_hlp_repo/.ws/devel/setup.bash"
  [ "$_hlp_nounset" = 1 ] && set -u
  unset _hlp_nounset
  export PATH="$_hlp_repo/.venv/bin:$PATH"
  export HLP_REPO="$_hlp_repo"
fi
unset _hlp_repo
