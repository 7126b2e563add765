/* Localization: one interface over the odometry, MCL, X-MCL, S-LOC and R-MCL
 * engines (see cb/loc.h). */
#include "cb/loc.h"

#include <limits.h>
#include <stddef.h>
#include <string.h>

#include "cb/geometry.h"

static const char *const engine_names[] = {"odometry", "mcl", "xmcl", "sloc", "rmcl", NULL};
static const char *const goal_names[] = {"blue", "yellow", NULL};
static const char *const init_names[] = {"unknown", "start", NULL};

#define P struct cb_loc_params
static const struct cb_param_desc loc_params[] = {
    CB_PARAM_E(P, "loc", "engine", engine, engine_names),
    CB_PARAM_FA(P, "loc", "start", start, 3, -10.0, 10.0),
    CB_PARAM_E(P, "loc", "opponent_goal", opponent_goal_yellow, goal_names),
    CB_PARAM_E(P, "loc", "init", init, init_names),
    CB_PARAM_F(P, "loc", "init_sd_xy", init_sd_xy, 0.0, 10.0),
    CB_PARAM_F(P, "loc", "init_sd_theta", init_sd_theta, 0.0, 4.0),
    CB_PARAM_I(P, "mcl", "particles", mcl.n_particles, 1, CB_MAX_PARTICLES),
    CB_PARAM_F(P, "mcl", "odo_trans_rel", mcl.odo_trans_rel, 0.0, 2.0),
    CB_PARAM_F(P, "mcl", "odo_rot_rel", mcl.odo_rot_rel, 0.0, 2.0),
    CB_PARAM_F(P, "mcl", "odo_rot_gain", mcl.odo_rot_gain, 0.0, 2.0),
    CB_PARAM_F(P, "mcl", "odo_trans_min", mcl.odo_trans_min, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "odo_rot_min", mcl.odo_rot_min, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "sd_bearing", mcl.sd_bearing, 0.001, 2.0),
    CB_PARAM_F(P, "mcl", "sd_dist_rel", mcl.sd_dist_rel, 0.0, 2.0),
    CB_PARAM_F(P, "mcl", "sd_dist_min", mcl.sd_dist_min, 0.001, 5.0),
    CB_PARAM_F(P, "mcl", "max_dist", mcl.max_dist, 0.0, 20.0),
    CB_PARAM_F(P, "mcl", "max_var_bearing", mcl.max_var_bearing, 0.0001, 100.0),
    CB_PARAM_F(P, "mcl", "age_var_bearing", mcl.age_var_bearing, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "age_var_dist", mcl.age_var_dist, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "lik_floor", mcl.lik_floor, 1e-9, 1.0),
    CB_PARAM_F(P, "mcl", "obs_power", mcl.obs_power, 0.0, 10.0),
    CB_PARAM_I(P, "mcl", "max_obs", mcl.max_obs, 1, CB_MCL_MAX_OBS),
    CB_PARAM_I(P, "mcl", "max_age", mcl.max_age, 0, 100000),
    CB_PARAM_B(P, "mcl", "corner_any_kind", mcl.corner_any_kind),
    CB_PARAM_F(P, "mcl", "post_swap", mcl.post_swap, 0.0, 0.5),
    CB_PARAM_F(P, "mcl", "random_share", mcl.random_share, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "best_share", mcl.best_share, 0.001, 1.0),
    CB_PARAM_F(P, "mcl", "best_gate", mcl.best_gate, 0.01, 20.0),
    CB_PARAM_F(P, "mcl", "best_gate_theta", mcl.best_gate_theta, 0.01, 4.0),
    CB_PARAM_F(P, "mcl", "switch_ratio", mcl.switch_ratio, 0.0, 1.0),
    CB_PARAM_I(P, "mcl", "switch_steps", mcl.switch_steps, 1, 1000),
    CB_PARAM_B(P, "mcl", "switch_needs_post", mcl.switch_needs_post),
    CB_PARAM_F(P, "mcl", "track_gain", mcl.track_gain, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "conf_decay", mcl.conf_decay, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "field_margin", mcl.field_margin, 0.0, 2.0),
    CB_PARAM_F(P, "mcl", "lines_window", mcl.lines_window, 0.0, 10.0),
    CB_PARAM_F(P, "mcl", "lines_window_theta", mcl.lines_window_theta, 0.0, 4.0),
    CB_PARAM_I(P, "mcl", "reset_max_age", mcl.reset.max_age, 0, 1000),
    CB_PARAM_F(P, "mcl", "reset_max_sd_dist", mcl.reset.max_sd_dist, 0.0, 10.0),
    CB_PARAM_F(P, "mcl", "reset_pair_gate", mcl.reset.pair_gate, 0.0, 10.0),
    CB_PARAM_F(P, "mcl", "reset_alpha_slow", mcl.reset_alpha_slow, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "reset_alpha_fast", mcl.reset_alpha_fast, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "reset_share_max", mcl.reset_share_max, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "reset_of_fresh", mcl.reset_of_fresh, 0.0, 1.0),
    CB_PARAM_F(P, "mcl", "reset_sd_xy", mcl.reset.sd_xy, 0.0, 5.0),
    CB_PARAM_F(P, "mcl", "reset_sd_theta", mcl.reset.sd_theta, 0.0, 4.0),
    CB_PARAM_B(P, "xmcl", "inter_percept", xmcl.inter_percept),
    CB_PARAM_B(P, "xmcl", "count_scaling", xmcl.count_scaling),
    CB_PARAM_B(P, "xmcl", "adaptive_count", xmcl.adaptive_count),
    CB_PARAM_B(P, "xmcl", "adaptive_spread", xmcl.adaptive_spread),
    CB_PARAM_F(P, "xmcl", "sd_inter", mcl.sd_inter, 0.001, 5.0),
    CB_PARAM_I(P, "xmcl", "max_pairs", mcl.max_pairs, 0, CB_MCL_MAX_PAIRS),
    CB_PARAM_F(P, "xmcl", "count_scale", mcl.count_scale, 0.01, 100.0),
    CB_PARAM_F(P, "xmcl", "keep_full_conf", mcl.keep_full_conf, 0.001, 1.0),
    CB_PARAM_F(P, "xmcl", "keep_min", mcl.keep_min, 0.0, 1.0),
    CB_PARAM_F(P, "xmcl", "spread_k", mcl.spread_k, 0.0, 20.0),
    CB_PARAM_F(P, "xmcl", "spread_theta_k", mcl.spread_theta_k, 0.0, 4.0),
    CB_PARAM_F(P, "xmcl", "spread_min", mcl.spread_min, 0.0, 10.0),
    CB_PARAM_F(P, "sloc", "gain", sloc.gain, 0.0, 1.0),
    CB_PARAM_F(P, "sloc", "bearing_gain", sloc.bearing_gain, 0.0, 1.0),
    CB_PARAM_F(P, "sloc", "corner_gate", sloc.corner_gate, 0.0, 5.0),
    CB_PARAM_F(P, "sloc", "residual_gate", sloc.residual_gate, 0.01, 10.0),
    CB_PARAM_F(P, "sloc", "jump", sloc.jump, 0.0, 20.0),
    CB_PARAM_F(P, "sloc", "conf_residual", sloc.conf_residual, 0.001, 10.0),
    CB_PARAM_F(P, "rmcl", "cell", rmcl.cell, 0.1, 2.0),
    CB_PARAM_I(P, "rmcl", "headings", rmcl.n_theta, 1, 64),
    CB_PARAM_I(P, "rmcl", "update_every", rmcl.update_every, 1, 1000),
    CB_PARAM_F(P, "rmcl", "obs_power", rmcl.obs_power, 0.0, 10.0),
    CB_PARAM_F(P, "rmcl", "uniform_mix", rmcl.uniform_mix, 0.0, 1.0),
    CB_PARAM_F(P, "rmcl", "region_frac", rmcl.region_frac, 0.0, 1.0),
    CB_PARAM_B(P, "rmcl", "confine", rmcl.confine),
};
#undef P

