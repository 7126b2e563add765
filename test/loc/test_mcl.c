/* MCL and the X-MCL extensions (src/loc/mcl.c): the resampler's statistics,
 * each extension's effect in isolation, convergence and kidnap recovery on
 * synthetic world estimates from a known true pose. */
#include "cb_test.h"

#include <string.h>

#include "cb/mcl.h"
#include "loc_synth.h"

static const struct cb_mcl_ext no_ext = {0, 0, 0, 0};

static void test_low_variance_resampling_counts_are_proportional_to_weights(void **state)
{
    (void)state;
    struct cb_mcl_particle in[10], out[550];
    struct cb_rng rng;
    cb_rng_seed(&rng, 3, 1);
    for (int i = 0; i < 10; i++) {
        memset(&in[i], 0, sizeof in[i]);
        in[i].x = (float)i;
        in[i].w = (float)(i + 1) / 55.0f;
    }
    cb_mcl_resample_low_variance(in, 10, out, 550, &rng);
    int count[10] = {0};
    for (int k = 0; k < 550; k++)
        count[(int)out[k].x]++;
    /* Systematic resampling: every count is within one of n * w_i = 10 (i + 1). */
    for (int i = 0; i < 10; i++)
        assert_true(abs(count[i] - 10 * (i + 1)) <= 1);
    for (int k = 0; k < 550; k++)
        assert_near(out[k].w, 1.0 / 550.0, 1e-9);
}

static void test_low_variance_resampling_keeps_the_weighted_mean(void **state)
{
    (void)state;
    struct cb_mcl_particle in[200], out[200];
    struct cb_rng rng;
    double sw = 0, sx = 0, sy = 0;
    cb_rng_seed(&rng, 5, 1);
    for (int i = 0; i < 200; i++) {
        memset(&in[i], 0, sizeof in[i]);
        in[i].x = cb_rng_range(&rng, -3, 3);
        in[i].y = cb_rng_range(&rng, -2, 2);
        in[i].w = cb_rng_uniform(&rng) * cb_rng_uniform(&rng);
        sw += in[i].w;
        sx += in[i].w * in[i].x;
        sy += in[i].w * in[i].y;
    }
    cb_mcl_resample_low_variance(in, 200, out, 200, &rng);
    double mx = 0, my = 0;
    for (int k = 0; k < 200; k++) {
        mx += out[k].x / 200.0;
        my += out[k].y / 200.0;
    }
    /* The systematic error is below one particle's share of the spread. */
    assert_near(mx, sx / sw, 0.03);
    assert_near(my, sy / sw, 0.02);
}

static void test_count_scaling_lets_three_confident_percepts_outweigh_one_weak(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    const struct cb_mcl_ext scaled = {0, 1, 0, 0};
    const float three[3] = {0.8f, 0.8f, 0.8f}, one[1] = {0.6f};
    cb_mcl_default_params(&p);
    /* Plain product: 0.512 < 0.6, the cascade loses. */
    assert_true(cb_mcl_combine(&p, &no_ext, three, 3, 3) < cb_mcl_combine(&p, &no_ext, one, 1, 1));
    /* Scaled: 0.8 g(3) > 0.6 g(1). */
    assert_true(cb_mcl_combine(&p, &scaled, three, 3, 3) > cb_mcl_combine(&p, &scaled, one, 1, 1));
    /* And the scaled value stays a confidence in [0, 1]. */
    assert_true(cb_mcl_combine(&p, &scaled, three, 3, 3) <= 1.0f);
}

static void test_count_scaling_raises_the_confidence_of_many_percepts(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    struct cb_landmark_map map;
    struct cb_world w;
    struct cb_loc_obs_set obs;
    struct cb_rng rng;
    struct loc_synth_params s;
    const struct cb_mcl_ext scaled = {0, 1, 0, 0};
    cb_mcl_default_params(&p);
    cb_field_landmarks(&cb_field_2008, 1, &map);
    loc_synth_default(&s);
    s.fov = CB_PI; /* everything within reach */
    cb_rng_seed(&rng, 9, 1);
    struct cb_pose2d truth = cb_pose2d_make(-1.0f, 0.5f, 0.3f);
    loc_synth_world(&map, truth, 0.0f, &s, &rng, &w);
    cb_loc_observations(&w, &p, &obs);
    assert_true(obs.n >= 6);
    float plain = expf(cb_mcl_log_likelihood(&p, &no_ext, &map, &obs, truth, 0, 0));
    float with = expf(cb_mcl_log_likelihood(&p, &scaled, &map, &obs, truth, 0, 0));
    assert_true(with > 0.5f);
    assert_true(with > 2.0f * plain);
}

