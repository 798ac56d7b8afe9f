#!/bin/sh
# couette sweep: the product of the values, one file each named from the
# values, each equal to the last bit to `couette simulate` of the scene
# with those values; DIR/index.tsv; complete files skipped on a second
# run, a missing one made again; the slices of a job array together make
# the same files; a sweep stopped by SIGTERM goes on from its checkpoints
# when run again and ends with the same files; bad --vary refused with
# the scene file's message; a foreign file in the way refused.  A run
# list (--runs): each line's run equal to the last bit to `couette
# simulate` with the line's --set, the index naming scene and
# assignments, complete runs skipped, slices, a failed run's exit 1, bad
# lines refused with LIST:LINE and the reason before anything runs.
. "$srcdir/tests/testlib.sh"
cd "$work" || exit 1
cell_scene 600 > cell.ini
vary="--vary collisions.e_n=0.7,0.9 --vary init.seed=1..2"
names="e_n=0.7,seed=1 e_n=0.7,seed=2 e_n=0.9,seed=1 e_n=0.9,seed=2"

expect_status 0 "$COUETTE" sweep cell.ini $vary -o runs -j2 -q && pass "sweep of 2 x 2 runs"
for n in $names; do [ -f "runs/$n.h5" ] || fail "runs/$n.h5 not made"; done
[ "$(grep -c '	done	' runs/index.tsv)" -eq 4 ] && pass "index.tsv: 4 runs done" \
  || fail "index.tsv: $(cat runs/index.tsv)"
expect_in runs/index.tsv '^0.9	2	e_n=0.9,seed=2.h5	done	[0-9.]*$' "index.tsv: values, file, status, CPU"

# one run by hand: the scene with e_n = 0.9 and seed 2 written out
sed 's/^e_n = 0.8/e_n = 0.9/' cell.ini > hand.ini
printf '[init]\nseed = 2\n' >> hand.ini
expect_status 0 "$COUETTE" simulate hand.ini -o A.h5 -q
cp "runs/e_n=0.9,seed=2.h5" B.h5
same_run A B "the sweep's e_n=0.9,seed=2 and simulate"

# again: everything skipped; then a lost file made again
cp runs/index.tsv index.first
expect_status 0 "$COUETTE" sweep cell.ini $vary -o runs -j2 -q
[ "$(grep -c '	skipped	' runs/index.tsv)" -eq 4 ] && pass "a second sweep skips the 4 complete runs" \
  || fail "second sweep: $(cat runs/index.tsv)"
rm "runs/e_n=0.7,seed=2.h5"
expect_status 0 "$COUETTE" sweep cell.ini $vary -o runs -j2 -q
[ "$(grep -c '	done	' runs/index.tsv)" -eq 1 ] && grep -q 'seed=2.h5	done' runs/index.tsv &&
  pass "a lost file is made again, the rest skipped" || fail "resumed sweep: $(cat runs/index.tsv)"

# a job array of 2 tasks
for t in 0 1; do
  expect_status 0 "$COUETTE" sweep cell.ini $vary -o arr --task $t --tasks 2 -q ||
    fail "task $t"
done
[ "$(cat arr/index.0.tsv arr/index.1.tsv | grep -c '	done	')" -eq 4 ] &&
  pass "2 tasks ran the 4 runs between them" || fail "tasks: $(cat arr/index.*.tsv)"
cp "arr/e_n=0.7,seed=1.h5" A.h5; cp "runs/e_n=0.7,seed=1.h5" B.h5
same_run A B "a task's run and the sweep's"

