/* The motion manager (include/cb/motion.h): engine selection at safe points,
 * blending across switches, fall handling, head, balance and odometry. */
#include "cb/motion.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "motions_builtin.h"

#define P(sec, key, field, lo, hi) CB_PARAM_F(struct cb_motion_params, sec, key, field, lo, hi)
#define PA(sec, key, field, n, lo, hi) CB_PARAM_FA(struct cb_motion_params, sec, key, field, n, lo, hi)

static const struct cb_param_desc motion_params[] = {
    PA("stand", "pose", stand_pose, CB_JOINT_COUNT, -2.2, 2.2),
    P("stand", "stiffness", stand_stiffness, 0.0, 1.0),
    P("stand", "time", stand_time, 0.05, 10.0),
    P("switch", "transition_time", transition_time, 0.0, 2.0),
    PA("odometry", "gain", odometry_gain, 3, 0.0, 2.0),
    PA("odometry", "model", odometry_model, 3, 0.0, 1.0),
    P("odometry", "fsr_min", odometry_fsr_min, 0.0, 100.0),
    P("odometry", "gyro_yaw", odometry_gyro_yaw, 0.0, 1.0),
    P("fall", "angle", fall.fall_angle, 0.1, 1.6),
    P("fall", "falling_angle", fall.falling_angle, 0.05, 1.6),
    P("fall", "falling_rate", fall.falling_rate, 0.0, 20.0),
    P("fall", "safe_stiffness", fall.safe_stiffness, 0.0, 1.0),
    P("fall", "rest_rate", fall.rest_rate, 0.0, 10.0),
    P("fall", "rest_time", fall.rest_time, 0.0, 10.0),
    P("fall", "rest_max", fall.rest_max, 0.0, 10.0),
    CB_PARAM_I(struct cb_motion_params, "fall", "roll_check_frame", fall.roll_check_frame, 0, CB_KEYFRAME_MAX_FRAMES),
    PA("fall", "arms_in", fall.arms_in, 4, -2.2, 2.2),
    P("balance", "k_ankle_pitch", balance.k_ankle_pitch, -1.0, 1.0),
    P("balance", "k_hip_pitch", balance.k_hip_pitch, -1.0, 1.0),
    P("balance", "k_ankle_roll", balance.k_ankle_roll, -1.0, 1.0),
    P("balance", "k_hip_roll", balance.k_hip_roll, -1.0, 1.0),
    P("balance", "filter", balance.filter, 0.0, 1.0),
    P("balance", "max_correction", balance.max_correction, 0.0, 0.5),
    P("head", "max_speed", head.max_speed, 0.1, 8.3),
    P("head", "yaw_limit", head.yaw_limit, 0.0, 2.0857),
    P("head", "margin", head.margin, 0.0, 0.2),
    P("head", "neck_height", head.neck_height, 0.1, 1.0),
    P("head", "goalie_yaw", head.goalie_yaw, 0.0, 2.0857),
    P("head", "goalie_pitch", head.goalie_pitch, -0.67, 0.51),
    P("head", "goalie_period", head.goalie_period, 0.1, 60.0),
    P("head", "ball_yaw", head.ball_yaw, 0.0, 2.0857),
    PA("head", "ball_pitch", head.ball_pitch, 2, -0.67, 0.51),
    P("head", "ball_period", head.ball_period, 0.1, 60.0),
    P("head", "stiffness", head.stiffness, 0.0, 1.0),
    P("legs", "hip_y", legs.hip_y, 0.0, 0.2),
    P("legs", "hip_z", legs.hip_z, 0.0, 0.2),
    P("legs", "thigh", legs.thigh, 0.01, 0.3),
    P("legs", "tibia", legs.tibia, 0.01, 0.3),
    P("legs", "foot_height", legs.foot_height, 0.0, 0.2),
    PA("legs", "fsr_left", legs.fsr[0], 2 * CB_FSR_PER_FOOT, -0.2, 0.2),
    PA("legs", "fsr_right", legs.fsr[1], 2 * CB_FSR_PER_FOOT, -0.2, 0.2),
};

const struct cb_param_table cb_motion_param_table = {
    "motion", motion_params, (int)(sizeof motion_params / sizeof motion_params[0]), sizeof(struct cb_motion_params)};

