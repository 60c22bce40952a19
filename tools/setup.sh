#!/usr/bin/env bash
# One idempotent setup step: Debian ROS 1 packages, a Python venv with the pinned packages,
# a catkin workspace, and a build of the package with its tests. A second run with nothing
# changed takes seconds.
#
# The venv is .venv in the clone; the catkin workspace is outside the clone (its folder is
# printed by tools/workspace_dir.sh), its src/hybrid_local_planner a link to the clone. A
# workspace left inside the clone by older versions of this setup (.ws) is removed.
#
# Environment:
#   HLP_WORKSPACE_ROOT folder that holds the catkin workspaces (see tools/workspace_dir.sh)
#   HLP_SKIP_APT=1     do not check or install Debian packages (you installed them yourself)
#   HLP_JOBS=N         parallel build jobs (default: number of cores)
#   HLP_SYSTEM_PYTHON  the interpreter Debian's ROS modules belong to (default /usr/bin/python3)
set -Eeuo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
VENV="$REPO/.venv"
SYSTEM_PYTHON="${HLP_SYSTEM_PYTHON:-/usr/bin/python3}"
JOBS="${HLP_JOBS:-$(nproc 2>/dev/null || echo 2)}"
STEP="starting"

say() { printf '[setup] %s\n' "$*"; }
die() {
  printf '[setup] FAILED: %s\n' "$1" >&2
  [ -n "${2:-}" ] && printf '[setup] how to fix: %s\n' "$2" >&2
  exit 1
}
WS="$(bash "$REPO/tools/workspace_dir.sh" "$REPO")" || die "cannot choose the catkin workspace folder (see above)" \
  "set HOME, or HLP_WORKSPACE_ROOT to an absolute folder outside the clone"
case "$WS/" in
  "$REPO/"*) die "the catkin workspace $WS would lie inside the clone $REPO" \
    "set HLP_WORKSPACE_ROOT to a folder outside the clone: rosrun searches the package folder and would find the workspace inside it" ;;
esac
trap 'die "step \"$STEP\" exited with an error (see the output above)" "fix the cause shown above and run the same command again; setup resumes where it stopped"' ERR

# --- 1. Debian packages -----------------------------------------------------------------------
STEP="Debian packages"
if [ "${HLP_SKIP_APT:-0}" != 1 ]; then
  command -v apt-get >/dev/null 2>&1 && command -v dpkg-query >/dev/null 2>&1 ||
    die "apt-get is not available: this setup installs Debian 12's ROS 1 packages with apt-get" \
        "on another system install the packages in tools/debian-packages.txt (or their equivalents from your ROS Noetic installation) and rerun with HLP_SKIP_APT=1"
  mapfile -t wanted < <(grep -Ev '^\s*(#|$)' "$REPO/tools/debian-packages.txt")
  missing=()
  for pkg in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$pkg")
  done
  if [ "${#missing[@]}" -gt 0 ]; then
    SUDO=""
    if [ "$(id -u)" != 0 ]; then
      command -v sudo >/dev/null 2>&1 || die "installing ${missing[*]} needs root and sudo is not available" \
        "run this setup as root once, or install those packages yourself and rerun"
      SUDO=sudo
    fi
    say "installing ${#missing[@]} Debian packages: ${missing[*]}"
    $SUDO apt-get update -qq || die "apt-get update failed" "check that the Debian package mirrors are reachable"
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" ||
      die "apt-get install failed for: ${missing[*]}" "see the apt output above; on a non-Debian-12 system install them yourself and set HLP_SKIP_APT=1"
  else
    say "Debian packages: all ${#wanted[@]} present"
  fi
fi

# --- 2. Python ---------------------------------------------------------------------------------
STEP="Python check"
[ -x "$SYSTEM_PYTHON" ] || die "$SYSTEM_PYTHON not found" "install Debian's python3 (3.11)"
pyver="$("$SYSTEM_PYTHON" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
[ "$pyver" = "3.11" ] || die "$SYSTEM_PYTHON is Python $pyver; Debian 12's ROS 1 modules need 3.11" \
  "use Debian 12 (bookworm), whose /usr/bin/python3 is 3.11"
"$SYSTEM_PYTHON" -c 'import rospy, catkin_pkg' 2>/dev/null ||
  die "$SYSTEM_PYTHON cannot import rospy/catkin_pkg" "install python3-rospy and python3-catkin-pkg (step 1 does this unless HLP_SKIP_APT=1)"

STEP="Python venv"
venv_base="$("$SYSTEM_PYTHON" -c 'import sys; print(sys.base_prefix)')"
if [ ! -x "$VENV/bin/python" ] || [ "$("$VENV/bin/python" -c 'import sys; print(sys.base_prefix)' 2>/dev/null)" != "$venv_base" ]; then
  say "creating venv $VENV from $SYSTEM_PYTHON (with system site packages)"
  rm -rf "$VENV"
  "$SYSTEM_PYTHON" -m venv --system-site-packages "$VENV"
fi
req_hash="$(sha256sum "$REPO/requirements.txt" | cut -d' ' -f1)"
if [ "$(cat "$VENV/.requirements.sha256" 2>/dev/null)" != "$req_hash" ]; then
  STEP="pip install"
  say "installing pinned Python packages (requirements.txt)"
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r "$REPO/requirements.txt" ||
    die "pip install -r requirements.txt failed" "see the pip output above; PyPI must be reachable"
  echo "$req_hash" > "$VENV/.requirements.sha256"
else
  say "Python packages: up to date"
fi
STEP="Python import check"
"$VENV/bin/python" -c 'import rospy, torch, numpy, gymnasium' ||
  die "the venv cannot import rospy, torch, numpy and gymnasium together" "delete $VENV and run setup again"

# --- 3. catkin workspace and build ------------------------------------------------------------
STEP="catkin workspace"
old_ws="$REPO/.ws"
if [ -e "$old_ws" ] || [ -L "$old_ws" ]; then
  say "removing $old_ws, the workspace older versions of this setup kept inside the clone (the new one: $WS)"
  rm -rf "$old_ws"
fi
mkdir -p "$WS/src"
case "$(cd "$WS" && pwd -P)/" in
  "$REPO/"*) die "the catkin workspace $WS resolves to a folder inside the clone $REPO" \
    "set HLP_WORKSPACE_ROOT to a folder outside the clone" ;;
esac
link="$WS/src/hybrid_local_planner"
if [ "$(readlink "$link" 2>/dev/null)" != "$REPO" ]; then
  rm -rf "$link"
  ln -s "$REPO" "$link"
fi
STEP="catkin build"
say "building (catkin_make, $JOBS jobs)"
export PATH="$VENV/bin:$PATH"
(
  cd "$WS"
  catkin_make --source src --build build -j"$JOBS" \
    -DCATKIN_ENABLE_TESTING=ON -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE="$VENV/bin/python" -DPython3_EXECUTABLE="$VENV/bin/python" \
    > "$WS/build.log" 2>&1 &&
  catkin_make --source src --build build -j"$JOBS" tests >> "$WS/build.log" 2>&1
) || { tail -n 60 "$WS/build.log" >&2; die "the catkin build failed (full log: $WS/build.log)" "fix the compiler error shown above"; }
say "ready: source tools/env.sh to use the workspace ($WS)"
