/* A scene from its text, for the tests: a scene that does not parse
 * fails the test with the parser's message. */
#ifndef COUETTE_TESTS_SCENE_TESTLIB_H
#define COUETTE_TESTS_SCENE_TESTLIB_H

#include <check.h>
#include "scene.h"
#include "status.h"

static inline couette_scene *
test_scene (const char *text)
{
  couette_status st;
  couette_status_clear (&st);
  couette_scene *s = scene_parse (text, "(test scene)", &st);
  ck_assert_msg (s != NULL, "scene: %s", st.msg);
  return s;
}

#endif
