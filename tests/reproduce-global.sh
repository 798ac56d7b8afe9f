#!/bin/sh
# A fast subset of reproduce/global/checks (`make reproduce-global`)
# inside `make check`, about 5 s of CPU: the regression of the global
# critical e_n of the paper's cell at 33 points (dense row, k_x = 0,
# bracket 0.7 .. 0.8 around it), and the agreement of the least stable
# eigenvalue at 33 and 65 points (dense, e_n = 0.9, k_x = 0).  Tolerances
# and reference values: reproduce/global/global.sh.
set -u
: "${COUETTE:?}" "${top_srcdir:?}"
out=$(mktemp -d "${TMPDIR:-/tmp}/couette-global.XXXXXX")
trap 'rm -rf "$out"' EXIT
srcdir=$(cd "$top_srcdir" && pwd)
export COUETTE srcdir
REPRODUCE_OUT=$out GNUPLOT='' REPRODUCE_MODE=quick
export REPRODUCE_OUT GNUPLOT REPRODUCE_MODE
. "$srcdir/reproduce/lib.sh"
. "$srcdir/reproduce/global/global.sh"
set +e

"$COUETTE" stability --global --scan=critical --kx 0 --en-min 0.7 \
  --en-max 0.8 --print --points 33 $GL_CELL > "$out/crit.txt" 2>&1
check global-critical-dense-cell-33 "dq < t" \
  dq="$(gl_dq "$(gl_get "$out/crit.txt" critical_e_n)" $REF_DENSE)" t=$QTOL
for p in 33 65; do
  "$COUETTE" stability --global --print --points $p --modes 1 --e-n 0.9 \
    --kx 0 $GL_CELL > "$out/s$p.txt" 2>&1
done
check global-converged-dense-33-65 "d < t" \
  d="$(gl_reldiff "$(gl_get "$out/s33.txt" least_stable_re)" \
       "$(gl_get "$out/s65.txt" least_stable_re)")" t=$CONV
finish