const struct cb_param_table cb_loc_param_table = {
    "loc", loc_params, (int)(sizeof loc_params / sizeof loc_params[0]), sizeof(struct cb_loc_params)};

const char *cb_loc_engine_name(int engine)
{
    return engine >= 0 && engine < CB_LOC_ENGINE_NUM ? engine_names[engine] : "?";
}

int cb_loc_engine_from_name(const char *name)
{
    for (int k = 0; name && engine_names[k]; k++)
        if (strcmp(engine_names[k], name) == 0)
            return k;
    return -1;
}

void cb_loc_default_params(struct cb_loc_params *p)
{
    memset(p, 0, sizeof *p);
    p->engine = CB_LOC_RMCL;
    p->start[0] = -1.0f; /* own half, facing the opponent goal */
    p->start[1] = 0.0f;
    p->start[2] = 0.0f;
    p->opponent_goal_yellow = 1;
    p->init = CB_LOC_INIT_UNKNOWN;
    p->init_sd_xy = 0.3f;
    p->init_sd_theta = 0.2f;
    cb_mcl_default_params(&p->mcl);
    p->xmcl.inter_percept = 1;
    p->xmcl.count_scaling = 1;
    p->xmcl.adaptive_count = 1;
    p->xmcl.adaptive_spread = 1;
    cb_sloc_default_params(&p->sloc);
    cb_rmcl_default_params(&p->rmcl);
}

static struct cb_pose2d start_pose(const struct cb_loc_params *p)
{
    return cb_pose2d_make(p->start[0], p->start[1], p->start[2]);
}

void cb_loc_init(struct cb_loc *l, const struct cb_loc_params *p, uint64_t seed)
{
    memset(l, 0, sizeof *l);
    cb_rng_seed(&l->rng, seed, 0x10c);
    l->pose = start_pose(p);
    cb_field_landmarks(&cb_field_2008, p->opponent_goal_yellow, &l->map);
    l->opponent_goal_yellow = p->opponent_goal_yellow;
    if (p->init == CB_LOC_INIT_START)
        cb_mcl_init_around(&l->mcl, &p->mcl, l->pose, p->init_sd_xy, p->init_sd_theta, &l->rng);
    else
        cb_mcl_init_uniform(&l->mcl, &p->mcl, &l->rng);
    cb_sloc_init(&l->sloc, l->pose);
    if (p->init == CB_LOC_INIT_START)
        l->sloc.valid = 1;
    cb_rmcl_init(&l->rmcl, &p->rmcl, &p->mcl);
}

