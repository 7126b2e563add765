/* The ODE world: field, goals, ball, robots built from the body config,
 * servos, sensors, contacts. See sim.h. */
#define _POSIX_C_SOURCE 199309L
#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cblcm_truth_t.h"

#define GRAVITY_Z (-1.0)

/* Armature (sim_params.armature_cap, off by default). Every Nao joint is a
 * coreless DC motor behind a 130-200:1 gearbox, so the rotor's inertia
 * appears at the joint multiplied by the ratio squared: J_rotor * N^2. Rotor
 * inertias (not in shared/reference; the maxon catalogue class of the motors,
 * about +-50 %): RE-max 24 (legs) 4.0e-7 kg m^2, RE-max 17 (arms, head)
 * 0.87e-7 kg m^2; ratios from nao-model.md section 4. That gives 0.0162
 * (ratio 201.3), 0.0068 (130.85), 0.0026 (173.22) and 0.0020 (150.27) kg m^2,
 * 2-100 times the link inertias. ODE has no armature (an inertia on the
 * relative joint rate): it is added to the child body about the joint axis,
 * which also adds it to whole-body rotations, hence the cap: at 0.001 kg m^2
 * nine pitch joints add 0.009 kg m^2 to a standing robot's 0.3 kg m^2 about
 * its ankles (+3 %). It helped quickstep with the light links between two
 * joints (0.06-0.14 kg, about 1e-5 kg m^2) with 22 hinges; find_merged_links
 * removes those links, which helps far more, so it is off by default. */
static double reflected_rotor_inertia(int j)
{
    const double rotor1 = 4.0e-7, rotor2 = 0.87e-7; /* kg m^2: RE-max 24, RE-max 17 */
    const double a1 = 201.3, b1 = 130.85, a2 = 150.27, b2 = 173.22;
    switch (j) {
    case CB_HEAD_YAW: case CB_L_SHOULDER_PITCH: case CB_R_SHOULDER_PITCH: case CB_L_ELBOW_YAW: case CB_R_ELBOW_YAW:
        return rotor2 * a2 * a2;
    case CB_HEAD_PITCH: case CB_L_SHOULDER_ROLL: case CB_R_SHOULDER_ROLL: case CB_L_ELBOW_ROLL: case CB_R_ELBOW_ROLL:
        return rotor2 * b2 * b2;
    case CB_L_HIP_YAW_PITCH: case CB_R_HIP_YAW_PITCH:
        return 0.5 * rotor1 * a1 * a1; /* one motor drives both */
    case CB_L_HIP_ROLL: case CB_R_HIP_ROLL: case CB_L_ANKLE_ROLL: case CB_R_ANKLE_ROLL:
        return rotor1 * a1 * a1;
    default: /* HipPitch, KneePitch, AnklePitch */
        return rotor1 * b1 * b1;
    }
}

void sim_default_params(struct sim_params *p)
{
    memset(p, 0, sizeof *p);
    p->step = 0.005;
    p->cycle = SIM_CYCLE_US * 1e-6;
    /* Quickstep (ODE 0.16: no warm start) converges badly through light links
     * between heavy ones. With 22 hinges, six standing Naos leaned 2.4 deg at
     * 20 iterations (joints up to 1.7 deg off target, accelerometer z sd
     * 0.82 m/s^2, gyro rms 0.21 rad/s; the exact dWorldStep: 0.09 deg) and
     * fell below 10. With the shapeless links merged into universal joints
     * (find_merged_links), 8 iterations give 0.3 deg (0.7 deg, 0.13 m/s^2,
     * 0.03 rad/s); the test suite passes at 8, 9, 11-14 and 20 (at 10
     * test_model_matches_body's one-sample accelerometer check reads 10.9).
     * Standing is not the hard case: with both feet down the legs close a
     * loop, and at 8 iterations a loaded hip roll overshoots its target by
     * 0.03-0.09 rad and a loaded sole rolls 6 deg onto its edge with every
     * encoder on target, so the static walk falls; from 12 it stands on
     * every seed tried (101-110). Walking fidelity sets the default. */
    p->iterations = 12;
    p->quickstep_w = 1.3;     /* ODE's default over-relaxation */
    p->gravity = 9.81;
    /* Per contact point: 3e4 N/m sinks a standing Nao (48 N over 8 points)
     * by 0.2 mm; 600 N s/m damps the sole well beyond critical (no bounce). */
    p->contact_kp = 3.0e4;
    p->contact_kd = 600.0;
    p->carpet_mu = 1.0;      /* rubber sole on carpet: no sliding under the Nao's shear forces */
    p->robot_mu = 0.5;
    p->ball_mu = 0.5;
    p->ball_rolling = 0.0015; /* m: decelerates a rolling ball by ~0.25 m/s^2 */
    p->ball_bounce = 0.3;
    p->servo_kp = 100.0;
    p->limp_friction = 0.01;
    p->fall_angle = 0.8;
    p->armature_cap = 0.0;
}

static int slave_joint(const struct cb_body *b)
{
    return b->hyp_master == CB_L_HIP_YAW_PITCH ? CB_R_HIP_YAW_PITCH : CB_L_HIP_YAW_PITCH;
}

/* ODE's 3x4 row-major matrix from ours. */
static void to_ode_rot(const struct cb_mat3 *m, dMatrix3 R)
{
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            R[i * 4 + j] = m->m[i][j];
        R[i * 4 + 3] = 0;
    }
}

static struct cb_mat3 rpy_rot(const float rpy[3])
{
    struct cb_mat3 z = cb_mat3_rot_z(rpy[2]), y = cb_mat3_rot_y(rpy[1]), x = cb_mat3_rot_x(rpy[0]);
    struct cb_mat3 zy = cb_mat3_mul(&z, &y);
    return cb_mat3_mul(&zy, &x);
}

/* ---------------------------------------------------------------- field */

/* Collision categories: the space skips static-static pairs (goals, border,
 * carpet) before any AABB test or callback. */
#define SIM_CAT_STATIC 1u
#define SIM_CAT_DYNAMIC 2u

static void set_static_bits(dGeomID g)
{
    dGeomSetCategoryBits(g, SIM_CAT_STATIC);
    dGeomSetCollideBits(g, SIM_CAT_DYNAMIC);
}

