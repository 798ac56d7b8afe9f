#!/bin/sh
# Files of format 2, which kept scalar results as attributes of their
# groups, are still read.  tests/make_format2_h5 turns a file of this
# version into one of format 2; then `couette info` prints it line for
# line as the new file (but format_version), `couette stats --scalar`
# reads the same numbers, init.placement = restart starts from it alike,
# and `couette diffusion` amends it into the file it makes of the new one,
# scalars as 0-D datasets with units.
. "$srcdir/tests/testlib.sh"
top=$(cd "$top_srcdir" && pwd)
cd "$work" || exit 1
to2="$top_builddir_tests/make_format2_h5"
expect_status 0 "$COUETTE" simulate "$top/tests/scenes/observed.ini" -q -o run.h5 || done_testing
expect_status 0 "$COUETTE" stability --e-n 0.9 --area-fraction 0.4 -o point.h5 || done_testing
expect_status 0 "$COUETTE" stability --global --e-n 0.9 --points 33 --modes 3 -o global.h5 \
  || done_testing
for f in run point global; do
  cp "$f.h5" "$f-2.h5"
  "$to2" "$f-2.h5" || { fail "make_format2_h5 $f-2.h5"; continue; }
  "$COUETTE" ls "$f-2.h5" | grep -q ' \[\]' && fail "$f-2.h5 still has 0-D datasets"
  "$top_builddir_tests/attribute_scalars" "$f-2.h5" | grep -q . \
    || fail "$f-2.h5: no scalar became an attribute"
  "$COUETTE" info "$f.h5" > "$f.info" && "$COUETTE" info "$f-2.h5" > "$f-2.info" \
    || { fail "info of $f.h5 or $f-2.h5"; continue; }
  grep -qx 'format_version = 2' "$f-2.info" || fail "$f-2.h5 is not format 2"
  grep -v '^format_version = ' "$f.info" > a && grep -v '^format_version = ' "$f-2.info" > b
  if [ "$(wc -l < a)" -gt 5 ] && cmp -s a b; then
    pass "info of format 2 $f.h5: the same $(wc -l < a) lines"
  else
    fail "info of format 2 $f.h5 differs: $(diff a b | head -n 6)"
  fi
done

for f in run run-2; do
  "$COUETTE" stats --scalar=/results/temperature "$f.h5" > "$f.stats" \
    || fail "stats --scalar of $f.h5: $(cat "$f.stats")"
done
grep -q '^mean = ' run.stats && cmp -s run.stats run-2.stats \
  && pass "stats --scalar reads a format 2 scalar: $(grep '^mean' run.stats)" \
  || fail "stats --scalar: $(cat run.stats) against $(cat run-2.stats)"

for f in run run-2; do
  "$COUETTE" simulate "$top/tests/scenes/observed.ini" -q -o "restart-$f.h5" \
    --set init.placement=restart --set "init.restart_file=$work/$f.h5" --set run.time=1 \
    > /dev/null 2> err || fail "restart from $f.h5: $(cat err)"
  "$COUETTE" export "restart-$f.h5" /state/x /state/vx > "restart-$f.txt"
done
[ -s restart-run.txt ] && cmp -s restart-run.txt restart-run-2.txt \
  && pass "a restart from a format 2 file runs as from the new one" \
  || fail "restarts from run.h5 and run-2.h5 differ"

for f in run run-2; do
  "$COUETTE" diffusion "$f.h5" > "$f.fits" 2> err || fail "diffusion $f.h5: $(cat err)"
  "$COUETTE" info "$f.h5" > "$f.amended"
  "$COUETTE" ls "$f.h5" > "$f.ls"
done
grep -q '^D_msd = ' run.fits && cmp -s run.fits run-2.fits \
  && pass "diffusion of a format 2 file prints the same fits" \
  || fail "diffusion prints differ: $(diff run.fits run-2.fits | head -n 4)"
grep -qx 'format_version = 3' run-2.amended && cmp -s run.amended run-2.amended \
  && pass "diffusion brings a format 2 file to format 3: info identical ($(wc -l < run.amended) lines)" \
  || fail "amended format 2 file: $(diff run.amended run-2.amended | head -n 6)"
grep -q '^/results/temperature  *\[\]  M L^2 T^-2$' run-2.ls && cmp -s run.ls run-2.ls \
  && pass "the amended file's scalars are 0-D datasets with units, as the new file's" \
  || fail "ls of the amended file: $(diff run.ls run-2.ls | head -n 6)"
done_testing
