/* config/walk.ini: the constants of the three walk engines. */
#include "cb/walk.h"

#include <stddef.h>

static const char *const engine_names[] = {"cpg", "sine", "static", NULL};

#define C(sec, key, field, lo, hi) CB_PARAM_F(struct cb_walk_params, sec, key, cpg.field, lo, hi)
#define CA(sec, key, field, n, lo, hi) CB_PARAM_FA(struct cb_walk_params, sec, key, cpg.field, n, lo, hi)
#define S(key, field, lo, hi) CB_PARAM_F(struct cb_walk_params, "sine", key, sine.field, lo, hi)
#define T(key, field, lo, hi) CB_PARAM_F(struct cb_walk_params, "static", key, stat.field, lo, hi)

static const struct cb_param_desc walk_params[] = {
    CB_PARAM_E(struct cb_walk_params, "walk", "engine", engine, engine_names),
    C("cpg", "frequency", frequency, 0.2, 5.0),
    CA("cpg", "v_max", v_max, 3, 0.0, 1.0),
    C("cpg", "accel", accel, 0.1, 100.0),
    C("cpg", "cmd_limit", cmd_limit, 0.1, 3.0),
    C("cpg", "back_scale", back_scale, 0.0, 1.0),
    C("cpg", "ramp_time", ramp_time, 0.0, 5.0),
    C("cpg", "a_shift", a_shift, -0.5, 0.5),
    C("cpg", "foot_shift", foot_shift, -2.0, 2.0),
    C("cpg", "v_short", v_short, 1.0, 10.0),
    C("cpg", "o_short", o_short, -3.2, 3.2),
    C("cpg", "a_short", a_short, 0.0, 1.0),
    C("cpg", "a_foot_short", a_foot_short, -1.0, 1.0),
    C("cpg", "v_load", v_load, 1.0, 10.0),
    C("cpg", "a_load", a_load, 0.0, 1.0),
    C("cpg", "a_load_speed", a_load_speed, 0.0, 1.0),
    C("cpg", "v_swing", v_swing, 1.01, 10.0),
    C("cpg", "o_swing", o_swing, -3.2, 3.2),
    C("cpg", "foot_swing", foot_swing, -2.0, 2.0),
    C("cpg", "fb_roll", fb_roll, -2.0, 2.0),
    C("cpg", "fb_roll_phase", fb_roll_phase, -3.2, 3.2),
    CA("cpg", "fb_pitch", fb_pitch, 5, -5.0, 5.0),
    CA("cpg", "lb_roll", lb_roll, 4, -5.0, 5.0),
    C("cpg", "gamma0", gamma0, -1.0, 0.0),
    C("cpg", "n_min", n_min, 0.5, 1.0),
    C("cpg", "sign_roll", sign_roll, -1.0, 1.0),
    C("cpg", "sign_pitch", sign_pitch, -1.0, 1.0),
    C("cpg", "sign_yaw", sign_yaw, -1.0, 1.0),
    C("cpg", "arm_swing", arm_swing, -3.0, 3.0),
    C("cpg", "stiffness", stiffness, 0.0, 1.0),
    CA("cpg", "step_rate", step_rate, 3, -5.0, 5.0),
    S("frequency", frequency, 0.2, 5.0),
    S("a_hip_roll", a_hip_roll, -0.5, 0.5),
    S("a_ankle_roll", a_ankle_roll, -0.5, 0.5),
    S("a_pitch", a_pitch, 0.0, 0.5),
    S("a_roll", a_roll, 0.0, 0.5),
    S("a_yaw", a_yaw, 0.0, 0.8),
    S("a_lift", a_lift, 0.0, 0.5),
    S("a_swing", a_swing, -0.5, 0.5),
    S("rest_hip", rest_hip, -1.5, 0.5),
    S("rest_knee", rest_knee, 0.0, 2.1),
    S("rest_ankle", rest_ankle, -1.2, 0.9),
    S("accel", accel, 0.1, 100.0),
    S("stiffness", stiffness, 0.0, 1.0),
    T("height", height, 0.20, 0.34),
    T("foot_y", foot_y, 0.03, 0.12),
    T("shift_y", shift_y, 0.0, 0.08),
    T("shift_speed", shift_speed, 0.005, 1.0),
    T("fsr_ratio", fsr_ratio, 0.5, 1.0),
    T("lift", lift, 0.0, 0.06),
    T("lift_speed", lift_speed, 0.005, 1.0),
    T("step_x", step_x, 0.0, 0.12),
    T("step_y", step_y, 0.0, 0.08),
    T("step_turn", step_turn, 0.0, 0.8),
    T("swing_speed", swing_speed, 0.005, 1.0),
    T("land_fast", land_fast, 0.001, 1.0),
    T("land_slow", land_slow, 0.001, 1.0),
    T("land_near", land_near, 0.0, 0.06),
    T("land_force", land_force, 0.0, 100.0),
    T("state_timeout", state_timeout, 0.1, 10.0),
    T("stiffness", stiffness, 0.0, 1.0),
};

