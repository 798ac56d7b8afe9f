# Shared by the reproduction scripts: sourced, not run.
# Environment from reproduce/local.mk: COUETTE, GNUPLOT, REPRODUCE_MODE,
# REPRODUCE_OUT, srcdir.
set -eu
: "${COUETTE:?}" "${REPRODUCE_OUT:?}" "${REPRODUCE_MODE:=quick}" "${srcdir:?}"
GNUPLOT=${GNUPLOT:-}

# check NAME EXPR VAR=VALUE...: one regression check.  EXPR is an awk
# expression in the variables; each check prints one line, and `finish`
# fails the script if any check failed.
repro_failures=0
check () {
  name=$1; expr=$2; shift 2
  args=
  for a in "$@"; do args="$args -v $a"; done
  # shellcheck disable=SC2086
  if awk $args "BEGIN { exit !($expr) }" </dev/null; then
    echo "check $name: ok ($expr; $*)"
  else
    echo "check $name: FAILED ($expr; $*)"
    repro_failures=$((repro_failures + 1))
  fi
}

# value FILE NAME: one scalar from `couette info`.
value () {
  "$COUETTE" info "$1" | awk -v n="$2" -F' = ' '$1 == n { print $2; found = 1 } END { exit !found }'
}

# plot SCRIPT OUTBASE: draw PDF and PNG with gnuplot when it is there.
plot () {
  if [ -z "$GNUPLOT" ]; then
    echo "gnuplot not configured: $2.pdf not drawn (data and checks still made)"
    return 0
  fi
  "$GNUPLOT" -e "outbase='$2'; outdir='$REPRODUCE_OUT'" "$1"
}

finish () {
  if [ "$repro_failures" -ne 0 ]; then
    echo "$repro_failures check(s) FAILED"
    exit 1
  fi
}
