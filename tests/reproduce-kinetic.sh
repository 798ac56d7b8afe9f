#!/bin/sh
# The checks of the paper's Figs 4-9 (reproduce/figNN/checks) inside
# `make check`: they take a fraction of a second.  Figures are not drawn
# here (GNUPLOT empty); `make reproduce-figNN` draws them.
set -u
: "${COUETTE:?}" "${top_srcdir:?}"
out=${top_builddir_tests:-.}/reproduce-kinetic.out
rm -rf "$out"
mkdir -p "$out"
srcdir=$(cd "$top_srcdir" && pwd)
status=0
for fig in fig04 fig05 fig06 fig07 fig08 fig09; do
  COUETTE=$COUETTE GNUPLOT= REPRODUCE_MODE=quick REPRODUCE_OUT=$out \
    srcdir=$srcdir sh "$srcdir/reproduce/$fig/checks" || status=1
done
exit $status
