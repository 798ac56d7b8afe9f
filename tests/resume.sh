#!/bin/sh
# `couette simulate --resume` continues an interrupted run bit for bit:
# run A goes to the end uninterrupted; run B, the same command, is killed
# (SIGKILL) once it has written a checkpoint, and a new process resumes it
# from that checkpoint.  The final states (positions, velocities, spins,
# image counts), the tallies and the observables of A and B must be
# identical to the last bit (testlib.sh's same_run).  Checked for both
# engines: the soft-sphere engine's steps stop at or just past a
# checkpoint instant.
. "$srcdir/tests/testlib.sh"
cd "$work" || exit 1
cell_scene 3000 | sed 's/^\[run\]/[run]\ncheckpoint_every = 50/' > cell.ini
# soft spheres cost more per time unit: a shorter run, checkpoints more often
sed -e 's/^time = 3000/time = 40/' -e 's/^checkpoint_every = 50/checkpoint_every = 0.5/' \
    -e 's/^\[run\]/[run]\nengine = dem/' cell.ini > soft.ini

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
  same_run A B "$scene"
}

resume_case cell.ini
resume_case soft.ini

# A resumed run keeps its run.time: the observers' blocks depend on it.
expect_status 2 "$COUETTE" simulate --resume B.ckpt --time 80 -o C.h5 -q &&
  grep -q 'keeps the run.time of its checkpoint' "$work/err" &&
  pass "--time cannot change a resumed run" || fail "--time on --resume: $(cat "$work/err")"
[ ! -f C.h5 ] || fail "a refused resume wrote C.h5"
done_testing