static dGeomID add_static(struct sim_world *w, dGeomID g)
{
    set_static_bits(g);
    if (w->n_statics < SIM_MAX_STATIC_GEOMS)
        w->statics[w->n_statics++] = g;
    dGeomSetData(g, &w->static_tag);
    return g;
}

static void add_box(struct sim_world *w, double x, double y, double z, double lx, double ly, double lz)
{
    dGeomID g = add_static(w, dCreateBox(w->space, lx, ly, lz));
    dGeomSetPosition(g, x, y, z);
}

static void build_field(struct sim_world *w)
{
    const struct cb_field *f = &cb_field_2008;
    double cl = f->carpet_length, cw = f->carpet_width, bh = SIM_BORDER_HEIGHT, bt = SIM_BORDER_THICKNESS;
    w->ground = dCreatePlane(w->space, 0, 0, 1, 0);
    set_static_bits(w->ground);
    dGeomSetData(w->ground, &w->ground_tag);
    /* Low border around the carpet. */
    add_box(w, 0, cw / 2 + bt / 2, bh / 2, cl + 2 * bt, bt, bh);
    add_box(w, 0, -cw / 2 - bt / 2, bh / 2, cl + 2 * bt, bt, bh);
    add_box(w, cl / 2 + bt / 2, 0, bh / 2, bt, cw, bh);
    add_box(w, -cl / 2 - bt / 2, 0, bh / 2, bt, cw, bh);
    /* Goals: yellow at +x, blue at -x. Posts and crossbar solid; the net
     * (back and sides of the 400 mm deep goal) as thin boxes. */
    for (int side = -1; side <= 1; side += 2) {
        double gx = side * f->length / 2;
        for (int post = -1; post <= 1; post += 2) {
            dGeomID g = add_static(w, dCreateCylinder(w->space, f->post_radius, f->goal_height));
            dGeomSetPosition(g, gx, post * f->goal_width / 2, f->goal_height / 2);
            /* net sides */
            add_box(w, gx + side * f->goal_depth / 2, post * f->goal_width / 2, f->goal_height / 2, f->goal_depth,
                    0.01, f->goal_height);
        }
        dGeomID bar = add_static(w, dCreateCylinder(w->space, f->crossbar_radius, f->goal_width));
        dMatrix3 R = {0};
        dRFromAxisAndAngle(R, 1, 0, 0, M_PI / 2);
        dGeomSetRotation(bar, R);
        dGeomSetPosition(bar, gx, 0, f->goal_height - f->crossbar_radius);
        add_box(w, gx + side * f->goal_depth, 0, f->goal_height / 2, 0.01, f->goal_width, f->goal_height);
    }
    /* Ball. */
    dMass m;
    w->ball = dBodyCreate(w->world);
    dMassSetSphereTotal(&m, f->ball_mass, f->ball_radius);
    dBodySetMass(w->ball, &m);
    w->ball_geom = dCreateSphere(w->space, f->ball_radius);
    dGeomSetBody(w->ball_geom, w->ball);
    dGeomSetData(w->ball_geom, &w->ball_tag);
    dBodySetPosition(w->ball, 0, 0, f->ball_radius);
}

/* ---------------------------------------------------------------- robot model */

/* merged[i] = the child link whose body link i joins, or -1: i is a shapeless
 * jointed link whose only child is jointed, anchored at i's origin, with an
 * axis perpendicular to i's. The two hinges then become one universal joint
 * and the light link (0.06-0.14 kg, 1e-5 kg m^2 for the Nao) no longer sits
 * between two heavier bodies, which is what keeps quickstep from converging
 * (bench/sim_stand6.sh). Its mass rotates with the second joint as well: its
 * centre of mass is 6-30 mm from that axis, moving the robot's by less than
 * 0.5 mm per radian of the second joint. */
static void find_merged_links(const struct cb_body *b, int merged[CB_MAX_LINKS])
{
    for (int i = 0; i < b->n_links; i++) {
        merged[i] = -1;
        const struct cb_body_link *l = &b->links[i];
        if (i == 0 || l->joint == CB_BODY_FIXED || l->shape != CB_BODY_SHAPE_NONE)
            continue;
        int n = 0, c = -1;
        for (int k = 1; k < b->n_links; k++)
            if (b->links[k].parent == i) {
                n++;
                c = k;
            }
        if (n != 1)
            continue;
        const struct cb_body_link *cl = &b->links[c];
        double dot = l->axis.x * cl->axis.x + l->axis.y * cl->axis.y + l->axis.z * cl->axis.z;
        if (cl->joint != CB_BODY_FIXED && fabs(cl->anchor.x) + fabs(cl->anchor.y) + fabs(cl->anchor.z) < 1e-6 &&
            fabs(dot) < 1e-3)
            merged[i] = c;
    }
}

