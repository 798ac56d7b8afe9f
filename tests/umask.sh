#!/bin/sh
# Output files are written under a private temporary name (mkstemp,
# mode 0600) and renamed at the end: the result must still carry the
# mode the umask gives any new file (0666 & ~umask), so colleagues can
# read it; `couette diffusion` rewriting a file keeps its mode.
. "$srcdir/tests/testlib.sh"
top=$(cd "$top_srcdir" && pwd)
cd "$work" || exit 1
mode () { stat -c %a "$1"; }
for mask in 022 027 077; do
  (umask $mask && "$COUETTE" jr --e-n 0.9 --area-fraction 0.4 -o jr$mask.h5 >/dev/null 2>err)
  want=$(printf '%o' $((0666 & ~0$mask)))
  got=$(mode jr$mask.h5 2>/dev/null)
  [ "$got" = "$want" ] && pass "jr -o under umask $mask: mode $got" \
    || fail "jr -o under umask $mask: mode '$got', expected $want ($(cat err))"
done
(umask 022 && "$COUETTE" simulate "$top/tests/scenes/observed.ini" -o run.h5 -q 2>err)
[ "$(mode run.h5 2>/dev/null)" = 644 ] && pass "simulate -o under umask 022: 644" \
  || fail "simulate -o under umask 022: mode '$(mode run.h5 2>/dev/null)' ($(cat err))"
chmod 640 run.h5
(umask 077 && "$COUETTE" diffusion run.h5 >/dev/null 2>err)
[ "$(mode run.h5)" = 640 ] && pass "diffusion rewriting a file keeps its mode 640" \
  || fail "diffusion rewrote run.h5 with mode $(mode run.h5) ($(cat err))"
done_testing
