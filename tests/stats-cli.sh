#!/bin/sh
# couette stats on files of known statistics (tests/make_stats_h5.c) and
# on known tables; its errors name the file, dataset or option.
. "${srcdir:-.}/tests/testlib.sh"

# v NAME: the value of NAME in the last command's output
v () { awk -F' = ' -v n="$1" '$1 == n { print $2; f = 1 } END { exit !f }' "$work/out"; }
# within X REF TOL: |X - REF| <= TOL, X a finite number
within () {
  awk -v x="$1" -v r="$2" -v t="$3" 'BEGIN {
    if (x !~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/) exit 1
    d = x - r; exit !(d <= t && -d <= t) }'
}

for s in 1 2 3 4; do
  sg=$(( s % 2 == 1 ? 1 : -1 ))
  "$top_builddir_tests"/make_stats_h5 "$work/r$s.h5" "$s" "$sg" || fail "make_stats_h5 $s"
done

expect_status 0 "$COUETTE" stats --help && grep -q '^Usage: couette stats' "$work/out" \
  && pass "--help" || fail "--help text"
expect_status 0 "$COUETTE" stats --version && grep -q '^couette (couette) ' "$work/out" \
  && pass "--version" || fail "--version text"

# AR(1), phi = 0.5, mean 0.3: error of the mean 0.0122 and tau_int 1.5.
# The blocking error is itself uncertain by err_err (a few %): 3 of
# those, ~0.0012, plus 5 % for the plateau's bias, make the window
# 0.0018; tau_int is asserted within 3 of its own errors.
if expect_status 0 "$COUETTE" stats -d /timeseries/ar "$work/r1.h5"; then
  m=$(v mean); e=$(v err); tau=$(v tau_int); te=$(v tau_int_err)
  within "$m" 0.3 "$(awk -v e="$e" 'BEGIN { print 3 * e }')" \
    && pass "series mean $m +- $e" || fail "series mean $m +- $e, true 0.3"
  within "$e" 0.0122 0.0018 && pass "blocking error $e" || fail "blocking error $e, true 0.0122"
  [ "$(v err_converged)" = 1 ] && pass "plateau reached" || fail "err_converged $(v err_converged)"
  within "$tau" 1.5 "$(awk -v e="$te" 'BEGIN { print 3 * e }')" \
    && pass "tau_int $tau +- $te" || fail "tau_int $tau +- $te, true 1.5"
  [ "$(v rows)" = 20000 ] && pass "rows" || fail "rows $(v rows)"
fi
# the window: rows 100..199
expect_status 0 "$COUETTE" stats -d /timeseries/ar --from=100 --to=199 "$work/r1.h5" \
  && [ "$(v rows)" = 100 ] && pass "window of 100 rows" || fail "window rows $(v rows)"
# a window past the run's end does not count
expect_status 0 "$COUETTE" stats -d /timeseries/ar --from=100 --to=30000 "$work/r1.h5" \
  && [ "$(v window_reached)" = 0 ] && [ "$(v mean)" = nan ] \
  && pass "window not reached: mean nan" || fail "window past the end: $(cat "$work/out")"
# several files: each run's lines numbered, the ensemble of their means
expect_status 0 "$COUETTE" stats -d /timeseries/ar "$work/r1.h5" "$work/r2.h5" \
  && [ "$(v runs)" = 2 ] && v 'mean[1]' >/dev/null && pass "two runs" \
  || fail "two runs: $(cat "$work/out")"

# decay of the signed ensemble mean: rate 1/2000 = 5e-4, within 3
# jackknife errors
if expect_status 0 "$COUETTE" stats -d /timeseries/decay --decay=500 --from=0 --to=8000 \
     --sign=1,-1,1,-1 "$work"/r1.h5 "$work"/r2.h5 "$work"/r3.h5 "$work"/r4.h5; then
  r=$(v rate); re=$(v rate_err)
  within "$r" 5e-4 "$(awk -v e="$re" 'BEGIN { print 3 * e }')" \
    && pass "decay rate $r +- $re" || fail "decay rate $r +- $re, true 5e-4"
  [ "$(v runs)" = 4 ] && [ "$(v bins)" -ge 3 ] && pass "decay: 4 runs" || fail "decay runs/bins"