/* Knees bent so the CoM sits over the feet with the arms hanging by the body. */
static const float default_stand[CB_JOINT_COUNT] = {
    [CB_HEAD_YAW] = 0.0f,          [CB_HEAD_PITCH] = 0.0f,
    [CB_L_SHOULDER_PITCH] = 1.4f,  [CB_L_SHOULDER_ROLL] = 0.2f,
    [CB_L_ELBOW_YAW] = -1.2f,      [CB_L_ELBOW_ROLL] = -0.5f,
    [CB_L_HIP_YAW_PITCH] = 0.0f,   [CB_L_HIP_ROLL] = 0.0f,
    [CB_L_HIP_PITCH] = -0.45f,     [CB_L_KNEE_PITCH] = 0.9f,
    [CB_L_ANKLE_PITCH] = -0.45f,   [CB_L_ANKLE_ROLL] = 0.0f,
    [CB_R_HIP_YAW_PITCH] = 0.0f,   [CB_R_HIP_ROLL] = 0.0f,
    [CB_R_HIP_PITCH] = -0.45f,     [CB_R_KNEE_PITCH] = 0.9f,
    [CB_R_ANKLE_PITCH] = -0.45f,   [CB_R_ANKLE_ROLL] = 0.0f,
    [CB_R_SHOULDER_PITCH] = 1.4f,  [CB_R_SHOULDER_ROLL] = -0.2f,
    [CB_R_ELBOW_YAW] = 1.2f,       [CB_R_ELBOW_ROLL] = 0.5f,
};

static const char *const special_names[CB_SPECIAL_NUM] = {"kick_left", "kick_right", "getup_front", "getup_back"};

const char *cb_motion_special_name(int id)
{
    return id >= 0 && id < CB_SPECIAL_NUM ? special_names[id] : NULL;
}

float cb_motion_smoothstep(float t)
{
    t = t < 0.0f ? 0.0f : t > 1.0f ? 1.0f : t;
    return t * t * (3.0f - 2.0f * t);
}

float cb_motion_approach(float x, float target, float max_step)
{
    if (target > x + max_step)
        return x + max_step;
    if (target < x - max_step)
        return x - max_step;
    return target;
}

void cb_motion_default_params(struct cb_motion_params *p)
{
    memset(p, 0, sizeof *p);
    memcpy(p->stand_pose, default_stand, sizeof p->stand_pose);
    p->stand_stiffness = 0.8f;
    p->stand_time = 1.0f;
    p->transition_time = 0.3f;
    /* The simulated stance leg reads 5 % short of the true stride (its soft
     * joints and a 2.6 % forward slip of the sole: seeds 501-503). */
    p->odometry_gain[0] = 1.054f;
    p->odometry_gain[1] = p->odometry_gain[2] = 1.0f;
    /* Measurement only: the legs and the gyro see slips the walk's model does not. */
    p->odometry_model[0] = p->odometry_model[1] = p->odometry_model[2] = 0.0f;
    p->odometry_fsr_min = 5.0f;
    p->odometry_gyro_yaw = 1.0f;
    p->fall.fall_angle = 0.8f;
    p->fall.falling_angle = 0.5f;
    p->fall.falling_rate = 1.0f;
    p->fall.safe_stiffness = 0.1f;
    p->fall.rest_rate = 0.3f;
    p->fall.rest_time = 0.5f;
    p->fall.rest_max = 2.0f;
    p->fall.roll_check_frame = 4;
    p->fall.arms_in[0] = 1.4f;
    p->fall.arms_in[1] = 0.05f;
    p->fall.arms_in[2] = -1.2f;
    p->fall.arms_in[3] = -1.3f;
    p->balance.k_ankle_pitch = 0.05f;
    p->balance.k_hip_pitch = 0.02f;
    p->balance.k_ankle_roll = 0.05f;
    p->balance.k_hip_roll = 0.02f;
    p->balance.filter = 0.3f;
    p->balance.max_correction = 0.15f;
    cb_head_default_params(&p->head);
    cb_leg_geometry_default(&p->legs);
    cb_walk_default_params(&p->walk);
    for (int i = 0; i < CB_SPECIAL_NUM; i++)
        if (cb_keyframe_parse_string(cb_motion_builtin_pose[i], special_names[i], &p->motions[i], NULL) != 0)
            p->motions[i].n_frames = 0; /* never: test_motion parses every built-in motion */
}