static void test_inter_percept_distance_penalises_inconsistent_percepts(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    struct cb_landmark_map map;
    struct cb_world w;
    struct cb_loc_obs_set obs;
    const struct cb_mcl_ext inter = {1, 0, 0, 0};
    cb_mcl_default_params(&p);
    cb_field_landmarks(&cb_field_2008, 1, &map);
    memset(&w, 0, sizeof w);
    w.n_objects = 5;
    for (int i = 0; i < 5; i++)
        w.objects[i].kind = i;
    /* From (1.5, 0, 0): the yellow posts at 1.5 m, +-0.7 m: consistent, 1.4 m apart. */
    struct cb_pose2d pose = cb_pose2d_make(1.5f, 0.0f, 0.0f);
    for (int i = 0; i < 2; i++) {
        struct cb_object_estimate *o = &w.objects[CB_OBJ_POST_YELLOW_LEFT + i];
        struct cb_vec2 rel = cb_pose2d_inverse_transform(pose, map.landmarks[i].pos);
        o->known = 1;
        o->dist = cb_vec2_norm(rel);
        o->bearing = cb_vec2_angle(rel);
        o->var_dist = 0.01f;
        o->var_bearing = 0.001f;
    }
    cb_loc_observations(&w, &p, &obs);
    float off = cb_mcl_log_likelihood(&p, &no_ext, &map, &obs, pose, 0, 0);
    float on = cb_mcl_log_likelihood(&p, &inter, &map, &obs, pose, 0, 0);
    assert_near(on, off, 0.05);
    /* Now the right post's distance says the posts are only 0.4 m apart: the
     * bearings still fit the pose, but the two percepts contradict each other. */
    w.objects[CB_OBJ_POST_YELLOW_RIGHT].dist = w.objects[CB_OBJ_POST_YELLOW_LEFT].dist;
    w.objects[CB_OBJ_POST_YELLOW_RIGHT].bearing = w.objects[CB_OBJ_POST_YELLOW_LEFT].bearing - 0.25f;
    cb_loc_observations(&w, &p, &obs);
    off = cb_mcl_log_likelihood(&p, &no_ext, &map, &obs, pose, 0, 0);
    on = cb_mcl_log_likelihood(&p, &inter, &map, &obs, pose, 0, 0);
    assert_true(on < off - 2.0f);
}

/* A set of n particles at one pose, all with likelihood lik, estimate there. */
static void one_cluster(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_pose2d pose, float conf)
{
    memset(m, 0, sizeof *m);
    m->n = p->n_particles;
    for (int i = 0; i < m->n; i++) {
        m->p[i].x = pose.x;
        m->p[i].y = pose.y;
        m->p[i].theta = pose.theta;
        m->p[i].w = 1.0f / (float)m->n;
        m->p[i].lik = 0.5f;
    }
    m->valid = 1;
    m->estimate = pose;
    m->confidence = conf;
}

static int count_fresh(const struct cb_mcl *m)
{
    int n = 0;
    for (int i = 0; i < m->n; i++)
        n += m->p[i].lik == 0.0f;
    return n;
}

