#include "cb/kinematics.h"

#include <math.h>

#define SQRT1_2 0.70710678118654752f

int cb_kin_leg_base(int foot)
{
    return foot == CB_FOOT_LEFT ? CB_L_HIP_YAW_PITCH : CB_R_HIP_YAW_PITCH;
}

void cb_leg_geometry_default(struct cb_leg_geometry *g)
{
    g->hip_y = 0.050f;
    g->hip_z = 0.085f;
    g->thigh = 0.100f;
    g->tibia = 0.1029f;
    g->foot_height = 0.04511f;
    static const float fsr[2][2 * CB_FSR_PER_FOOT] = {
        {0.07025f, 0.0299f, 0.07025f, -0.0231f, -0.03025f, 0.0299f, -0.02965f, -0.0191f},
        {0.07025f, 0.0231f, 0.07025f, -0.0299f, -0.03025f, 0.0191f, -0.02965f, -0.0299f},
    };
    for (int f = 0; f < 2; f++)
        for (int i = 0; i < 2 * CB_FSR_PER_FOOT; i++)
            g->fsr[f][i] = fsr[f][i];
}

int cb_leg_geometry_from_body(const struct cb_body *b, struct cb_leg_geometry *g)
{
    int hyp = b->joint_link[CB_L_HIP_YAW_PITCH];
    int knee = b->joint_link[CB_L_KNEE_PITCH];
    int ankle = b->joint_link[CB_L_ANKLE_PITCH];
    if (hyp < 0 || knee < 0 || ankle < 0)
        return -1;
    g->hip_y = fabsf(b->links[hyp].anchor.y);
    g->hip_z = -b->links[hyp].anchor.z;
    g->thigh = -b->links[knee].anchor.z;
    g->tibia = -b->links[ankle].anchor.z;
    g->foot_height = -b->sole_z;
    for (int f = 0; f < 2; f++)
        for (int i = 0; i < CB_FSR_PER_FOOT; i++) {
            g->fsr[f][2 * i] = b->fsr[f][i].x;
            g->fsr[f][2 * i + 1] = b->fsr[f][i].y;
        }
    return 0;
}

struct cb_transform3 cb_kin_foot_pose_body(const struct cb_body *b, const float q[CB_JOINT_COUNT], int foot)
{
    struct cb_transform3 frames[CB_MAX_LINKS];
    cb_body_forward(b, q, frames);
    struct cb_transform3 sole = cb_transform3_make(cb_mat3_identity(), cb_vec3_make(0.0f, 0.0f, b->sole_z));
    return cb_transform3_compose(&frames[b->foot_link[foot]], &sole);
}

struct cb_vec3 cb_kin_hip_point(const struct cb_leg_geometry *g, int foot)
{
    return cb_vec3_make(0.0f, foot == CB_FOOT_LEFT ? g->hip_y : -g->hip_y, -g->hip_z);
}

/* The HipYawPitch axis of each leg in the torso frame. */
static struct cb_mat3 hyp_rot(int foot, float a)
{
    struct cb_vec3 axis = cb_vec3_make(0.0f, SQRT1_2, foot == CB_FOOT_LEFT ? -SQRT1_2 : SQRT1_2);
    return cb_mat3_rot_axis(axis, a);
}

static struct cb_transform3 tf(struct cb_mat3 r, float x, float y, float z)
{
    return cb_transform3_make(r, cb_vec3_make(x, y, z));
}

static struct cb_transform3 chain(const struct cb_transform3 *a, struct cb_transform3 b)
{
    return cb_transform3_compose(a, &b);
}

struct cb_transform3 cb_kin_leg_forward(const struct cb_leg_geometry *g, int foot, const float leg[CB_LEG_JOINTS])
{
    struct cb_transform3 t = tf(hyp_rot(foot, leg[CB_LEG_HYP]), 0, 0, 0);
    t = chain(&t, tf(cb_mat3_rot_x(leg[CB_LEG_HIP_ROLL]), 0, 0, 0));
    t = chain(&t, tf(cb_mat3_rot_y(leg[CB_LEG_HIP_PITCH]), 0, 0, 0));
    t = chain(&t, tf(cb_mat3_rot_y(leg[CB_LEG_KNEE]), 0, 0, -g->thigh));
    t = chain(&t, tf(cb_mat3_rot_y(leg[CB_LEG_ANKLE_PITCH]), 0, 0, -g->tibia));
    t = chain(&t, tf(cb_mat3_rot_x(leg[CB_LEG_ANKLE_ROLL]), 0, 0, 0));
    return chain(&t, tf(cb_mat3_identity(), 0, 0, -g->foot_height));
}

struct cb_transform3 cb_kin_foot_pose(const struct cb_leg_geometry *g, const float q[CB_JOINT_COUNT], int foot)
{
    int base = cb_kin_leg_base(foot);
    float leg[CB_LEG_JOINTS];
    for (int i = 0; i < CB_LEG_JOINTS; i++)
        leg[i] = q[base + i];
    leg[CB_LEG_HYP] = q[CB_L_HIP_YAW_PITCH]; /* one motor: the left joint drives both */
    struct cb_transform3 hip = tf(cb_mat3_identity(), 0, 0, 0);
    hip.trans = cb_kin_hip_point(g, foot);
    return chain(&hip, cb_kin_leg_forward(g, foot, leg));
}

/* The ankle frame (AnkleRoll link) of a sole pose. */
static struct cb_vec3 ankle_point(const struct cb_leg_geometry *g, const struct cb_transform3 *sole)
{
    return cb_transform3_apply(sole, cb_vec3_make(0.0f, 0.0f, g->foot_height));
}

