/* The walk engines (report section 5.2), each a cb_motion_engine:
 *   cb_cpg_walk     the dynamic CPG walk after NimbRo, equations 5.1-5.26;
 *   cb_sine_walk    the report's custom sinusoidal CPG walk;
 *   cb_static_walk  the static walk with the CoM criterion (section 5.2.1).
 * All constants live in config/walk.ini (cb_walk_param_table). Commands are
 * struct cb_walk_request: vx forward, vy left, vturn counter-clockwise, each
 * -1..1 of the engine's maximum.
 * Step reads: the walk request, cb_sensors (FSRs and joint angles, static walk).
 * Step writes: leg and arm joint targets and stiffness (struct cb_engine_output). */
#ifndef CB_WALK_H
#define CB_WALK_H

#include "cb/config.h"
#include "cb/kinematics.h"
#include "cb/motion_engine.h"

/* ---------------------------------------------------------------- CPG walk */

struct cb_cpg_params {
    float frequency;       /* Hz, central clock: one period = a step with each leg */
    float v_max[3];        /* rad, amplitudes that command 1 means: v0 lateral, v1 forward, v2 turn */
    float accel;           /* 1/s, most change of each command per second */
    float cmd_limit;       /* most |vx| + |vy| + |vturn| (commands 0..1); larger sums are scaled down */
    float back_scale;      /* 0..1, factor on the v1 amplitude when walking backwards */
    float ramp_time;       /* s, gait amplitude 0 -> 1 on start and back on stop */
    float a_shift;         /* rad, lateral shift (5.1) */
    float foot_shift;      /* factor of the shift at the foot (5.3: -0.5) */
    float v_short, o_short; /* shortening speed and phase (5.4) */
    float a_short;         /* leg shortening, of the normalised extension (5.5) */
    float a_foot_short;    /* rad, foot pitch while shortening (5.6; the report writes no factor, i.e. 1) */
    float v_load;          /* loading speed (5.7) */
    float a_load, a_load_speed; /* loading: a_load + a_load_speed * |v1| / v_max[1] (5.8) */
    float v_swing, o_swing; /* swing speed and phase (5.9) */
    float foot_swing;      /* factor of the swing at the foot (5.14, 5.15: 0.25) */
    float fb_roll, fb_roll_phase; /* foot roll balance: fb_roll * v0 * cos(phi + phase) (5.16: 0.5, 0.35) */
    float fb_pitch[5];     /* foot pitch balance c0 + c1 v1 - c2 v1 cos(c3 phi + c4) (5.17: 0.02 0.08 0.04 2.0 0.7) */
    float lb_roll[4];      /* leg roll balance c0 + c1 ls v0 + c2 |v0| + c3 v2 (5.18: 0.01 1 1 0.1) */
    float gamma0;          /* stance leg extension (-1..0) added to 5.24 */
    float n_min;           /* shortest normalised leg (rule 1: 0.875) */
    float sign_roll, sign_pitch, sign_yaw; /* NimbRo's angle conventions -> Aldebaran's (+1 or -1) */
    float arm_swing;       /* rad of shoulder pitch per rad of hip pitch swing */
    float stiffness;       /* 0..1, leg stiffness while walking */
    float step_rate[3];    /* m/s forward, m/s left, rad/s ccw the walk makes at command 1 (measured in the simulator) */
};

/* The motion features of one leg (report 5.1-5.24), in NimbRo's convention. */
struct cb_cpg_features {
    float phi_leg, phi_short, phi_load, phi_swing; /* rad */
    float shift, gamma_short, foot_short, gamma_load, swing; /* 5.1, 5.5, 5.6, 5.8, 5.10 */
    float leg_r, leg_p, leg_y;  /* 5.19-5.21 */
    float foot_r, foot_p;       /* 5.22-5.23 */
    float gamma;                /* 5.24 plus the stance extension, clamped to [-1, 0] */
    float ls;                   /* the leg's sign (-1 left, +1 right; 0 counts as right) */
};

/* The joints of one leg from its features (rules 1-4, 5.25, 5.26; rule 3 read
 * for the Nao's joint order, see cpg_walk.c), in NimbRo's convention. */
struct cb_cpg_leg_joints {
    float hip_y, hip_r, hip_p, knee, ankle_r, ankle_p; /* rad */
};

struct cb_cpg_walk {
    float phase;       /* rad, central clock phi_trunk in [-pi, pi) */
    float v[3];        /* rad, current v0 v1 v2 (after acceleration limits) */
    float level;       /* 0..1 gait amplitude */
    float stand[CB_JOINT_COUNT]; /* rad, the targets the walk started from (arms, head) */
};

/* Maps x into [-pi, pi) ("piCut"). */
float cb_cpg_picut(float x);
/* The features of the leg with sign ls (-1 left, +1 right) at trunk phase
 * phi_trunk for speeds v (rad) and gait amplitude level (0..1). */
