#!/bin/sh
# Job arrays: `couette simulate --members A:B` writes the part of an
# ensemble run that holds members A..B, and `couette merge` combines the
# parts, in any order, into the file of the whole run -- equal to the last
# bit to `--jobs 1` and to `--jobs 3` (every way of running the members
# adds them to the total one at a time in member order, ensemble.h).  All
# the observers are on (profiles, pressure, walls, time series,
# snapshots, MSD and VACF); the comparison covers every scalar result
# but the CPU times and the datasets of each group (testlib.sh's
# ensemble_results).  Also: merge refuses
# parts that are not one run's members, each once, naming the file; and
# --jobs defaults to the CPUs of the affinity mask (taskset).
. "$srcdir/tests/testlib.sh"
scenes=$(cd "$srcdir/tests/scenes" && pwd)
cd "$work" || exit 1
cp "$scenes/ensemble-cell.ini" ens.ini

expect_status 0 "$COUETTE" simulate ens.ini -o S.h5 -j1 -q && pass "the whole run, one process"
expect_status 0 "$COUETTE" simulate ens.ini -o P.h5 -j3 -q && pass "the whole run, 3 workers"
for r in 0:1 2:3 4:4; do
  expect_status 0 "$COUETTE" simulate ens.ini --members $r -o part$r.h5 -q &&
    pass "part $r"
done
expect_status 0 "$COUETTE" merge part4:4.h5 part0:1.h5 part2:3.h5 -o M.h5 &&
  pass "merge of the parts, out of order"
for f in S P M; do ensemble_results $f.h5 > $f.txt 2> $f.err || fail "results of $f.h5: $(cat $f.err)"; done
[ "$(wc -l < S.txt)" -gt 100 ] || fail "too little compared: $(wc -l < S.txt) lines"
cmp -s S.txt P.txt && pass "3 workers = one process, to the last bit ($(wc -l < S.txt) lines)" \
  || fail "3 workers differ: $(diff S.txt P.txt | head -n 4)"
cmp -s S.txt M.txt && pass "merged parts = one process, to the last bit" \
  || fail "merged parts differ: $(diff S.txt M.txt | head -n 4)"

# --jobs defaults to the CPUs of the affinity mask, not the online CPUs
if command -v taskset >/dev/null && [ "$(nproc --all)" -ge 2 ]; then
  expect_status 0 taskset -c 0 "$COUETTE" simulate ens.ini -o T1.h5 -q
  expect_status 0 taskset -c 0,1 "$COUETTE" simulate ens.ini -o T2.h5 -q
  j1=$("$COUETTE" info T1.h5 | sed -n 's/^ensemble_jobs = //p')
  j2=$("$COUETTE" info T2.h5 | sed -n 's/^ensemble_jobs = //p')
  [ "$j1" = 1 ] && [ "$j2" = 2 ] && pass "--jobs default: 1 worker on 1 CPU of the mask, 2 on 2" \
    || fail "--jobs default under taskset: $j1 and $j2 workers, expected 1 and 2"
fi

# refusals: a member missing, a member twice, a foreign file, another seed
expect_status 2 "$COUETTE" merge part0:1.h5 part4:4.h5 -o X.h5 &&
  expect_in "$work/err" 'expected the part that starts at member 2' \
    "merge: a missing member is refused"
expect_status 2 "$COUETTE" merge part0:1.h5 part0:1.h5 part2:3.h5 part4:4.h5 -o X.h5 &&
  expect_in "$work/err" 'each member once' "merge: a member twice is refused"
expect_status 2 "$COUETTE" merge part0:1.h5 S.h5 -o X.h5 &&
  expect_in "$work/err" 'S.h5 is not a couette part' "merge: a foreign file is refused"
expect_status 0 "$COUETTE" simulate ens.ini --seed 8 --members 2:4 -o other.h5 -q
expect_status 2 "$COUETTE" merge part0:1.h5 other.h5 -o X.h5 &&
  expect_in "$work/err" 'other.h5: another scene, run length, seed' \
    "merge: a part of another run is refused"
[ ! -f X.h5 ] || fail "a refused merge wrote X.h5"
expect_status 2 "$COUETTE" simulate ens.ini --members 4:9 -o Y.h5 -q &&
  expect_in "$work/err" 'allowed a range within 0..4' "--members beyond the ensemble is refused"
expect_status 2 "$COUETTE" simulate ens.ini --members 3 -o Y.h5 -q &&
  expect_in "$work/err" '\-\-members=3: allowed A:B' "--members needs A:B"
[ ! -f Y.h5 ] || fail "a refused --members wrote Y.h5"
done_testing
