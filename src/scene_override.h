/* couette: one key of a scene set from outside its file ("section.key=value",
 * as `couette simulate --set` and `couette sweep --vary` give it).
 *
 * The assignment rewrites the scene's text -- the key's own line where the
 * text has the key, else a "[section]" and "key = value" added at the end,
 * so the lines of the file keep their numbers -- and the scene is parsed
 * again from that text.  The scene is therefore validated exactly like a
 * file after every assignment (no separate re-validation is needed), its
 * text stays the whole provenance that output files and checkpoints keep,
 * and defaults that follow other keys (walls.e_n from collisions.e_n, ...)
 * follow the new value.  A field changed in the structure alone, not in
 * the text, is lost: apply assignments before such changes.  */
#ifndef COUETTE_SCENE_OVERRIDE_H
#define COUETTE_SCENE_OVERRIDE_H

#include "scene.h"
#include "status.h"

/* Set one key of SCENE from ASSIGNMENT, "section.key=value" (blanks around
 * the parts allowed).  Returns 0 with SCENE replaced by the parsed result;
 * on any error returns COUETTE_EINVAL (or COUETTE_ENOMEM), leaves SCENE as
 * it was, and STATUS reads "ASSIGNMENT: what is wrong and what is allowed"
 * -- for a bad value, the scene parser's own message, e.g.
 * "collisions.e_n=2: scene.ini:7: collisions.e_n: 2 is out of range;
 * allowed: a number in [0, 1]".  */
int scene_override_apply (couette_scene *scene, const char *assignment,
                          couette_status *status);
/* The N ASSIGNMENTS made in order in the text, which is parsed once at
 * the end: keys that are valid only together (placement = restart and its
 * restart_file) can be set in any order.  On error SCENE is as it was. */
int scene_override_apply_all (couette_scene *scene,
                              const char *const *assignments, size_t n,
                              couette_status *status);

#endif
