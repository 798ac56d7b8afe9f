#!/bin/sh
# The quick mode of reproduce/fig01 .. fig03, symstart, instability,
# lifetime and the banded series of fig10 (its symmetric series and fig11
# cost a minute more and are not run here):
# every measurement check of the simulation figures (the paper's claims
# are printed as `claim` lines with their verdict and never fail the
# test; see doc/results-symmetry.md).
# Figures are not drawn here (gnuplot is not needed for make check).
. "$srcdir/tests/testlib.sh"
case $("$COUETTE" simulate --help 2>&1) in
  *"not built"*) echo "couette simulate is not built yet: skipped"; exit 77 ;;
esac
top=$(cd "$top_srcdir" && pwd)
for fig in fig01 fig02 fig03 symstart instability lifetime fig10; do
  if COUETTE="$COUETTE" GNUPLOT= REPRODUCE_MODE=quick REPRODUCE_OUT="$work/out" FIG10_SERIES=banded \
       srcdir="$top" sh "$top/reproduce/$fig/run" > "$work/$fig.log" 2>&1
  then pass "reproduce/$fig (quick)"
  else fail "reproduce/$fig (quick): $(grep -E 'FAILED|failed|rror' "$work/$fig.log" | head -n 5)"
  fi
  sed "s|^|  $fig: |" "$work/$fig.log"
done
done_testing
