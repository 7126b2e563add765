/* Motion: joint targets at the actuator rate (report chapter 5).
 * Step reads: cb_motion_request, cb_sensors.
 * Step writes: cb_actuators, cb_odometry, cb_motion_status.
 *
 * The motion manager owns one state per engine (include/cb/motion_engine.h)
 * and runs one at a time, chosen from the request:
 *   LIMP     every stiffness 0, at once;
 *   STAND    the stand pose, reached smoothly from wherever the joints are;
 *   WALK     the walk engine named in walk.ini (cpg, sine or static);
 *   KICK     the key-frame kick of kick_leg;
 *   SPECIAL  the key-frame motion `special` (enum cb_motion_special).
 * It switches only at safe points: a walk is asked to stop and hands over
 * once at rest, always through STAND (walk -> stand -> kick); a stand hands
 * over once its pose is reached; a key-frame motion once finished. A fall
 * (include/cb/fall.h) overrides everything but LIMP: the safe fall at once,
 * then, lying still, the get-up from the front or the back, then STAND. A
 * switch into a walk blends the joint targets over transition_time so no
 * joint jumps; the stand and key-frame motions start from the current targets
 * themselves. The head engine drives the head during STAND and WALK; gyro
 * balance feedback is added to the legs during them. Odometry, every cycle
 * while upright: the support foot (FSRs, else the engine's, else the lower
 * sole) is picked and the point of its sole under its centre of pressure
 * (FSRs) is held still on the ground from the last cycle to this one; the
 * torso is placed around it by forward kinematics of the measured joint
 * angles and the torso's attitude (the board's roll and pitch, the
 * heading), so a foot rolling on its toe or pivoting on a corner moves the
 * torso as it does. The heading turns by the yaw gyro (odometry_gyro_yaw; it
 * sees the soles turn on the carpet) and/or the legs' kinematics (the sole's
 * yaw held still). The sum, scaled per axis (odometry_gain) and blended per
 * axis (odometry_model) with the walk engine's model of its executed steps
 * where it has one (the CPG walk), goes into cb_odometry. Off the feet (a
 * fall, lying, a get-up, a kick), with a yaw gyro, the gyro's rates are
 * integrated into the torso's attitude, and the heading it has turned by
 * when the robot stands again is added (a back get-up rolls over and turns
 * the robot by up to half a turn); the position is not guessed at.
 *
 * Configuration: config/motion.ini (cb_motion_param_table), config/walk.ini
 * (cb_walk_param_table, into params.walk) and the key-frame files
 * config/motions/NAME.pose (cb_motion_load_motions, into params.motions);
 * the defaults equal the shipped files. */
#ifndef CB_MOTION_H
#define CB_MOTION_H

#include "cb/config.h"
#include "cb/fall.h"
#include "cb/head.h"
#include "cb/joints.h"
#include "cb/keyframe.h"
#include "cb/kinematics.h"
#include "cb/motion_request.h"
#include "cb/sensors.h"
#include "cb/walk.h"

/* Key-frame motions by id (cb_motion_request.special); file names in cb_motion_special_name. */
enum cb_motion_special {
    CB_SPECIAL_KICK_LEFT,
    CB_SPECIAL_KICK_RIGHT,
    CB_SPECIAL_GETUP_FRONT,
    CB_SPECIAL_GETUP_BACK,
    CB_SPECIAL_NUM
};

/* The engine the manager runs (cb_motion.engine). */
enum cb_motion_engine_id {
    CB_ENGINE_LIMP,
    CB_ENGINE_STAND,
    CB_ENGINE_CPG,
    CB_ENGINE_SINE,
    CB_ENGINE_STATIC,
    CB_ENGINE_KEYFRAME,
    CB_ENGINE_SAFE_FALL,
    CB_ENGINE_NUM
};

struct cb_motion_params {
    float stand_pose[CB_JOINT_COUNT]; /* rad, in enum cb_joint order */
    float stand_stiffness;            /* 0..1 */
    float stand_time;                 /* s to reach the stand pose from anywhere */
    float transition_time;            /* s of blending into a walk */
    float odometry_gain[3];           /* x, y, theta factors on the kinematic odometry */
    float odometry_model[3];          /* 0..1 per x, y, theta: weight of the walk's executed-step model against the kinematics */
    float odometry_fsr_min;           /* N on both feet together to trust the FSRs for the support foot */
    float odometry_gyro_yaw;          /* 0..1: weight of the yaw gyro's heading against the legs' (needs a 3-axis gyro) */
    struct cb_fall_params fall;
    struct cb_balance_params balance;
    struct cb_head_params head;
    struct cb_leg_geometry legs;      /* m, the body's leg dimensions (config/nao_body.ini) */
    struct cb_walk_params walk;       /* config/walk.ini */
    struct cb_keyframe_motion motions[CB_SPECIAL_NUM]; /* config/motions/ *.pose */
};

struct cb_motion_stand {
    float from[CB_JOINT_COUNT]; /* rad */
    float t;                    /* s since the stand started */
};

struct cb_motion {
    struct cb_odometry odometry;
    int fallen;
    int engine;                       /* enum cb_motion_engine_id */
    int special;                      /* the key-frame motion running (enum cb_motion_special) */
    int special_done;                 /* the last requested key-frame motion finished */
    int getup_mirror;                 /* 1: the next back get-up rolls to the other side (the last one failed) */
    float target[CB_JOINT_COUNT];     /* rad, last commanded targets */
    float blend_from[CB_JOINT_COUNT]; /* rad */
    float blend_left;                 /* s of blending still to go */
    cb_time_us last;
    int started;
    int odo_support;                  /* enum cb_foot held on the ground, -1 before the first cycle */
    struct cb_transform3 odo_feet[2]; /* m, both soles in the torso frame at the last odometry cycle */
    float odo_tilt[2];                /* rad, the board's roll and pitch then */
    int off_feet;                     /* 1 while the odometry is off (a fall, a get-up, a key-frame motion) */
    struct cb_mat3 off_attitude;      /* the torso's attitude since then, from the gyro, in the frame of the
                                         last odometry cycle's heading */
    struct cb_motion_stand stand;
    struct cb_cpg_walk cpg;
    struct cb_sine_walk sine;
    struct cb_static_walk stat;
    struct cb_keyframe_player keyframe;
    struct cb_safe_fall safe_fall;
    struct cb_head head;
    struct cb_fall fall_state;
    struct cb_balance balance;
};

/* Writes the default motion parameters into p (walk and key frames included). */
void cb_motion_default_params(struct cb_motion_params *p);
/* The parameter table for config/motion.ini. */
extern const struct cb_param_table cb_motion_param_table;
/* The file name (without ".pose") of key-frame motion id, or NULL. */
const char *cb_motion_special_name(int id);
/* Loads dir/NAME.pose for every enum cb_motion_special into p->motions.
 * All or nothing: returns 0, or -1 with err (file:line) and p untouched. */
int cb_motion_load_motions(const char *dir, struct cb_motion_params *p, struct cb_config_error *err);

/* Resets m: standing in the stand pose, odometry at the origin, not fallen. */
void cb_motion_init(struct cb_motion *m, const struct cb_motion_params *p);
/* Runs one actuator cycle at time now. */
void cb_motion_step(struct cb_motion *m, const struct cb_motion_params *p,
                    const struct cb_motion_request *req, const struct cb_sensors *sensors,
                    cb_time_us now, struct cb_actuators *act, struct cb_odometry *odo,
                    struct cb_motion_status *status);

#endif
