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
snapshots = 12
stress = yes
INI
# soft spheres cost more per time unit: a shorter run, checkpoints more often
sed -e 's/^time = 3000/time = 40/' -e 's/^checkpoint_every = 50/checkpoint_every = 0.5/' \
    -e 's/^\[run\]/[run]\nengine = dem/' cell.ini > soft.ini
# the TC model (collisions.tc) at an e_n where it acts: each disk's time
# of its last collision decides the next one's rule, and must survive
sed -e 's/^e_n = 0.8/e_n = 0.6\ntc = 0.005/' cell.ini > tc.ini

datasets="/state/x /state/y /state/vx /state/vy /state/omega /state/image_x /state/image_y"
profiles="/profiles/area_fraction /profiles/T_x /profiles/T_x_err /stress/P_xy /stress/P_yy_err"
series="/timeseries/t /timeseries/mean_y"
tallies='^(collisions|tc_elastic|events|wall_collisions_lower|dissipated|power_in|asymmetry|asymmetry_err) ='

# interrupt SCENE NAME: run SCENE into NAME.h5 and kill it (SIGKILL) once
# it has written its checkpoint NAME.ckpt.
interrupt () {
  "$COUETTE" simulate $1 -o $2.h5 --checkpoint $2.ckpt -q &
  pid=$!
  i=0
  while [ ! -f $2.ckpt ] && [ $i -lt 600 ] && kill -0 $pid 2>/dev/null; do
    sleep 0.05; i=$((i + 1))
  done
  kill -KILL $pid 2>/dev/null
  wait $pid 2>/dev/null
  if [ -f $2.h5 ] || [ ! -f $2.ckpt ]; then
    fail "$1: run $2 was not interrupted after a checkpoint (too fast?)"
    return 1
  fi
  pass "$1: run $2 killed after a checkpoint"
}

# resume_case SCENE: A uninterrupted; B killed after its first checkpoint,
# then resumed; compare.
resume_case () {
  scene=$1
  rm -f A.* B.*
  expect_status 0 "$COUETTE" simulate $scene -o A.h5 -q && pass "$scene: run A to the end"
  interrupt $scene B || return
  expect_status 0 "$COUETTE" simulate --resume B.ckpt -o B.h5 -q &&
    pass "$scene: run B resumed from its checkpoint"
  for f in A B; do
    { "$COUETTE" export $f.h5 $datasets && "$COUETTE" export $f.h5 $profiles &&
      "$COUETTE" export $f.h5 /stress/wall_P_xy &&
      "$COUETTE" export $f.h5 $series; } > $f.txt || fail "$scene: export of $f.h5"
  done
  "$COUETTE" ls A.h5 | awk '$2 ~ /^\[[0-9]/ { print $1 }' > A.sets
  "$COUETTE" ls B.h5 | awk '$2 ~ /^\[[0-9]/ { print $1 }' > B.sets
  if [ "$(grep -c . A.sets)" -gt 40 ] && cmp -s A.sets B.sets; then
    same=0
    while read -r set; do
      "$COUETTE" export A.h5 "$set" > A.set && "$COUETTE" export B.h5 "$set" > B.set &&
        cmp -s A.set B.set && same=$((same + 1)) || fail "$scene: $set differs"
    done < A.sets
    pass "$scene: all $same datasets of the resumed file equal the uninterrupted one's"
  else
    fail "$scene: the files hold other datasets: $(diff A.sets B.sets | head -n 4)"
  fi
  ls B.h5.tmp.* >/dev/null 2>&1 && fail "$scene: the resumed run left its partial output"
  grep -q '^/snapshots/x$' A.sets && grep -q '^/timeseries/t$' A.sets ||
    fail "$scene: no streamed snapshots or time series to compare"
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
[ "${tc_elastic:-0}" -gt 0 ] && pass "tc.ini: the TC model acted ($tc_elastic elastic collisions)" \
  || fail "tc.ini: no collision was made elastic (tc_elastic = $tc_elastic): the case tests nothing"

# A checkpoint whose partial output is gone or damaged is refused,
# naming that file, and leaves no output.
interrupt cell.ini D
partial=$(ls D.h5.tmp.* 2>/dev/null | head -n 1)
if [ -n "$partial" ]; then
  : > "$partial"
  expect_status 2 "$COUETTE" simulate --resume D.ckpt -o D.h5 -q &&
    grep -q "$partial: the partial output .* damaged" "$work/err" &&
    pass "a damaged partial output: exit 2 naming it" || fail "damaged partial: $(cat "$work/err")"
  [ ! -f D.h5 ] || fail "a refused resume wrote D.h5"
else
  fail "no partial output left beside B.h5 to damage"
fi

# A resumed run keeps its run.time: the observers' blocks depend on it.
expect_status 2 "$COUETTE" simulate --resume B.ckpt --time 80 -o C.h5 -q &&
  grep -q 'keeps the run.time of its checkpoint' "$work/err" &&
  pass "--time cannot change a resumed run" || fail "--time on --resume: $(cat "$work/err")"
[ ! -f C.h5 ] || fail "a refused resume wrote C.h5"
done_testing
