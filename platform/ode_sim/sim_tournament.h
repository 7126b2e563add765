/* The tournament: G seeded matches (sim_match.h), each an independent
 * cerberus-sim process (--scenario match --json), up to `jobs` at a time on
 * this machine; the win rate and the goal difference per game with its
 * standard error. scripts/tournament.sh hands the same games to GNU parallel. */
#ifndef CB_SIM_TOURNAMENT_H
#define CB_SIM_TOURNAMENT_H

#include <stdint.h>
#include <stdio.h>

#define SIM_TOURNAMENT_MAX_GAMES 10000

struct sim_tournament_args {
    const char *self;          /* the cerberus-sim executable */
    int games;
    uint64_t seed;             /* game i plays seed + i */
    double half_minutes;
    int per_team;
    int home, away;            /* enum cb_plan_behaviour */
    double loss;
    double ready_s;            /* > 0: READY's limit (short test games) */
    int jobs;                  /* processes at once */
    const char *config_dir, *body_file;
    const char *away_config_dir; /* NULL: config_dir */
};

struct sim_tournament_result {
    int games, wins, draws, losses;
    int crashes;               /* games whose process failed or reported a crash */
    int stuck, ball_lost, falls, removals; /* removals: robots the referee took off (fallen, leaving) */
    int falls_home;            /* of falls: the home team's */
    int mouth_home_s;          /* s the ball lay in the home goal's mouth (sim_play_stats.h) */
    int own_goals_home, own_goals_away; /* goals against the team that one of its robots touched last */
    double goal_diff_mean, goal_diff_se;
    double win_rate, draw_rate;
};

/* Plays the games; one "game:" line per finished game goes to games_out.
 * Returns 0, or -1 with a message in err. */
int sim_tournament_run(const struct sim_tournament_args *a, struct sim_tournament_result *res, FILE *games_out,
                       char *err, size_t err_size);

#endif