int cb_motion_load_motions(const char *dir, struct cb_motion_params *p, struct cb_config_error *err)
{
    struct cb_keyframe_motion staged[CB_SPECIAL_NUM];
    char path[CB_CONFIG_MAX_PATH];
    for (int i = 0; i < CB_SPECIAL_NUM; i++) {
        int n = snprintf(path, sizeof path, "%s/%s.pose", dir, special_names[i]);
        if (n < 0 || (size_t)n >= sizeof path) {
            if (err) {
                memset(err, 0, sizeof *err);
                snprintf(err->file, sizeof err->file, "%s.pose", special_names[i]);
                snprintf(err->message, sizeof err->message, "motions directory path too long");
            }
            return -1;
        }
        if (cb_keyframe_load_file(path, &staged[i], err) != 0)
            return -1;
    }
    memcpy(p->motions, staged, sizeof staged);
    return 0;
}

/* ---------------------------------------------------------------- stand and limp */

static void stand_init(void *state, const void *params, const float current[CB_JOINT_COUNT])
{
    struct cb_motion_stand *s = state;
    (void)params;
    memcpy(s->from, current, sizeof s->from);
    s->t = 0.0f;
}

static void stand_step(void *state, const void *params, const struct cb_engine_input *in, struct cb_engine_output *out)
{
    struct cb_motion_stand *s = state;
    const struct cb_motion_params *p = params;
    s->t += in->dt;
    float k = cb_motion_smoothstep(s->t / p->stand_time);
    for (int j = 0; j < CB_JOINT_COUNT; j++) {
        out->position[j] = k >= 1.0f ? p->stand_pose[j] : s->from[j] + (p->stand_pose[j] - s->from[j]) * k;
        out->stiffness[j] = p->stand_stiffness;
    }
    out->support = -1;
}

static int stand_can_stop(const void *state, const void *params)
{
    const struct cb_motion_stand *s = state;
    const struct cb_motion_params *p = params;
    return s->t >= p->stand_time;
}

static const struct cb_motion_engine stand_engine = {"stand", stand_init, stand_step, stand_can_stop, stand_can_stop};

/* ---------------------------------------------------------------- manager */

static int is_walk(int e)
{
    return e == CB_ENGINE_CPG || e == CB_ENGINE_SINE || e == CB_ENGINE_STATIC;
}

struct slot {
    const struct cb_motion_engine *engine;
    void *state;
    const void *params;
};

static struct slot slot_of(struct cb_motion *m, const struct cb_motion_params *p, int e)
{
    struct slot s = {&stand_engine, &m->stand, p};
    switch (e) {
    case CB_ENGINE_CPG: s.engine = &cb_cpg_engine; s.state = &m->cpg; s.params = &p->walk.cpg; break;
    case CB_ENGINE_SINE: s.engine = &cb_sine_engine; s.state = &m->sine; s.params = &p->walk.sine; break;
    case CB_ENGINE_STATIC: s.engine = &cb_static_engine; s.state = &m->stat; s.params = &p->walk.stat; break;
    case CB_ENGINE_KEYFRAME:
        s.engine = &cb_keyframe_engine; s.state = &m->keyframe; s.params = &p->motions[m->special];
        break;
    case CB_ENGINE_SAFE_FALL: s.engine = &cb_safe_fall_engine; s.state = &m->safe_fall; s.params = &p->fall; break;
    default: break;
    }
    return s;
}

static void start(struct cb_motion *m, const struct cb_motion_params *p, int e, int special)
{
    m->engine = e;
    if (e == CB_ENGINE_KEYFRAME)
        m->special = special;
    if (e != CB_ENGINE_LIMP) {
        struct slot s = slot_of(m, p, e);
        s.engine->init(s.state, s.params, m->target);
    }
    if (e == CB_ENGINE_KEYFRAME)
        m->keyframe.mirror = special == CB_SPECIAL_GETUP_BACK && m->getup_mirror;
    if (e == CB_ENGINE_STATIC)
        m->stat.legs = p->legs;
    m->blend_left = is_walk(e) ? p->transition_time : 0.0f;
    memcpy(m->blend_from, m->target, sizeof m->blend_from);
}

