#!/bin/sh
# Every kind of bad scene gives "FILE:LINE: section.key: ..." on stderr,
# exit status 2 and no output file.  Each tests/scenes/bad-*.ini names the
# message it must produce on its first line ("; expect: ...").
. "${srcdir:-.}/tests/testlib.sh"

for scene in "$srcdir"/tests/scenes/bad-*.ini; do
  name=$(basename "$scene")
  expect=$(sed -n '1s/^; expect: //p' "$scene")
  (cd "$(dirname "$scene")" && "$COUETTE" simulate "$name" -o "$work/out.h5") \
    >"$work/out" 2>"$work/err"
  rc=$?
  if [ "$rc" -ne 2 ]; then fail "$name: exit $rc, expected 2"; continue; fi
  if ! grep -qF "$expect" "$work/err"; then
    fail "$name: stderr lacks '$expect': $(cat "$work/err")"; continue
  fi
  if ls "$work" | grep -q '^out\.h5'; then fail "$name: an output file was created"; continue; fi
  pass "$name"
done
done_testing
