/* The match: two teams of cb_players on the ODE field, every robot running
 * the real cognition on rendered camera frames (render_sim.h) at
 * 15 fps (sim_world_frame_cycle) and the real motion at 100 Hz, the referee (sim_referee.h)
 * speaking GameController packets through the core's codec, the team
 * network (sim_network.h) carrying SPL standard messages through the core's
 * codec. Nothing of the truth reaches the robots: they know only where the
 * rules put them (kick-off positions at the start and at half time,
 * re-entry points after a removal). Seeded and deterministic. */
#ifndef CB_SIM_MATCH_H
#define CB_SIM_MATCH_H

#include <stdint.h>
#include <stdio.h>

#include "sim.h"
#include "sim_drill.h"
#include "sim_play_stats.h"

struct sim_match_args {
    uint64_t seed;
    int per_team;              /* robots per team */
    double half_s;             /* s of play per half */
    int home, away;            /* enum cb_plan_behaviour */
    double loss;               /* team message loss, 0..1 */
    int width;                 /* px, rendered width */
    int blur;                  /* 1: the renderer's motion blur (default exposure); 0: exposure 0 */
    int bodies;                /* 1: robots drawn from their ODE links (render_sim_scene); 0: simple robots */
    double max_s;              /* > 0: stop after this much simulated time */
    double remove_at_s;        /* > 0: remove home player remove_number this far into play (takeover) */
    int remove_number;
    double silence_at_s;       /* > 0: the home attacker's team messages stop this far into play (silent takeover) */
    double ready_s;            /* > 0: READY's limit instead of the referee's 20 s (short test matches) */
    int drill_trials;          /* > 0: the attack drill instead of a match (sim_drill.h): one home robot, this many balls */
    double drill_trial_s;      /* s a drill trial may last */
    const char *log;           /* LCM log (telemetry, truth, CB_MATCH) or NULL */
    const char *config_dir;
    const char *away_config_dir; /* the away team's player config directory; NULL: config_dir */
    const char *body_file;
};

struct sim_match_robot {
    int team;                  /* 0 home, 1 away */
    int number;
    int goals, falls, role_switches, removals, stuck;
    int own_goals;             /* goals against its team it touched last */
    int removals_leaving;      /* of removals: for leaving the field (the rest: fallen, not getting up) */
    double loc_err_med;        /* m, median |estimate - truth| while in play */
    uint64_t msgs_sent, msgs_received, msgs_dropped;
    uint32_t gc_received, gc_ignored;
    uint32_t gc_returns;       /* its return packets the referee took */
};

struct sim_match_result {
    int robots;
    int score[2];
    int falls, crashes, ball_lost, stuck, outs, removals;
    int falls_home;            /* of falls: the home team's */
    int own_goals[2];          /* goals against home / away that a robot of that team touched last */
    double loc_err_med;        /* m, over every robot's samples */
    uint64_t msgs_sent, msgs_dropped;
    double sim_s, wall_s, cpu_s, rtf, cpu_rtf;
    double physics_share, render_share, cognition_share, motion_share; /* of the run's CPU time */
    double takeover_s;         /* s from the removal (or the silent robot's last message) until a teammate is attacker; -1: not measured */
    int finished;              /* the referee blew the final whistle */
    struct sim_match_robot robot[CB_MAX_ROBOTS];
    struct sim_play_stats play; /* reaches, touches, pushes, time fallen / removed / lost (sim_play_stats.h) */
    struct sim_drill_result drill; /* the attack drill's figures (drill_trials > 0) */
};

/* Writes the default match: seed 1, 2 v 2, 10 min halves, market v chaser,
 * 15 fps at 320 px, no loss, no drill (60 s trials when one is asked for). */
void sim_match_default_args(struct sim_match_args *a);
/* Plays one match. Progress lines go to progress (may be NULL). Returns 0,
 * or -1 with a message in err. */
int sim_match_run(const struct sim_match_args *a, struct sim_match_result *res, FILE *progress, char *err,
                  size_t err_size);
/* Writes res as one line of JSON (the tournament's exchange format). */
void sim_match_print_json(FILE *f, const struct sim_match_args *a, const struct sim_match_result *res);
/* Writes the result line and one line per robot. */
void sim_match_print(FILE *f, const char *scenario, const struct sim_match_args *a,
                     const struct sim_match_result *res);

#endif