fi
# without the signs the mean is near 0: no rate, a note, exit 0
expect_status 0 "$COUETTE" stats -d /timeseries/decay --decay=500 --from=0 \
  "$work"/r1.h5 "$work"/r2.h5 && [ "$(v rate)" = nan ] && v note >/dev/null \
  && pass "decay not resolved: nan and a note" || fail "unresolved decay: $(cat "$work/out")"

# scalars over the runs: x = 1, 2, 3, 4: mean 2.5, sd 1.29099, err 0.645497
expect_status 0 "$COUETTE" stats --scalar=/results/x "$work"/r1.h5 "$work"/r2.h5 \
  "$work"/r3.h5 "$work"/r4.h5 && [ "$(v mean)" = 2.5 ] && [ "$(v err)" = 0.645497 ] \
  && pass "scalar mean and error" || fail "scalar: $(cat "$work/out")"
printf '1\n2\n# a comment\n3\n4\n' > "$work/nums"
expect_status 0 "$COUETTE" stats --mean "$work/nums" && [ "$(v n)" = 4 ] \
  && [ "$(v mean)" = 2.5 ] && [ "$(v err)" = 0.645497 ] && pass "--mean" \
  || fail "--mean: $(cat "$work/out")"
expect_status 0 sh -c "printf '2\n4\n' | '$COUETTE' stats --mean -" \
  && [ "$(v mean)" = 3 ] && pass "--mean from stdin" || fail "--mean -: $(cat "$work/out")"

# the hinge of y = 2 + 5 max(0, 0.82 - x): knee 0.82 exactly on the grid
awk 'BEGIN { for (i = 0; i < 15; i++) { x = 0.70 + 0.02 * i
  printf "%.2f %.6f 0.01\n", x, 2 + 5 * (x < 0.82 ? 0.82 - x : 0) } }' > "$work/hinge"
expect_status 0 "$COUETTE" stats --hinge=below "$work/hinge" && [ "$(v knee)" = 0.82 ] \
  && within "$(v slope)" 5 1e-6 && pass "hinge knee 0.82" || fail "hinge: $(cat "$work/out")"

# Clopper-Pearson: 47 of 47 gives 0.05^(1/47) = 0.93825; 5 of 10 at
# 2.5 % each side the tabulated 0.1871 .. 0.8129
expect_status 0 "$COUETTE" stats --binomial=47/47 && [ "$(v lower)" = 0.93825 ] \
  && pass "binomial 47/47" || fail "binomial 47/47: $(cat "$work/out")"
expect_status 0 "$COUETTE" stats --binomial=5/10 --alpha=0.025 --p=0.5 \
  && within "$(v lower)" 0.1871 5e-5 && within "$(v upper)" 0.8129 5e-5 \
  && within "$(v cdf)" 0.623047 1e-6 && pass "binomial 5/10" || fail "binomial 5/10: $(cat "$work/out")"

# Student's t: the tabulated two-sided 1 % point for 3 dof is 5.841; the
# two-sided tail beyond 3 for 5 dof is 0.0301
expect_status 0 "$COUETTE" stats --student=3 --alpha=0.01 && within "$(v quantile)" 5.841 5e-4 \
  && pass "t quantile 3 dof" || fail "student 3: $(cat "$work/out")"
expect_status 0 "$COUETTE" stats --student=5 --t=3 && within "$(v p)" 0.0301 5e-5 \
  && pass "t tail 5 dof" || fail "student 5: $(cat "$work/out")"

