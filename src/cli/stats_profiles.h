/* couette stats --profiles: the runs' stripe profiles against a theory's
 * steady state, stripe by stripe (stats/profile.h). */
#ifndef COUETTE_CLI_STATS_PROFILES_H
#define COUETTE_CLI_STATS_PROFILES_H

/* The NRUNS run files RUNS (one scene, independent seeds) against the
 * steady state in THEORY (`couette jr --steady -o`): the summary of each
 * profile printed as `name = value` lines, |z| counted beyond Q; the
 * table of every stripe written to TABLE when not NULL.  0, or the exit
 * status after a message. */
int stats_profiles (const char *theory, int nruns, char **runs, double q,
                    const char *table);

#endif
