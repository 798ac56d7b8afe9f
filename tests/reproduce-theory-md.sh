#!/bin/sh
# The quick mode of reproduce/theory-md (`make reproduce-theory-md`): its
# checks (momentum balance of the measured stress, the theories' recorded
# steady states); the theories' distances from the simulation are printed
# as `claim` lines and never fail the test.
. "$srcdir/tests/testlib.sh"
top=$(cd "$top_srcdir" && pwd)
if COUETTE="$COUETTE" GNUPLOT= REPRODUCE_MODE=quick REPRODUCE_OUT="$work/out" \
     srcdir="$top" sh "$top/reproduce/theory-md/run" > "$work/run.log" 2>&1
then pass "reproduce/theory-md (quick)"
else fail "reproduce/theory-md (quick): $(grep -E 'FAILED|failed|rror' "$work/run.log" | head -n 5)"
fi
sed "s|^|  theory-md: |" "$work/run.log"
done_testing
