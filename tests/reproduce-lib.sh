#!/bin/sh
# reproduce/lib.sh's checks cannot pass by accident: check, agree and
# binom_ok fail on an empty, nan, -nan or infinite input (awk reads an
# empty value as 0 and mawk compares nan as true), zverdict is undecided
# on one, and they pass or fail on numbers as their expressions say.
# sweep_runs runs a run list through couette sweep: a collapsed run kept,
# named and counted, kept runs counted too under REPRODUCE_RESUME=1, a
# failed run named and the script stopped.
. "${srcdir:-.}/tests/testlib.sh"
top=$(cd "$top_srcdir" && pwd)
REPRODUCE_OUT=$work srcdir=$top
. "$top/reproduce/lib.sh"
set +e

# expect_check WANT CMD...: the check CMD prints one line with WANT (ok
# or FAILED).
expect_check () {
  want=$1; shift
  line=$("$@")
  case $line in
    *": $want ("*) pass "$want: $line" ;;
    *) fail "expected $want from '$*', got: $line" ;;
  esac
}

expect_check ok check t1 'd <= 3' d=1
expect_check FAILED check t1b 'd <= 3' d=4
for bad in '' nan -nan NaN inf -inf Infinity abc 1..2 - ; do
  expect_check FAILED check "t_$bad" 'd <= 3' "d=$bad"
  expect_check FAILED check "t2_$bad" 'd <= 3 * sqrt(ex * ex)' d=1 "ex=$bad"
done
expect_check ok check t5 'd <= 3' d=-2.5e-3
expect_check ok check t6 'd <= 3' d=+.5

expect_check ok agree a1 0.10 0.01 0.11 0.01
expect_check FAILED agree a2 0.10 0.01 0.20 0.01
for bad in '' nan -nan inf; do
  expect_check FAILED agree "a_x$bad" "$bad" 0.01 0.11 0.01
  expect_check FAILED agree "a_ex$bad" 0.10 "$bad" 0.11 0.01
  expect_check FAILED agree "a_r$bad" 0.10 0.01 "$bad" 0.01
  expect_check FAILED agree "a_er$bad" 0.10 0.01 0.11 "$bad"
done

# Welch: errors 0.01 (4 seeds) and 0.005 (8 seeds) give nu = 4 (4.6
# rounded down) and the 1 % point 4.604 of t: |d| <= 4.604 * 0.01118 =
# 0.0515
expect_check ok agree w1 0.10 0.01 0.15 0.005 4 8
expect_check FAILED agree w2 0.10 0.01 0.16 0.005 4 8
expect_check FAILED agree w3 0.10 0.01 0.13 0.005 1 8
for bad in '' nan inf; do
  expect_check FAILED agree "w_x$bad" "$bad" 0.01 0.13 0.005 4 8
  expect_check FAILED agree "w_nq$bad" 0.10 0.01 0.13 0.005 "$bad" 8
done

# 45 of 47 at p = 0.94: P(X <= 45) = 0.78; 30 of 47: 4e-8
expect_check ok binom_ok b1 45 47 0.94
expect_check FAILED binom_ok b2 30 47 0.94
for bad in '' nan -nan inf; do
  expect_check FAILED binom_ok "b_k$bad" "$bad" 47 0.94
  expect_check FAILED binom_ok "b_n$bad" 45 "$bad" 0.94
  expect_check FAILED binom_ok "b_p$bad" 45 47 "$bad"
done

# isnum, which the checks and the claims use
for x in 0 -1 2.5 .5 +3e-7 1E10; do
  isnum "$x" && pass "isnum $x" || fail "isnum '$x' false"
done
for x in '' nan -nan inf -inf 1e 1.2.3 '1 2' 0x10; do
  isnum "$x" && fail "isnum '$x' true" || pass "not isnum '$x'"
done

# meanerr: 1..4 have mean 2.5, standard error sqrt(5/3)/2 = 0.645497
r=$(printf '1\n2\n3\n4\n' | meanerr)
[ "$r" = "2.5 0.645497 4" ] && pass "meanerr $r" || fail "meanerr: '$r'"
# zverdict: 2 sigma without degrees of freedom; with them Student's
# two-sided 4.55 % point, 4.53 for 2 dof (3 seeds), 2.43 for 7; and
# undecided on anything that is not a number
expect_verdict () {
  want=$1; shift
  got=$(zverdict "$@")
  [ "$got" = "$want" ] && pass "zverdict $*: $got" || fail "zverdict $*: $got, want $want"
}
expect_verdict supported 2.5
expect_verdict contradicted -2.5
expect_verdict undecided 1.9
expect_verdict undecided 2.5 2
expect_verdict supported 4.6 2
expect_verdict contradicted -4.6 2
expect_verdict supported 2.5 7
expect_verdict undecided 2.4 7
for bad in '' nan inf; do
  expect_verdict undecided "$bad"
  expect_verdict undecided 5 "$bad"