static void test_adaptive_count_refreshes_more_particles_at_low_confidence(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    struct cb_rng rng;
    struct cb_loc_obs_set obs;
    struct cb_landmark_map map;
    cb_field_landmarks(&cb_field_2008, 1, &map);
    const struct cb_mcl_ext count = {0, 0, 1, 0};
    cb_mcl_default_params(&p);
    memset(&obs, 0, sizeof obs);
    obs.n_posts = 1; /* not the lines-only case */
    cb_rng_seed(&rng, 1, 1);
    struct cb_pose2d pose = cb_pose2d_make(0.5f, 0.5f, 0.0f);
    int fresh_plain_low, fresh_high, fresh_low;
    one_cluster(&m, &p, pose, 0.05f);
    cb_mcl_resample(&m, &p, &no_ext, &map, &obs, &rng, NULL, NULL);
    fresh_plain_low = count_fresh(&m);
    one_cluster(&m, &p, pose, 0.9f);
    cb_mcl_resample(&m, &p, &count, &map, &obs, &rng, NULL, NULL);
    fresh_high = count_fresh(&m);
    one_cluster(&m, &p, pose, 0.05f);
    cb_mcl_resample(&m, &p, &count, &map, &obs, &rng, NULL, NULL);
    fresh_low = count_fresh(&m);
    int share = (int)lroundf(p.random_share * (float)p.n_particles);
    assert_int_equal(fresh_plain_low, share);  /* without the extension: the fixed share */
    assert_int_equal(fresh_high, share);       /* confident: the fixed share */
    int want_low = p.n_particles - (int)lroundf((1.0f - p.random_share) * p.keep_min * (float)p.n_particles);
    assert_int_equal(fresh_low, want_low);
    assert_true(fresh_low > 3 * fresh_high);
}

static float farthest_fresh(const struct cb_mcl *m, struct cb_pose2d pose)
{
    float d = 0.0f;
    for (int i = 0; i < m->n; i++)
        if (m->p[i].lik == 0.0f)
            d = fmaxf(d, fmaxf(fabsf(m->p[i].x - pose.x), fabsf(m->p[i].y - pose.y)));
    return d;
}

static void test_adaptive_spread_window_shrinks_as_confidence_grows(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    struct cb_rng rng;
    struct cb_loc_obs_set obs;
    struct cb_landmark_map map;
    cb_field_landmarks(&cb_field_2008, 1, &map);
    const struct cb_mcl_ext spread = {0, 0, 0, 1};
    cb_mcl_default_params(&p);
    p.random_share = 0.3f; /* plenty of fresh particles to look at */
    memset(&obs, 0, sizeof obs);
    obs.n_posts = 1;
    cb_rng_seed(&rng, 2, 1);
    struct cb_pose2d pose = cb_pose2d_make(0.0f, 0.0f, 0.0f);
    one_cluster(&m, &p, pose, 0.9f);
    cb_mcl_resample(&m, &p, &spread, &map, &obs, &rng, NULL, NULL);
    float high = farthest_fresh(&m, pose);
    one_cluster(&m, &p, pose, 0.1f);
    cb_mcl_resample(&m, &p, &spread, &map, &obs, &rng, NULL, NULL);
    float low = farthest_fresh(&m, pose);
    one_cluster(&m, &p, pose, 0.9f);
    cb_mcl_resample(&m, &p, &no_ext, &map, &obs, &rng, NULL, NULL);
    float plain = farthest_fresh(&m, pose);
    assert_true(high <= p.spread_k / 0.9f + 1e-4f); /* inside spread_k / confidence */
    assert_true(low > 2.0f);                        /* at 0.1: most of the field */
    assert_true(plain > 2.0f);                      /* without the extension: the whole field */
}

static void test_estimate_heading_is_the_circular_mean_across_pi(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    cb_mcl_default_params(&p);
    p.n_particles = 100;
    one_cluster(&m, &p, cb_pose2d_make(1, 1, 0), 0.5f);
    m.valid = 0;
    for (int i = 0; i < m.n; i++)
        m.p[i].theta = (i % 2) ? CB_PI - 0.1f : -CB_PI + 0.1f;
    cb_mcl_estimate(&m, &p, 0);
    assert_int_equal(m.valid, 1);
    assert_near(fabsf(cb_angle_diff(m.estimate.theta, CB_PI)), 0.0, 1e-4);
    assert_near(m.cov[8], 0.01, 1e-4); /* heading variance: 0.1^2 */
    assert_near(m.confidence, 0.5, 1e-6);
}

static void test_estimate_uses_the_highest_likelihood_subset(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    cb_mcl_default_params(&p);
    p.n_particles = 100;
    one_cluster(&m, &p, cb_pose2d_make(-2, -1, 0), 0.5f);
    m.valid = 0;
    for (int i = 0; i < 20; i++) { /* a fifth of the set, far better, elsewhere */
        m.p[i * 5].x = 1.0f + 0.01f * (float)(i % 3);
        m.p[i * 5].y = 1.0f;
        m.p[i * 5].lik = 0.9f;
    }
    cb_mcl_estimate(&m, &p, 0);
    assert_near(m.estimate.x, 1.01, 0.011);
    assert_near(m.estimate.y, 1.0, 1e-5);
    assert_near(m.confidence, 0.9, 1e-5);
}

