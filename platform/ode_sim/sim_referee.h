/* The simulator's referee: the 2008 SPL rules of shared/reference/
 * spl-protocols.md on a sim_world, spoken to the robots as GameController
 * packets (version 7, cb/gc_packet.h) at 2 Hz.
 *
 *   INITIAL -> READY (robots walk to their kick-off positions, at most
 *   ready_s) -> SET (set_s) -> PLAYING; the half clock runs in PLAYING only.
 *   Goal (the whole ball over the goal line between the posts, under the
 *   bar): the scorers' goal count, the ball to the centre, READY with the
 *   other team kicking off. Ball out over a line: the ball to the throw-in
 *   line (0.4 m inside the side line), 1 m from where it left towards the
 *   goal of the team that touched it last (our reading of the 2008 throw-in,
 *   kept inside |x| <= L/2 - 1 m). Half time: INITIAL for halftime_s, sides
 *   and marker colours swap, the robots are put on their kick-off positions
 *   of the new side and the other team kicks off. After the second half:
 *   FINISHED.
 *   Penalties (removal for penalty_s, 30 s): a fallen robot that has not
 *   started getting up within getup_start_s (the 2008 rule: 5 s; a
 *   key-frame get-up under way counts as getting up), one down for more
 *   than fallen_limit_s in all (its get-ups keep failing), or a robot whose torso is
 *   more than leave_margin outside the field lines (leaving the field). A
 *   removed robot stands off the field and comes back on the side line of
 *   its own half, facing into the field.
 *
 * Frames: the world (x towards the yellow goal); the blue team attacks the
 * yellow goal. */
#ifndef CB_SIM_REFEREE_H
#define CB_SIM_REFEREE_H

#include "cb/gc_packet.h"
#include "sim.h"

/* SPL v7 penalty codes used. */
#define SIM_PENALTY_LEAVING 6       /* leaving the field */
#define SIM_PENALTY_PICKUP 8        /* request for pick-up (fallen, not up in time) */
#define SIM_PENALTY_MANUAL 15       /* the robot's handler pressed its chest button */

struct sim_referee_params {
    double half_s;          /* s of PLAYING per half (600) */
    double initial_s;       /* s of INITIAL before the first READY */
    double ready_s;         /* s, READY's limit */
    double set_s;           /* s */
    double halftime_s;      /* s of the (simulated) break */
    double getup_start_s;   /* s a fallen robot may lie without getting up (2008: 5 s) */
    double fallen_limit_s;  /* s down in all (failed get-ups included) before removal */
    double penalty_s;       /* s, removal penalty */
    double leave_margin;    /* m beyond the lines that counts as leaving */
    double packet_period_s; /* s between GameController packets (0.5: 2 Hz) */
    double touch_dist;      /* m, ball to torso (ground) distance that counts as a touch */
};

struct sim_referee_robot {
    int team;               /* 0 home, 1 away */
    int number;             /* player number */
    int penalty;            /* SIM_PENALTY_*, 0 none */
    double penalty_left_s;
    double lying_s;         /* s fallen and not getting up, without a break */
    double down_s;          /* s fallen without a break, get-ups included */
    int removals_fallen, removals_leaving;
    double pickup_lying_s, pickup_down_s; /* lying_s, down_s at the last pick-up (which rule took it) */
    int goals;              /* goals it scored (touched last) */
    int own_goals;          /* goals against its own team it touched last (touch: its torso within touch_dist
                             * of the ball; a ball shot past it, or a get-up's kick, counts too) */
    uint32_t returns;       /* return packets accepted from it */
    double last_return_s;   /* s of sim time, when the last one came */
};

struct sim_referee {
    struct sim_referee_params params;
    int n_robots;
    struct sim_referee_robot robots[CB_MAX_ROBOTS];
    int team_number[2];
    int colour[2];          /* enum cb_gc_team_colour now */
    int score[2];
    int state;              /* enum cb_gc_state */
    int first_half;
    int kickoff_team;       /* 0 / 1 */
    double state_s;         /* s in the state */
    double clock_s;         /* s left in the half */
    double next_packet_s;   /* sim time of the next packet */
    int last_touch;         /* robot index, -1 none */
    int half_time_done;     /* the swap happened */
    int finished;
    /* Counters. */
    int goals, outs, ball_lost, packets_sent;
    uint32_t returns_received, returns_ignored; /* return packets taken / refused */
};

/* Writes the defaults: 10 min halves, READY 20 s, SET 2 s, removal after
 * 5 s lying without getting up or 25 s down, 30 s penalties, 0.3 m leaving margin, packets at 2 Hz. */
void sim_referee_default_params(struct sim_referee_params *p);
/* Sets up the referee for robots 0..n-1, robot r playing for team team[r]
 * with player number number[r]; home (team 0) is blue and kicks off first. */
void sim_referee_init(struct sim_referee *ref, const struct sim_referee_params *p, int n, const int *team,
                      const int *number, int home_number, int away_number);
/* The kick-off pose (world frame x, y, yaw) of robot r for the kick-off now
 * pending (cb_game_state_kickoff_pose in its team's frame). */
void sim_referee_kickoff_pose(const struct sim_referee *ref, int r, double out[3]);
/* Team t's field frame -> world: identity for the team attacking yellow. */
void sim_referee_team_to_world(const struct sim_referee *ref, int t, const double in[3], double out[3]);
/* Advances the rules by one cycle of dt s on w (places the ball and robots
 * as the rules say). Returns 1 when a GameController packet is due. */
int sim_referee_step(struct sim_referee *ref, struct sim_world *w, double dt);
/* Removes robot r now with penalty (SIM_PENALTY_*) for params.penalty_s. */
void sim_referee_remove(struct sim_referee *ref, struct sim_world *w, int r, int penalty);
/* Takes one return packet (len bytes) that arrived at now_s: ALIVE marks
 * its robot on the network, MAN_PENALISE removes it (SIM_PENALTY_MANUAL,
 * for params.penalty_s like any removal), MAN_UNPENALISE ends a manual
 * penalty at once. Malformed packets and unknown robots are counted in
 * returns_ignored. Returns the enum cb_gc_result (CB_GC_OTHER_TEAMS for a
 * robot not in this game). */
int sim_referee_return_in(struct sim_referee *ref, struct sim_world *w, const uint8_t *buf, size_t len,
                          double now_s);
/* 1 when robot r's last return packet came within 2 s before now_s (what
 * the GameController shows as online). */
int sim_referee_online(const struct sim_referee *ref, int r, double now_s);
/* Fills the GameController packet of now. */
void sim_referee_packet(const struct sim_referee *ref, struct cb_gc_packet *pk);

#endif
