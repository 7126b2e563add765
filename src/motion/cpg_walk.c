/* The dynamic CPG walk (report section 5.2.2, after NimbRo): equations
 * 5.1-5.26 as written, with these readings of the report's typesetting:
 *  - 5.8 has an unbalanced parenthesis: gamma_load = -0.5 a_load (cos(phi_load) + 1);
 *  - 5.10's outer branches are b (phi_swing - pi/2) + 1 and b (phi_swing + pi/2) - 1,
 *    the only reading that joins the sine branch (b is the slope that returns the
 *    leg from +1 to -1 over the rest of the cycle);
 *  - rule 1's "theta_knee = -2 cos(n)" is the arc cosine the text names;
 *  - 5.11 and 5.14 are read with ls = -1 for both legs (the left leg as
 *    written): the legs' phases are pi apart and theta_swing nearly flips sign
 *    over half a cycle, so with ls both legs' roll swings would move the
 *    same way at once - a second shift, not a sideways step (measured: 0.009
 *    m/s sideways at full command; 0.065 m/s with the step);
 *  - 5.18's v0 terms (ls v0 + |v0|) are mirror-symmetric only in a
 *    leg-mirrored roll convention; in ours (one roll sign for both legs, the
 *    one 5.1's shift needs) they become ls (ls v0 + |v0|) = v0 + ls |v0|.
 *    As written the walk goes 0.07 m/s left but falls going right;
 *  - rules 3 and 4 (5.25, 5.26) turn by each leg's physical yaw (-hip_y for
 *    the left leg), and rule 3 is read for the Nao's chain, whose HipRoll and
 *    HipPitch follow HipYawPitch: (hip_r, hip_p) = R(-yaw) (leg_r, leg_p) + (0, k)
 *    (see cb_cpg_leg_joints; as printed, the walk turned right at 44 deg/s
 *    against 78 left);
 *  - v0, v1, v2 are NimbRo's amplitudes in rad: command (-1..1) times v_max;
 *  - 5.6 gets an amplitude a_foot_short (the report prints none);
 *  - the stance extension gamma0 is added to 5.24 (otherwise the knees would
 *    be straight at rest) and the sum is kept in rule 1's range [-1, 0];
 *  - shift, shortening, loading and balance scale with the gait amplitude
 *    (level) so the walk starts and stops smoothly. */
#include "cb/walk.h"

#include <math.h>
#include <string.h>

#define TWO_PI (2.0f * CB_PI)

float cb_cpg_picut(float x)
{
    if (!isfinite(x))
        return 0.0f;
    x = fmodf(x + CB_PI, TWO_PI);
    if (x < 0.0f)
        x += TWO_PI;
    x -= CB_PI;
    return x >= CB_PI ? -CB_PI : x;
}