/* Runs engine ext from a uniform cloud on synthetic world estimates of a
 * robot standing at truth and scanning; returns the final position error. */
static float converge(const struct cb_mcl_ext *ext, struct cb_mcl *m, struct cb_pose2d truth, int frames,
                      int reinit, uint64_t seed)
{
    struct cb_mcl_params p;
    struct cb_landmark_map map;
    struct cb_world w;
    struct cb_loc_obs_set obs;
    struct cb_rng rng, noise;
    struct loc_synth_params s;
    cb_mcl_default_params(&p);
    cb_field_landmarks(&cb_field_2008, 1, &map);
    loc_synth_default(&s);
    s.fov = 1.0f; /* the world model's memory: about a third of the scan at once */
    cb_rng_seed(&rng, seed, 1);
    cb_rng_seed(&noise, seed, 2);
    if (reinit)
        cb_mcl_init_uniform(m, &p, &rng);
    for (int f = 0; f < frames; f++) {
        float head = 1.5f * sinf(2.0f * CB_PI * (float)f / 45.0f);
        loc_synth_world(&map, truth, head, &s, &noise, &w);
        cb_loc_observations(&w, &p, &obs);
        cb_mcl_step(m, &p, ext, &map, &obs, cb_pose2d_make(0, 0, 0), &rng, NULL, NULL);
    }
    return hypotf(m->estimate.x - truth.x, m->estimate.y - truth.y);
}

/* Runs from an unknown start on seeds 10..19: how many end within 0.15 m and
 * 0.1 rad of truth. One seed says little (plain MCL can need longer than the
 * 10 s given, and the draws differ between compilers), ten say how often. */
static int converged_of_10(const struct cb_mcl_ext *ext, struct cb_pose2d truth, struct cb_mcl *m)
{
    int ok = 0;
    for (uint64_t seed = 10; seed < 20; seed++) {
        float err = converge(ext, m, truth, 150, 1, seed);
        ok += err < 0.15f && fabsf(cb_angle_diff(m->estimate.theta, truth.theta)) < 0.1f;
    }
    return ok;
}

static void test_mcl_converges_from_an_unknown_start(void **state)
{
    (void)state;
    static struct cb_mcl m;
    struct cb_pose2d truth = cb_pose2d_make(-1.2f, 0.8f, 2.0f);
    assert_true(converged_of_10(&no_ext, truth, &m) >= 8);
    /* The last run (seed 19) converged: its covariance is small and positive. */
    assert_true(converge(&no_ext, &m, truth, 150, 1, 19) < 0.15f);
    assert_true(m.confidence > 0.05f);
    assert_true(m.cov[0] > 0.0f && m.cov[0] < 0.05f && m.cov[4] > 0.0f && m.cov[4] < 0.05f);
}

static void test_xmcl_converges_from_an_unknown_start(void **state)
{
    (void)state;
    static struct cb_mcl m;
    const struct cb_mcl_ext all = {1, 1, 1, 1};
    struct cb_pose2d truth = cb_pose2d_make(1.7f, -1.1f, -2.5f);
    assert_true(converged_of_10(&all, truth, &m) >= 9);
    /* The confidence follows the percepts in view during the head scan:
     * 0.10-0.38 over seeds 10-21 (seed 12 ends 0.19 m off, the one miss). */
    assert_true(converge(&all, &m, truth, 150, 1, 19) < 0.15f);
    assert_true(m.confidence > 0.1f);
}

static void test_xmcl_recovers_from_a_kidnap(void **state)
{
    (void)state;
    static struct cb_mcl m;
    const struct cb_mcl_ext all = {1, 1, 1, 1};
    struct cb_pose2d a = cb_pose2d_make(-1.5f, 1.0f, 0.5f), b = cb_pose2d_make(1.5f, -0.5f, -2.0f);
    assert_true(converge(&all, &m, a, 100, 1, 13) < 0.15f);
    /* Teleported: 10 s (150 frames) later it is found again. */
    assert_true(converge(&all, &m, b, 150, 0, 14) < 0.2f);
}