static void build_robot(struct sim_world *w, struct sim_robot *rb)
{
    const struct cb_body *b = &w->body;
    float q0[CB_JOINT_COUNT] = {0};
    struct cb_transform3 fr[CB_MAX_LINKS];
    cb_body_forward(b, q0, fr); /* zero pose: every rotation is the identity */
    rb->space = dSimpleSpaceCreate(w->space);
    dSpaceSetCleanup(rb->space, 0);
    int merged[CB_MAX_LINKS];
    find_merged_links(b, merged);
    for (int i = 0; i < b->n_links; i++)
        rb->owner[i] = (i > 0 && b->links[i].joint == CB_BODY_FIXED) ? rb->owner[b->links[i].parent] : i;
    for (int i = 0; i < b->n_links; i++)
        if (merged[i] >= 0)
            rb->owner[i] = merged[i];
    for (int o = 0; o < b->n_links; o++) {
        if (rb->owner[o] != o)
            continue;
        dMass total;
        dMassSetZero(&total);
        for (int i = 0; i < b->n_links; i++) {
            if (rb->owner[i] != o)
                continue;
            const struct cb_body_link *l = &b->links[i];
            const float *I = l->inertia;
            dMass m;
            dMassSetParameters(&m, l->mass, 0, 0, 0, I[0], I[1], I[2], I[3], I[4], I[5]);
            dMassTranslate(&m, fr[i].trans.x - fr[o].trans.x + l->com.x, fr[i].trans.y - fr[o].trans.y + l->com.y,
                           fr[i].trans.z - fr[o].trans.z + l->com.z);
            dMassAdd(&total, &m);
        }
        for (int k = 0; k < 3; k++)
            rb->com[o][k] = total.c[k];
        dMassTranslate(&total, -total.c[0], -total.c[1], -total.c[2]);
        for (int i = 1; i < b->n_links; i++) {
            if (rb->owner[i] != o || b->links[i].joint == CB_BODY_FIXED)
                continue;
            double arm = reflected_rotor_inertia(b->links[i].joint);
            arm = arm < w->params.armature_cap ? arm : w->params.armature_cap;
            const double ax[3] = {b->links[i].axis.x, b->links[i].axis.y, b->links[i].axis.z};
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++)
                    total.I[r * 4 + c] += arm * ax[r] * ax[c];
        }
        rb->body[o] = dBodyCreate(w->world);
        dBodySetMass(rb->body[o], &total);
        dBodySetPosition(rb->body[o], fr[o].trans.x + rb->com[o][0], fr[o].trans.y + rb->com[o][1],
                         fr[o].trans.z + rb->com[o][2]);
    }
    for (int i = 0; i < b->n_links; i++) {
        const struct cb_body_link *l = &b->links[i];
        int o = rb->owner[i];
        rb->body[i] = rb->body[o];
        struct sim_geom_tag *t = &rb->tag[i];
        t->kind = SIM_GEOM_ROBOT;
        t->robot = rb->index;
        t->link = i;
        t->foot = i == b->foot_link[CB_FOOT_LEFT] ? CB_FOOT_LEFT : i == b->foot_link[CB_FOOT_RIGHT] ? CB_FOOT_RIGHT : -1;
        /* Legs: the links below the hip roll joint, for leg-against-leg collisions. */
        t->leg = -1;
        for (int a = i; a > 0; a = b->links[a].parent) {
            if (b->links[a].joint == CB_L_HIP_PITCH)
                t->leg = 0;
            if (b->links[a].joint == CB_R_HIP_PITCH)
                t->leg = 1;
        }
        rb->geom[i] = NULL;
        if (l->shape == CB_BODY_SHAPE_NONE)
            continue;
        const float *s = l->shape_size;
        dGeomID g;
        switch (l->shape) {
        case CB_BODY_SHAPE_BOX: g = dCreateBox(rb->space, s[0], s[1], s[2]); break;
        case CB_BODY_SHAPE_SPHERE: g = dCreateSphere(rb->space, s[0]); break;
        case CB_BODY_SHAPE_CAPSULE: g = dCreateCapsule(rb->space, s[0], s[1]); break;
        default: g = dCreateCylinder(rb->space, s[0], s[1]); break;
        }
        dGeomSetBody(g, rb->body[o]);
        dGeomSetOffsetPosition(g, l->shape_pos.x + fr[i].trans.x - fr[o].trans.x - rb->com[o][0],
                               l->shape_pos.y + fr[i].trans.y - fr[o].trans.y - rb->com[o][1],
                               l->shape_pos.z + fr[i].trans.z - fr[o].trans.z - rb->com[o][2]);
        struct cb_mat3 rot = rpy_rot(l->shape_rpy);
        dMatrix3 R = {0};
        to_ode_rot(&rot, R);
        dGeomSetOffsetRotation(g, R);
        dGeomSetData(g, t);
        rb->geom[i] = g;
    }
    for (int i = 1; i < b->n_links; i++) {
        const struct cb_body_link *l = &b->links[i];
        if (l->joint == CB_BODY_FIXED || merged[i] >= 0)
            continue;
        if (merged[l->parent] >= 0) {
            /* Universal: body1 = the parent of the shapeless link, axis 1 its
             * joint's (fixed in body1), body2 = this link, axis 2 this
             * joint's. ODE measures both angles the other way round from
             * the hinges, hence the signs in joint_angle / set_servo. */
            const struct cb_body_link *m = &b->links[l->parent];
            dJointID u = dJointCreateUniversal(w->world, 0);
            dJointAttach(u, rb->body[rb->owner[m->parent]], rb->body[i]);
            dJointSetUniversalAnchor(u, fr[i].trans.x, fr[i].trans.y, fr[i].trans.z);
            /* The default axes are x and y: go through an axis perpendicular
             * to both x and axis 1, so that no step makes the two parallel. */
            double v[3] = {0, -m->axis.z, m->axis.y}; /* x cross axis 1 */
            if (fabs(v[1]) + fabs(v[2]) > 1e-6)
                dJointSetUniversalAxis2(u, v[0], v[1], v[2]);
            else
                dJointSetUniversalAxis2(u, l->axis.x, l->axis.y, l->axis.z);
            dJointSetUniversalAxis1(u, m->axis.x, m->axis.y, m->axis.z);
            dJointSetUniversalAxis2(u, l->axis.x, l->axis.y, l->axis.z);
            dJointSetUniversalParam(u, dParamLoStop, -m->max_angle);
            dJointSetUniversalParam(u, dParamHiStop, -m->min_angle);
            dJointSetUniversalParam(u, dParamLoStop2, -l->max_angle);
            dJointSetUniversalParam(u, dParamHiStop2, -l->min_angle);
            dJointSetUniversalParam(u, dParamStopERP, 0.8);
            dJointSetUniversalParam(u, dParamStopERP2, 0.8);
            dJointSetUniversalParam(u, dParamFMax, 0);
            dJointSetUniversalParam(u, dParamFMax2, 0);
            rb->joint[m->joint] = u;
            rb->joint_axis[m->joint] = 1;
            rb->joint[l->joint] = u;
            rb->joint_axis[l->joint] = 2;
            rb->joint_partner[m->joint] = l->joint;
            continue;
        }
        /* body1 = child, body2 = parent: the hinge angle is the child's rotation about the axis. */
        dJointID h = dJointCreateHinge(w->world, 0);
        dJointAttach(h, rb->body[i], rb->body[rb->owner[l->parent]]);
        dJointSetHingeAnchor(h, fr[i].trans.x, fr[i].trans.y, fr[i].trans.z);
        dJointSetHingeAxis(h, l->axis.x, l->axis.y, l->axis.z);
        dJointSetHingeParam(h, dParamLoStop, l->min_angle);
        dJointSetHingeParam(h, dParamHiStop, l->max_angle);
        dJointSetHingeParam(h, dParamStopERP, 0.8); /* stiff stops: a limb resting on one stays there */
        dJointSetHingeParam(h, dParamFMax, 0);
        rb->joint[l->joint] = h;
        rb->joint_axis[l->joint] = 0;
    }
}

