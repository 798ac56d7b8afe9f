#!/bin/sh
# The checks of the paper's Figs 4-9 (reproduce/figNN/checks) inside
# `make check`: they take a fraction of a second.  Figures are not drawn
# here (GNUPLOT empty); `make reproduce-figNN` draws them.
set -u
: "${COUETTE:?}" "${top_srcdir:?}"
out=$(mktemp -d "${TMPDIR:-/tmp}/couette-kinetic.XXXXXX")
trap 'rm -rf "$out"' EXIT
srcdir=$(cd "$top_srcdir" && pwd)
status=0
for fig in fig04 fig05 fig06 fig07 fig08 fig09; do
  COUETTE=$COUETTE GNUPLOT= REPRODUCE_MODE=quick REPRODUCE_OUT=$out \
    srcdir=$srcdir sh "$srcdir/reproduce/$fig/checks" || status=1
done
exit $status
