#!/bin/sh
# couette simulate --set and --dry-run: keys set from the command line are
# validated like the file and reach the output; the resolved scene prints
# as a scene file that reads back as the same scene.
. "${srcdir:-.}/tests/testlib.sh"

cat > "$work/s.ini" <<'INI'
[box]
Lx = 20
Ly = 20
[particles]
N = 50
[collisions]
e_n = 0.9
[walls]
U = 1
[run]
time = 1
INI

expect_status 0 "$COUETTE" simulate "$work/s.ini" --dry-run \
  --set collisions.e_n=0.7 --set init.seed=3 && cp "$work/out" "$work/d1.ini" \
  && grep -qx 'e_n = 0.7' "$work/d1.ini" && grep -qx 'seed = 3' "$work/d1.ini" \
  && grep -qx 'rebase_every = 100' "$work/d1.ini" \
  && pass "--dry-run prints the scene with the --set keys and the defaults" \
  || fail "--dry-run output: $(head -c 400 "$work/out")"
# walls.e_n follows collisions.e_n when the file does not give it
[ "$(grep -c '^e_n = 0.7$' "$work/d1.ini")" -eq 2 ] \
  && pass "--set moves the defaults that follow the key" || fail "walls.e_n"
expect_status 0 "$COUETTE" simulate "$work/d1.ini" -n \
  && sed 1d "$work/out" > "$work/d2" && sed 1d "$work/d1.ini" | cmp -s - "$work/d2" \
  && pass "the resolved scene reads back as the same scene" \
  || fail "resolved scene differs on reading back: $(diff "$work/d1.ini" "$work/out" | head -5)"
[ ! -e "$work/none.h5" ] && pass "--dry-run writes no file" || fail "--dry-run wrote a file"

expect_status 2 "$COUETTE" simulate "$work/s.ini" -n --set collisions.e_n=7 \
  && expect_in "$work/err" \
  "^couette simulate: --set collisions.e_n=7: .*s.ini:7: collisions.e_n: 7 is out of range; allowed: a number in \[0, 1\]" \
  "a bad --set value names the option, the key and the range"
expect_status 2 "$COUETTE" simulate "$work/s.ini" -n --set walls.colour=red \
  && expect_in "$work/err" "^couette simulate: --set walls.colour=red: .*unknown key; \[walls\] allows:" \
  "an unknown --set key names the allowed keys"
expect_status 2 "$COUETTE" simulate "$work/s.ini" -n --set e_n \
  && expect_in "$work/err" "not an assignment; allowed: section.key=value" \
  "a --set without section.key=value"

expect_status 0 "$COUETTE" simulate "$work/s.ini" -q -o "$work/a.h5" \
  --set run.time=0.5 --set collisions.e_n=0.8 --set run.checkpoint_every=0.25 \
  && expect_status 0 "$COUETTE" info "$work/a.h5" \
  && grep -qx 'scene.e_n = 0.80000000000000004' "$work/out" \
  && grep -qx 'scene.time = 0.5' "$work/out" \
  && pass "--set reaches the run and its file" || fail "--set run: $(cat "$work/out" | head -5)"
# a checkpoint's scene is parsed from the scene text it keeps
expect_status 0 "$COUETTE" simulate --resume="$work/a.h5.ckpt" --dry-run \
  && [ "$(grep -c '^e_n = 0.8$' "$work/out")" -eq 2 ] \
  && pass "the scene text kept in the files holds the --set value" \
  || fail "checkpoint scene: $(grep e_n "$work/out")"
expect_status 2 "$COUETTE" simulate --resume="$work/a.h5" -o "$work/b.h5" --set init.seed=2 \
  && expect_in "$work/err" "^couette simulate: --set cannot change a resumed run" \
  "--set refused with --resume"
done_testing