static void test_lines_alone_cannot_tell_the_mirrored_pose(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    struct cb_landmark_map map;
    struct cb_world w;
    struct cb_loc_obs_set obs;
    struct cb_rng rng;
    struct loc_synth_params s;
    cb_mcl_default_params(&p);
    cb_field_landmarks(&cb_field_2008, 1, &map);
    loc_synth_default(&s);
    s.posts = 0;
    s.fov = CB_PI;
    s.sd_bearing = 0.0f;
    s.sd_dist_rel = 0.0f;
    cb_rng_seed(&rng, 1, 1);
    struct cb_pose2d truth = cb_pose2d_make(1.0f, 0.7f, 0.4f), mirror = cb_pose2d_make(-1.0f, -0.7f, 0.4f - CB_PI);
    loc_synth_world(&map, truth, 0.0f, &s, &rng, &w);
    cb_loc_observations(&w, &p, &obs);
    assert_int_equal(obs.n_posts, 0);
    /* Why the symmetry guard exists: the likelihood is the same at both poses. */
    assert_near(cb_mcl_log_likelihood(&p, &no_ext, &map, &obs, truth, 0, 0),
                cb_mcl_log_likelihood(&p, &no_ext, &map, &obs, mirror, 0, 0), 1e-3);
}

static void test_no_fresh_particles_far_from_the_estimate_while_no_post_is_known(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    struct cb_rng rng;
    struct cb_loc_obs_set obs;
    struct cb_landmark_map map;
    cb_field_landmarks(&cb_field_2008, 1, &map);
    const struct cb_mcl_ext all = {1, 1, 1, 1};
    cb_mcl_default_params(&p);
    memset(&obs, 0, sizeof obs);
    obs.n = 1; /* a corner, no post */
    obs.obs[0].kind = CB_OBJ_CORNER_L;
    cb_rng_seed(&rng, 4, 1);
    struct cb_pose2d pose = cb_pose2d_make(1.0f, 1.0f, 0.0f);
    one_cluster(&m, &p, pose, 0.02f);
    cb_mcl_resample(&m, &p, &all, &map, &obs, &rng, NULL, NULL);
    assert_true(count_fresh(&m) > 0);
    assert_true(farthest_fresh(&m, pose) <= p.lines_window + 1e-4f);
}

static void test_augmented_share_is_one_minus_fast_over_slow_capped(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    cb_mcl_default_params(&p);
    memset(&m, 0, sizeof m);
    assert_near(cb_mcl_reset_share(&m, &p), 0.0, 1e-9); /* no averages yet */
    m.w_slow = 0.4f;
    m.w_fast = 0.3f;
    assert_near(cb_mcl_reset_share(&m, &p), 0.25, 1e-6); /* 1 - 0.3 / 0.4 */
    m.w_fast = 0.04f;
    assert_near(cb_mcl_reset_share(&m, &p), p.reset_share_max, 1e-6); /* 0.9, capped */
    m.w_fast = 0.5f;
    assert_near(cb_mcl_reset_share(&m, &p), 0.0, 1e-9); /* fitting better than usual */
}

static void test_weighing_moves_the_fast_and_slow_averages_by_their_rates(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    struct cb_landmark_map map;
    struct cb_loc_obs_set obs;
    struct cb_world w;
    struct cb_rng rng;
    struct loc_synth_params s;
    const struct cb_pose2d truth = cb_pose2d_make(-1.0f, 0.5f, 0.2f);
    cb_mcl_default_params(&p);
    cb_field_landmarks(&cb_field_2008, 1, &map);
    loc_synth_default(&s);
    cb_rng_seed(&rng, 5, 1);
    loc_synth_world(&map, truth, 0.0f, &s, &rng, &w);
    cb_loc_observations(&w, &p, &obs);
    assert_true(obs.n > 0);
    one_cluster(&m, &p, truth, 0.5f);
    cb_mcl_weigh(&m, &p, &no_ext, &map, &obs);
    /* first weighing: both start at the mean likelihood */
    assert_true(m.lik_mean > 0.0f);
    assert_near(m.w_slow, m.lik_mean, 1e-7);
    assert_near(m.w_fast, m.lik_mean, 1e-7);
    float first = m.lik_mean;
    one_cluster(&m, &p, cb_pose2d_make(1.0f, -0.5f, 2.0f), 0.5f); /* far off: fits worse */
    m.w_slow = m.w_fast = first;
    cb_mcl_weigh(&m, &p, &no_ext, &map, &obs);
    assert_true(m.lik_mean < first);
    assert_near(m.w_slow, first + p.reset_alpha_slow * (m.lik_mean - first), 1e-6);
    assert_near(m.w_fast, first + p.reset_alpha_fast * (m.lik_mean - first), 1e-6);
    assert_true(cb_mcl_reset_share(&m, &p) > 0.0f);
}