static float clampf(float x, float lo, float hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

/* Knee angle for a hip-ankle distance d; sets *out_of_reach when clamped. */
static float knee_for(const struct cb_leg_geometry *g, float d, int *out_of_reach)
{
    float l1 = g->thigh, l2 = g->tibia;
    float c = (d * d - l1 * l1 - l2 * l2) / (2.0f * l1 * l2);
    if (c > 1.0f || c < -1.0f)
        *out_of_reach = 1;
    return acosf(clampf(c, -1.0f, 1.0f));
}

int cb_kin_leg_inverse_fixed_hyp(const struct cb_leg_geometry *g, int foot, const struct cb_transform3 *sole_in_hip,
                                 float hyp, float leg[CB_LEG_JOINTS])
{
    int out = 0;
    float l1 = g->thigh, l2 = g->tibia;
    struct cb_mat3 rh = hyp_rot(foot, hyp);
    struct cb_mat3 rht = cb_mat3_transpose(&rh);
    struct cb_vec3 p = cb_mat3_apply(&rht, ankle_point(g, sole_in_hip));
    struct cb_mat3 r = cb_mat3_mul(&rht, &sole_in_hip->rot);
    float d = cb_vec3_norm(p);
    float knee = knee_for(g, d, &out);
    float rr = sqrtf(p.y * p.y + p.z * p.z);
    float roll = atan2f(p.y, -p.z);
    float pitch = atan2f(-p.x, rr) - atan2f(l2 * sinf(knee), l1 + l2 * cosf(knee));
    /* The foot's remaining rotation after hip and knee: Ry(ankle pitch) Rx(ankle roll). */
    struct cb_mat3 a = cb_mat3_rot_y(-(pitch + knee));
    struct cb_mat3 b = cb_mat3_rot_x(-roll);
    struct cb_mat3 ab = cb_mat3_mul(&a, &b);
    struct cb_mat3 k = cb_mat3_mul(&ab, &r);
    leg[CB_LEG_HYP] = hyp;
    leg[CB_LEG_HIP_ROLL] = roll;
    leg[CB_LEG_HIP_PITCH] = pitch;
    leg[CB_LEG_KNEE] = knee;
    leg[CB_LEG_ANKLE_PITCH] = atan2f(-k.m[2][0], k.m[0][0]);
    leg[CB_LEG_ANKLE_ROLL] = atan2f(-k.m[1][2], k.m[1][1]);
    return out ? -1 : 0;
}

/* The HipYawPitch of the full 6-DoF solution. */
static float hyp_for(const struct cb_leg_geometry *g, int foot, const struct cb_transform3 *sole_in_hip)
{
    int out = 0;
    float l1 = g->thigh, l2 = g->tibia;
    struct cb_vec3 p = ankle_point(g, sole_in_hip);
    struct cb_mat3 rt = cb_mat3_transpose(&sole_in_hip->rot);
    struct cb_vec3 h = cb_vec3_scale(cb_mat3_apply(&rt, p), -1.0f); /* hip in the ankle frame */
    float knee = knee_for(g, cb_vec3_norm(p), &out);
    float ankle_roll = atan2f(h.y, h.z);
    float ankle_pitch = atan2f(-l1 * sinf(knee), l2 + l1 * cosf(knee)) - atan2f(h.x, sqrtf(h.y * h.y + h.z * h.z));
    /* Rotation at the hip: R * Rx(-ankle roll) * Ry(-(knee + ankle pitch)). */
    struct cb_mat3 x = cb_mat3_rot_x(-ankle_roll);
    struct cb_mat3 y = cb_mat3_rot_y(-(knee + ankle_pitch));
    struct cb_mat3 t = cb_mat3_mul(&sole_in_hip->rot, &x);
    struct cb_mat3 hip = cb_mat3_mul(&t, &y);
    /* Rot(axis, hyp) = Rx(s pi/4) Rz(-s hyp) Rx(-s pi/4) with s = +1 left, -1 right,
     * so Rx(-s pi/4) * hip = Rz(-s hyp) Rx(.) Ry(.): read the z angle off it. */
    float s = foot == CB_FOOT_LEFT ? 1.0f : -1.0f;
    struct cb_mat3 u = cb_mat3_rot_x(-s * CB_PI / 4.0f);
    struct cb_mat3 n = cb_mat3_mul(&u, &hip);
    float z = atan2f(-n.m[0][1], n.m[1][1]);
    return -s * z;
}

int cb_kin_leg_inverse(const struct cb_leg_geometry *g, int foot, const struct cb_transform3 *sole_in_hip,
                       float leg[CB_LEG_JOINTS])
{
    return cb_kin_leg_inverse_fixed_hyp(g, foot, sole_in_hip, hyp_for(g, foot, sole_in_hip), leg);
}

int cb_kin_legs_inverse(const struct cb_leg_geometry *g, const struct cb_transform3 *left_sole,
                        const struct cb_transform3 *right_sole, float q[CB_JOINT_COUNT])
{
    const struct cb_transform3 *soles[2] = {left_sole, right_sole};
    struct cb_transform3 in_hip[2];
    float hyp = 0.0f;
    int rc = 0;
    for (int f = 0; f < 2; f++) {
        in_hip[f] = *soles[f];
        in_hip[f].trans = cb_vec3_sub(soles[f]->trans, cb_kin_hip_point(g, f));
        hyp += 0.5f * hyp_for(g, f, &in_hip[f]);
    }
    for (int f = 0; f < 2; f++) {
        float leg[CB_LEG_JOINTS];
        if (cb_kin_leg_inverse_fixed_hyp(g, f, &in_hip[f], hyp, leg) != 0)
            rc = -1;
        for (int i = 0; i < CB_LEG_JOINTS; i++)
            q[cb_kin_leg_base(f) + i] = leg[i];
    }
    return rc;
}
