#!/bin/sh
# couette jr and couette stability as a user meets them: output lines,
# HDF5 output read back with info and export, and clear errors (exit 2).
. "${srcdir:-.}/tests/testlib.sh"

# jr --print: the promised scalars, each once, as name = value
expect_status 0 "$COUETTE" jr --e-n 0.9 --area-fraction 0.486 --print || true
for name in lambda S_over_N slip T_center T_wall nu_center nu_wall \
            shear_rate_center resid_normal resid_tangential resid_energy; do
  [ "$(grep -c "^$name = " "$work/out")" -eq 1 ] && pass "jr prints $name" \
    || fail "jr --print lacks $name"
done
# the regression value of lambda (tests/check_jr checks the equation; this
# checks the command's inputs: sigma = 2, L = 38.5, theta = pi/6), 1e-12
lambda=$(awk -F' = ' '$1 == "lambda" { print $2 }' "$work/out")
awk -v l="$lambda" 'BEGIN { exit !(l / 2.85649416720666 - 1 < 1e-12 && 1 - l / 2.85649416720666 < 1e-12) }' \
  && pass "jr lambda at e_n = 0.9" || fail "jr lambda = $lambda"

# jr -o: info prints the same scalars; export gives the profile columns
expect_status 0 "$COUETTE" jr --e-n 0.95 --points 11 -o "$work/jr.h5" \
  && expect_status 0 "$COUETTE" info "$work/jr.h5" \
  && grep -q '^lambda = ' "$work/out" && pass "jr -o, info" || fail "jr -o, info"
expect_status 0 "$COUETTE" export "$work/jr.h5" /jr/y /jr/nu /jr/T /jr/u \
  && [ "$(wc -l < "$work/out")" -eq 11 ] \
  && awk 'NR == 6 { exit !($1 == 0 && $4 == 0) }' "$work/out" \
  && pass "jr profiles: 11 rows, u(0) = 0" || fail "jr export: $(cat "$work/out")"

# stability --print at one wave vector: four eigenvalue lines, sorted
expect_status 0 "$COUETTE" stability --e-n 0.9 --kx 0.1 --ky 0.1 --print \
  && [ "$(grep -c '^eigenvalue = ' "$work/out")" -eq 4 ] \
  && grep '^eigenvalue = ' "$work/out" | awk '{ if (NR > 1 && $3 < prev - 1e-12) bad = 1; prev = $3 }
       END { exit bad }' && pass "stability eigenvalues sorted" \
  || fail "stability --print: $(cat "$work/out")"
expect_status 0 "$COUETTE" stability --e-n 0.9 --scan angle --points 9 \
  -o "$work/st.h5" && expect_status 0 "$COUETTE" export "$work/st.h5" \
  /stability/param /stability/re && [ "$(wc -l < "$work/out")" -eq 9 ] \
  && [ "$(awk 'NR == 1 { print NF }' "$work/out")" -eq 5 ] \
  && pass "stability angle scan: 9 rows, 4 real parts" || fail "stability -o"

# errors: exit 2 and a message naming the value
expect_status 2 "$COUETTE" jr --e-n 1 --print \
  && grep -q 'elastic' "$work/err" && pass "jr e_n = 1 refused" || fail "e_n = 1"
expect_status 2 "$COUETTE" jr --area-fraction 0.95 --print \
  && grep -q 'area_fraction = 0.95' "$work/err" && pass "jr dense refused" \
  || fail "area fraction 0.95"
expect_status 2 "$COUETTE" jr --e-n abc --print \
  && grep -q "e-n = 'abc'" "$work/err" && pass "jr bad number" || fail "bad number"
expect_status 2 "$COUETTE" jr --no-such-option && pass "jr bad option"
expect_status 2 "$COUETTE" jr && grep -q 'nothing to do' "$work/err" \
  && pass "jr without output" || fail "jr without output"
expect_status 2 "$COUETTE" stability --scan nonsense --print \
  && grep -q "scan = 'nonsense'" "$work/err" && pass "stability bad scan" \
  || fail "bad scan"
# a missing scene is an I/O error: exit 1 (status.h), naming the file
expect_status 1 "$COUETTE" stability --scene /nonexistent.ini --print \
  && grep -q '/nonexistent.ini' "$work/err" && pass "stability missing scene" \
  || fail "missing scene"
done_testing