# Welch: 0.10 +- 0.01 (4 seeds) against 0.15 +- 0.005 (8 seeds) has
# t = -0.05 / sqrt(1.25e-4) = -4.472 and Welch's dof = 1.5625e-8 /
# (1e-8 / 3 + 6.25e-10 / 7) = 4.565; the test at 4 dof: the two-sided
# 1 % point is 4.604 (tables), so the two agree; the p is that of --student
expect_status 0 "$COUETTE" stats --welch=0.10,0.01,4,0.15,0.005,8 --alpha=0.01 \
  && within "$(v t)" -4.4721 5e-5 && within "$(v dof)" 4.5652 5e-5 \
  && [ "$(v test_dof)" = 4 ] && within "$(v quantile)" 4.604 5e-4 && [ "$(v agree)" = 1 ] \
  && p=$(v p) && "$COUETTE" stats --student=4 --t=4.4721360 > "$work/t4" \
  && within "$p" "$(awk -F' = ' '$1 == "p" { print $2 }' "$work/t4")" 1e-6 \
  && pass "welch 4 and 8 seeds" || fail "welch: $(cat "$work/out")"
# equal errors of 5 seeds each: the pooled 8 dof; 3 sigma is beyond the
# two-sided 5 % point 2.306 of 8 dof
expect_status 0 "$COUETTE" stats --welch=1,0.1,5,0.5764,0.1,5 \
  && within "$(v dof)" 8 1e-9 && [ "$(v agree)" = 0 ] \
  && pass "welch pooled limit disagrees at 3 sigma" || fail "welch pooled: $(cat "$work/out")"

# the asymmetry over seeds: |A| 0.1 and 0.3 (mean 0.2, error 0.1), both
# decided and following sign(v_d): follow_lo95 = 0.05^(1/2) = 0.2236
printf '1 A=0.1 A_err=0.01 A_conv=1 blocks=8 dn=3\n-1 A=-0.3 A_err=0.02 A_conv=1 blocks=8 dn=-5\n' > "$work/seeds"
expect_status 0 "$COUETTE" stats --seeds "$work/seeds" && [ "$(v runs)" = 2 ] \
  && within "$(v absA)" 0.2 1e-9 && within "$(v absA_err)" 0.1 1e-9 \
  && [ "$(v followed)" = 2 ] && within "$(v follow_lo95)" 0.223607 1e-6 \
  && within "$(v chi2_ref)" 1.4 1e-9 && within "$(v dn)" 4 1e-9 \
  && pass "seeds" || fail "seeds: $(cat "$work/out")"

# errors name their cause, exit 2
expect_status 2 "$COUETTE" stats "$work/none.h5" && grep -q 'none.h5: No such file' "$work/err" \
  && pass "missing file named" || fail "missing file: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats -d /timeseries/nope "$work/r1.h5" \
  && grep -q '/timeseries/nope' "$work/err" && grep -q 'r1.h5' "$work/err" \
  && pass "missing dataset named" || fail "missing dataset: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats --from=abc "$work/r1.h5" && grep -q -- '--from=abc' "$work/err" \
  && pass "bad --from named" || fail "bad --from: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats --sign=1 "$work/r1.h5" "$work/r2.h5" && grep -q -- '--sign=1' "$work/err" \
  && pass "short --sign list named" || fail "short --sign: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats --scalar=/results/none "$work/r1.h5" && grep -q 'none' "$work/err" \
  && pass "missing scalar named" || fail "missing scalar: $(cat "$work/err")"
printf '1\nnan\n' > "$work/bad"
expect_status 2 "$COUETTE" stats --mean "$work/bad" && grep -q 'bad:2' "$work/err" \
  && pass "nan in a table named by line" || fail "nan table: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats --binomial=5/4 && grep -q '5/4' "$work/err" \
  && pass "binomial K > N" || fail "binomial 5/4: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats --student=0 && grep -q -- '--student=0' "$work/err" \
  && pass "student 0 dof named" || fail "student 0: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats --welch=1,0.1,1,0,0.1,5 && grep -q 'seed count 1' "$work/err" \
  && pass "welch with one seed named" || fail "welch 1 seed: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats --welch=1,0,3,0,0,5 && grep -q 'not both 0' "$work/err" \
  && pass "welch without errors named" || fail "welch no errors: $(cat "$work/err")"
