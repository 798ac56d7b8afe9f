/* couette: a run list -- the runs `couette sweep` makes, each a whole
 * scene (a scene file with keys set) and the name of its output file,
 * DIR/NAME.h5, with the words its line of DIR/index.tsv starts with.
 *
 * A list comes from a product (sweep.h: one run per combination of the
 * values, the values as the index's words) or from a run list file
 * (`couette sweep --runs LIST`), one run a line:
 *
 *   # a comment; blank lines are skipped too
 *   SCENE [SECTION.KEY=VALUE]... [-o NAME]
 *
 * SCENE is a scene file (a path as the command line would take it), the
 * assignments are made in order as `couette simulate --set` makes them
 * (after the assignments every line shares), and NAME is the output's
 * name without .h5: letters, digits and . + - _ = , only, not starting
 * with a dot.  Without -o the name is SCENE's file name without its
 * extension and the assignments, KEY=VALUE with the key's section left
 * out, joined by commas (en070,seed=3).  Words are separated by blanks
 * (so values have none).  A line's scene is checked as the file's would
 * be, and every refusal names the list's file and line: an unreadable
 * scene, a bad assignment, a word that is neither an assignment nor -o
 * NAME, a bad or repeated name.  The index's words of a list file's run
 * are its SCENE and its assignments (joined by blanks).  */
#ifndef COUETTE_RUN_LIST_H
#define COUETTE_RUN_LIST_H

#include <stddef.h>
#include "scene.h"
#include "status.h"

typedef struct run_list run_list;

/* An empty list whose runs carry N_COLUMNS words, named COLUMNS (the
 * headings of the index's first columns). */
run_list *run_list_alloc (size_t n_columns, const char *const *columns,
                          couette_status *status);
void run_list_free (run_list *l);

/* Add the run of SCENE (copied) into NAME with the words WORDS[0 ..
 * n_columns - 1], from WHERE ("runs.txt:4" for a list file's line; NULL
 * when it has no place of its own).  0, or COUETTE_EINVAL when another run
 * has NAME (STATUS names both runs' places, or their numbers from 1). */
int run_list_add (run_list *l, const char *name, const couette_scene *scene,
                  const char *const *words, const char *where,
                  couette_status *status);

/* The runs of the list file PATH, each with the N_SETS assignments SETS
 * made before its own, in a new list with the columns scene and set.
 * NULL on failure: STATUS reads "PATH:LINE: what is wrong and what is
 * allowed" (COUETTE_EINVAL), or names the file that cannot be read
 * (COUETTE_ENOINPUT). */
run_list *run_list_read (const char *path, const char *const *sets, size_t n_sets,
                         couette_status *status);

size_t run_list_runs (const run_list *l);
size_t run_list_columns (const run_list *l);
const char *run_list_column (const run_list *l, size_t k);
/* Run I's name and its word K. */
const char *run_list_name (const run_list *l, size_t i);
const char *run_list_word (const run_list *l, size_t i, size_t k);
/* Run I's scene (release with scene_free); NULL on failure. */
couette_scene *run_list_scene (const run_list *l, size_t i, couette_status *status);

#endif
