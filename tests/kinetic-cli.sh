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
# a missing input is bad input: exit 2 (status.h), naming the file
expect_status 2 "$COUETTE" stability --scene /nonexistent.ini --print \
  && grep -q '/nonexistent.ini' "$work/err" && pass "stability missing scene" \
  || fail "missing scene"
# jr --steady: the steady state of the discretised channel, its residual at
# round-off (relative to its terms: 3e-16 measured, 1e-12 asserted) and a
# symmetric state; /steady read back
expect_status 0 "$COUETTE" jr --steady --e-n 0.99 --points 33 --print \
  -o "$work/steady.h5" || true
for name in constitutive residual_max asymmetry points rcond T_center; do
  [ "$(grep -c "^$name = " "$work/out")" -eq 1 ] && pass "jr --steady prints $name" || fail "jr --steady lacks $name"
done
r=$(awk -F' = ' '$1 == "residual_max" { print $2 }' "$work/out")
a=$(awk -F' = ' '$1 == "asymmetry" { print $2 }' "$work/out")
# numbers first: mawk compares nan as true
num='^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$'
printf '%s\n%s\n' "$r" "$a" | grep -Evq "$num" && fail "jr --steady: residual '$r', asymmetry '$a' not numbers"
awk -v r="$r" -v a="$a" 'BEGIN { exit !(r < 1e-12 && a < 1e-9 && -a < 1e-9) }' \
  && pass "jr --steady: residual $r, asymmetry $a" || fail "jr --steady: residual '$r', asymmetry '$a'"
expect_status 0 "$COUETTE" export "$work/steady.h5" /steady/y /steady/T \
  && [ "$(wc -l < "$work/out")" -eq 33 ] && pass "/steady: 33 points" || fail "/steady export"
# stability --global: eigenvalue lines and an odd least stable mode at k_x = 0
expect_status 0 "$COUETTE" stability --global --e-n 0.9 --points 33 --modes 3 --print \
  && [ "$(grep -c '^eigenvalue = ' "$work/out")" -eq 3 ] \
  && grep -q '^parity = odd$' "$work/out" && pass "stability --global" || fail "stability --global: $(cat "$work/out" "$work/err")"
# jr --continue: the table's rows and a bad range
expect_status 0 "$COUETTE" jr --continue --no-spectrum --en-min 0.95 --en-max 0.99 --table \
  && [ "$(grep -vc '^#' "$work/out")" -ge 3 ] && pass "jr --continue --table" || fail "jr --continue: $(cat "$work/err")"
expect_status 2 "$COUETTE" jr --continue --en-min 0.99 --en-max 0.9 --table \
  && grep -q 'allowed 0 < min < max < 1' "$work/err" && pass "jr --continue bad range" || fail "bad range: $(cat "$work/err")"
expect_status 2 "$COUETTE" jr --print --constitutive nonsense \
  && grep -q 'allowed dense, enskog' "$work/err" && pass "bad constitutive" || fail "bad constitutive: $(cat "$work/err")"
expect_status 2 "$COUETTE" jr --print --constitutive enskog \
  && grep -q 'use the steady state' "$work/err" && pass "analytic JR needs dense" || fail "enskog analytic: $(cat "$work/err")"
# --wall-contact: a bad name names the choices; the analytic state has
# the paper's only; the steady state records which; balance changes the
# enskog state (its wall transmits the row's whole pressure: a smaller
# slip, 0.92 against 1.28 at e_n = 0.99) and leaves the bulk relations
expect_status 2 "$COUETTE" jr --print --wall-contact=bogus \
  && grep -q 'allowed paper, balance' "$work/err" && pass "bad wall contact" || fail "bad wall contact: $(cat "$work/err")"
expect_status 2 "$COUETTE" jr --print --wall-contact=balance \
  && grep -q 'use the steady state' "$work/err" && pass "analytic JR needs the paper's wall contact" \
  || fail "analytic balance: $(cat "$work/err")"
for w in paper balance; do
  expect_status 0 "$COUETTE" jr --steady --e-n 0.99 --points 33 --constitutive=enskog --wall-contact=$w --print \
    && grep -q "^wall_contact = $w\$" "$work/out" || fail "jr --steady --wall-contact=$w: $(cat "$work/err")"
  eval "slip_$w=\$(awk -F' = ' '\$1 == \"slip\" { print \$2 }' \"\$work/out\")"
done
# shellcheck disable=SC2154
printf '%s\n%s\n' "$slip_paper" "$slip_balance" | grep -Evq "$num" && fail "slips '$slip_paper', '$slip_balance' not numbers"
awk -v p="$slip_paper" -v b="$slip_balance" 'BEGIN { exit !(b < 0.8 * p) }' \
  && pass "balance: slip $slip_balance below the paper contact's $slip_paper" || fail "slips $slip_paper, $slip_balance"
expect_status 2 "$COUETTE" stability --global --points 5 --print \
  && grep -q 'allowed 9..683' "$work/err" && pass "stability --global bad points" || fail "global points: $(cat "$work/err")"
# the rough row and the relations alone: --local prints the row's numbers
# at one state; the rough row is the enskog row without tangential
# impulses (e_t = 1) and another one with them
for et in 1 -0.3; do
  expect_status 0 "$COUETTE" jr --local=0.5,2,0.2 --constitutive=rough --e-t=$et --mu=0.2 \
    && grep '^S_over_N = ' "$work/out" > "$work/rough$et" || fail "jr --local rough e_t = $et: $(cat "$work/err")"
done
expect_status 0 "$COUETTE" jr --local=0.5,2,0.2 --constitutive=enskog \
  && grep '^S_over_N = ' "$work/out" > "$work/enskog-local" || fail "jr --local enskog: $(cat "$work/err")"
cmp -s "$work/rough1" "$work/enskog-local" && ! cmp -s "$work/rough-0.3" "$work/enskog-local" \
  && pass "rough row: enskog at e_t = 1, another at e_t = -0.3" || fail "rough row against enskog"
expect_status 2 "$COUETTE" jr --local=0.5,2 \
  && grep -q 'NU,T,SHEAR' "$work/err" && pass "jr --local needs three numbers" || fail "--local 2 numbers"
expect_status 2 "$COUETTE" jr --local=0.5,2,0.2 --steady \
  && grep -q 'prints alone' "$work/err" && pass "jr --local alone" || fail "--local with --steady"
expect_status 2 "$COUETTE" jr --local=0.5,2,0.2 --e-t=1.5 \
  && grep -q 'e_t = 1.5' "$work/err" && pass "jr --e-t out of range" || fail "--e-t 1.5: $(cat "$work/err")"
expect_status 2 "$COUETTE" jr --local=0.5,2,0.2 --mu=-1 \
  && grep -q 'mu = -1' "$work/err" && pass "jr --mu negative" || fail "--mu -1: $(cat "$work/err")"
done_testing