printf '0 A=0.1\n' > "$work/badseeds"
expect_status 2 "$COUETTE" stats --seeds "$work/badseeds" && grep -q 'badseeds:1' "$work/err" \
  && pass "seeds with a bad sign named by line" || fail "bad seeds: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats && pass "no FILE: exit 2"
# --plateau: an AR(1) series around 0.3 with sd 1 switches often and its
# state's h over the running mean's noise is below 1 (h = 0.15, noise
# sqrt(2 * 1.5 / 20) = 0.39); the window's length is exact
if expect_status 0 "$COUETTE" stats -d /timeseries/ar --from=100 --to=19999 --plateau "$work/r1.h5"; then
  [ "$(v t_plateau)" = 19899 ] && pass "plateau length" || fail "t_plateau $(v t_plateau)"
  within "$(v h_noise)" 0.38 0.1 && pass "h_noise $(v h_noise)" || fail "h_noise $(v h_noise), about 0.38"
  [ "$(v switches)" -gt 10 ] && pass "switches $(v switches)" || fail "switches $(v switches)"
fi
expect_status 2 "$COUETTE" stats --plateau "$work/r1.h5" "$work/r2.h5" \
  && grep -q -- '--plateau' "$work/err" && pass "--plateau wants one FILE" || fail "--plateau with two files"
# --weighted: weights 1, 3 on 0, 4: mean 3, variance (9 + 3) / 4 = 3
printf '1 0\n3 4\n' > "$work/w.txt"
if expect_status 0 "$COUETTE" stats --weighted "$work/w.txt"; then
  [ "$(v mean)" = 3 ] && [ "$(v var)" = 3 ] && [ "$(v weight)" = 4 ] \
    && pass "weighted mean and variance" || fail "weighted: mean $(v mean) var $(v var)"
fi
printf '%s\n' '-1 0' > "$work/wneg.txt"
expect_status 2 "$COUETTE" stats --weighted "$work/wneg.txt" && grep -q 'weight' "$work/err" \
  && pass "weighted refuses a negative weight" || fail "weighted with weight -1"
# --channel: a file without profiles and stress is refused, naming what
# it lacks; the summary's numbers are tests/check_verdicts' (channel_by_hand)
expect_status 2 "$COUETTE" stats --channel=19.25,5 "$work/r1.h5" && grep -q '/profiles/y' "$work/err" \
  && pass "--channel names the missing profiles" || fail "--channel on a file without profiles"
expect_status 2 "$COUETTE" stats --channel=19.25 "$work/r1.h5" && grep -q -- '--channel' "$work/err" \
  && pass "--channel wants HALF_WIDTH,U" || fail "--channel=19.25"

# --profiles: the theory must be a steady state, the runs at least two
# (their scatter is the error), --table only with --profiles; the
# numbers are tests/check_verdicts' (profile_by_hand), the whole mode
# runs in tests/reproduce-theory-md.sh
expect_status 2 "$COUETTE" stats --profiles="$work/r1.h5" "$work/r1.h5" "$work/r2.h5" \
  && grep -q '/steady/y' "$work/err" \
  && pass "--profiles names the missing steady state" || fail "--profiles on a run as theory"
expect_status 2 "$COUETTE" stats --profiles="$work/r1.h5" "$work/r1.h5" \
  && grep -q '2 or more run' "$work/err" \
  && pass "--profiles wants two runs" || fail "--profiles with one run"
expect_status 2 "$COUETTE" stats --table="$work/t.txt" --mean "$work/r1.h5" \
  && grep -q -- '--table' "$work/err" \
  && pass "--table only with --profiles" || fail "--table with --mean"