void sim_robot_place(struct sim_world *w, int r, double x, double y, double yaw, const float q[CB_JOINT_COUNT],
                     double height)
{
    const struct cb_body *b = &w->body;
    struct sim_robot *rb = &w->robots[r];
    rb->angle_fresh = 0;
    float qc[CB_JOINT_COUNT];
    struct cb_transform3 fr[CB_MAX_LINKS];
    cb_body_clamp_angles(b, q, qc);
    cb_body_forward(b, qc, fr);
    /* Lowest point of the sole boxes in the torso frame. */
    double lowest = 0;
    for (int f = 0; f < 2; f++) {
        const struct cb_body_link *l = &b->links[b->foot_link[f]];
        for (int c = 0; c < 4; c++) {
            struct cb_vec3 p = cb_vec3_make(l->shape_pos.x + ((c & 1) ? 0.5f : -0.5f) * l->shape_size[0],
                                            l->shape_pos.y + ((c & 2) ? 0.5f : -0.5f) * l->shape_size[1], b->sole_z);
            struct cb_vec3 wp = cb_transform3_apply(&fr[b->foot_link[f]], p);
            if (wp.z < lowest)
                lowest = wp.z;
        }
    }
    struct cb_transform3 torso = cb_transform3_make(cb_mat3_rot_z((float)yaw),
                                                    cb_vec3_make((float)x, (float)y, (float)(height - lowest)));
    for (int i = 0; i < b->n_links; i++) {
        if (rb->owner[i] != i)
            continue;
        struct cb_transform3 t = cb_transform3_compose(&torso, &fr[i]);
        struct cb_vec3 c = cb_transform3_apply(&t, cb_vec3_make((float)rb->com[i][0], (float)rb->com[i][1],
                                                                (float)rb->com[i][2]));
        dMatrix3 R = {0};
        to_ode_rot(&t.rot, R);
        dBodySetPosition(rb->body[i], c.x, c.y, c.z);
        dBodySetRotation(rb->body[i], R);
        dBodySetLinearVel(rb->body[i], 0, 0, 0);
        dBodySetAngularVel(rb->body[i], 0, 0, 0);
    }
    for (int j = 0; j < CB_JOINT_COUNT; j++) {
        rb->target[j] = qc[j];
        rb->target_rate[j] = 0;
    }
    rb->have_targets = 1;
    rb->fallen = 0;
    rb->push_pending = 0;
    memset(rb->accel_vel, 0, sizeof rb->accel_vel);
}

void sim_robot_park(struct sim_world *w, int r, int on)
{
    struct sim_robot *rb = &w->robots[r];
    for (int i = 0; i < w->body.n_links; i++) {
        if (rb->owner[i] != i)
            continue;
        if (on)
            dBodyDisable(rb->body[i]);
        else
            dBodyEnable(rb->body[i]);
    }
    rb->parked = on;
}

/* ---------------------------------------------------------------- world */

int sim_world_create(struct sim_world *w, const struct sim_params *p, const struct cb_body *body,
                     const struct cb_player_config *config, int n_robots, uint64_t seed, char *err, size_t err_size)
{
    memset(w, 0, sizeof *w);
    if (p->step <= 0 || p->step > 0.005 + 1e-12) {
        snprintf(err, err_size, "physics step %g s: must be in (0, 0.005]", p->step);
        return -1;
    }
    w->substeps = (int)lround(p->cycle / p->step);
    if (w->substeps < 1 || fabs(w->substeps * p->step - p->cycle) > 1e-9) {
        snprintf(err, err_size, "physics step %g s does not divide the %g ms actuator cycle", p->step, p->cycle * 1e3);
        return -1;
    }
    if (!(p->armature_cap >= 0)) {
        snprintf(err, err_size, "armature cap %g kg m^2: must be >= 0", p->armature_cap);
        return -1;
    }
    if (n_robots < 0 || n_robots > CB_MAX_ROBOTS) {
        snprintf(err, err_size, "%d robots: at most %d", n_robots, CB_MAX_ROBOTS);
        return -1;
    }
    w->params = *p;
    w->body = *body;
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    dRandSetSeed((unsigned long)(seed & 0xffffffffu));
    w->world = dWorldCreate();
    dWorldSetGravity(w->world, 0, 0, GRAVITY_Z * p->gravity);
    dWorldSetQuickStepNumIterations(w->world, p->iterations);
    dWorldSetERP(w->world, 0.2);
    dWorldSetCFM(w->world, 1e-6);
    dWorldSetQuickStepW(w->world, p->quickstep_w);
    dWorldSetAutoDisableFlag(w->world, 0);
    w->space = dSimpleSpaceCreate(0);
    w->contacts = dJointGroupCreate(0);
    w->ground_tag.kind = SIM_GEOM_GROUND;
    w->static_tag.kind = SIM_GEOM_STATIC;
    w->ball_tag.kind = SIM_GEOM_BALL;
    w->ground_tag.foot = w->static_tag.foot = w->ball_tag.foot = -1;
    w->ground_tag.leg = w->static_tag.leg = w->ball_tag.leg = -1;
    build_field(w);
    /* Far-reaching but slight: keeps the ball from rolling for ever on numerical noise. */
    dBodySetAngularDamping(w->ball, 0.002);
    w->n_robots = n_robots;
    w->robots = n_robots ? calloc((size_t)n_robots, sizeof *w->robots) : NULL;
    if (n_robots && !w->robots) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    for (int r = 0; r < n_robots; r++) {
        struct sim_robot *rb = &w->robots[r];
        struct cb_player_config c = *config;
        rb->index = r;
        c.player.player_number = r % CB_MAX_TEAM + 1;
        c.player.team_number = config->player.team_number + r / CB_MAX_TEAM;
        c.player.team_color = (config->player.team_color + r / CB_MAX_TEAM) % 2;
        cb_player_init(&rb->player, &c, seed * 1000003u + (uint64_t)r);
        cb_rng_seed(&rb->rng, seed, 1000u + (uint64_t)r);
        build_robot(w, rb);
    }
    return 0;
}

