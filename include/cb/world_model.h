/* World model: one Kalman filter per object, robot-relative (report §4.1).
 * Step reads: cb_percepts, cb_odometry. Step writes: cb_world.
 *
 * Stationary objects (the four goal posts, the centre circle, L and T
 * corners) have state m = (d, theta) with identity evolution and observation
 * models. The ball has m = (d, theta, d', theta') with the report's
 * constant-velocity evolution, less the carpet's rolling friction
 * (ball_decel); the report's unit time step is one frame, here it is the
 * frame interval dt in seconds, so the velocities are per second.
 * Odometry (dx, dy, dtheta) moves every known estimate geometrically and grows
 * its uncertainty in proportion to the motion. An object unseen for
 * stationary_reset_frames (270) or dynamic_reset_frames (90) is reset and
 * reported unknown. A percept too far from its estimate (reset_gate, in
 * squared standard deviations) restarts the estimate from the percept instead
 * of blending into it, so a kidnapped robot's memory does not hold it back.
 * The ball starts or restarts only when a second such percept within
 * ball_confirm_frames agrees with the first: a lone false ball (a fragment
 * of the ball at the image's edge fitted as a small circle, metres off)
 * neither starts nor moves the estimate.
 * Corners carry no identity: a corner percept updates the
 * nearest tracked corner of its type within assoc_gate, or starts a new track. */
#ifndef CB_WORLD_MODEL_H
#define CB_WORLD_MODEL_H

#include "cb/config.h"
#include "cb/motion_request.h"
#include "cb/percepts.h"
#include "cb/world.h"

/* Fixed object slots in cb_world.objects; corner tracks follow. */
enum { CB_WM_SLOT_POSTS = 0, CB_WM_SLOT_CIRCLE = 4, CB_WM_FIRST_CORNER = 5 };
#define CB_WM_MAX_CORNER_TRACKS (CB_MAX_LANDMARKS - CB_WM_FIRST_CORNER)

struct cb_world_model_params {
    int stationary_reset_frames; /* frames unseen before a stationary object is reset */
    int dynamic_reset_frames;    /* frames unseen before the ball is reset */
    float obs_dist_rel;          /* observation sigma of d as a fraction of d */
    float obs_dist_min;          /* m, floor of that sigma */
    float obs_bearing;           /* rad, observation sigma of theta */
    float post_no_foot;          /* factor on the distance sigma of a post whose foot is not in the image */
    float odo_trans_rel;         /* sigma added per metre walked, as a fraction of it */
    float odo_rot_rel;           /* rad of sigma added per rad turned */
    float odo_rot_gain;          /* factor on the odometry's turn (the walk's over-reports it) */
    float stationary_q;          /* m^2 and rad^2 of process variance per frame (stationary) */
    float ball_q_pos;            /* process variance of d and theta per s */
    float ball_q_vel;            /* process variance of d' and theta' per s (m^2/s^3, rad^2/s^3) */
    float ball_init_vel_var;     /* initial variance of d' (m^2/s^2) and theta' (rad^2/s^2) */
    float ball_decel;            /* m/s^2, the carpet's rolling friction taken off the ball's speed
                                    (0: the report's constant velocity) */
    float assoc_gate;            /* m, corner association distance */
    float reset_gate;            /* squared Mahalanobis distance of an innovation beyond which the
                                    estimate restarts from the percept (a moved or kidnapped robot) */
    float frame_dt;              /* s, frame interval assumed when stamps do not advance */
    int ball_confirm_frames;     /* frames within which a second percept must agree with one that would
                                    start the ball (unknown, or outside reset_gate) (0: the first does) */
};

/* A ball percept that would start the ball (none yet, or beyond reset_gate), waiting for a second. */
struct cb_ball_candidate {
    int known;
    float dist;    /* m */
    float bearing; /* rad */
    int frames;    /* frames since it was seen */
};

struct cb_world_model {
    struct cb_ball_candidate candidate;
    struct cb_odometry last_odometry;
    int have_odometry;
    cb_time_us last_stamp;
    int have_stamp;
};

/* Writes the default world-model parameters (report: 270 and 90 frames) into p. */
void cb_world_model_default_params(struct cb_world_model_params *p);
/* The parameter table for config/world_model.ini. */
extern const struct cb_param_table cb_world_model_param_table;

/* Resets m and writes an empty world (every object unknown) into out. */
void cb_world_model_init(struct cb_world_model *m, const struct cb_world_model_params *p,
                         struct cb_world *out);
/* One frame: moves the estimates by the odometry since the last step,
 * predicts, and corrects with the frame's percepts; out is updated in place. */
void cb_world_model_step(struct cb_world_model *m, const struct cb_world_model_params *p,
                         const struct cb_percepts *in, const struct cb_odometry *odo,
                         struct cb_world *out);

#endif