static float clampf(float x, float lo, float hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

void cb_cpg_features(const struct cb_cpg_params *p, float phi_trunk, float ls, const float v[3], float level,
                     struct cb_cpg_features *f)
{
    const float half_pi = 0.5f * CB_PI;
    float v0 = v[0], v1 = v[1], v2 = v[2];
    f->phi_leg = cb_cpg_picut(phi_trunk + ls * half_pi);
    /* 5.1-5.3 shifting */
    f->shift = ls * p->a_shift * level * sinf(f->phi_leg);
    /* 5.4-5.6 shortening */
    f->phi_short = p->v_short * (f->phi_leg + half_pi + p->o_short);
    if (f->phi_short >= -CB_PI && f->phi_short < CB_PI) {
        float c = 0.5f * (cosf(f->phi_short) + 1.0f);
        f->gamma_short = -p->a_short * level * c;
        f->foot_short = p->a_foot_short * level * c;
    } else {
        f->gamma_short = 0.0f;
        f->foot_short = 0.0f;
    }
    /* 5.7-5.8 loading */
    f->phi_load = p->v_load * cb_cpg_picut(f->phi_leg + half_pi - CB_PI / p->v_short + p->o_short) - CB_PI;
    float a_load = (p->a_load + p->a_load_speed * fabsf(v1) / (p->v_max[1] > 0.0f ? p->v_max[1] : 1.0f)) * level;
    if (f->phi_load >= -CB_PI && f->phi_load < CB_PI)
        f->gamma_load = -0.5f * a_load * (cosf(f->phi_load) + 1.0f);
    else
        f->gamma_load = 0.0f;
    /* 5.9-5.10 swinging */
    f->phi_swing = p->v_swing * f->phi_leg + half_pi + p->o_swing;
    float b = -(2.0f / (2.0f * CB_PI * p->v_swing - CB_PI));
    if (f->phi_swing >= -half_pi && f->phi_swing < half_pi)
        f->swing = sinf(f->phi_swing);
    else if (f->phi_swing >= half_pi)
        f->swing = b * (f->phi_swing - half_pi) + 1.0f;
    else
        f->swing = b * (f->phi_swing + half_pi) - 1.0f;
    /* 5.11-5.15 */
    /* 5.11, 5.14 read with ls = -1 for both legs (see the header comment). */
    float leg_swing_r = -v0 * f->swing;
    float leg_swing_p = v1 * f->swing;
    float leg_swing_y = ls * v2 * f->swing;
    float foot_swing_r = -p->foot_swing * v0 * f->swing;
    float foot_swing_p = p->foot_swing * v1 * f->swing;
    /* 5.16-5.18 balance */
    float foot_bal_r = ls * p->fb_roll * v0 * cosf(f->phi_leg + p->fb_roll_phase);
    float foot_bal_p = p->fb_pitch[0] + p->fb_pitch[1] * v1 - p->fb_pitch[2] * v1 * cosf(p->fb_pitch[3] * f->phi_leg + p->fb_pitch[4]);
    /* 5.18's v0 terms as in a leg-mirrored roll convention (see the header). */
    float leg_bal_r = p->lb_roll[0] + p->lb_roll[1] * v0 + p->lb_roll[2] * ls * fabsf(v0) + p->lb_roll[3] * v2;
    foot_bal_r *= level;
    foot_bal_p *= level;
    leg_bal_r *= level;
    /* 5.19-5.24 */
    f->leg_r = leg_swing_r + f->shift + leg_bal_r;
    f->leg_p = leg_swing_p;
    f->leg_y = leg_swing_y;
    f->foot_r = foot_swing_r + p->foot_shift * f->shift + foot_bal_r;
    f->foot_p = foot_swing_p + f->foot_short + foot_bal_p;
    f->gamma = clampf(p->gamma0 + f->gamma_short + f->gamma_load, -1.0f, 0.0f);
    f->ls = ls;
}

void cb_cpg_leg_joints(const struct cb_cpg_params *p, const struct cb_cpg_features *f, struct cb_cpg_leg_joints *j)
{
    /* Rule 1: knee from the extension alone. */
    float n = 1.0f + (1.0f - p->n_min) * f->gamma;
    j->knee = -2.0f * acosf(clampf(n, -1.0f, 1.0f));
    /* Rule 2: hip yaw from the turn. */
    j->hip_y = f->leg_y;
    /* Rules 3 and 4 with the leg's physical yaw: 5.13's hip yaws carry ls
     * (the left one is mirrored, see cb_cpg_to_joints) but our rolls do not,
     * so the left leg's yaw is -hip_y. */
    float yaw = f->ls < 0.0f ? -j->hip_y : j->hip_y;
    float c = cosf(yaw), s = sinf(yaw);
    float k = -0.5f * j->knee;
    /* Rule 3, read for the Nao's chain: 5.25 adds the knee's half bend, turned
     * by the yaw, to leg angles in the torso frame (NimbRo's hip roll and
     * pitch). The Nao's HipRoll and HipPitch come after HipYawPitch, in the
     * yawed frame: there the knee's bend is pure pitch and the leg angles are
     * turned back by the yaw, (hip_r, hip_p) = R(-yaw) (leg_r, leg_p) + (0, k),
     * equal to 5.25 at yaw 0. As 5.25 (and with hip_y for both legs) the
     * walk turned left at 78 deg/s and right at 44, seed 103. */
    j->hip_r = c * f->leg_r + s * f->leg_p;
    j->hip_p = -s * f->leg_r + c * f->leg_p + k;
    /* Rule 4, 5.26: (ankle_r, ankle_p) = (0, k) + R(hip_y)^-1 (foot - leg). */
    float dr = f->foot_r - f->leg_r, dp = f->foot_p - f->leg_p;
    j->ankle_r = c * dr + s * dp;
    j->ankle_p = k - s * dr + c * dp;
}

void cb_cpg_to_joints(const struct cb_cpg_params *p, const struct cb_cpg_leg_joints *left,
                      const struct cb_cpg_leg_joints *right, float q[CB_JOINT_COUNT])
{
    const struct cb_cpg_leg_joints *legs[2] = {left, right};
    for (int f = 0; f < 2; f++) {
        int base = cb_kin_leg_base(f);
        q[base + CB_LEG_HIP_ROLL] = p->sign_roll * legs[f]->hip_r;
        q[base + CB_LEG_HIP_PITCH] = p->sign_pitch * legs[f]->hip_p;
        q[base + CB_LEG_KNEE] = p->sign_pitch * legs[f]->knee;
        q[base + CB_LEG_ANKLE_PITCH] = p->sign_pitch * legs[f]->ankle_p;
        q[base + CB_LEG_ANKLE_ROLL] = p->sign_roll * legs[f]->ankle_r;
    }
    /* One HipYawPitch motor: it yaws the left foot by about -hyp/sqrt2 and the
     * right by +hyp/sqrt2. The hip yaws of 5.13 carry ls, i.e. they are
     * mirrored for the left leg (physical left yaw = -hip_y): only then does
     * the turn add up over a step with each leg. The least-squares value for
     * both legs' physical yaws is then (hip_y(R) + hip_y(L)) / sqrt2. */
    float hyp = p->sign_yaw * (right->hip_y + left->hip_y) * 0.70710678f;
    q[CB_L_HIP_YAW_PITCH] = hyp;
    q[CB_R_HIP_YAW_PITCH] = hyp;
}

static void cpg_init(void *state, const void *params, const float current[CB_JOINT_COUNT])
{
    struct cb_cpg_walk *w = state;
    (void)params;
    memset(w, 0, sizeof *w);
    memcpy(w->stand, current, sizeof w->stand);
}

static void cpg_step(void *state, const void *params, const struct cb_engine_input *in, struct cb_engine_output *out)
{
    struct cb_cpg_walk *w = state;
    const struct cb_cpg_params *p = params;
    float cmd[3] = {in->walk->vy, in->walk->vx, in->walk->vturn};
    /* The commands share one budget: |v0| + |v1| + |v2| (each 0..1) at most
     * cmd_limit, so full speed on one axis is never combined with full speed
     * on another (the gait is tuned and tested on each axis). */
    float sum = 0.0f;
    for (int i = 0; i < 3; i++) {
        cmd[i] = clampf(cmd[i], -1.0f, 1.0f);
        sum += fabsf(cmd[i]);
    }
    float scale = sum > p->cmd_limit && sum > 0.0f ? p->cmd_limit / sum : 1.0f;
    int at_rest = 1;
    for (int i = 0; i < 3; i++) {
        float target = in->stop ? 0.0f : cmd[i] * scale * p->v_max[i];
        if (i == 1 && target < 0.0f)
            target *= p->back_scale; /* backwards the gait falls at the forward amplitudes */
        w->v[i] = cb_motion_approach(w->v[i], target, p->accel * p->v_max[i] * in->dt);
        if (w->v[i] != 0.0f)
            at_rest = 0;
    }
    float ramp = p->ramp_time > 0.0f ? in->dt / p->ramp_time : 1.0f;
    w->level = cb_motion_approach(w->level, in->stop && at_rest ? 0.0f : 1.0f, ramp);
    w->phase = cb_cpg_picut(w->phase + TWO_PI * p->frequency * in->dt);

    struct cb_cpg_features fl, fr;
    struct cb_cpg_leg_joints jl, jr;
    cb_cpg_features(p, w->phase, -1.0f, w->v, w->level, &fl);
    cb_cpg_features(p, w->phase, 1.0f, w->v, w->level, &fr);
    cb_cpg_leg_joints(p, &fl, &jl);
    cb_cpg_leg_joints(p, &fr, &jr);
    memcpy(out->position, w->stand, sizeof out->position);
    cb_cpg_to_joints(p, &jl, &jr, out->position);
    /* Arms swing against the legs' pitch swing. */
    out->position[CB_L_SHOULDER_PITCH] += p->arm_swing * p->sign_pitch * fl.leg_p;
    out->position[CB_R_SHOULDER_PITCH] += p->arm_swing * p->sign_pitch * fr.leg_p;
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        out->stiffness[j] = p->stiffness;
    /* The executed steps: the step rates scale with the amplitudes actually
     * commanded (after the acceleration limits) and the gait level. */
    out->has_rate = 1;
    out->rate[0] = p->v_max[1] > 0.0f ? p->step_rate[0] * w->level * w->v[1] / p->v_max[1] : 0.0f;
    out->rate[1] = p->v_max[0] > 0.0f ? p->step_rate[1] * w->level * w->v[0] / p->v_max[0] : 0.0f;
    out->rate[2] = p->v_max[2] > 0.0f ? p->step_rate[2] * w->level * w->v[2] / p->v_max[2] : 0.0f;
    int left_up = fl.gamma_short < 0.0f, right_up = fr.gamma_short < 0.0f;
    out->support = left_up == right_up ? -1 : left_up ? CB_FOOT_RIGHT : CB_FOOT_LEFT;
}

static int cpg_can_stop(const void *state, const void *params)
{
    const struct cb_cpg_walk *w = state;
    (void)params;
    return w->level <= 0.0f;
}

static int cpg_is_done(const void *state, const void *params)
{
    return cpg_can_stop(state, params);
}

const struct cb_motion_engine cb_cpg_engine = {"cpg", cpg_init, cpg_step, cpg_can_stop, cpg_is_done};
