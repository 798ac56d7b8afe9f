#!/bin/sh
# A run that the batch system ends survives it: SIGTERM (or SIGINT) stops
# `couette simulate` at the engine's next safe instant with a checkpoint
# and exit status 143 (130), though the scene asks for no checkpoints;
# resumed, it ends identical to the last bit to a run never stopped
# (testlib.sh's same_run).  Both engines.  Also: --progress=lines prints
# plain lines with the percent done, collisions per second and time left.
. "$srcdir/tests/testlib.sh"
cd "$work" || exit 1
cell_scene 4000 > cell.ini   # no run.checkpoint_every
sed -e 's/^time = 4000/time = 60/' -e 's/^\[run\]/[run]\nengine = dem/' cell.ini > soft.ini

# signal_case SCENE SIGNAL STATUS: A to the end; B stopped by SIGNAL once
# its progress lines show it measuring, then resumed; compare.
signal_case () {
  rm -f A.* B.*
  expect_status 0 "$COUETTE" simulate "$1" -o A.h5 -q && pass "$1: run A to the end"
  "$COUETTE" simulate "$1" -o B.h5 --progress=lines --progress-every=0.05 2> B.err &
  pid=$!
  i=0
  while ! grep -q 'done' B.err && [ $i -lt 600 ] && kill -0 $pid 2>/dev/null; do
    sleep 0.05; i=$((i + 1))
  done
  kill -"$2" $pid 2>/dev/null
  wait $pid
  got=$?
  if [ "$got" -ne "$3" ] || [ -f B.h5 ] || [ ! -f B.h5.ckpt ]; then
    fail "$1: SIG$2: exit $got (expected $3), B.h5 $([ -f B.h5 ] && echo written || echo absent), checkpoint $([ -f B.h5.ckpt ] && echo written || echo absent): $(tail -n 2 B.err)"
    return
  fi
  pass "$1: SIG$2 stopped run B with exit $got and a checkpoint: $(tail -n 1 B.err)"
  if grep -Eq '^couette simulate: [0-9.]+ % done, [0-9.e+]+ collisions/s, [0-9]+ s left$' B.err; then
    pass "$1: --progress=lines: $(head -n 1 B.err)"
  else
    fail "$1: --progress=lines: $(head -n 2 B.err)"
  fi
  expect_status 0 "$COUETTE" simulate --resume B.h5.ckpt -o B.h5 -q &&
    pass "$1: run B resumed from its checkpoint"
  same_run A B "$1 after SIG$2"
}

signal_case cell.ini TERM 143
signal_case soft.ini INT 130
done_testing
