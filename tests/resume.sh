#!/bin/sh
# `couette simulate --resume` continues an interrupted run bit for bit:
# run A goes to the end uninterrupted; run B, the same command, is killed
# (SIGKILL) once it has written a checkpoint, and a new process resumes it
# from that checkpoint.  The final states (positions, velocities, spins,
# image counts), the tallies and the observables of A and B must be
# identical to the last bit (`couette export` prints %.17g, which
# round-trips doubles exactly).  Checked for both engines: the soft-sphere
# engine's steps stop at or just past a checkpoint instant.
. "$srcdir/tests/testlib.sh"
cd "$work" || exit 1
cat > cell.ini <<'INI'
; the paper's cell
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
time = 3000
checkpoint_every = 50
rebase_every = 7
[observe]
timeseries = 1
pressure = yes
INI
# soft spheres cost more per time unit: a shorter run, checkpoints more often
sed -e 's/^time = 3000/time = 40/' -e 's/^checkpoint_every = 50/checkpoint_every = 0.5/' \
    -e 's/^\[run\]/[run]\nengine = dem/' cell.ini > soft.ini
# the TC model (collisions.tc) at an e_n where it acts: each disk's time
# of its last collision decides the next one's rule, and must survive
sed -e 's/^e_n = 0.8/e_n = 0.6\ntc = 0.005/' cell.ini > tc.ini

datasets="/state/x /state/y /state/vx /state/vy /state/omega /state/image_x /state/image_y"
profiles="/profiles/area_fraction /profiles/T_x /profiles/T_x_err"
series="/timeseries/t /timeseries/mean_y"
tallies='^(collisions|tc_elastic|events|wall_collisions_lower|dissipated|power_in|asymmetry|asymmetry_err) ='

# resume_case SCENE: A uninterrupted; B killed after its first checkpoint,
# then resumed; compare.
resume_case () {
  scene=$1
  rm -f A.* B.*
  expect_status 0 "$COUETTE" simulate $scene -o A.h5 -q && pass "$scene: run A to the end"
  "$COUETTE" simulate $scene -o B.h5 --checkpoint B.ckpt -q &
  pid=$!
  i=0
  while [ ! -f B.ckpt ] && [ $i -lt 600 ] && kill -0 $pid 2>/dev/null; do
    sleep 0.05; i=$((i + 1))
  done
  kill -KILL $pid 2>/dev/null
  wait $pid 2>/dev/null
  if [ -f B.h5 ] || [ ! -f B.ckpt ]; then
    fail "$scene: run B was not interrupted after a checkpoint (too fast?)"
    return
  fi
  pass "$scene: run B killed after a checkpoint"
  expect_status 0 "$COUETTE" simulate --resume B.ckpt -o B.h5 -q &&
    pass "$scene: run B resumed from its checkpoint"
  for f in A B; do
    { "$COUETTE" export $f.h5 $datasets && "$COUETTE" export $f.h5 $profiles &&
      "$COUETTE" export $f.h5 $series; } > $f.txt || fail "$scene: export of $f.h5"
  done
  if [ -s A.txt ] && cmp -s A.txt B.txt; then
    pass "$scene: final state and profiles identical bit for bit ($(wc -l < A.txt) rows)"
  else
    fail "$scene: final state or profiles differ: $(diff A.txt B.txt | head -n 4)"
  fi
  "$COUETTE" info A.h5 | grep -E "$tallies" > A.info
  "$COUETTE" info B.h5 | grep -E "$tallies" > B.info
  if [ -s A.info ] && cmp -s A.info B.info; then
    pass "$scene: tallies and results identical: $(tr '\n' ' ' < A.info)"
  else
    fail "$scene: tallies differ: $(paste A.info B.info | head -n 4)"
  fi
}

resume_case cell.ini
resume_case soft.ini
resume_case tc.ini
tc_elastic=$("$COUETTE" info A.h5 | sed -n 's/^tc_elastic = //p')
[ "${tc_elastic:-0}" -gt 0 ] && pass "tc.ini: the TC model acted ($tc_elastic elastic collisions)" ||
  fail "tc.ini: no collision was made elastic (tc_elastic = $tc_elastic): the case tests nothing"

# A resumed run keeps its run.time: the observers' blocks depend on it.
expect_status 2 "$COUETTE" simulate --resume B.ckpt --time 80 -o C.h5 -q &&
  grep -q 'keeps the run.time of its checkpoint' "$work/err" &&
  pass "--time cannot change a resumed run" || fail "--time on --resume: $(cat "$work/err")"
[ ! -f C.h5 ] || fail "a refused resume wrote C.h5"
done_testing