void sim_world_destroy(struct sim_world *w)
{
    if (!w->world)
        return;
    for (int r = 0; r < w->n_robots; r++) {
        /* the robot spaces do not clean up their geoms (the tags live here) */
        struct sim_robot *rb = &w->robots[r];
        for (int i = 0; i < w->body.n_links; i++)
            if (rb->geom[i])
                dGeomDestroy(rb->geom[i]);
    }
    dJointGroupDestroy(w->contacts);
    dSpaceDestroy(w->space);
    dWorldDestroy(w->world);
    free(w->robots);
    w->robots = NULL;
    w->world = NULL;
    dCloseODE();
}

/* ---------------------------------------------------------------- contacts */

static void collide_pair(struct sim_world *w, dGeomID o1, dGeomID o2)
{
    const struct sim_params *p = &w->params;
    dContact c[8];
    dBodyID b1 = dGeomGetBody(o1), b2 = dGeomGetBody(o2);
    const struct sim_geom_tag *t1 = dGeomGetData(o1), *t2 = dGeomGetData(o2);
    int n = dCollide(o1, o2, 8, &c[0].geom, sizeof c[0]);
    if (n <= 0)
        return;
    double hk = p->step * p->contact_kp;
    int ball = t1->kind == SIM_GEOM_BALL || t2->kind == SIM_GEOM_BALL;
    int ground = t1->kind == SIM_GEOM_GROUND || t2->kind == SIM_GEOM_GROUND;
    for (int i = 0; i < n; i++) {
        dSurfaceParameters *s = &c[i].surface;
        memset(s, 0, sizeof *s);
        s->mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        s->soft_erp = hk / (hk + p->contact_kd);
        s->soft_cfm = 1.0 / (hk + p->contact_kd);
        s->mu = ground ? p->carpet_mu : p->robot_mu;
        if (ball) {
            s->mu = p->ball_mu;
            s->mode |= dContactBounce;
            s->bounce = p->ball_bounce;
            s->bounce_vel = 0.1;
            if (ground) {
                s->mode |= dContactRolling;
                s->rho = s->rho2 = p->ball_rolling;
                s->rhoN = 0;
            }
        }
        if (w->n_contacts >= SIM_MAX_CONTACTS) {
            w->contacts_dropped++;
            return;
        }
        struct sim_contact *rec = &w->contact[w->n_contacts++];
        dJointID j = dJointCreateContact(w->world, w->contacts, &c[i]);
        dJointAttach(j, b1, b2);
        rec->foot = -1;
        if (t1->foot >= 0 || t2->foot >= 0) {
            int first = t1->foot >= 0;
            rec->robot = first ? t1->robot : t2->robot;
            rec->foot = first ? t1->foot : t2->foot;
            rec->foot_is_body1 = first;
            for (int k = 0; k < 3; k++)
                rec->pos[k] = c[i].geom.pos[k];
            dJointSetFeedback(j, &rec->fb);
        }
    }
}

static void near_cb(void *data, dGeomID o1, dGeomID o2)
{
    struct sim_world *w = data;
    if (dGeomIsSpace(o1) || dGeomIsSpace(o2)) {
        dSpaceCollide2(o1, o2, data, near_cb);
        return;
    }
    if (!dGeomGetBody(o1) && !dGeomGetBody(o2))
        return;
    const struct sim_geom_tag *t1 = dGeomGetData(o1), *t2 = dGeomGetData(o2);
    if (t1->kind == SIM_GEOM_ROBOT && t2->kind == SIM_GEOM_ROBOT && t1->robot == t2->robot)
        return; /* self collisions: only leg against leg, below */
    if ((t1->kind == SIM_GEOM_ROBOT && w->robots[t1->robot].parked) ||
        (t2->kind == SIM_GEOM_ROBOT && w->robots[t2->robot].parked))
        return; /* held off the field: touches nothing */
    if (t1->kind == SIM_GEOM_GROUND || t2->kind == SIM_GEOM_GROUND) {
        /* The plane's bounding box is infinite, so ODE tests every link
         * against it; one above the plane cannot touch it. */
        dReal a[6];
        dGeomGetAABB(t1->kind == SIM_GEOM_GROUND ? o2 : o1, a);
        if (a[4] > 0)
            return;
    }
    collide_pair(w, o1, o2);
}

/* ---------------------------------------------------------------- servos and sensors */

/* Every joint's angle (rad), each ODE joint read once: a universal joint's
 * two angles come from one call, half the cost of asking for each (the
 * servos read every joint at every physics step). */
static void joint_angles(const struct sim_robot *rb, double out[CB_JOINT_COUNT])
{
    for (int j = 0; j < CB_JOINT_COUNT; j++) {
        switch (rb->joint_axis[j]) {
        case 1: {
            dReal a1, a2;
            dJointGetUniversalAngles(rb->joint[j], &a1, &a2);
            out[j] = -a1;
            out[rb->joint_partner[j]] = -a2;
            break;
        }
        case 2: break; /* read with its axis-1 partner */
        default: out[j] = dJointGetHingeAngle(rb->joint[j]);
        }
    }
}

static double joint_angle(const struct sim_robot *rb, int j)
{
    switch (rb->joint_axis[j]) {
    case 1: return -dJointGetUniversalAngle1(rb->joint[j]);
    case 2: return -dJointGetUniversalAngle2(rb->joint[j]);
    default: return dJointGetHingeAngle(rb->joint[j]);
    }
}

/* Velocity servo: target joint rate v (rad/s) with at most fmax (N m). */
static void set_servo(const struct sim_robot *rb, int j, double v, double fmax)
{
    dJointID h = rb->joint[j];
    switch (rb->joint_axis[j]) {
    case 1:
        dJointSetUniversalParam(h, dParamVel, -v);
        dJointSetUniversalParam(h, dParamFMax, fmax);
        break;
    case 2:
        dJointSetUniversalParam(h, dParamVel2, -v);
        dJointSetUniversalParam(h, dParamFMax2, fmax);
        break;
    default:
        dJointSetHingeParam(h, dParamVel, v);
        dJointSetHingeParam(h, dParamFMax, fmax);
    }
}