void cb_motion_init(struct cb_motion *m, const struct cb_motion_params *p)
{
    memset(m, 0, sizeof *m);
    memcpy(m->target, p->stand_pose, sizeof m->target);
    start(m, p, CB_ENGINE_STAND, 0);
    m->stand.t = p->stand_time; /* already standing */
    cb_head_init(&m->head, p->stand_pose[CB_HEAD_YAW], p->stand_pose[CB_HEAD_PITCH]);
    cb_fall_init(&m->fall_state);
    cb_balance_init(&m->balance);
    m->odo_support = -1;
}

/* The engine and key-frame motion a request asks for. */
static int wanted(const struct cb_motion_params *p, const struct cb_motion_request *req, int *special)
{
    *special = 0;
    switch (req->type) {
    case CB_MOTION_LIMP: return CB_ENGINE_LIMP;
    case CB_MOTION_WALK:
        return p->walk.engine == CB_WALK_SINE ? CB_ENGINE_SINE : p->walk.engine == CB_WALK_STATIC ? CB_ENGINE_STATIC : CB_ENGINE_CPG;
    case CB_MOTION_KICK:
        *special = req->kick_leg == CB_FOOT_RIGHT ? CB_SPECIAL_KICK_RIGHT : CB_SPECIAL_KICK_LEFT;
        return CB_ENGINE_KEYFRAME;
    case CB_MOTION_SPECIAL:
        if (req->special < 0 || req->special >= CB_SPECIAL_NUM)
            return CB_ENGINE_STAND;
        *special = req->special;
        return CB_ENGINE_KEYFRAME;
    default: return CB_ENGINE_STAND;
    }
}

static int is_getup(const struct cb_motion *m)
{
    return m->engine == CB_ENGINE_KEYFRAME && (m->special == CB_SPECIAL_GETUP_FRONT || m->special == CB_SPECIAL_GETUP_BACK);
}

/* The back get-up rolls onto the front first, open loop; a roll that fell
 * back (a leg or an arm caught, a robot beside) leaves the robot on its back,
 * where the rest of the motion cannot lift it: better to start over at once,
 * rolling to the other side, than to play the 6 s out. */
static int roll_failed(const struct cb_motion *m, const struct cb_motion_params *p, const struct cb_sensors *s)
{
    return m->special == CB_SPECIAL_GETUP_BACK && p->fall.roll_check_frame > 0 &&
           m->keyframe.frame == p->fall.roll_check_frame && !m->keyframe.done && s->torso_angle[1] < 0.0f;
}

/* The yaw (rad) of a frame's x axis about the parent's z. */
static float yaw_of(const struct cb_transform3 *t)
{
    return atan2f(t->rot.m[1][0], t->rot.m[0][0]);
}

/* The rate (rad/s) of the torso's heading (the yaw of its z-y-x angles) from
 * the gyro and the board's roll and pitch; 0 without a yaw gyro. */
static float gyro_heading_rate(const struct cb_sensors *s)
{
    float roll = s->torso_angle[0], cp = cosf(s->torso_angle[1]);
    if (cp < 0.2f)
        cp = 0.2f; /* near vertical the heading is undefined: the robot is falling anyway */
    return (sinf(roll) * s->gyro[1] + cosf(roll) * s->gyro[2]) / cp;
}

/* The foot the robot stands on: the FSRs, else the engine's (hint), else the
 * lower sole, else the last one. */
static int support_foot(const struct cb_motion *m, const struct cb_motion_params *p, const struct cb_transform3 feet[2],
                        const float load[2], int hint)
{
    if (load[0] + load[1] >= p->odometry_fsr_min && load[0] != load[1])
        return load[0] > load[1] ? CB_FOOT_LEFT : CB_FOOT_RIGHT;
    if (hint >= 0)
        return hint;
    if (fabsf(feet[0].trans.z - feet[1].trans.z) > 1e-3f)
        return feet[0].trans.z < feet[1].trans.z ? CB_FOOT_LEFT : CB_FOOT_RIGHT;
    return m->odo_support >= 0 ? m->odo_support : CB_FOOT_LEFT;
}

