/* couette: a scene -- geometry, physics model, initial condition, run
 * control and observables -- parsed from an INI file and validated.
 *
 * Units and conventions (stated once, here and in the manual):
 *   - lengths in the units of the scene file (the paper: disk radius r = 1,
 *     so the diameter sigma = 2 r = 2); masses in units of the disk mass;
 *     time in the same units as the wall speed U gives it.
 *   - the channel is periodic in x, 0 <= x < Lx; the wall-disk centres lie
 *     on y = -Ly/2 and y = +Ly/2; y = 0 is the centre line.
 *   - the area fraction is N pi r^2 / (Lx (Ly - 1.5 r)): the area between
 *     the walls less the part the wall disks block, in the convention that
 *     reproduces the paper's quoted values (0.49 for N = 240 in 40 x 40,
 *     0.426 for N = 50 in 20 x 20).  A fully periodic box uses Lx Ly.
 *   - spins are scalars (2D), counter-clockwise positive; I = q m r^2.
 */
#ifndef COUETTE_SCENE_H
#define COUETTE_SCENE_H

#include <stddef.h>
#include <stdint.h>
#include "status.h"
#include "field.h"

typedef enum { SCENE_PERIODIC_X, SCENE_PERIODIC_XY } scene_periodic;
typedef enum { SCENE_MODEL_WALTON, SCENE_MODEL_SMOOTH } scene_model;
typedef enum { SCENE_FRAME_SYMMETRIC, SCENE_FRAME_LOWER_AT_REST } scene_frame;
typedef enum { SCENE_COLLAPSE_STOP, SCENE_COLLAPSE_TC } scene_collapse;
typedef enum { SCENE_PLACE_RANDOM, SCENE_PLACE_STRIPE, SCENE_PLACE_RESTART,
               SCENE_PLACE_LATTICE } scene_placement;
typedef enum { SCENE_ENGINE_EDMD, SCENE_ENGINE_DEM } scene_engine;
typedef enum { SCENE_BACKSTOP_AUTO, SCENE_BACKSTOP_YES, SCENE_BACKSTOP_NO }
  scene_backstop;

/* Restitution and friction of one kind of contact. */
typedef struct
{
  double e_n;  /* normal restitution, 0..1 */
  double e_t;  /* tangential restitution when sticking, -1..1 */
  double mu;   /* Coulomb friction coefficient, >= 0 */
} scene_contact;

typedef struct
{
  /* [box] */
  double lx, ly;
  scene_periodic periodic;

  /* [particles] */
  size_t n;               /* number of disks (given or from area_fraction) */
  double area_fraction;   /* as defined above (always filled in) */
  double radius, mass, inertia_q;

  /* [collisions] */
  scene_model model;      /* walton (rough) or smooth: smooth has no spins */
  scene_contact gas;
  double tc;              /* TC-model contact duration; 0 = off */
  scene_collapse collapse;
  double collapse_dt;     /* shortest resolvable interval between two
                             collisions of one disk, in time units */

  /* [walls] (periodic = x only) */
  double wall_spacing;    /* distance between wall-disk centres, d */
  double wall_u;          /* U: walls at +-U, or 0 and 2U */
  scene_frame frame;
  scene_contact wall;     /* defaults to the gas values */
  scene_backstop backstop;
  int has_backstop;       /* resolved: 1 if a flat backstop wall is present */

  /* [init] */
  scene_placement placement;
  double v_d;             /* <v_x> - U_mean at the start */
  double temperature;     /* initial granular temperature (per direction) */
  uint64_t seed;
  double stripe_width;    /* placement = stripe: width of the lattice stripe */
  char *restart_file;     /* placement = restart */

  /* [run] */
  scene_engine engine;
  double time;            /* measured time after relaxation */
  double relax;           /* time to relax before measuring */
  double checkpoint_every;/* 0 = no checkpoints */
  double rebase_every;    /* time between time rebasings (edmd) */
  double dem_stiffness;   /* dem: normal spring constant k_n; 0 = from overlap bound */
  double dem_dt;          /* dem: time step; 0 = from the contact duration */
  double dem_max_overlap; /* dem: overlap bound (fraction of r) used for k_n */

  /* [observe]; each observable costs nothing unless asked for */
  int profiles;
  double stripe_width_obs;/* width of the profile stripes */
  double sample_every;    /* time between samples of profiles and transport */
  size_t snapshots;       /* number of snapshots written, 0 = none */
  double timeseries;      /* interval of the time series, 0 = none */
  int pressure;           /* pressure tensor and collision rate */
  int stress;             /* local stress per stripe (observe/stress.c) */
  int wall_sequences;     /* counts of wall-disk collision sequences */
  int msd, vacf;          /* transport observables */
  double corr_time;       /* longest lag of MSD and VACF */
  double transport_stripe;/* stripe width for per-stripe VACF, 0 = none */
  int ensemble;           /* members of the transport ensemble */
  double ensemble_relax;  /* each member's relaxation after its velocity
                             perturbation (src/ensemble.h) */
  double ensemble_profile_time; /* length of the T(y) pass before the
                             members (src/ensemble.h) */

  /* provenance */
  char *path;             /* file the scene came from */
  char *text;             /* its full text */
} couette_scene;

