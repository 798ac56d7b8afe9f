#!/bin/sh
# The quick mode of reproduce/symstart and reproduce/instability: their
# checks (no collapse with the TC model, the stripe draws no random
# number) must hold; their claims are printed and never fail the test.
# Figures are not drawn here.
. "$srcdir/tests/testlib.sh"
case $("$COUETTE" simulate --help 2>&1) in
  *"not built"*) echo "couette simulate is not built yet: skipped"; exit 77 ;;
esac
top=$(cd "$top_srcdir" && pwd)
for exp in symstart instability; do
  if COUETTE="$COUETTE" GNUPLOT= REPRODUCE_MODE=quick REPRODUCE_OUT="$work/out" \
       srcdir="$top" sh "$top/reproduce/$exp/run" > "$work/$exp.log" 2>&1
  then pass "reproduce/$exp (quick)"
  else fail "reproduce/$exp (quick): $(grep -E 'FAILED|failed|rror' "$work/$exp.log" | head -n 5)"
  fi
  sed "s|^|  $exp: |" "$work/$exp.log"
done
done_testing