void cb_cpg_features(const struct cb_cpg_params *p, float phi_trunk, float ls, const float v[3], float level,
                     struct cb_cpg_features *f);
/* Rules 1-4: the leg's joints from its features. */
void cb_cpg_leg_joints(const struct cb_cpg_params *p, const struct cb_cpg_features *f, struct cb_cpg_leg_joints *j);
/* Writes the leg (and HipYawPitch) entries of q for features of both legs,
 * converted to Aldebaran's conventions with sign_roll/pitch/yaw. */
void cb_cpg_to_joints(const struct cb_cpg_params *p, const struct cb_cpg_leg_joints *left,
                      const struct cb_cpg_leg_joints *right, float q[CB_JOINT_COUNT]);

extern const struct cb_motion_engine cb_cpg_engine; /* state struct cb_cpg_walk, params struct cb_cpg_params */

/* ---------------------------------------------------------------- sine walk */

struct cb_sine_params {
    float frequency;       /* Hz, of "period" 0..2 pi */
    float a_hip_roll;      /* rad, A_hip_roll: body sway */
    float a_ankle_roll;    /* rad, A_ankle_roll */
    float a_pitch;         /* rad, A_pitch at forward = 1 */
    float a_roll;          /* rad, A_roll at left = 1 */
    float a_yaw;           /* rad, A_yaw (HipYawPitch) at turn = 1 */
    float a_lift;          /* rad, knee shortening of the swinging leg */
    float a_swing;         /* rad, hip pitch swing of the step at forward = 1 (the ankle keeps the sole level) */
    float rest_hip, rest_knee, rest_ankle; /* rad, the pitch chain's rest angles */
    float accel;           /* 1/s, most change of each command per second */
    float stiffness;       /* 0..1 */
};

struct cb_sine_walk {
    float period;          /* rad, 0..2 pi */
    float v[3];            /* -1..1, current commands */
    float level;           /* 0..1 amplitude */
    int stopping;
    float stand[CB_JOINT_COUNT];
};

extern const struct cb_motion_engine cb_sine_engine; /* struct cb_sine_walk, struct cb_sine_params */

/* ---------------------------------------------------------------- static walk */

enum cb_static_state { CB_STATIC_IDLE, CB_STATIC_SHIFT, CB_STATIC_LIFT, CB_STATIC_SWING, CB_STATIC_LAND, CB_STATIC_STATE_NUM };

struct cb_static_params {
    float height;          /* m, sole plane below the torso origin while walking */
    float foot_y;          /* m, each sole's |y| from the torso centre line */
    float shift_y;         /* m, lateral torso shift over the support foot */
    float shift_speed;     /* m/s */
    float fsr_ratio;       /* 0..1, share of the weight on the support foot that ends the shift */
    float lift;            /* m, swing foot height */
    float lift_speed;      /* m/s */
    float step_x;          /* m, step length at vx = 1 */
    float step_y;          /* m, sideways step at vy = 1 */
    float step_turn;       /* rad, turn per step at vturn = 1 */
    float swing_speed;     /* m/s, of the swing foot forward */
    float land_fast, land_slow; /* m/s, lowering speed far from / near the ground */
    float land_near;       /* m, below this height above the support sole land slowly */
    float land_force;      /* N, on the swing foot's FSRs means landed */
    float state_timeout;   /* s, a state ends after this even without FSR feedback */
    float stiffness;       /* 0..1 */
};

struct cb_static_walk {
    int state;             /* enum cb_static_state */
    int support;           /* enum cb_foot */
    float t;               /* s in the state */
    float shift;           /* m, current torso shift (positive: over the left foot) */
    struct cb_vec3 foot[2]; /* m, sole positions relative to the torso origin's ground point */
    float yaw[2];          /* rad, sole yaw */
    float step[3];         /* this step's x (m), y (m), turn (rad) */
    int stopping;
    float stand[CB_JOINT_COUNT];
    struct cb_leg_geometry legs;
};

extern const struct cb_motion_engine cb_static_engine; /* struct cb_static_walk, struct cb_static_params */

/* ---------------------------------------------------------------- walk.ini */

enum cb_walk_engine_id { CB_WALK_CPG, CB_WALK_SINE, CB_WALK_STATIC, CB_WALK_ENGINE_NUM };

struct cb_walk_params {
    int engine;            /* enum cb_walk_engine_id, the engine CB_MOTION_WALK runs */
    struct cb_cpg_params cpg;
    struct cb_sine_params sine;
    struct cb_static_params stat;
};

void cb_walk_default_params(struct cb_walk_params *p);
/* The parameter table for config/walk.ini. */
extern const struct cb_param_table cb_walk_param_table;

#endif