/* The centre of pressure (m, sole frame, z = 0) of foot f from its FSRs; the
 * sole frame's origin when it carries nothing. */
static struct cb_vec3 centre_of_pressure(const struct cb_motion_params *p, const struct cb_sensors *s, int f)
{
    float sum = 0.0f, x = 0.0f, y = 0.0f;
    for (int i = 0; i < CB_FSR_PER_FOOT; i++) {
        sum += s->fsr[f][i];
        x += s->fsr[f][i] * p->legs.fsr[f][2 * i];
        y += s->fsr[f][i] * p->legs.fsr[f][2 * i + 1];
    }
    return sum > 0.0f ? cb_vec3_make(x / sum, y / sum, 0.0f) : cb_vec3_make(0.0f, 0.0f, 0.0f);
}

/* The torso's orientation in the odometry frame: heading, then the board's pitch and roll. */
static struct cb_mat3 torso_attitude(float heading, const float tilt[2])
{
    struct cb_mat3 z = cb_mat3_rot_z(heading), y = cb_mat3_rot_y(tilt[1]), x = cb_mat3_rot_x(tilt[0]);
    struct cb_mat3 zy = cb_mat3_mul(&z, &y);
    return cb_mat3_mul(&zy, &x);
}

/* One cycle of odometry. The support sole's point under its centre of
 * pressure is held still on the ground from the last cycle to this one (a
 * flat foot: any of its points; a foot rolling on its toe or pivoting on a
 * corner: that point), and the torso is placed around it through the leg's
 * forward kinematics and the torso's attitude (the board's roll and pitch,
 * the heading). The heading turns by the legs' kinematics (the sole's yaw held
 * still) and/or the yaw gyro (odometry_gyro_yaw). */
static void odometry_update(struct cb_motion *m, const struct cb_motion_params *p, const struct cb_sensors *s,
                            const struct cb_engine_output *out, float dt)
{
    struct cb_transform3 feet[2];
    float load[2] = {0.0f, 0.0f};
    for (int f = 0; f < 2; f++) {
        feet[f] = cb_kin_foot_pose(&p->legs, s->joint_angle, f);
        for (int i = 0; i < CB_FSR_PER_FOOT; i++)
            load[f] += s->fsr[f][i];
    }
    int support = support_foot(m, p, feet, load, out->support);
    struct cb_pose2d d = cb_pose2d_make(0.0f, 0.0f, 0.0f);
    if (m->odo_support >= 0) {
        const struct cb_transform3 *before = &m->odo_feet[support];
        float w = p->odometry_gyro_yaw;
        float kin_turn = cb_angle_normalize(yaw_of(before) - yaw_of(&feet[support]));
        d.theta = p->odometry_gain[2] * ((1.0f - w) * kin_turn + w * gyro_heading_rate(s) * dt);
        struct cb_vec3 c = centre_of_pressure(p, s, support);
        struct cb_mat3 r0 = torso_attitude(0.0f, m->odo_tilt), r1 = torso_attitude(d.theta, s->torso_angle);
        struct cb_vec3 p0 = cb_transform3_apply(before, c), p1 = cb_transform3_apply(&feet[support], c);
        struct cb_vec3 move = cb_vec3_sub(cb_mat3_apply(&r0, p0), cb_mat3_apply(&r1, p1));
        d.x = p->odometry_gain[0] * move.x;
        d.y = p->odometry_gain[1] * move.y;
    }
    if (out->has_rate) {
        /* The executed steps' model, weighted against the kinematics per axis. */
        float *k[3] = {&d.x, &d.y, &d.theta};
        for (int i = 0; i < 3; i++)
            *k[i] += p->odometry_model[i] * (out->rate[i] * dt - *k[i]);
    }
    m->odometry.pose = cb_pose2d_compose(m->odometry.pose, d);
    m->odometry.pose.theta = cb_angle_normalize(m->odometry.pose.theta);
    m->odo_support = support;
    m->odo_feet[0] = feet[0];
    m->odo_feet[1] = feet[1];
    m->odo_tilt[0] = s->torso_angle[0];
    m->odo_tilt[1] = s->torso_angle[1];
}