# stopped by SIGTERM to its process group, then run again
if command -v setsid >/dev/null; then
  sed 's/^time = 600/time = 20000/' cell.ini > long.ini
  setsid "$COUETTE" sweep long.ini --vary init.seed=1..2 -o stop -j2 -q 2> stop.err &
  pid=$!
  sleep 1
  kill -TERM -- -$pid 2>/dev/null
  wait $pid
  got=$?
  [ "$got" -eq 143 ] && pass "SIGTERM stops the sweep with 143" \
    || fail "stopped sweep exited $got: $(cat stop.err)"
  [ "$(grep -c '	stopped	' stop/index.tsv)" -eq 2 ] && ls stop/*.ckpt >/dev/null 2>&1 &&
    pass "both runs stopped at checkpoints" || fail "stopped: $(cat stop/index.tsv)"
  expect_status 0 "$COUETTE" sweep long.ini --vary init.seed=1..2 -o stop -j2 -q &&
    pass "the stopped sweep goes on"
  expect_status 0 "$COUETTE" simulate long.ini --seed 2 -o A.h5 -q
  cp stop/seed=2.h5 B.h5
  same_run A B "a stopped and resumed sweep run and simulate"
else
  echo "setsid missing: the stopped sweep is not tested"
fi

# refusals
expect_status 2 "$COUETTE" sweep cell.ini --vary collisions.e_n=0.7,1.5 -o bad -q &&
  expect_in "$work/err" 'collisions.e_n: 1.5 is out of range' "a bad value: the scene's message"
expect_status 2 "$COUETTE" sweep cell.ini --vary collisions.nonsense=1 -o bad -q &&
  expect_in "$work/err" 'nonsense' "an unknown key refused"
[ ! -d bad ] || fail "a refused sweep made its directory"
cp A.h5 "runs/e_n=0.7,seed=1.h5"
expect_status 2 "$COUETTE" sweep cell.ini $vary -o runs -q &&
  expect_in "$work/err" 'made from another scene or values' "a foreign file in the way refused"
# run lists: lines of two scenes, with and without a name, and comments
cat > runs.txt <<EOF
# the runs of a run list
cell.ini collisions.e_n=0.9 init.seed=2 -o hot

$work/hand.ini init.v_d=2.5 run.time=300   # the other scene, named by its values
cell.ini init.placement=stripe init.stripe_width=28 -o stripe
EOF
expect_status 0 "$COUETTE" sweep --runs runs.txt --set run.relax=5 -o list -j2 -q &&
  pass "a run list of 3 runs"
[ "$(grep -c '	done	' list/index.tsv)" -eq 3 ] && pass "index.tsv of the list: 3 runs done" \
  || fail "list index.tsv: $(cat list/index.tsv)"
expect_in list/index.tsv '^# scene	set	file	status	cpu_s$' "the list's index: scene, set, file, status, CPU"
expect_in list/index.tsv "^$work/hand.ini	init.v_d=2.5 run.time=300	hand,v_d=2.5,time=300.h5	done	" \
  "a line without -o is named by its scene and values"
expect_status 0 "$COUETTE" simulate cell.ini --set run.relax=5 --set collisions.e_n=0.9 \
  --set init.seed=2 -o A.h5 -q
cp list/hot.h5 B.h5
same_run A B "a run list's run and simulate with its --set"
expect_status 0 "$COUETTE" simulate hand.ini --set run.relax=5 --set init.v_d=2.5 \
  --set run.time=300 -o A.h5 -q
cp "list/hand,v_d=2.5,time=300.h5" B.h5
same_run A B "a run list's run of another scene and simulate"
expect_status 0 "$COUETTE" sweep --runs runs.txt --set run.relax=5 -o list -q
[ "$(grep -c '	skipped	' list/index.tsv)" -eq 3 ] && pass "a run list again: the 3 runs skipped" \
  || fail "list again: $(cat list/index.tsv)"
for t in 0 1; do
  expect_status 0 "$COUETTE" sweep --runs runs.txt --set run.relax=5 -o larr --task $t --tasks 2 -q
done
[ "$(cut -f 3,4 larr/index.0.tsv | tr '\t\n' ': ')" = "file:status hot.h5:done stripe.h5:done " ] &&
  [ "$(cut -f 3,4 larr/index.1.tsv | tr '\t\n' ': ')" = "file:status hand,v_d=2.5,time=300.h5:done " ] &&
  pass "a run list in 2 slices: runs 1 and 3, run 2" || fail "list slices: $(cat larr/index.*.tsv)"
cp larr/stripe.h5 A.h5; cp list/stripe.h5 B.h5
same_run A B "a slice's run and the whole list's"

# a run that fails: the others still run, the index says which, exit 1
printf '%s\n' "cell.ini init.placement=restart init.restart_file=cell.ini -o broken" \
  "cell.ini -o fine" > fails.txt
expect_status 1 "$COUETTE" sweep --runs fails.txt -o fails -j1 -q &&
  expect_in fails/index.tsv '	broken.h5	failed(2)	' "a failed run: failed(2) in the index, exit 1"
expect_in fails/index.tsv '	fine.h5	done	' "the run after a failed one is made"
expect_in "$work/err" 'broken: init.restart_file: cell.ini: not an HDF5 file' "the failed run's message"

# bad lines: refused with the list's file and line, nothing run
bad_list () { # LINE2 WANT WHAT: a list whose second line is LINE2
  printf '%s\n' "cell.ini -o good" "$1" > bad.txt
  expect_status 2 "$COUETTE" sweep --runs bad.txt -o badlist -q &&
    expect_in "$work/err" "bad.txt:2: $2" "$3"
}
bad_list "cell.ini collisions.e_n=1.5" 'collisions.e_n=1.5: .*collisions.e_n: 1.5 is out of range' \
  "a bad value refused with LIST:LINE and the scene's message"
bad_list "cell.ini init.seed" 'init.seed: allowed SECTION.KEY=VALUE or -o NAME' "a stray word refused"
bad_list "missing.ini" 'missing.ini: ' "a missing scene refused"
bad_list "cell.ini -o good" 'good: already the name of the run of bad.txt:1' "a name twice refused"
bad_list "cell.ini -o a/b" '-o a/b: allowed a name of letters' "a name with a slash refused"
[ ! -d badlist ] || fail "a refused run list made its directory"
expect_status 2 "$COUETTE" sweep --runs runs.txt cell.ini -o badlist -q &&
  expect_in "$work/err" 'give no SCENE' "--runs with a SCENE refused"
expect_status 2 "$COUETTE" sweep --runs runs.txt --vary init.seed=1,2 -o badlist -q &&
  expect_in "$work/err" '--runs and --vary do not go together' "--runs with --vary refused"
expect_status 2 "$COUETTE" sweep --runs nothing.txt -o badlist -q &&
  expect_in "$work/err" 'nothing.txt: No such file' "a missing list refused"
done_testing
