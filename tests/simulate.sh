#!/bin/sh
# `couette simulate` as a user meets it: the paper's cell writes its
# observables and `couette info` prints them, errors with their tau and
# convergence flag; bad options give exit 2 and
# no file; inelastic collapse gives exit 3 and a file that records it.
. "$srcdir/tests/testlib.sh"
top=$(cd "$top_srcdir" && pwd)
cd "$work" || exit 1
scene="$top/reproduce/scenes/paper-cell.ini"
expect_status 0 "$COUETTE" simulate "$scene" --time 20 -o run.h5 -q &&
  pass "paper cell runs"
"$COUETTE" info run.h5 > info.txt
for key in collisions cpu_s collisions_per_s power_in power_dissipated collapsed; do
  grep -q "^$key = " info.txt && pass "info prints $key" || fail "info lacks $key"
done
grep -q '^collapsed = 0$' info.txt || fail "paper cell reported a collapse"
# each error comes with its correlation time and convergence flag; 20
# time units are too short for the blocking analysis to converge
for key in temperature pressure granular_temperature asymmetry; do
  grep -Eq "^${key}_err_tau = [0-9.e+-]+$" info.txt && pass "info prints ${key}_err_tau" || fail "info lacks ${key}_err_tau"
  grep -Eq "^${key}_err_converged = [01]$" info.txt && pass "info prints ${key}_err_converged" || fail "info lacks ${key}_err_converged"
done
grep -q '^temperature_err_converged = 0$' info.txt && pass "a short run flags its error" || fail "20 time units counted as converged"
n=$("$COUETTE" export run.h5 /state/x | wc -l)
[ "$n" -eq 240 ] && pass "/state holds 240 disks" || fail "/state holds $n disks"

expect_status 2 "$COUETTE" simulate "$scene" && pass "no -o: exit 2"
grep -q "output" "$work/err" || fail "no -o: message does not name the output"
expect_status 2 "$COUETTE" simulate "$scene" -o bad.h5 --time=-1 && pass "--time=-1: exit 2"
expect_status 2 "$COUETTE" simulate "$scene" -o bad.h5 --engine=md && pass "--engine=md: exit 2"
expect_status 2 "$COUETTE" simulate "$scene" -o bad.h5 --bogus && pass "unknown option: exit 2"
expect_status 2 "$COUETTE" simulate missing.ini -o bad.h5 && pass "missing scene: exit 2"
expect_status 2 "$COUETTE" simulate --resume missing.ckpt -o bad.h5 && pass "missing checkpoint: exit 2"
ls bad.h5* >/dev/null 2>&1 && fail "a bad invocation left a file" || pass "bad invocations leave no file"
expect_status 0 "$COUETTE" simulate --help \
  && expect_in "$work/out" --resume "--help documents --resume"

# smooth disks with e_n = 0.05 at area fraction 0.4 collapse within a
# fraction of a time unit
cat > collapse.ini <<'INI'
[box]
Lx = 20
Ly = 20
periodic = xy
[particles]
area_fraction = 0.4
radius = 0.5
[collisions]
model = smooth
e_n = 0.05
[run]
time = 100
INI
expect_status 3 "$COUETTE" simulate collapse.ini -o c.h5 -q && pass "collapse: exit 3"
grep -q "inelastic collapse at t = " "$work/err" && pass "collapse: message names the time" || fail "collapse message: $(cat "$work/err")"
"$COUETTE" info c.h5 | grep -q '^collapsed = 1$' && pass "collapse recorded in the file" || fail "collapse not recorded"
done_testing