# --compare: the numbers, and a refusal of what is not a number
if expect_status 0 "$COUETTE" stats --compare=0.62,0.05,0.5,0 --q=3; then
  [ "$(v z)" = 2.4 ] && [ "$(v side)" = 0 ] && pass "compare z 2.4 within 3" || fail "compare: z $(v z) side $(v side)"
fi
expect_status 0 "$COUETTE" stats --compare=1,0,1,0 && [ "$(v side)" = nan ] \
  && pass "compare without errors: side nan" || fail "compare 1,0,1,0: side $(v side)"
expect_status 2 "$COUETTE" stats --compare=1,nan,1,0 && grep -q -- '--compare' "$work/err" \
  && pass "compare refuses nan" || fail "compare 1,nan,1,0"
expect_status 2 "$COUETTE" stats --compare=1,1,1,1 --q=-1 && grep -q -- '--q' "$work/err" \
  && pass "compare refuses q <= 0" || fail "compare --q=-1"
# onset: the decay series starts at SIGN (1 +- 0.1), 20 block errors of
# 0.05 / sqrt(10) from 0, and stays beyond 3 for 6000 rows: formed at
# t = 0 on the side of SIGN; the AR(1) series (mean 0.3, a block mean's
# error ~ 0.6) never leaves zero for 10 blocks in a row
if expect_status 0 "$COUETTE" stats -d /timeseries/decay --onset=10 "$work/r1.h5" "$work/r2.h5"; then
  [ "$(v 'onset[0]')" = 0 ] && [ "$(v 'side[0]')" = 1 ] && [ "$(v 'side[1]')" = -1 ] &&
    [ "$(v formed)" = 2 ] && [ "$(v upper)" = 1 ] && pass "onset of the decay series, both sides" \
    || fail "onset: $(cat "$work/out")"
fi
expect_status 0 "$COUETTE" stats -d /timeseries/ar --onset=10 "$work/r1.h5" &&
  [ "$(v onset)" = inf ] && [ "$(v formed)" = 0 ] && pass "no onset in AR(1) noise" \
  || fail "onset in noise: $(cat "$work/out")"
expect_status 2 "$COUETTE" stats --onset=-1 "$work/r1.h5" &&
  grep -q -- '--onset=-1: allowed a block length > 0' "$work/err" && pass "--onset=-1 refused" \
  || fail "--onset=-1: $(cat "$work/err")"
# --lifetime: a noiseless decay to the plateau 0.05 is found as one; a
# second run with the other times, a bad line and too few runs refused
awk 'BEGIN { for (i = 0; i < 20; i++) { t = 1e4 + 2e4 * i
  printf "%g %.9f 0.003\n", t, 0.05 + 0.1 * exp(-2e-5 * (t - 1e4)) } }' > "$work/life"
expect_status 0 "$COUETTE" stats --lifetime "$work/life" && within "$(v plateau)" 0.05 1e-6 \
  && [ "$(v plateau_resolved)" = 1 ] && pass "lifetime plateau 0.05" || fail "lifetime: $(cat "$work/out")"
sed '1d' "$work/life" > "$work/life2"
expect_status 2 "$COUETTE" stats --lifetime "$work/life" "$work/life" "$work/life2" &&
  grep -q 'times differ' "$work/err" && pass "--lifetime: runs of other times refused" \
  || fail "--lifetime other times: $(cat "$work/err")"
printf '1 2\n' > "$work/life3"
expect_status 2 "$COUETTE" stats --lifetime "$work/life3" &&
  grep -q 'life3:1: column 3: allowed a finite number' "$work/err" && pass "--lifetime: short line refused" \
  || fail "--lifetime short line: $(cat "$work/err")"
expect_status 2 "$COUETTE" stats --lifetime "$work/life" "$work/life" &&
  grep -q '2 runs: allowed >= 3' "$work/err" && pass "--lifetime: two runs refused" \
  || fail "--lifetime two runs: $(cat "$work/err")"
done_testing