/* Two exact post percepts of the true pose. */
static void two_posts(const struct cb_landmark_map *map, struct cb_pose2d truth, struct cb_loc_obs_set *obs)
{
    memset(obs, 0, sizeof *obs);
    for (int k = 0; k < map->n_landmarks && obs->n < 2; k++) {
        int kind = map->landmarks[k].kind;
        if (kind != CB_OBJ_POST_YELLOW_LEFT && kind != CB_OBJ_POST_YELLOW_RIGHT)
            continue;
        struct cb_vec2 r = cb_pose2d_inverse_transform(truth, map->landmarks[k].pos);
        struct cb_loc_obs *o = &obs->obs[obs->n++];
        o->kind = kind;
        o->dist = cb_vec2_norm(r);
        o->bearing = cb_vec2_angle(r);
        o->ux = cosf(o->bearing);
        o->uy = sinf(o->bearing);
        o->var_d = 0.01f;
        o->var_b = 0.001f;
    }
    obs->n_posts = obs->n;
}

static int count_near(const struct cb_mcl *m, struct cb_pose2d pose, float r)
{
    int n = 0;
    for (int i = 0; i < m->n; i++)
        n += hypotf(m->p[i].x - pose.x, m->p[i].y - pose.y) < r;
    return n;
}

static void test_a_lost_filter_draws_its_reset_share_where_the_posts_put_the_robot(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    struct cb_landmark_map map;
    struct cb_loc_obs_set obs;
    struct cb_rng rng;
    const struct cb_pose2d truth = cb_pose2d_make(1.2f, -0.4f, -0.3f), wrong = cb_pose2d_make(-2.0f, 1.0f, 2.5f);
    cb_mcl_default_params(&p);
    p.reset_of_fresh = 0.0f; /* only Augmented MCL's share */
    cb_field_landmarks(&cb_field_2008, 1, &map);
    two_posts(&map, truth, &obs);
    cb_rng_seed(&rng, 6, 1);
    one_cluster(&m, &p, wrong, 0.9f);
    m.w_slow = 0.5f;
    m.w_fast = 0.1f; /* share 1 - 0.2, capped at reset_share_max */
    cb_mcl_resample(&m, &p, &no_ext, &map, &obs, &rng, NULL, NULL);
    int want = (int)lroundf(p.reset_share_max * (float)p.n_particles);
    assert_int_equal(m.n_reset, want);
    /* triangulated from two exact posts: sd 0.1 m, so nearly all within 0.4 m */
    assert_true(count_near(&m, truth, 0.4f) >= want - 2);
    /* not lost (fast = slow): no reset particles */
    one_cluster(&m, &p, wrong, 0.9f);
    m.w_slow = m.w_fast = 0.5f;
    cb_mcl_resample(&m, &p, &no_ext, &map, &obs, &rng, NULL, NULL);
    assert_int_equal(m.n_reset, 0);
    assert_true(count_near(&m, truth, 0.4f) <= 2);
}

static void test_objects_unseen_longer_than_max_age_are_not_used(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    struct cb_world w;
    struct cb_loc_obs_set obs;
    cb_mcl_default_params(&p);
    memset(&w, 0, sizeof w);
    w.n_objects = 2;
    for (int i = 0; i < 2; i++) {
        w.objects[i].kind = CB_OBJ_POST_YELLOW_LEFT + i;
        w.objects[i].known = 1;
        w.objects[i].dist = 2.0f;
        w.objects[i].bearing = 0.1f * (float)i;
        w.objects[i].var_bearing = 0.001f;
        w.objects[i].var_dist = 0.01f;
    }
    w.objects[0].frames_unseen = p.max_age;     /* still fresh enough */
    w.objects[1].frames_unseen = p.max_age + 1; /* the particles already carry it */
    cb_loc_observations(&w, &p, &obs);
    assert_int_equal(obs.n, 1);
    assert_int_equal(obs.obs[0].kind, CB_OBJ_POST_YELLOW_LEFT);
    assert_int_equal(obs.obs[0].age, p.max_age);
}

