#!/usr/bin/env bash
# Fake keepaway_player for trainer tests: checks that a keeper's --policy nn:FILE exists, then waits to be killed.
set -u
policy=
while [ $# -gt 0 ]; do
  case "$1" in
    --policy) policy=$2; shift 2 ;;
    *) shift ;;
  esac
done
case "$policy" in
  nn:*) [ -r "${policy#nn:}" ] || { echo "no policy file ${policy#nn:}" >&2; exit 4; } ;;
esac
exec sleep 600
