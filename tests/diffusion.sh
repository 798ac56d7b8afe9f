#!/bin/sh
# couette diffusion on a file of known MSD and VACF (tests/make_transport_h5.c):
# the fitted D, b, A, tau; the /fits group written in place (atomically)
# or into a new file; and the errors a user can make.
. "${srcdir:-.}/tests/testlib.sh"

run="$work/run.h5"
"$top_builddir_tests"/make_transport_h5 "$run" || fail "make_transport_h5"

# value NAME: the value of `NAME = value` in $work/out
value () { sed -n "s/^$1 = //p" "$work/out"; }
# near X WANT TOL: |X - WANT| <= TOL
near () { awk -v x="$1" -v w="$2" -v t="$3" 'BEGIN { d = x - w; if (d < 0) d = -d; exit !(x != "" && d <= t) }'; }

# The wiggle is 1 % of the MSD and 0.1 % of A: the fits must land within
# 1 % of D = 1.7 and D_vacf = 8 (A tau), b within the 0.02 of diffusive.
cp "$run" "$work/before.h5"
expect_status 0 "$COUETTE" diffusion --print "$run" \
  && near "$(value D_msd)" 1.7 0.017 && near "$(value b)" 1 0.02 \
  && [ "$(value diffusive)" = 1 ] && near "$(value A)" 2 0.02 \
  && near "$(value tau)" 4 0.04 && near "$(value D_vacf)" 8 0.08 \
  && [ -n "$(value D_msd_err)" ] && [ -n "$(value tau_err)" ] \
  && near "$(value D_slope)" 1.7 0.017 \
  && pass "fits recover D, b, A, tau" || fail "fit values: $(cat "$work/out")"
cmp -s "$run" "$work/before.h5" && pass "--print leaves the file alone" \
  || fail "--print changed the file"

# y: MSD ~ t^0.5 is not diffusive, and b is reported as fitted; y has
# per-lag errors, so these fits are weighted (x's are not)
expect_status 0 "$COUETTE" diffusion --print --direction=y "$run" \
  && near "$(value b)" 0.5 0.01 && [ "$(value diffusive)" = 0 ] \
  && near "$(value D_msd)" 0.3 0.006 && near "$(value tau)" 1 0.01 \
  && [ "$(value msd_weighted)" = 1 ] && [ "$(value vacf_weighted)" = 1 ] \
  && pass "--direction=y, subdiffusive, weighted" \
  || fail "direction y: $(cat "$work/out")"
expect_status 0 "$COUETTE" diffusion --print "$run" && [ "$(value msd_weighted)" = 0 ] \
  && pass "x without errors: unweighted" || fail "x weighting: $(cat "$work/out")"

# a fit window: only the lags in it are used
expect_status 0 "$COUETTE" diffusion --print --fit-from=10 --fit-to=20 "$run" \
  && [ "$(value msd_fit_points)" = 21 ] && pass "--fit-from/--fit-to window" \
  || fail "window: $(cat "$work/out")"

# in place: /fits added, no temporary left, a second run replaces it
expect_status 0 "$COUETTE" diffusion "$run" \
  && expect_status 0 "$COUETTE" info "$run" && grep -q '^D_msd = ' "$work/out" \
  && grep -q '^D_vacf = ' "$work/out" && pass "/fits written in place" \
  || fail "in place: $(cat "$work/out") $(cat "$work/err")"
expect_status 0 "$COUETTE" diffusion --fit-from=5 "$run" \
  && expect_status 0 "$COUETTE" info "$run" && grep -qx 'msd_fit_from = 5' "$work/out" \
  && pass "a second run replaces /fits" || fail "replace: $(cat "$work/out")"
chmod 640 "$run" && "$COUETTE" diffusion "$run" >/dev/null \
  && [ "$(stat -c %a "$run")" = 640 ] && pass "rewrite keeps the file mode" \
  || fail "mode after rewrite: $(stat -c %a "$run")"
[ -z "$(ls "$work" | grep '\.tmp\.')" ] && pass "no temporary file left" \
  || fail "temporary left: $(ls "$work")"
expect_status 0 "$COUETTE" export "$run" /fits/t /fits/msd_model \
  && [ "$(wc -l < "$work/out")" -eq 201 ] && pass "fitted curve exported" \
  || fail "fit curve export"

# -o: a new file; the run file stays as it was
cp "$run" "$work/before.h5"
expect_status 0 "$COUETTE" diffusion -o "$work/fits.h5" "$run" \
  && cmp -s "$run" "$work/before.h5" \
  && expect_status 0 "$COUETTE" info "$work/fits.h5" && grep -q '^tau = ' "$work/out" \
  && pass "--output writes a new file" || fail "--output"

# errors
expect_status 2 "$COUETTE" diffusion --direction=z "$run" && pass "bad --direction: exit 2"
expect_status 2 "$COUETTE" diffusion --fit-from=abc "$run" && pass "bad number: exit 2"
expect_status 2 "$COUETTE" diffusion --print --fit-from=30 --fit-to=20 "$run" \
  && expect_in "$work/err" 'from must not exceed to' "inverted window: exit 2"
expect_status 2 "$COUETTE" diffusion --print --fit-from=99.9 "$run" \
  && expect_in "$work/err" 'need >= 3' "window too short: exit 2"
expect_status 2 "$COUETTE" diffusion "$work/fits.h5" \
  && expect_in "$work/err" 'observe.msd = yes' "file without /transport: exit 2"
expect_status 2 "$COUETTE" diffusion && pass "no file: exit 2"
expect_status 0 "$COUETTE" diffusion --help \
  && expect_in "$work/out" '--fit-from' "--help names --fit-from" \
  && expect_in "$work/out" '--output' "--help names --output"

done_testing
