/* Fall detection from the IMU, the safe fall, and gyro balance feedback.
 *
 * cb_fall_step reads cb_sensors (torso_angle, gyro) and writes the fall state:
 * FALLING when the torso leans beyond falling_angle and still tips further
 * (angular rate beyond falling_rate in the same direction); FALLEN when it
 * leans beyond fall_angle; back to UPRIGHT below falling_angle. lying_front
 * says which get-up applies (torso pitched forward, positive pitch).
 *
 * cb_safe_fall_engine: stiffness down to safe_stiffness, arms in by the body,
 * head level, knees bent (a cb_motion_engine; state struct cb_safe_fall, params
 * struct cb_fall_params). It is done once the robot has lain still for
 * rest_time, or rest_max after it began: a robot on the carpet that a limb's
 * jitter or a nudge keeps above rest_rate still gets up in time (the rules
 * give 5 s).
 *
 * cb_balance_apply: gyro feedback added to hip and ankle pitch and roll of
 * both legs (rad per rad/s), on a low-passed gyro; reads cb_sensors.gyro. */
#ifndef CB_FALL_H
#define CB_FALL_H

#include "cb/motion_engine.h"

enum cb_fall_state { CB_FALL_UPRIGHT, CB_FALL_FALLING, CB_FALL_FALLEN };

struct cb_fall_params {
    float fall_angle;      /* rad, |roll| or |pitch| beyond: fallen */
    float falling_angle;   /* rad, beyond this and still tipping: falling */
    float falling_rate;    /* rad/s, tipping rate that means falling */
    float safe_stiffness;  /* 0..1, during the safe fall */
    float rest_rate;       /* rad/s, |gyro| below this counts as lying still */
    float rest_time;       /* s lying still before the get-up */
    float rest_max;        /* s in the safe fall after which it is done, still or not (0: no limit) */
    int roll_check_frame;  /* getup_back.pose frame by which its roll has the robot on its front (0: no check) */
    float arms_in[4];      /* rad, shoulder pitch, shoulder roll, elbow yaw, elbow roll of the left arm (the right mirrors) */
};

struct cb_fall {
    int state;             /* enum cb_fall_state */
    int lying_front;       /* 1: on the front, 0: on the back (valid when fallen) */
    float still_time;      /* s the gyro has been quiet */
};

struct cb_safe_fall {
    float pose[CB_JOINT_COUNT]; /* rad, targets held */
    float still;                /* s lying still */
    float time;                 /* s since the safe fall began */
};

struct cb_balance_params {
    float k_ankle_pitch, k_hip_pitch; /* rad per rad/s of gyro y */
    float k_ankle_roll, k_hip_roll;   /* rad per rad/s of gyro x */
    float filter;          /* 0..1, weight of the new gyro reading in the low-pass */
    float max_correction;  /* rad, each correction at most */
};

struct cb_balance {
    float gyro[2];         /* rad/s, filtered x and y */
};

void cb_fall_init(struct cb_fall *f);
/* One cycle of dt s; returns the new state. */
int cb_fall_step(struct cb_fall *f, const struct cb_fall_params *p, const struct cb_sensors *s, float dt);

extern const struct cb_motion_engine cb_safe_fall_engine;
/* The safe fall engine's input must carry the sensors; rest is measured from the gyro. */

void cb_balance_init(struct cb_balance *b);
/* Adds the gyro feedback to the leg joints of q (rad). */
void cb_balance_apply(struct cb_balance *b, const struct cb_balance_params *p, const struct cb_sensors *s,
                      float q[CB_JOINT_COUNT]);

#endif