/* Parse and validate a scene file.  Returns NULL with STATUS holding
 * "FILE:LINE: section.key: what is wrong and what is allowed" on any error. */
couette_scene *scene_load (const char *path, couette_status *status);

/* Same from a string (PATH only names it in messages). */
couette_scene *scene_parse (const char *text, const char *path,
                            couette_status *status);

/* A scene with every default filled in (the paper's cell). */
couette_scene *scene_default (couette_status *status);

/* Check the cross-key rules (fit, spacing, backstop) of a filled scene.
 * Messages name the file and line of the key concerned where known. */
int scene_validate (couette_scene *scene, couette_status *status);

void scene_free (couette_scene *scene);

/* The scene's keys as fields (field.h), one per row of the schema: named
 * by the key, or SECTION_KEY where an earlier section has the key too;
 * numbers and yes/no as scalars, words and file names as text, the seed
 * as a count.  A string not given is left out. */
#define SCENE_FIELDS_MAX 64
typedef struct
{
  couette_field f[SCENE_FIELDS_MAX];
  double value[SCENE_FIELDS_MAX];
  char name[SCENE_FIELDS_MAX][48];
  size_t n;
} scene_field_table;

void scene_fields (const couette_scene *scene, scene_field_table *table);

/* The schema's rows one by one, as the resolved scene gives them (what
 * `couette simulate --dry-run` prints): row I < scene_key_count () of
 * SCENE, its section, key name and value as the file would write it
 * (numbers to the last bit, words, yes/no).  ROLE says whether a file may
 * give the key in this scene: SET (it may), DERIVED (its value follows from
 * other keys: particles.area_fraction from N), UNUSED (the scene forbids
 * it, e.g. walls.* in a fully periodic box, or an absent restart file). */
typedef enum { SCENE_KEY_SET, SCENE_KEY_DERIVED, SCENE_KEY_UNUSED }
  scene_key_role;
typedef struct
{
  const char *section, *name;
  char value[256];
  scene_key_role role;
} scene_key_view;

size_t scene_key_count (void);
void scene_key_show (const couette_scene *scene, size_t i,
                     scene_key_view *view);

/* Derived quantities. */
double scene_sigma (const couette_scene *scene);       /* 2 r */
double scene_free_area (const couette_scene *scene);   /* area the fraction refers to */
double scene_wall_speed (const couette_scene *scene, int upper); /* x-velocity of a wall */
size_t scene_wall_disks (const couette_scene *scene);  /* disks per wall */

#endif
