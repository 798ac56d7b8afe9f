/* couette: a sweep -- the product of the values of several scene keys,
 * as `couette sweep --vary section.key=VALUES` gives them.
 *
 * VALUES is a comma-separated list of values and integer ranges A..B
 * (both included: init.seed=1..8); every value of every key is checked by
 * setting it on the base scene (scene_override_apply), so a bad key or
 * value is refused before anything runs, with the scene file's message.
 * The runs are numbered 0 .. sweep_runs - 1, the first key varying
 * slowest (nested loops in the order the keys were given).  Run I's name
 * is its values, KEY=VALUE joined by commas, KEY the key's name without
 * its section unless two keys share it ("e_n=0.7,seed=3"); characters
 * other than letters, digits and . + - become _, and two runs whose names
 * would be the same are refused.  */
#ifndef COUETTE_SWEEP_H
#define COUETTE_SWEEP_H

#include <stddef.h>
#include "scene.h"
#include "status.h"

typedef struct sweep sweep;

/* A sweep over BASE (which it keeps a copy of), with no keys yet. */
sweep *sweep_alloc (const couette_scene *base, couette_status *status);
void sweep_free (sweep *s);

/* Add the key and values of VARY, "section.key=VALUES"; 0, or
 * COUETTE_EINVAL naming VARY (a key given twice, a bad range, a value
 * the scene refuses, two runs of one name). */
int sweep_add (sweep *s, const char *vary, couette_status *status);

size_t sweep_runs (const sweep *s);
size_t sweep_keys (const sweep *s);
/* Key K ("collisions.e_n") and its value in run I. */
const char *sweep_key (const sweep *s, size_t k);
const char *sweep_value (const sweep *s, size_t i, size_t k);
/* Run I's name (sweep.h above); valid until the next sweep_add. */
const char *sweep_name (const sweep *s, size_t i);

/* The scene of run I (release with scene_free); NULL on failure. */
couette_scene *sweep_scene (const sweep *s, size_t i, couette_status *status);

/* Runs I of slice TASK of TASKS: I = TASK, TASK + TASKS, ... (so that
 * each slice has values from the whole product). */
int sweep_in_slice (size_t i, size_t task, size_t tasks);

#endif
