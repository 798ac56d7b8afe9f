/* couette: the inputs of the kinetic commands -- a scene file (or the
 * default scene) with optional overrides -- turned into jr_params.
 * Shared by `couette jr`, `couette stability` and the kinetic bench. */
#ifndef COUETTE_KINETIC_INPUT_H
#define COUETTE_KINETIC_INPUT_H

#include "kinetic/jr.h"
#include "scene.h"
#include "status.h"

/* Every number is NAN when not given. */
typedef struct
{
  const char *scene_path;   /* NULL: the default scene */
  const char *constitutive; /* a row of constitutive.h; NULL: the first */
  const char *wall_contact; /* wall_contact.h's name; NULL: paper */
  double e_n, area_fraction, ly, radius, mass, spacing, wall_u;
  double e_t, mu;           /* the rough-disk rule (constitutive rough) */
  double width;             /* L; default Ly - 1.5 r */
  double theta;             /* radians; default asin(spacing / (2 sigma)) */
} jr_input;

void jr_input_init (jr_input *in);

/* The getopt_long entries of these inputs, each returning CODE, for a
 * command's option table (`couette jr`, `couette stability`). */
#define JR_INPUT_OPTIONS(code) \
  { "scene", required_argument, NULL, (code) }, \
  { "e-n", required_argument, NULL, (code) }, \
  { "e-t", required_argument, NULL, (code) }, \
  { "mu", required_argument, NULL, (code) }, \
  { "area-fraction", required_argument, NULL, (code) }, \
  { "ly", required_argument, NULL, (code) }, \
  { "radius", required_argument, NULL, (code) }, \
  { "mass", required_argument, NULL, (code) }, \
  { "spacing", required_argument, NULL, (code) }, \
  { "wall-speed", required_argument, NULL, (code) }, \
  { "width", required_argument, NULL, (code) }, \
  { "theta", required_argument, NULL, (code) }, \
  { "constitutive", required_argument, NULL, (code) }, \
  { "wall-contact", required_argument, NULL, (code) }

/* The range of a scan or a continuation, options of `couette jr` and
 * `couette stability`: --from and --to (the parameter scanned), --en-min
 * and --en-max (the range of e_n) and --points (how many; 0: the
 * command's default). */
typedef struct
{
  double from, to, en_min, en_max;
  size_t points;
} jr_range;

/* The getopt_long entries of the range, each returning CODE. */
#define JR_RANGE_OPTIONS(code) \
  { "from", required_argument, NULL, (code) }, \
  { "to", required_argument, NULL, (code) }, \
  { "en-min", required_argument, NULL, (code) }, \
  { "en-max", required_argument, NULL, (code) }, \
  { "points", required_argument, NULL, (code) }

/* Set the option NAME of the range (from, to, en-min, en-max: a finite
 * number; points: a whole number 2..1e6) from TEXT, with a message
 * naming it. */
int jr_range_set (jr_range *r, const char *name, const char *text,
                  couette_status *status);

/* Set the input named NAME (an option name without "--": scene, e-n,
 * e-t, mu, area-fraction, ly, radius, mass, spacing, wall-speed, width, theta,
 * constitutive, wall-contact) from
 * TEXT.  Returns 1 (not 0) in *KNOWN when NAME is one of these. */
int jr_input_set (jr_input *in, const char *name, const char *text,
                  int *known, couette_status *status);

/* A number from TEXT for option NAME, with a message naming both. */
int jr_input_number (const char *name, const char *text, double *value,
                     couette_status *status);

/* The parameters; *SCENE (caller frees with scene_free) is the scene used,
 * for provenance. */
int jr_input_params (const jr_input *in, jr_params *par,
                     couette_scene **scene, couette_status *status);

#endif