/* Off its feet (falling, lying, a get-up, a key-frame motion) the legs say
 * nothing of how the robot turns, and a back get-up that rolls over turns it
 * by up to half a turn: the gyro's rates are integrated into the torso's
 * attitude instead, starting from the last odometry cycle's. Without a yaw
 * gyro (odometry_gyro_yaw 0) the integral would be wrong: nothing is kept. */
static void off_feet_track(struct cb_motion *m, const struct cb_motion_params *p, const struct cb_sensors *s,
                           float dt)
{
    if (p->odometry_gyro_yaw <= 0.0f || m->odo_support < 0)
        return;
    if (!m->off_feet) {
        m->off_feet = 1;
        m->off_attitude = torso_attitude(0.0f, m->odo_tilt);
    }
    struct cb_vec3 w = cb_vec3_make(s->gyro[0], s->gyro[1], s->gyro[2]);
    float rate = cb_vec3_norm(w);
    if (rate < 1e-6f)
        return;
    /* The gyro reads in the torso frame: the step turns the attitude from its right. */
    struct cb_mat3 step = cb_mat3_rot_axis(w, rate * dt);
    m->off_attitude = cb_mat3_mul(&m->off_attitude, &step);
}

/* Back on its feet: the heading the attitude ended with turns the odometry,
 * and the legs' chain starts afresh (the soles have moved meanwhile). */
static void off_feet_land(struct cb_motion *m, const struct cb_motion_params *p)
{
    if (!m->off_feet)
        return;
    m->off_feet = 0;
    float turn = atan2f(m->off_attitude.m[1][0], m->off_attitude.m[0][0]);
    float gain = p->odometry_gain[2] * p->odometry_gyro_yaw;
    m->odometry.pose.theta = cb_angle_normalize(m->odometry.pose.theta + gain * turn);
    m->odo_support = -1;
}

void cb_motion_step(struct cb_motion *m, const struct cb_motion_params *p, const struct cb_motion_request *req,
                    const struct cb_sensors *sensors, cb_time_us now, struct cb_actuators *act,
                    struct cb_odometry *odo, struct cb_motion_status *status)
{
    float dt = 0.01f;
    if (m->started) {
        dt = (float)cb_time_to_s(now - m->last);
        dt = dt < 0.0f ? 0.0f : dt > 0.05f ? 0.05f : dt;
    }
    m->started = 1;
    m->last = now;

    int fall = cb_fall_step(&m->fall_state, &p->fall, sensors, dt);
    m->fallen = fall == CB_FALL_FALLEN;
    int special;
    int want = wanted(p, req, &special);

    /* Engine selection. */
    if (want == CB_ENGINE_LIMP) {
        if (m->engine != CB_ENGINE_LIMP)
            start(m, p, CB_ENGINE_LIMP, 0);
    } else if (m->engine == CB_ENGINE_SAFE_FALL) {
        struct slot s = slot_of(m, p, m->engine);
        if (s.engine->is_done(s.state, s.params)) {
            if (m->fallen)
                start(m, p, CB_ENGINE_KEYFRAME, m->fall_state.lying_front ? CB_SPECIAL_GETUP_FRONT : CB_SPECIAL_GETUP_BACK);
            else if (fall == CB_FALL_UPRIGHT)
                start(m, p, CB_ENGINE_STAND, 0);
        }
    } else if (fall != CB_FALL_UPRIGHT && !is_getup(m)) {
        start(m, p, CB_ENGINE_SAFE_FALL, 0);
    } else {
        struct slot s = slot_of(m, p, m->engine);
        int same = want == m->engine && (want != CB_ENGINE_KEYFRAME || special == m->special);
        if (m->engine == CB_ENGINE_LIMP) {
            start(m, p, CB_ENGINE_STAND, 0);
        } else if (m->engine == CB_ENGINE_KEYFRAME) {
            if (roll_failed(m, p, sensors)) {
                m->getup_mirror ^= 1;
                start(m, p, CB_ENGINE_SAFE_FALL, 0);
            } else if (s.engine->is_done(s.state, s.params)) {
                if (is_getup(m) && m->fallen) {
                    m->getup_mirror ^= 1;
                    start(m, p, CB_ENGINE_SAFE_FALL, 0); /* the get-up failed: lie still and retry */
                } else {
                    if (is_getup(m))
                        m->getup_mirror = 0; /* up: the next one rolls the tuned way first */
                    else
                        m->special_done = 1;
                    start(m, p, CB_ENGINE_STAND, 0);
                }
            }
        } else if (!same && s.engine->can_stop(s.state, s.params)) {
            /* Walks and key-frame motions are entered and left through the stand. */
            int next = m->engine == CB_ENGINE_STAND ? want : CB_ENGINE_STAND;
            if (next == CB_ENGINE_KEYFRAME)
                m->special_done = 0;
            start(m, p, next, special);
        }
    }

