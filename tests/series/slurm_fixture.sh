#!/usr/bin/env bash
# The ctest fixture of the Slurm tests. setup: start the local cluster unless one is running,
# and leave a stamp when this fixture started it. cleanup: stop it only if the stamp says so, so a
# cluster that .ci/run or a developer started stays up.
# Usage: slurm_fixture.sh setup|cleanup SLURM_LOCAL_SH CLUSTER_DIR STAMP
set -euo pipefail
action="$1" script="$2" dir="$3" stamp="$4"
case "$action" in
  setup)
    if "$script" status --dir "$dir" >/dev/null 2>&1; then
      echo "slurm fixture: a cluster is running in $dir; using it"
      rm -f "$stamp"
    else
      "$script" start --dir "$dir"
      touch "$stamp"
    fi
    ;;
  cleanup)
    if [[ -e "$stamp" ]]; then
      "$script" stop --dir "$dir"
      rm -f "$stamp"
    else
      echo "slurm fixture: the cluster was not started here; left running"
    fi
    ;;
  *)
    echo "usage: $0 setup|cleanup SLURM_LOCAL_SH CLUSTER_DIR STAMP" >&2
    exit 2
    ;;
esac