static void apply_servos(struct sim_world *w, struct sim_robot *rb)
{
    const struct cb_body *b = &w->body;
    const struct sim_params *p = &w->params;
    if (!rb->angle_fresh)
        joint_angles(rb, rb->angle);
    for (int j = 0; j < CB_JOINT_COUNT; j++) {
        const struct cb_body_link *l = &b->links[b->joint_link[j]];
        double angle = rb->angle[j];
        double v = 0, fmax = p->limp_friction * l->max_torque;
        /* The slave HipYawPitch gets the master's target and stiffness (take_commands). */
        if (rb->stiffness[j] > 0.0f) {
            v = p->servo_kp * (rb->target[j] - angle) + rb->target_rate[j];
            if (v > l->max_speed)
                v = l->max_speed;
            if (v < -l->max_speed)
                v = -l->max_speed;
            double f = rb->stiffness[j] * l->max_torque;
            if (f > fmax)
                fmax = f;
        }
        set_servo(rb, j, v, fmax);
    }
}

/* Splits the sole force fn at foot-frame point (x, y) onto the four FSRs by
 * bilinear weights over their rectangle (points outside are clamped to it), so
 * the FSR sum is the sole's normal force and their centre of pressure moves
 * with the contact's. */
static void add_fsr(const struct cb_body *b, int foot, double x, double y, double fn, double out[CB_FSR_PER_FOOT])
{
    const struct cb_vec2 *s = b->fsr[foot];
    double xf = 0.5 * (s[CB_FSR_FRONT_LEFT].x + s[CB_FSR_FRONT_RIGHT].x);
    double xr = 0.5 * (s[CB_FSR_REAR_LEFT].x + s[CB_FSR_REAR_RIGHT].x);
    double yl = 0.5 * (s[CB_FSR_FRONT_LEFT].y + s[CB_FSR_REAR_LEFT].y);
    double yr = 0.5 * (s[CB_FSR_FRONT_RIGHT].y + s[CB_FSR_REAR_RIGHT].y);
    double u = (x - xr) / (xf - xr), v = (y - yr) / (yl - yr);
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    out[CB_FSR_FRONT_LEFT] += fn * u * v;
    out[CB_FSR_FRONT_RIGHT] += fn * u * (1 - v);
    out[CB_FSR_REAR_LEFT] += fn * (1 - u) * v;
    out[CB_FSR_REAR_RIGHT] += fn * (1 - u) * (1 - v);
}

static void measure_contacts(struct sim_world *w)
{
    const struct cb_body *b = &w->body;
    for (int k = 0; k < w->n_contacts; k++) {
        const struct sim_contact *c = &w->contact[k];
        if (c->foot < 0)
            continue;
        struct sim_robot *rb = &w->robots[c->robot];
        int fl = b->foot_link[c->foot];
        dBodyID foot = rb->body[fl];
        const dReal *f = c->foot_is_body1 ? c->fb.f1 : c->fb.f2;
        const dReal *R = dBodyGetRotation(foot);
        /* Force on the foot along the foot's z: pressure on the sole. */
        double fn = f[0] * R[2] + f[1] * R[6] + f[2] * R[10];
        dVector3 local;
        dBodyGetPosRelPoint(foot, c->pos[0], c->pos[1], c->pos[2], local);
        double lx = local[0] + rb->com[fl][0], ly = local[1] + rb->com[fl][1], lz = local[2] + rb->com[fl][2];
        if (fn <= 0 || lz > b->sole_z + 0.005)
            continue; /* pulling, or touching the side or top of the foot */
        add_fsr(b, c->foot, lx, ly, fn, rb->fsr_acc[c->foot]);
        rb->foot_force[c->foot] += fn;
    }
}

static void physics_step(struct sim_world *w)
{
    for (int r = 0; r < w->n_robots; r++) {
        struct sim_robot *rb = &w->robots[r];
        if (rb->parked)
            continue;
        apply_servos(w, rb);
        if (rb->push_pending) {
            dBodyAddForce(rb->body[0], rb->push[0] / w->params.step, rb->push[1] / w->params.step,
                          rb->push[2] / w->params.step);
            rb->push_pending = 0;
        }
    }
    w->n_contacts = 0;
    dSpaceCollide(w->space, w, near_cb);
    for (int r = 0; r < w->n_robots; r++) {
        struct sim_robot *rb = &w->robots[r];
        if (rb->parked)
            continue;
        for (int i = 0; i < w->body.n_links; i++) {
            if (!rb->geom[i] || rb->tag[i].leg != 0)
                continue;
            dReal a[6];
            dGeomGetAABB(rb->geom[i], a);
            for (int k = 0; k < w->body.n_links; k++) {
                if (!rb->geom[k] || rb->tag[k].leg != 1)
                    continue;
                dReal c[6];
                dGeomGetAABB(rb->geom[k], c);
                if (a[0] > c[1] || c[0] > a[1] || a[2] > c[3] || c[2] > a[3] || a[4] > c[5] || c[4] > a[5])
                    continue; /* apart: no contact (dCollide would find none) */
                collide_pair(w, rb->geom[i], rb->geom[k]);
            }
        }
    }
    dWorldQuickStep(w->world, w->params.step);
    for (int r = 0; r < w->n_robots; r++)
        w->robots[r].angle_fresh = 0;
    measure_contacts(w);
    dJointGroupEmpty(w->contacts);
    for (int r = 0; r < w->n_robots; r++) {
        struct sim_robot *rb = &w->robots[r];
        const dReal *av = dBodyGetAngularVel(rb->body[0]);
        dVector3 wl;
        dBodyVectorFromWorld(rb->body[0], av[0], av[1], av[2], wl);
        for (int k = 0; k < 3; k++)
            rb->gyro_acc[k] += wl[k];
        rb->steps_acc++;
    }
}

static float clampf(float v, float lim)
{
    return v > lim ? lim : v < -lim ? -lim : v;
}