const struct cb_param_table cb_walk_param_table = {
    "walk", walk_params, (int)(sizeof walk_params / sizeof walk_params[0]), sizeof(struct cb_walk_params)};

void cb_walk_default_params(struct cb_walk_params *w)
{
    struct cb_cpg_params *p = &w->cpg;
    struct cb_sine_params *s = &w->sine;
    struct cb_static_params *t = &w->stat;
    w->engine = CB_WALK_CPG;

    p->frequency = 2.758f;
    p->v_max[0] = 0.1268f;
    p->v_max[1] = 0.3f;
    p->v_max[2] = 0.22f;
    p->accel = 3.538f;
    p->cmd_limit = 1.0f;
    p->back_scale = 0.3f;
    p->ramp_time = 0.5f;
    p->a_shift = -0.06384f;
    p->foot_shift = -0.5f;
    p->v_short = 3.0f;
    p->o_short = -1.291f;
    p->a_short = 0.8428f;
    p->a_foot_short = 0.3531f;
    p->v_load = 3.0f;
    p->a_load = 0.2239f;
    p->a_load_speed = 0.1797f;
    p->v_swing = 2.0f;
    p->o_swing = 0.0f;
    p->foot_swing = 1.0f;
    p->fb_roll = 0.5f;
    p->fb_roll_phase = 0.35f;
    p->fb_pitch[0] = 0.05486f;
    p->fb_pitch[1] = 0.2607f;
    p->fb_pitch[2] = 0.04f;
    p->fb_pitch[3] = 2.0f;
    p->fb_pitch[4] = 0.7f;
    p->lb_roll[0] = -0.00931f;
    p->lb_roll[1] = 0.5475f;
    p->lb_roll[2] = 1.029f;
    p->lb_roll[3] = 0.1f;
    p->gamma0 = -0.3612f;
    p->n_min = 0.875f;
    p->sign_roll = -1.0f;
    p->sign_pitch = -1.0f;
    p->sign_yaw = 1.0f;
    p->arm_swing = -0.04385f;
    p->stiffness = 0.9839f;
    p->step_rate[0] = 0.36f;
    p->step_rate[1] = 0.15f;
    p->step_rate[2] = 1.05f;

    s->frequency = 1.5f;
    s->a_hip_roll = -0.08f;
    s->a_ankle_roll = -0.08f;
    s->a_pitch = 0.15f;
    s->a_roll = 0.08f;
    s->a_yaw = 0.25f;
    s->a_lift = 0.15f;
    s->a_swing = 0.08f;
    s->rest_hip = -0.40f;
    s->rest_knee = 0.80f;
    s->rest_ankle = -0.45f;
    s->accel = 2.0f;
    s->stiffness = 0.9f;

    t->height = 0.30f;
    t->foot_y = 0.05f;
    t->shift_y = 0.04f;
    t->shift_speed = 0.06f;
    t->fsr_ratio = 0.85f;
    t->lift = 0.02f;
    t->lift_speed = 0.08f;
    t->step_x = 0.05f;
    t->step_y = 0.03f;
    t->step_turn = 0.25f;
    t->swing_speed = 0.10f;
    t->land_fast = 0.08f;
    t->land_slow = 0.02f;
    t->land_near = 0.008f;
    t->land_force = 5.0f;
    t->state_timeout = 2.0f;
    t->stiffness = 0.9f;
}