static void test_estimate_moves_to_a_heavier_cluster_only_after_switch_steps(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    const struct cb_pose2d a = cb_pose2d_make(-1.0f, 0.0f, 0.0f), b = cb_pose2d_make(1.5f, 1.0f, 1.0f);
    cb_mcl_default_params(&p);
    /* 250 particles at a (the estimate) fitting well but with little weight,
     * 50 at b fitting a bit better and holding 97.5% of the weight. */
    one_cluster(&m, &p, a, 0.5f);
    for (int i = 0; i < m.n; i++) {
        int at_b = i < 50;
        m.p[i].x = at_b ? b.x : a.x;
        m.p[i].y = at_b ? b.y : a.y;
        m.p[i].theta = at_b ? b.theta : a.theta;
        m.p[i].lik = at_b ? 0.95f : 0.9f;
        m.p[i].w = at_b ? 0.975f / 50.0f : 0.0001f;
    }
    for (int k = 1; k < p.switch_steps; k++) {
        cb_mcl_estimate(&m, &p, 0);
        assert_near(m.estimate.x, a.x, 1e-5); /* held: b has won only k steps */
    }
    cb_mcl_estimate(&m, &p, 0);
    assert_near(m.estimate.x, b.x, 1e-5);
    assert_near(m.estimate.y, b.y, 1e-5);
}

/* 240 particles at a (the estimate) fitting badly, 60 (the best 20 %) at b. */
static void estimate_at_a_best_at_b(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_pose2d a,
                                    struct cb_pose2d b)
{
    one_cluster(m, p, a, 0.5f);
    for (int i = 0; i < 60; i++) {
        m->p[i].x = b.x;
        m->p[i].y = b.y;
        m->p[i].theta = b.theta;
        m->p[i].lik = 0.95f;
    }
    for (int i = 60; i < m->n; i++)
        m->p[i].lik = 0.1f;
}

static void test_without_a_post_the_estimate_never_jumps_to_another_cluster(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    const struct cb_pose2d a = cb_pose2d_make(0.5f, -0.5f, 1.6f), b = cb_pose2d_make(0.3f, -0.2f, 2.6f);
    cb_mcl_default_params(&p);
    assert_int_equal(p.n_particles, 300);
    estimate_at_a_best_at_b(&m, &p, a, b);
    for (int k = 0; k < p.switch_steps + 2; k++)
        cb_mcl_estimate(&m, &p, 1); /* lines only: b is 1 rad off, outside the gate */
    assert_near(m.estimate.x, a.x, 1e-6);
    assert_near(m.estimate.y, a.y, 1e-6);
    assert_near(m.estimate.theta, a.theta, 1e-6);
    assert_near(m.confidence, 0.5 * pow(p.conf_decay, p.switch_steps + 2), 1e-5);
    /* a post in view: the empty old subset lets b win at once */
    cb_mcl_estimate(&m, &p, 0);
    assert_near(m.estimate.x, b.x, 1e-6);
    assert_near(m.estimate.theta, b.theta, 1e-6);
    /* switched off: lines alone move it at once too (the old behaviour) */
    p.switch_needs_post = 0;
    estimate_at_a_best_at_b(&m, &p, a, b);
    cb_mcl_estimate(&m, &p, 1);
    assert_near(m.estimate.x, b.x, 1e-6);
    assert_near(m.estimate.y, b.y, 1e-6);
}

