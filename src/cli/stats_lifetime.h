/* couette stats --lifetime FILE...: decay to zero against decay to a
 * plateau (stats/lifetime.h) of the `t y err` lines of the text FILE
 * (`-`: standard input); with three or more FILEs, one per run (the same
 * times, err unused), of their mean, with the jackknife over the runs.
 * One `name = value` line each. */
#ifndef COUETTE_CLI_STATS_LIFETIME_H
#define COUETTE_CLI_STATS_LIFETIME_H

/* ARGV: "stats", "--lifetime", FILE....  The exit status of couette stats. */
int stats_lifetime_command (int argc, char **argv);

#endif
