#!/bin/sh
# The manual's file layout (doc/layout.texi, between "@c layout begin"
# and "@c layout end") is what the layout tables that the files are
# written from say (tests/print_layout prints them): a dataset added,
# renamed or given other units in one and not the other fails here.
# To update the manual: tests/print_layout, pasted between the markers.
. "$srcdir/tests/testlib.sh"
manual="$top_srcdir/doc/layout.texi"
sed -n '/^@c layout begin$/,/^@c layout end$/p' "$manual" | sed '1d;$d' > "$work/manual.txt"
"$top_builddir_tests/print_layout" > "$work/tables.txt" || fail "print_layout failed"
if [ -s "$work/tables.txt" ] && diff -u "$work/manual.txt" "$work/tables.txt" > "$work/diff"; then
  pass "doc/layout.texi matches the layout tables"
else
  fail "doc/layout.texi differs from the layout tables: $(head -40 "$work/diff")"
fi

# Every dataset and scalar result that the commands write is in a table:
# a writer that adds one without a row (no units in `couette ls`), or
# leaves a scalar result an attribute (tests/attribute_scalars), fails
# here.
top=$(cd "$top_srcdir" && pwd)
cd "$work" || exit 1
sed -e 's/^\[run\]/[run]\nengine = dem/' -e 's/^time = 5/time = 0.5/' \
  "$top/tests/scenes/observed.ini" > soft.ini
for run in "simulate $top/tests/scenes/observed.ini -q -o edmd.h5" \
           "simulate soft.ini -q -o dem.h5" \
           "simulate $top/tests/scenes/ensemble-cell.ini -q -o ensemble.h5" \
           "jr --e-n 0.9 --area-fraction 0.4 -o jr.h5" \
           "jr --steady --e-n 0.99 --points 33 -o steady.h5" \
           "jr --continue --no-spectrum --en-min 0.95 --en-max 0.99 -o continue.h5" \
           "stability --e-n 0.9 --area-fraction 0.4 -o point.h5" \
           "stability --scan=edge --e-n 0.9 --area-fraction 0.4 -o edge.h5" \
           "stability --global --e-n 0.9 --points 33 --modes 3 -o global.h5" \
           "stability --global --scan=critical --kx 0 --en-min 0.9 --en-max 0.99 --points 25 -o critical.h5" \
           "stability --scan=angle --e-n 0.9 --area-fraction 0.4 --points 5 -o angle.h5" \
           "stability --scan=critical --e-n 0.9 --area-fraction 0.4 -o critical-local.h5"; do
  file=${run##* }
  # shellcheck disable=SC2086
  if "$COUETTE" $run > /dev/null 2> err; then
    # diffusion adds its /fits to the run file
    [ "$file" = edmd.h5 ] && { "$COUETTE" diffusion edmd.h5 > /dev/null 2>&1 ||
      fail "diffusion edmd.h5"; }
    "$COUETTE" ls "$file" | grep '\]$' > bare
    [ -s bare ] && fail "$file: datasets without units: $(tr '\n' ' ' < bare)" \
      || pass "$file: every dataset and scalar has units"
    "$COUETTE" ls "$file" | grep -q ' \[\]  ' || fail "$file: no scalar result"
    "$top_builddir_tests/attribute_scalars" "$file" > loose \
      || fail "attribute_scalars $file"
    [ -s loose ] && fail "$file: scalar results left attributes: $(tr '\n' ' ' < loose)" \
      || pass "$file: no scalar result left an attribute"
  else
    fail "couette $run: $(cat err)"
  fi
done
"$COUETTE" ls edmd.h5 | grep -q '^/fits/msd_model .*L^2$' && pass "diffusion's /fits has units" \
  || fail "no /fits/msd_model with units in edmd.h5"
done_testing
