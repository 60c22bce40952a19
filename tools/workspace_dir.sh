#!/usr/bin/env bash
# Prints the catkin workspace folder of a clone (default: the clone holding this script).
#
# The workspace lives outside the clone: rosrun searches the package folder with `find -L`,
# so a workspace inside the clone, whose src/ links back to the clone, would be searched
# inside itself and every executable found several times. Each clone gets its own folder,
# named after the clone and a hash of its absolute path, so clones never share a build.
#
# Environment:
#   HLP_WORKSPACE_ROOT  folder that holds the workspaces
#                       (default ${XDG_CACHE_HOME:-$HOME/.cache}/hybrid_local_planner/workspaces)
set -Eeuo pipefail

repo="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)}"
root="${HLP_WORKSPACE_ROOT:-}"
if [ -z "$root" ]; then
  cache="${XDG_CACHE_HOME:-}"
  if [ -z "$cache" ]; then
    [ -n "${HOME:-}" ] || { echo "neither HLP_WORKSPACE_ROOT nor XDG_CACHE_HOME nor HOME is set: cannot place the catkin workspace" >&2; exit 1; }
    cache="$HOME/.cache"
  fi
  root="$cache/hybrid_local_planner/workspaces"
fi
case "$root" in
  /*) ;;
  *) echo "the workspaces' folder '$root' (from HLP_WORKSPACE_ROOT, XDG_CACHE_HOME or HOME) is not an absolute path" >&2; exit 1 ;;
esac
hash="$(printf '%s' "$repo" | sha256sum | cut -c1-12)"
printf '%s/%s-%s\n' "${root%/}" "${repo##*/}" "$hash"