    /* Run it. */
    struct cb_engine_output out;
    struct cb_engine_input in;
    in.walk = &req->walk;
    in.sensors = sensors;
    in.dt = dt;
    in.stop = want != m->engine || m->fallen;
    memcpy(out.position, m->target, sizeof out.position);
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        out.stiffness[j] = 0.0f;
    out.support = -1;
    out.has_rate = 0;
    if (m->engine != CB_ENGINE_LIMP) {
        struct slot s = slot_of(m, p, m->engine);
        s.engine->step(s.state, s.params, &in, &out);
    }
    if (m->blend_left > 0.0f && p->transition_time > 0.0f) {
        float k = cb_motion_smoothstep(1.0f - m->blend_left / p->transition_time);
        for (int j = 0; j < CB_JOINT_COUNT; j++)
            out.position[j] = m->blend_from[j] + (out.position[j] - m->blend_from[j]) * k;
        m->blend_left -= dt;
    }
    int upright_engine = m->engine == CB_ENGINE_STAND || is_walk(m->engine);
    if (upright_engine) {
        float yaw, pitch;
        cb_head_step(&m->head, &p->head, &req->head, dt, &yaw, &pitch);
        out.position[CB_HEAD_YAW] = yaw;
        out.position[CB_HEAD_PITCH] = pitch;
        out.stiffness[CB_HEAD_YAW] = out.stiffness[CB_HEAD_PITCH] = p->head.stiffness;
        cb_balance_apply(&m->balance, &p->balance, sensors, out.position);
    } else {
        cb_head_init(&m->head, out.position[CB_HEAD_YAW], out.position[CB_HEAD_PITCH]);
    }
    out.position[CB_R_HIP_YAW_PITCH] = out.position[CB_L_HIP_YAW_PITCH];
    for (int j = 0; j < CB_JOINT_COUNT; j++) {
        float lo, hi;
        cb_motion_joint_range(j, &lo, &hi);
        float a = out.position[j];
        out.position[j] = !isfinite(a) ? m->target[j] : a < lo ? lo : a > hi ? hi : a;
    }
    memcpy(m->target, out.position, sizeof m->target);

    if (upright_engine && !m->fallen) {
        off_feet_land(m, p);
        odometry_update(m, p, sensors, &out, dt);
    } else {
        off_feet_track(m, p, sensors, dt);
    }

    act->stamp = now;
    memcpy(act->position, out.position, sizeof act->position);
    memcpy(act->stiffness, out.stiffness, sizeof act->stiffness);
    m->odometry.stamp = now;
    *odo = m->odometry;
    status->stamp = now;
    switch (m->engine) {
    case CB_ENGINE_LIMP: status->active = CB_MOTION_LIMP; break;
    case CB_ENGINE_STAND: status->active = CB_MOTION_STAND; break;
    case CB_ENGINE_KEYFRAME:
        status->active = m->special <= CB_SPECIAL_KICK_RIGHT ? CB_MOTION_KICK : CB_MOTION_SPECIAL;
        break;
    case CB_ENGINE_SAFE_FALL: status->active = CB_MOTION_SPECIAL; break;
    default: status->active = CB_MOTION_WALK; break;
    }
    status->fallen = m->fallen;
    if (req->type == CB_MOTION_KICK || req->type == CB_MOTION_SPECIAL)
        status->done = m->special_done;
    else if (req->type == CB_MOTION_STAND)
        status->done = m->engine == CB_ENGINE_STAND && stand_can_stop(&m->stand, p);
    else
        status->done = m->engine == want;
}