static void read_sensors(struct sim_world *w, struct sim_robot *rb, cb_time_us cycle_us)
{
    const struct cb_body *b = &w->body;
    struct cb_sensors *s = &rb->sensors;
    struct cb_rng *rng = &rb->rng;
    int slave = slave_joint(b);
    double cycle = (double)cycle_us * 1e-6;
    s->stamp = w->now;
    joint_angles(rb, rb->angle);
    rb->angle_fresh = 1;
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        if (j != slave)
            s->joint_angle[j] = (float)rb->angle[j] + cb_rng_gaussian(rng, 0.0f, b->encoder_noise);
    s->joint_angle[slave] = s->joint_angle[b->hyp_master];
    double n = rb->steps_acc > 0 ? rb->steps_acc : 1;
    for (int f = 0; f < 2; f++) {
        for (int k = 0; k < CB_FSR_PER_FOOT; k++) {
            float v = (float)(rb->fsr_acc[f][k] / n);
            s->fsr[f][k] = v < 0 ? 0 : v > b->fsr_max ? b->fsr_max : v;
            rb->fsr_acc[f][k] = 0;
        }
        rb->foot_force[f] /= n;
    }
    dBodyID torso = rb->body[0];
    dVector3 wl, v, a, al;
    const dReal *av = dBodyGetAngularVel(torso);
    dBodyVectorFromWorld(torso, av[0], av[1], av[2], wl);
    /* The gyro's mean over the cycle (a MEMS gyro's own filter), not the last
     * step's: a sample of the spiky rate at foot impacts makes its integral,
     * the heading, wander (0.2-0.3 rad in 120 s of walking). */
    for (int k = 0; k < 3; k++) {
        double rate = rb->steps_acc > 0 ? rb->gyro_acc[k] / n : wl[k];
        rb->gyro_acc[k] = 0;
        s->gyro[k] = clampf((float)rate + cb_rng_gaussian(rng, 0.0f, b->gyro_noise), b->gyro_range);
    }
    if (b->gyro_axes == 2)
        s->gyro[2] = 0.0f;
    /* Accelerometer: the proper acceleration of its point, from the velocity
     * change over the actuator cycle, in the torso frame. */
    dBodyGetRelPointVel(torso, b->accel_pos.x - rb->com[0][0], b->accel_pos.y - rb->com[0][1],
                        b->accel_pos.z - rb->com[0][2], v);
    for (int k = 0; k < 3; k++)
        a[k] = (v[k] - rb->accel_vel[k]) / cycle;
    a[2] += w->params.gravity;
    memcpy(rb->accel_vel, v, sizeof v);
    dBodyVectorFromWorld(torso, a[0], a[1], a[2], al);
    for (int k = 0; k < 3; k++)
        s->accel[k] = clampf((float)al[k] + cb_rng_gaussian(rng, 0.0f, b->accel_noise), b->accel_range);
    /* The board's fused torso angles: the true roll and pitch with a little noise. */
    const dReal *R = dBodyGetRotation(torso);
    s->torso_angle[0] = (float)atan2(R[9], R[10]) + cb_rng_gaussian(rng, 0.0f, 0.005f);
    s->torso_angle[1] = (float)atan2(-R[8], sqrt(R[9] * R[9] + R[10] * R[10])) + cb_rng_gaussian(rng, 0.0f, 0.005f);
    s->battery = 1.0f;
}

static void take_commands(struct sim_world *w, struct sim_robot *rb, cb_time_us cycle_us)
{
    const struct cb_body *b = &w->body;
    int slave = slave_joint(b);
    float pos[CB_JOINT_COUNT], clamped[CB_JOINT_COUNT];
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        pos[j] = rb->override_on ? rb->override_pos[j] : rb->act.position[j];
    cb_body_clamp_angles(b, pos, clamped); /* RHipYawPitch follows LHipYawPitch: one motor */
    for (int j = 0; j < CB_JOINT_COUNT; j++) {
        float st = rb->override_on ? rb->override_stiffness : rb->act.stiffness[j == slave ? b->hyp_master : j];
        st = st < 0 ? 0 : st > 1 ? 1 : st;
        rb->target_rate[j] = rb->have_targets ? (clamped[j] - rb->target[j]) / ((float)cycle_us * 1e-6f) : 0.0f;
        rb->target[j] = clamped[j];
        rb->stiffness[j] = st;
    }
    rb->have_targets = 1;
}

double sim_robot_tilt(const struct sim_world *w, int r)
{
    const dReal *R = dBodyGetRotation(w->robots[r].body[0]);
    double c = R[10];
    return acos(c > 1 ? 1 : c < -1 ? -1 : c);
}

/* Thread CPU time (s), for the profile. */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int sim_world_frame_cycle(long cycle)
{
    return (3 * cycle) % 20 < 3;
}

/* Fall bookkeeping (ground truth) after the physics. */
static void update_falls(struct sim_world *w)
{
    for (int r = 0; r < w->n_robots; r++) {
        struct sim_robot *rb = &w->robots[r];
        double tilt = sim_robot_tilt(w, r);
        if (!rb->fallen && tilt > w->params.fall_angle) {
            rb->fallen = 1;
            rb->falls++;
        } else if (rb->fallen && tilt < 0.5 * w->params.fall_angle) {
            rb->fallen = 0;
        }
    }
}

void sim_robot_sense(struct sim_world *w, int r, cb_time_us dt_us)
{
    struct sim_robot *rb = &w->robots[r];
    read_sensors(w, rb, dt_us);
    rb->foot_force[0] = rb->foot_force[1] = 0; /* read_sensors consumed the means */
    rb->steps_acc = 0;
}

void sim_robot_command(struct sim_world *w, int r, cb_time_us dt_us)
{
    take_commands(w, &w->robots[r], dt_us);
}

int sim_world_advance(struct sim_world *w, cb_time_us dt_us)
{
    long n = lround((double)dt_us * 1e-6 / w->params.step);
    if (n < 1 || fabs((double)n * w->params.step - (double)dt_us * 1e-6) > 1e-9)
        return -1;
    for (long s = 0; s < n; s++)
        physics_step(w);
    w->now += dt_us;
    w->cycles++;
    update_falls(w);
    return 0;
}

/* With profiling: the CPU time since *t goes to *part, and *t moves on. */
static void charge(const struct sim_world *w, double *t, double *part)
{
    if (!w->profile)
        return;
    double now = cpu_now();
    *part += now - *t;
    *t = now;
}

