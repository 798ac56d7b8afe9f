#!/bin/sh
# couette sweep: the product of the values, one file each named from the
# values, each equal to the last bit to `couette simulate` of the scene
# with those values; DIR/index.tsv; complete files skipped on a second
# run, a missing one made again; the slices of a job array together make
# the same files; a sweep stopped by SIGTERM goes on from its checkpoints
# when run again and ends with the same files; bad --vary refused with
# the scene file's message; a foreign file in the way refused.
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
done_testing