static void test_while_tracking_the_estimate_closes_track_gain_of_the_gap(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    static struct cb_mcl m;
    const struct cb_pose2d a = cb_pose2d_make(2.25f, -1.19f, 3.05f), c = cb_pose2d_make(2.05f, -1.09f, -3.1f);
    cb_mcl_default_params(&p);
    assert_near(p.track_gain, 0.5, 1e-6);
    one_cluster(&m, &p, c, 0.5f); /* the cluster 0.22 m and 0.133 rad (across pi) from the estimate */
    m.estimate = a;
    cb_mcl_estimate(&m, &p, 0);
    assert_near(m.estimate.x, 2.15, 1e-5);
    assert_near(m.estimate.y, -1.14, 1e-5);
    assert_near(m.estimate.theta, 3.05 + 0.5 * (2.0 * CB_PI - 6.15), 1e-4);
    cb_mcl_estimate(&m, &p, 0); /* three quarters of the way */
    assert_near(m.estimate.x, 2.10, 1e-5);
    assert_near(m.estimate.y, -1.115, 1e-5);
    /* no smoothing with gain 1; the first estimate is taken whole */
    p.track_gain = 1.0f;
    m.estimate = a;
    cb_mcl_estimate(&m, &p, 0);
    assert_near(m.estimate.x, c.x, 1e-6);
    p.track_gain = 0.5f;
    one_cluster(&m, &p, c, 0.5f);
    m.valid = 0;
    m.estimate = a;
    cb_mcl_estimate(&m, &p, 0);
    assert_near(m.estimate.x, c.x, 1e-6);
    assert_near(m.estimate.y, c.y, 1e-6);
}

static void test_a_post_seen_as_its_partner_costs_the_swap_probability(void **state)
{
    (void)state;
    struct cb_mcl_params p;
    struct cb_landmark_map map;
    struct cb_loc_obs_set obs;
    const struct cb_pose2d truth = cb_pose2d_make(0.5f, -0.3f, 0.4f);
    cb_mcl_default_params(&p);
    cb_field_landmarks(&cb_field_2008, 1, &map);
    two_posts(&map, truth, &obs);
    obs.n = 1;
    obs.n_posts = 1;
    obs.obs[0].kind ^= 1; /* the left post labelled right (or the reverse) */
    obs.obs[0].ux = cosf(obs.obs[0].bearing);
    obs.obs[0].uy = sinf(obs.obs[0].bearing);
    p.post_swap = 0.1f;
    /* exact for the partner: the term is log(post_swap) */
    assert_near(cb_mcl_log_likelihood(&p, &no_ext, &map, &obs, truth, 0, 0), logf(0.1f), 1e-4);
    p.post_swap = 0.0f;
    /* trusted labels: the (1.4 m off) post gives the floor */
    assert_near(cb_mcl_log_likelihood(&p, &no_ext, &map, &obs, truth, 0, 0), logf(p.lik_floor), 1e-4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_low_variance_resampling_counts_are_proportional_to_weights),
        cmocka_unit_test(test_low_variance_resampling_keeps_the_weighted_mean),
        cmocka_unit_test(test_count_scaling_lets_three_confident_percepts_outweigh_one_weak),
        cmocka_unit_test(test_count_scaling_raises_the_confidence_of_many_percepts),
        cmocka_unit_test(test_inter_percept_distance_penalises_inconsistent_percepts),
        cmocka_unit_test(test_adaptive_count_refreshes_more_particles_at_low_confidence),
        cmocka_unit_test(test_adaptive_spread_window_shrinks_as_confidence_grows),
        cmocka_unit_test(test_estimate_heading_is_the_circular_mean_across_pi),
        cmocka_unit_test(test_estimate_uses_the_highest_likelihood_subset),
        cmocka_unit_test(test_mcl_converges_from_an_unknown_start),
        cmocka_unit_test(test_xmcl_converges_from_an_unknown_start),
        cmocka_unit_test(test_xmcl_recovers_from_a_kidnap),
        cmocka_unit_test(test_lines_alone_cannot_tell_the_mirrored_pose),
        cmocka_unit_test(test_no_fresh_particles_far_from_the_estimate_while_no_post_is_known),
        cmocka_unit_test(test_augmented_share_is_one_minus_fast_over_slow_capped),
        cmocka_unit_test(test_weighing_moves_the_fast_and_slow_averages_by_their_rates),
        cmocka_unit_test(test_a_lost_filter_draws_its_reset_share_where_the_posts_put_the_robot),
        cmocka_unit_test(test_objects_unseen_longer_than_max_age_are_not_used),
        cmocka_unit_test(test_estimate_moves_to_a_heavier_cluster_only_after_switch_steps),
        cmocka_unit_test(test_a_post_seen_as_its_partner_costs_the_swap_probability),
        cmocka_unit_test(test_without_a_post_the_estimate_never_jumps_to_another_cluster),
        cmocka_unit_test(test_while_tracking_the_estimate_closes_track_gain_of_the_gap),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
