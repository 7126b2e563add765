/* Scenarios and the headless run loop shared by cerberus-sim and the tests. */
#ifndef CB_SIM_RUN_H
#define CB_SIM_RUN_H

#include <stdint.h>
#include <stdio.h>

#include "sim.h"

#define SIM_MAX_IMPULSES 8

enum sim_scenario {
    SIM_SCENARIO_STAND,
    SIM_SCENARIO_DROP,
    SIM_SCENARIO_PUSH,
    SIM_SCENARIO_WALK,
    SIM_SCENARIO_GETUP,
    SIM_SCENARIO_KICK,
    SIM_SCENARIO_TARGETS,
    SIM_SCENARIO_OPTIMIZE_WALK,
    SIM_SCENARIO_MATCH,         /* sim_match.c (run by main, not sim_run) */
    SIM_SCENARIO_TOURNAMENT,    /* sim_tournament.c (likewise) */
    SIM_SCENARIO_NUM
};

struct sim_scenario_info {
    const char *name;
    const char *help;
    double default_duration; /* s */
    int default_robots;
};
extern const struct sim_scenario_info sim_scenarios[SIM_SCENARIO_NUM];

struct sim_run_args {
    int scenario;               /* enum sim_scenario */
    uint64_t seed;
    double duration;            /* simulated s */
    int robots;                 /* 0: the scenario's default */
    const char *log;            /* LCM log file, or NULL */
    /* The Station's link (sim_remote.h; stand, drop and push only): */
    const char *lcm_url;        /* publish the telemetry live on this LCM bus, or NULL */
    const char *remote_url;     /* take CB_COMMAND from this bus, or NULL */
    int camera_every;           /* > 0: cameras for the robots (cognition on pixels), every Nth frame on CB_IMAGE */
    int realtime;               /* pace the run to the wall clock */
    int quiet;                  /* no progress lines */
    double impulses[SIM_MAX_IMPULSES]; /* push: N s, one robot each */
    int n_impulses;
    double push_time;           /* push: s after the start */
    double step;                /* physics step (s), 0: default */
    int iterations;             /* quickstep iterations, 0: default */
    double armature;            /* armature cap (kg m^2, sim_params.armature_cap), < 0: default */
    const char *config_dir;     /* player configs (motion.ini ...) */
    const char *body_file;
    const char *walk_config;    /* a walk.ini loaded over the config directory's, or NULL */
    /* walk */
    double vx, vy, vturn;       /* walk command, -1..1 */
    int engine;                 /* enum cb_walk_engine_id, -1: walk.ini's */
    double change_every;        /* s, > 0: a new random command this often (direction-change walk) */
    const char *dump_joints;    /* CSV of act.position[] per cycle, or NULL */
    int kick_leg;               /* kick: enum cb_foot */
    int iterations_opt;         /* optimize-walk: evaluations */
    int opt_forward;            /* optimize-walk: 1 scores the forward walk only, 0 every direction and stability */
    int n_targets;              /* targets: how many */
};

struct sim_run_result {
    int robots;
    int falls;                  /* fall events of all robots */
    double sim_s, wall_s, rtf;
    double cpu_s, cpu_rtf;      /* process CPU time of the run loop, sim_s / cpu_s (robust on a loaded machine) */
    double step_ms;
    double mass;                /* kg of one robot (ODE) */
    double fsr_ratio;           /* stand: mean FSR sum / weight over the last 0.5 s */
    double fsr_ratio_min, fsr_ratio_max; /* per robot */
    int fallen[CB_MAX_ROBOTS];  /* fallen at the end or ever fell */
    double impulse[CB_MAX_ROBOTS];
    double max_tilt[CB_MAX_ROBOTS]; /* rad */
    int contacts_dropped;
    int64_t log_events;
    int commands, commands_rejected; /* --remote: CB_COMMAND messages taken, refused */
    /* walk */
    double speed_x, speed_y;    /* m/s, mean, robot frame */
    double turn_dps;            /* deg/s, mean */
    double odo_err_rel;         /* |odometry displacement - true| / distance walked */
    double odo_err_seg;         /* the same over 10 s segments: summed errors / summed paths */
    double distance;            /* m walked (path length) */
    /* getup */
    double upright_s;           /* largest time from the fall to standing */
    double upright_side_s[2];   /* s, the same for the fall onto the front [0] and onto the back [1] */
    double turn_side[2];        /* rad, the torso's true heading change over each fall and get-up */
    double odo_turn_err_side[2]; /* rad, |odometry's heading change - the true one| over each */
    int getups, failures;
    /* kick */
    double ball_travel_m;
    /* targets */
    int reached, of;
    double max_miss_m;
    /* optimize-walk */
    double speed_before, speed_after;
    double score_before, score_after;
};

void sim_run_default_args(struct sim_run_args *a);
/* Returns the scenario called name, or -1. */
int sim_scenario_from_name(const char *name);
/* Runs a scenario. Progress lines go to progress (may be NULL). Returns 0, or
 * -1 with a message in err. */
int sim_run(const struct sim_run_args *a, struct sim_run_result *res, FILE *progress, char *err, size_t err_size);

/* The motion scenarios (sim_motion.c): walk, getup, kick, targets,
 * optimize-walk; config is the loaded player config (a->engine applied). */
int sim_run_motion(const struct sim_run_args *a, const struct sim_params *p, const struct cb_body *body,
                   struct cb_player_config *config, double duration, struct sim_run_result *res, FILE *progress,
                   char *err, size_t n);

#endif