static void from_mcl(const struct cb_mcl *m, struct cb_pose_estimate *out, struct cb_particles *particles)
{
    out->valid = m->valid;
    out->pose = m->estimate;
    out->confidence = m->confidence;
    memcpy(out->cov, m->cov, sizeof out->cov);
    int stride = (m->n + CB_MAX_SHOWN_PARTICLES - 1) / CB_MAX_SHOWN_PARTICLES;
    stride = stride < 1 ? 1 : stride;
    particles->n_particles = 0;
    for (int i = 0; i < m->n && particles->n_particles < CB_MAX_SHOWN_PARTICLES; i += stride) {
        struct cb_particle *q = &particles->particles[particles->n_particles++];
        q->pose = cb_pose2d_make(m->p[i].x, m->p[i].y, m->p[i].theta);
        q->weight = m->p[i].w;
    }
}

static void single_particle(struct cb_pose2d pose, struct cb_particles *particles)
{
    particles->n_particles = 1;
    particles->particles[0].pose = pose;
    particles->particles[0].weight = 1.0f;
}

void cb_loc_set_opponent_goal(struct cb_loc *l, int opponent_goal_yellow)
{
    /* The particles stay: the field frame is the attacked goal's, so after a
     * switch the estimate re-converges from the new map like after a kidnap. */
    cb_field_landmarks(&cb_field_2008, opponent_goal_yellow, &l->map);
    l->opponent_goal_yellow = opponent_goal_yellow;
}

void cb_loc_step(struct cb_loc *l, const struct cb_loc_params *p, const struct cb_world *world,
                 const struct cb_odometry *odo, struct cb_pose_estimate *out, struct cb_particles *particles)
{
    const struct cb_mcl_ext none = {0, 0, 0, 0};
    struct cb_pose2d step = cb_pose2d_make(0.0f, 0.0f, 0.0f);
    if (l->have_odometry)
        step = cb_pose2d_between(l->last_odometry.pose, odo->pose);
    step.theta *= p->mcl.odo_rot_gain;
    l->last_odometry = *odo;
    l->have_odometry = 1;
    l->pose = cb_pose2d_compose(l->pose, step);

    memset(out, 0, sizeof *out);
    out->stamp = world->stamp;
    out->engine = p->engine;
    particles->stamp = world->stamp;
    /* S-LOC triangulates over the world model's memory (its percept history);
     * the particle filters carry the past themselves and weigh fresh objects only. */
    struct cb_mcl_params obs_params = p->mcl;
    if (p->engine == CB_LOC_SLOC)
        obs_params.max_age = INT_MAX;
    cb_loc_observations(world, &obs_params, &l->obs);
    switch (p->engine) {
    case CB_LOC_MCL:
    case CB_LOC_XMCL:
        cb_mcl_step(&l->mcl, &p->mcl, p->engine == CB_LOC_XMCL ? &p->xmcl : &none, &l->map, &l->obs, step,
                    &l->rng, NULL, NULL);
        from_mcl(&l->mcl, out, particles);
        break;
    case CB_LOC_RMCL:
        cb_rmcl_step(&l->rmcl, &p->rmcl, &p->mcl, &l->map, &l->obs, step);
        cb_mcl_step(&l->mcl, &p->mcl, &p->xmcl, &l->map, &l->obs, step, &l->rng,
                    l->rmcl.updates > 0 ? cb_rmcl_sample : NULL, &l->rmcl);
        if (l->obs.n_posts > 0)
            cb_rmcl_confine(&l->rmcl, &p->rmcl, &l->mcl, &l->rng);
        from_mcl(&l->mcl, out, particles);
        break;
    case CB_LOC_SLOC:
        cb_sloc_step(&l->sloc, &p->sloc, &l->map, &l->obs, step);
        out->valid = l->sloc.valid;
        out->pose = l->sloc.pose;
        out->confidence = l->sloc.confidence;
        memcpy(out->cov, l->sloc.cov, sizeof out->cov);
        single_particle(l->sloc.pose, particles);
        break;
    default:
        out->valid = 1;
        out->pose = l->pose;
        out->confidence = 0.0f; /* dead reckoning only: no evidence */
        single_particle(l->pose, particles);
        break;
    }
    if (!out->valid) {
        /* No estimate yet: the dead-reckoned start pose, flagged invalid, with no confidence. */
        out->pose = l->pose;
        out->confidence = 0.0f;
    }
    if (out->valid && world->ball.known) {
        struct cb_vec2 rel = cb_vec2_polar(world->ball.dist, world->ball.bearing);
        out->ball = cb_pose2d_transform(out->pose, rel);
        out->ball_known = 1;
    }
}