void sim_world_cycle(struct sim_world *w)
{
    double t = w->profile ? cpu_now() : 0.0;
    int frame = sim_world_frame_cycle(w->cycles);
    for (int r = 0; r < w->n_robots; r++) {
        struct sim_robot *rb = &w->robots[r];
        sim_robot_sense(w, r, SIM_CYCLE_US);
        if (frame) {
            struct cb_image img;
            memset(&img, 0, sizeof img);
            img.stamp = w->now;
            charge(w, &t, &w->cpu_motion_s); /* the sensors */
            if (!w->camera || w->camera(w->camera_ctx, w, r, &img) != 0)
                img.yuyv = NULL; /* no camera: cognition runs on "no frame" */
            charge(w, &t, &w->cpu_camera_s);
            cb_player_cognition(&rb->player, &img, &rb->sensors, w->now);
            charge(w, &t, &w->cpu_cognition_s);
        }
        if (rb->request_on) {
            rb->player.exchange.request = rb->request;
            rb->player.exchange.request.stamp = w->now;
        }
        cb_player_motion(&rb->player, &rb->sensors, w->now, &rb->act);
        take_commands(w, rb, SIM_CYCLE_US);
        if (frame)
            charge(w, &t, &w->cpu_motion_s);
    }
    if (!frame)
        charge(w, &t, &w->cpu_motion_s); /* every robot's motion at once */
    for (int s = 0; s < w->substeps; s++)
        physics_step(w);
    charge(w, &t, &w->cpu_physics_s);
    w->now += SIM_CYCLE_US;
    w->cycles++;
    update_falls(w);
}

void sim_robot_push(struct sim_world *w, int r, const double impulse[3])
{
    struct sim_robot *rb = &w->robots[r];
    memcpy(rb->push, impulse, sizeof rb->push);
    rb->push_pending = 1;
}

double sim_robot_mass(const struct sim_world *w, int r)
{
    double m = 0;
    for (int i = 0; i < w->body.n_links; i++) {
        if (w->robots[r].owner[i] != i)
            continue;
        dMass dm;
        dBodyGetMass(w->robots[r].body[i], &dm);
        m += dm.mass;
    }
    return m;
}

void sim_robot_torso_pose(const struct sim_world *w, int r, double out[3])
{
    dBodyID t = w->robots[r].body[0];
    dVector3 p;
    dBodyGetRelPointPos(t, -w->robots[r].com[0][0], -w->robots[r].com[0][1], -w->robots[r].com[0][2], p);
    const dReal *R = dBodyGetRotation(t);
    out[0] = p[0];
    out[1] = p[1];
    out[2] = atan2(R[4], R[0]);
}

double sim_robot_joint(const struct sim_world *w, int r, int joint)
{
    return joint_angle(&w->robots[r], joint);
}

void sim_robot_add_joint_torque(struct sim_world *w, int r, int joint, double torque)
{
    const struct sim_robot *rb = &w->robots[r];
    switch (rb->joint_axis[joint]) {
    case 1: dJointAddUniversalTorques(rb->joint[joint], -torque, 0); break;
    case 2: dJointAddUniversalTorques(rb->joint[joint], 0, -torque); break;
    default: dJointAddHingeTorque(rb->joint[joint], torque);
    }
}

int sim_world_publish_truth(const struct sim_world *w, struct cb_telemetry_out *out)
{
    const struct cb_body *b = &w->body;
    cblcm_body_truth_t bt[CB_MAX_ROBOTS];
    double pos[CB_MAX_ROBOTS][CB_MAX_LINKS][3], quat[CB_MAX_ROBOTS][CB_MAX_LINKS][4];
    double *pos_rows[CB_MAX_ROBOTS][CB_MAX_LINKS], *quat_rows[CB_MAX_ROBOTS][CB_MAX_LINKS];
    cblcm_truth_t t;
    memset(&t, 0, sizeof t);
    t.stamp_us = w->now;
    const dReal *bp = dBodyGetPosition(w->ball), *bv = dBodyGetLinearVel(w->ball);
    for (int k = 0; k < 3; k++) {
        t.ball[k] = bp[k];
        t.ball_velocity[k] = bv[k];
    }
    t.n_robots = w->n_robots;
    t.robots = bt;
    for (int r = 0; r < w->n_robots; r++) {
        const struct sim_robot *rb = &w->robots[r];
        cblcm_body_truth_t *m = &bt[r];
        memset(m, 0, sizeof *m);
        m->team = rb->player.robot.team_number;
        m->player = rb->player.robot.player_number;
        sim_robot_torso_pose(w, r, m->pose);
        int n = 0;
        for (int i = 0; i < b->n_links; i++) {
            if (rb->owner[i] != i)
                continue;
            /* The link frame (not the body's CoM): position and orientation. */
            dBodyGetRelPointPos(rb->body[i], -rb->com[i][0], -rb->com[i][1], -rb->com[i][2], pos[r][n]);
            const dReal *q = dBodyGetQuaternion(rb->body[i]);
            for (int k = 0; k < 4; k++)
                quat[r][n][k] = q[k];
            pos_rows[r][n] = pos[r][n];
            quat_rows[r][n] = quat[r][n];
            n++;
        }
        m->n_bodies = n;
        m->position = pos_rows[r];
        m->quaternion = quat_rows[r];
        for (int f = 0; f < 2; f++) {
            double sum = 0;
            for (int k = 0; k < CB_FSR_PER_FOOT; k++)
                sum += rb->sensors.fsr[f][k];
            m->foot_force[f] = sum;
            m->foot_contact[f] = sum > 0.5;
        }
        m->fallen = (int8_t)rb->fallen;
    }
    return CB_TELEMETRY_SEND(out, CB_CH_TRUTH, cblcm_truth_t, &t);
}

void sim_world_open_field(struct sim_world *w)
{
    for (int i = 0; i < w->n_statics; i++)
        dGeomDisable(w->statics[i]);
}

void sim_ball_place(struct sim_world *w, double x, double y)
{
    dBodySetPosition(w->ball, x, y, cb_field_2008.ball_radius);
    dBodySetLinearVel(w->ball, 0, 0, 0);
    dBodySetAngularVel(w->ball, 0, 0, 0);
}

void sim_ball_pos(const struct sim_world *w, double out[2])
{
    const dReal *p = dBodyGetPosition(w->ball);
    out[0] = p[0];
    out[1] = p[1];
}

void sim_robot_foot_pos(const struct sim_world *w, int r, int foot, double out[3])
{
    const struct sim_robot *rb = &w->robots[r];
    int l = w->body.foot_link[foot];
    int o = rb->owner[l];
    dVector3 p;
    /* The owner's link frame origin (the foot link owns its body: the ankle's
     * universal joint gives the foot its own). */
    dBodyGetRelPointPos(rb->body[o], -rb->com[o][0], -rb->com[o][1], -rb->com[o][2], p);
    for (int k = 0; k < 3; k++)
        out[k] = p[k];
}
