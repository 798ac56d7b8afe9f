#!/bin/sh
# `couette simulate --resume` continues a run bit for bit: run A goes to
# T uninterrupted (checkpointing at T/2 on its way); run B stops just
# after its checkpoint at T/2 and a new process resumes it to T.  The
# final states (positions, velocities, spins, image counts) and the
# collision counts of A and B must be identical to the last bit
# (`couette export` prints %.17g, which round-trips doubles exactly).
. "$srcdir/tests/testlib.sh"
cd "$work" || exit 1
cat > cell.ini <<'INI'
; the paper's cell, short
[box]
Lx = 40
Ly = 40
[particles]
N = 240
[collisions]
e_n = 0.8
e_t = -0.3
mu = 0.2
[walls]
U = 5
[run]
relax = 10
time = 40
checkpoint_every = 25
rebase_every = 7
[observe]
timeseries = 1
pressure = yes
INI
state="/state/x /state/y /state/vx /state/vy /state/omega /state/image_x /state/image_y"
expect_status 0 "$COUETTE" simulate cell.ini -o A.h5 --checkpoint A.ckpt -q &&
  pass "run A to T = 50"
[ -f A.ckpt ] && pass "run A left its checkpoint" || fail "no checkpoint A.ckpt"
# B: measurement 15.5 ends at 25.5, just past the checkpoint at 25
expect_status 0 "$COUETTE" simulate cell.ini --time 15.5 -o B1.h5 --checkpoint B.ckpt -q &&
  pass "run B to 25.5"
expect_status 0 "$COUETTE" simulate --resume B.ckpt --time 40 -o B.h5 -q &&
  pass "run B resumed from its checkpoint at 25 to 50"
"$COUETTE" export A.h5 $state > A.txt && "$COUETTE" export B.h5 $state > B.txt
if [ -s A.txt ] && cmp -s A.txt B.txt; then
  pass "final states identical bit for bit ($(wc -l < A.txt) disks)"
else
  fail "final states differ: $(diff A.txt B.txt | head -n 4)"
fi
"$COUETTE" info A.h5 | grep -E '^(collisions|events|wall_collisions_lower|dissipated) =' > A.info
"$COUETTE" info B.h5 | grep -E '^(collisions|events|wall_collisions_lower|dissipated) =' > B.info
if [ -s A.info ] && cmp -s A.info B.info; then
  pass "tallies identical: $(tr '\n' ' ' < A.info)"
else
  fail "tallies differ: $(paste A.info B.info | head -n 4)"
fi
# B's first leg must really have stopped early, or the test proves nothing
t1=$("$COUETTE" info B1.h5 | sed -n 's/^t_end = //p')
[ "$t1" = "25.5" ] && pass "run B's first leg ended at t = 25.5" || fail "B1 ended at $t1"
done_testing
