#include "cb/fall.h"

#include <math.h>
#include <string.h>

void cb_fall_init(struct cb_fall *f)
{
    memset(f, 0, sizeof *f);
}

int cb_fall_step(struct cb_fall *f, const struct cb_fall_params *p, const struct cb_sensors *s, float dt)
{
    float roll = s->torso_angle[0], pitch = s->torso_angle[1];
    float lean = fabsf(roll) > fabsf(pitch) ? fabsf(roll) : fabsf(pitch);
    /* Tipping rate away from upright on each axis. */
    float tip_r = roll * s->gyro[0] > 0.0f ? fabsf(s->gyro[0]) : 0.0f;
    float tip_p = pitch * s->gyro[1] > 0.0f ? fabsf(s->gyro[1]) : 0.0f;
    float tip = tip_r > tip_p ? tip_r : tip_p;
    if (lean > p->fall_angle) {
        /* Front or back from the torso's x axis: its height is -sin(pitch)
         * whatever the roll, so the sign of pitch holds also when the roll
         * reads near +-pi (lying past flat, head lower than the hips). Lying
         * on the side (pitch near 0) keeps the last decision. */
        if (f->state != CB_FALL_FALLEN || fabsf(pitch) > 0.3f)
            f->lying_front = pitch > 0.0f;
        f->state = CB_FALL_FALLEN;
    } else if (lean > p->falling_angle && (tip > p->falling_rate || f->state != CB_FALL_UPRIGHT)) {
        if (f->state == CB_FALL_UPRIGHT)
            f->state = CB_FALL_FALLING;
    } else if (lean <= p->falling_angle) {
        f->state = CB_FALL_UPRIGHT;
    }
    float rate = sqrtf(s->gyro[0] * s->gyro[0] + s->gyro[1] * s->gyro[1] + s->gyro[2] * s->gyro[2]);
    f->still_time = rate < p->rest_rate ? f->still_time + dt : 0.0f;
    return f->state;
}

static void sf_init(void *state, const void *params, const float current[CB_JOINT_COUNT])
{
    struct cb_safe_fall *sf = state;
    const struct cb_fall_params *p = params;
    memcpy(sf->pose, current, sizeof sf->pose);
    sf->pose[CB_HEAD_YAW] = 0.0f;
    sf->pose[CB_HEAD_PITCH] = 0.0f;
    sf->pose[CB_L_SHOULDER_PITCH] = p->arms_in[0];
    sf->pose[CB_L_SHOULDER_ROLL] = p->arms_in[1];
    sf->pose[CB_L_ELBOW_YAW] = p->arms_in[2];
    sf->pose[CB_L_ELBOW_ROLL] = p->arms_in[3];
    sf->pose[CB_R_SHOULDER_PITCH] = p->arms_in[0];
    sf->pose[CB_R_SHOULDER_ROLL] = -p->arms_in[1];
    sf->pose[CB_R_ELBOW_YAW] = -p->arms_in[2];
    sf->pose[CB_R_ELBOW_ROLL] = -p->arms_in[3];
    sf->still = 0.0f;
    sf->time = 0.0f;
}

static void sf_step(void *state, const void *params, const struct cb_engine_input *in, struct cb_engine_output *out)
{
    struct cb_safe_fall *sf = state;
    const struct cb_fall_params *p = params;
    const float *g = in->sensors->gyro;
    float rate = sqrtf(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    sf->still = rate < p->rest_rate ? sf->still + in->dt : 0.0f;
    sf->time += in->dt;
    memcpy(out->position, sf->pose, sizeof out->position);
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        out->stiffness[j] = p->safe_stiffness;
    out->support = -1;
}

static int sf_done(const void *state, const void *params)
{
    const struct cb_safe_fall *sf = state;
    const struct cb_fall_params *p = params;
    return sf->still >= p->rest_time || (p->rest_max > 0.0f && sf->time >= p->rest_max);
}

const struct cb_motion_engine cb_safe_fall_engine = {"safe_fall", sf_init, sf_step, sf_done, sf_done};

void cb_balance_init(struct cb_balance *b)
{
    memset(b, 0, sizeof *b);
}

static float clampf(float x, float m)
{
    return x < -m ? -m : x > m ? m : x;
}

void cb_balance_apply(struct cb_balance *b, const struct cb_balance_params *p, const struct cb_sensors *s,
                      float q[CB_JOINT_COUNT])
{
    for (int i = 0; i < 2; i++)
        b->gyro[i] += p->filter * (s->gyro[i] - b->gyro[i]);
    /* Tipping forward (positive pitch rate) is met by pushing the toes down
     * (ankle pitch up) and the hips back; tipping sideways by the rolls. */
    float ap = clampf(p->k_ankle_pitch * b->gyro[1], p->max_correction);
    float hp = clampf(p->k_hip_pitch * b->gyro[1], p->max_correction);
    float ar = clampf(p->k_ankle_roll * b->gyro[0], p->max_correction);
    float hr = clampf(p->k_hip_roll * b->gyro[0], p->max_correction);
    for (int f = 0; f < 2; f++) {
        int base = f == 0 ? CB_L_HIP_YAW_PITCH : CB_R_HIP_YAW_PITCH;
        q[base + 4] += ap;
        q[base + 2] += hp;
        q[base + 5] += ar;
        q[base + 1] += hr;
    }
}