done
# holds: a comparison of numbers only
holds 'a > b' a=2 b=1 && pass "holds 2 > 1" || fail "holds 2 > 1 false"
holds 'a > b' a=1 b=2 && fail "holds 1 > 2 true" || pass "holds 1 > 2 false"
for bad in '' nan -nan inf; do
  holds 'a > b' "a=$bad" b=1 && fail "holds '$bad' > 1 true" || pass "holds '$bad' > 1 false"
  holds 'a <= b' a=1 "b=$bad" && fail "holds 1 <= '$bad' true" || pass "holds 1 <= '$bad' false"
done
# zcompare / zdiff: 3 +- 0.3 against 1 +- 0.4 is 4 errors apart, 100 %
# relative (4 sqrt(0.09 + 1.44) / 16 = 0.3092); no errors or a
# non-number: nan, never a difference of 0
w=$(zcompare 3 0.3 1 0.4)
[ "$(kv z $w)" = 4 ] && [ "$(kv rel $w)" = 1 ] && [ "$(kv rel_err $w)" = 0.3092 ] &&
  [ "$(kv side $w)" = 1 ] && pass "zcompare: $w" || fail "zcompare 3 0.3 1 0.4: $w"
[ "$(zdiff 1 0.5 3 0)" = -4 ] && pass "zdiff against an exact value" || fail "zdiff 1 0.5 3 0: $(zdiff 1 0.5 3 0)"
for args in "1 0 1 0" "nan 1 1 1" "1 1 '' 1" "1 inf 1 1"; do
  eval "set -- $args"
  [ "$(zdiff "$@")" = nan ] && pass "zdiff $args: nan" || fail "zdiff $args: $(zdiff "$@")"
done
# zdof: equal errors of 5 seeds each pool to 8; 4 and 8 seeds with
# errors 0.01 and 0.005 give 4.6, rounded down to 4; one seed gives none
[ "$(zdof 0.1 5 0.1 5)" = 8 ] && pass "zdof pooled" || fail "zdof 0.1 5 0.1 5: $(zdof 0.1 5 0.1 5)"
[ "$(zdof 0.01 4 0.005 8)" = 4 ] && pass "zdof 4 and 8" || fail "zdof 0.01 4 0.005 8: $(zdof 0.01 4 0.005 8)"
[ -z "$(zdof 0.1 1 0.1 5)" ] && pass "zdof of one seed is empty" || fail "zdof of one seed: $(zdof 0.1 1 0.1 5)"
# sweep_runs: one run that ends normally, one that collapses (hard disks
# at e_n = 0.5 without the TC model collapse at t = 12.5)
base=$top/reproduce/asymmetry/base.ini
: > "$work/list"
queue_run "$work/list" "$base" fine collisions.e_n=0.9 run.relax=10 run.time=10 observe.profiles=no
queue_run "$work/list" "$base" falls collisions.e_n=0.5 collisions.tc=0 run.time=30 observe.profiles=no
[ "$(sed -n 2p "$work/list")" = "$base collisions.e_n=0.5 collisions.tc=0 run.time=30 observe.profiles=no -o falls" ] &&
  pass "queue_run: a run list line" || fail "queue_run: $(cat "$work/list")"
said=$(sweep_runs "$work/list" "$work/sr")
case $said in
  *"note: $work/sr/falls.h5: inelastic collapse at t = "[0-9]*": disk "*"collapsed=1 of 2 runs")
    pass "sweep_runs: the collapse named with its message and counted" ;;
  *) fail "sweep_runs: $said" ;;
esac
run_collapsed "$work/sr/falls.h5" && ! run_collapsed "$work/sr/fine.h5" &&
  pass "run_collapsed: from the run's file" || fail "run_collapsed"
said=$(REPRODUCE_RESUME=1; sweep_runs "$work/list" "$work/sr")
[ "$(grep -c '	skipped	' "$work/sr/index.tsv")" = 2 ] &&
  case $said in *"falls.h5: inelastic collapse at t = "[0-9]*" (a run kept)"*"collapsed=1 of 2 runs") true ;; *) false ;; esac &&
  pass "sweep_runs under REPRODUCE_RESUME=1: both kept, the kept collapse counted" || fail "resumed: $said"
said=$(sweep_runs "$work/list" "$work/sr")
[ "$(grep -c '	skipped	' "$work/sr/index.tsv")" = 0 ] && pass "sweep_runs: without resuming every run made anew" \
  || fail "fresh: $(cat "$work/sr/index.tsv")"
queue_run "$work/list" "$base" broken init.placement=restart init.restart_file="$base"
said=$(sweep_runs "$work/list" "$work/sr")
said="$said exit $?"
case $said in
  *"run $work/sr/broken.h5: failed(2): couette sweep: broken: init.restart_file: "*"simulation failed exit 1")
    pass "sweep_runs: a failed run named, the script stopped" ;;
  *) fail "a failed run: $said" ;;
esac
done_testing
