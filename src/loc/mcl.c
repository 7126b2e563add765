/* Monte Carlo localization with the X-MCL extensions (see the header). */
#include "cb/mcl.h"

#include <math.h>
#include <string.h>

#include "cb/geometry.h"
#include "cb/sensor_reset.h"

/* fmaxf is a libm call at -O2 (NaN rules); this is not. */
static float maxf(float a, float b)
{
    return a > b ? a : b;
}

void cb_mcl_default_params(struct cb_mcl_params *p)
{
    p->n_particles = 300;
    p->odo_trans_rel = 0.20f;
    p->odo_rot_rel = 0.50f;
    p->odo_rot_gain = 0.85f;
    p->odo_trans_min = 0.006f;
    p->odo_rot_min = 0.07f;
    p->sd_bearing = 0.06f;
    p->sd_dist_rel = 0.10f;
    p->sd_dist_min = 0.05f;
    p->max_dist = 4.0f;
    p->max_var_bearing = 0.09f;
    p->age_var_bearing = 0.002f;
    p->age_var_dist = 0.0002f;
    p->lik_floor = 0.01f;
    p->obs_power = 1.0f;
    p->max_obs = 10;
    p->max_age = 1;
    p->corner_any_kind = 0;
    p->post_swap = 0.1f;
    p->max_pairs = 12;
    p->random_share = 0.03f;
    p->best_share = 0.2f;
    p->best_gate = 0.5f;
    p->best_gate_theta = 0.5f;
    p->switch_ratio = 0.3f;
    p->switch_steps = 5;
    p->switch_needs_post = 1;
    p->track_gain = 0.5f;
    p->conf_decay = 0.995f;
    p->field_margin = 0.3f;
    p->sd_inter = 0.15f;
    p->count_scale = 2.0f;
    p->keep_full_conf = 0.3f;
    p->keep_min = 0.7f;
    p->spread_k = 0.6f;
    p->spread_theta_k = 0.6f;
    p->spread_min = 0.2f;
    p->lines_window = 0.5f;
    p->lines_window_theta = 0.3f;
    p->reset.max_age = 2;
    p->reset.max_sd_dist = 0.3f;
    p->reset.pair_gate = 0.3f;
    p->reset.sd_xy = 0.1f;
    p->reset.sd_theta = 0.05f;
    p->reset_alpha_slow = 0.02f;
    p->reset_alpha_fast = 0.1f;
    p->reset_share_max = 0.3f;
    p->reset_of_fresh = 0.5f;
}

static int is_post(int kind)
{
    return kind >= CB_OBJ_POST_BLUE_LEFT && kind <= CB_OBJ_POST_YELLOW_RIGHT;
}

/* Sort key: posts and the circle first, then by bearing variance. */
static float obs_rank(const struct cb_loc_obs *o)
{
    return (o->kind <= CB_OBJ_CIRCLE ? -1000.0f : 0.0f) + o->var_b;
}

void cb_loc_observations(const struct cb_world *w, const struct cb_mcl_params *p, struct cb_loc_obs_set *out)
{
    int max_obs = p->max_obs < 1 ? 1 : (p->max_obs > CB_MCL_MAX_OBS ? CB_MCL_MAX_OBS : p->max_obs);
    out->n = 0;
    out->n_posts = 0;
    for (int i = 0; i < w->n_objects && i < CB_MAX_LANDMARKS; i++) {
        const struct cb_object_estimate *o = &w->objects[i];
        if (!o->known || !(o->dist > 0.05f) || !isfinite(o->bearing) || o->var_bearing > p->max_var_bearing)
            continue;
        if (o->kind < 0 || o->kind >= CB_OBJ_KIND_NUM || out->n >= CB_MCL_MAX_OBS || o->frames_unseen > p->max_age)
            continue;
        struct cb_loc_obs *b = &out->obs[out->n++];
        float sd = maxf(p->sd_dist_rel * o->dist, p->sd_dist_min);
        float age = o->frames_unseen > 0 ? (float)o->frames_unseen : 0.0f;
        b->kind = o->kind;
        b->dist = o->dist;
        b->bearing = o->bearing;
        b->ux = cosf(o->bearing);
        b->uy = sinf(o->bearing);
        b->x = o->dist * b->ux;
        b->y = o->dist * b->uy;
        b->var_b = p->sd_bearing * p->sd_bearing + o->var_bearing + age * p->age_var_bearing;
        b->age = o->frames_unseen > 0 ? o->frames_unseen : 0;
        b->var_d = o->dist <= p->max_dist ? sd * sd + o->var_dist + age * p->age_var_dist * o->dist * o->dist : 0.0f;
    }
    /* Keep the max_obs best (insertion sort of at most CB_MCL_MAX_OBS). */
    for (int i = 1; i < out->n; i++) {
        struct cb_loc_obs t = out->obs[i];
        int j = i - 1;
        while (j >= 0 && obs_rank(&out->obs[j]) > obs_rank(&t)) {
            out->obs[j + 1] = out->obs[j];
            j--;
        }
        out->obs[j + 1] = t;
    }
    if (out->n > max_obs)
        out->n = max_obs;
    for (int i = 0; i < out->n; i++) {
        const struct cb_loc_obs *a = &out->obs[i];
        if (is_post(a->kind))
            out->n_posts++;
        for (int j = i + 1; j < out->n; j++) {
            const struct cb_loc_obs *b = &out->obs[j];
            out->pair_dist[i][j] = hypotf(a->x - b->x, a->y - b->y);
            out->pair_inv_var[i][j] = 1.0f / (p->sd_inter * p->sd_inter + a->var_d + b->var_d);
        }
    }
}

float cb_mcl_combine(const struct cb_mcl_params *p, const struct cb_mcl_ext *ext, const float *lik, int n,
                     int n_percepts)
{
    float s = 0.0f;
    if (n <= 0)
        return 1.0f;
    for (int i = 0; i < n; i++)
        s += logf(maxf(lik[i], 1e-30f));
    if (ext->count_scaling)
        return expf(s / (float)n) * (1.0f - expf(-(float)n_percepts / p->count_scale));
    return expf(s);
}

/* What one likelihood evaluation needs, prepared once per weighing: the map
 * by kind, the pose-independent inter-percept terms and the list of the
 * pose-dependent pairs (those with a corner, at most max_pairs). */
struct prep {
    int n_kind[CB_OBJ_KIND_NUM];
    struct cb_vec2 pos[CB_OBJ_KIND_NUM][CB_FIELD_MAX_LANDMARKS];
    float log_floor;
    float swap_cost;   /* -2 log(post_swap): error added when a post is taken for its partner; 0: off */
    float const_sum;
    int const_terms;
    int pairs[CB_MCL_MAX_PAIRS][2];
    int n_pairs;
};

static int is_corner_kind(int kind)
{
    return kind == CB_OBJ_CORNER_L || kind == CB_OBJ_CORNER_T;
}

static void prepare(const struct cb_mcl_params *p, const struct cb_mcl_ext *ext, const struct cb_landmark_map *map,
                    const struct cb_loc_obs_set *obs, float extra_xy, struct prep *q)
{
    memset(q->n_kind, 0, sizeof q->n_kind);
    for (int i = 0; i < map->n_landmarks; i++) {
        int k = map->landmarks[i].kind;
        if (p->corner_any_kind && is_corner_kind(k))
            k = CB_OBJ_CORNER_L;
        if (k >= 0 && k < CB_OBJ_KIND_NUM && q->n_kind[k] < CB_FIELD_MAX_LANDMARKS)
            q->pos[k][q->n_kind[k]++] = map->landmarks[i].pos;
    }
    if (p->corner_any_kind) {
        /* Vision tells L from T badly and reports the crossings of the centre
         * circle with the halfway line as corners too: every line junction is
         * a candidate for every corner percept. */
        for (int sgn = -1; sgn <= 1; sgn += 2)
            if (q->n_kind[CB_OBJ_CORNER_L] < CB_FIELD_MAX_LANDMARKS)
                q->pos[CB_OBJ_CORNER_L][q->n_kind[CB_OBJ_CORNER_L]++] =
                    cb_vec2_make(0.0f, (float)sgn * cb_field_2008.circle_radius);
        q->n_kind[CB_OBJ_CORNER_T] = q->n_kind[CB_OBJ_CORNER_L];
        memcpy(q->pos[CB_OBJ_CORNER_T], q->pos[CB_OBJ_CORNER_L], sizeof q->pos[0]);
    }
    q->log_floor = logf(p->lik_floor);
    q->swap_cost = p->post_swap > 0.0f ? -2.0f * logf(p->post_swap) : 0.0f;
    q->const_sum = 0.0f;
    q->const_terms = 0;
    q->n_pairs = 0;
    if (!ext->inter_percept)
        return;
    for (int i = 0; i < obs->n; i++) {
        const struct cb_loc_obs *a = &obs->obs[i];
        if (a->var_d <= 0.0f || q->n_kind[a->kind] == 0)
            continue;
        for (int j = i + 1; j < obs->n; j++) {
            const struct cb_loc_obs *b = &obs->obs[j];
            if (b->var_d <= 0.0f || q->n_kind[b->kind] == 0)
                continue;
            if (!is_corner_kind(a->kind) && !is_corner_kind(b->kind)) {
                struct cb_vec2 d = cb_vec2_sub(q->pos[a->kind][0], q->pos[b->kind][0]);
                float dd = obs->pair_dist[i][j] - cb_vec2_norm(d);
                float iv = 1.0f / (1.0f / obs->pair_inv_var[i][j] + 2.0f * extra_xy * extra_xy);
                q->const_sum += maxf(-0.5f * dd * dd * iv, q->log_floor);
                q->const_terms++;
            } else if (q->n_pairs < p->max_pairs && q->n_pairs < CB_MCL_MAX_PAIRS) {
                q->pairs[q->n_pairs][0] = i;
                q->pairs[q->n_pairs][1] = j;
                q->n_pairs++;
            }
        }
    }
}

/* Squared Mahalanobis error of percept o against landmark l from pose (c, s:
 * its cos and sin), with the extra model widening of R-MCL's cells. */
static float term_error(const struct cb_loc_obs *o, const struct cb_vec2 *l, struct cb_pose2d pose, float c, float s,
                        float extra_xy, float extra_theta)
{
    float dx = l->x - pose.x, dy = l->y - pose.y;
    float rx = c * dx + s * dy, ry = -s * dx + c * dy; /* landmark in the robot frame */
    float ed = sqrtf(rx * rx + ry * ry);
    float r = maxf(ed, 0.3f);
    float vb = o->var_b + extra_theta * extra_theta + (extra_xy / r) * (extra_xy / r);
    /* sin of the bearing error from the cross product of the two directions;
     * behind the robot it is the floor's business. */
    float cr = (o->ux * ry - o->uy * rx) / maxf(ed, 1e-6f);
    float e = (o->ux * rx + o->uy * ry) > 0.0f ? cr * cr / vb : 1e9f;
    if (o->var_d > 0.0f) {
        float dd = o->dist - ed;
        e += dd * dd / (o->var_d + extra_xy * extra_xy);
    }
    return e;
}

/* Returns the log-likelihood (the sum of the terms); writes the log of the
 * particle's confidence into *conf (the same, or with count_scaling the log
 * of the geometric mean times g(n)). */
static float log_likelihood(const struct prep *q, const struct cb_mcl_ext *ext, const struct cb_loc_obs_set *obs,
                            struct cb_pose2d pose, float extra_xy, float extra_theta, float count_scale,
                            float *conf)
{
    const struct cb_vec2 *assoc[CB_MCL_MAX_OBS];
    float c = cosf(pose.theta), s = sinf(pose.theta);
    float sum = 0.0f;
    int terms = 0, percepts = 0;
    *conf = 0.0f;
    if (obs->n <= 0)
        return 0.0f;
    for (int i = 0; i < obs->n; i++) {
        const struct cb_loc_obs *o = &obs->obs[i];
        int nk = q->n_kind[o->kind];
        const struct cb_vec2 *l = nk > 0 ? &q->pos[o->kind][0] : NULL;
        if (nk > 1) { /* a corner: the nearest map corner of its kind */
            float fx = pose.x + c * o->x - s * o->y, fy = pose.y + s * o->x + c * o->y;
            float best = 1e30f;
            for (int k = 0; k < nk; k++) {
                float dx = q->pos[o->kind][k].x - fx, dy = q->pos[o->kind][k].y - fy;
                float d = dx * dx + dy * dy;
                if (d < best) {
                    best = d;
                    l = &q->pos[o->kind][k];
                }
            }
        }
        assoc[i] = l;
        if (!l)
            continue;
        float e = term_error(o, l, pose, c, s, extra_xy, extra_theta);
        if (q->swap_cost > 0.0f && is_post(o->kind) && q->n_kind[o->kind ^ 1] > 0) {
            /* Vision may have told left from right wrongly: the other post of
             * the goal, at the cost of that mistake's probability. */
            float e_swap = term_error(o, &q->pos[o->kind ^ 1][0], pose, c, s, extra_xy, extra_theta) + q->swap_cost;
            e = e_swap < e ? e_swap : e;
        }
        sum += maxf(-0.5f * e, q->log_floor);
        terms++;
        percepts++;
    }
    sum += q->const_sum;
    terms += q->const_terms;
    for (int k = 0; k < q->n_pairs; k++) {
        int i = q->pairs[k][0], j = q->pairs[k][1];
        if (!assoc[i] || !assoc[j] || assoc[i] == assoc[j])
            continue;
        float mx = assoc[i]->x - assoc[j]->x, my = assoc[i]->y - assoc[j]->y;
        float dd = obs->pair_dist[i][j] - sqrtf(mx * mx + my * my);
        float iv = extra_xy > 0.0f ? 1.0f / (1.0f / obs->pair_inv_var[i][j] + 2.0f * extra_xy * extra_xy)
                                   : obs->pair_inv_var[i][j];
        sum += maxf(-0.5f * dd * dd * iv, q->log_floor);
        terms++;
    }
    if (terms == 0)
        return 0.0f;
    *conf = ext->count_scaling ? sum / (float)terms + logf(1.0f - expf(-(float)percepts / count_scale)) : sum;
    return sum;
}

float cb_mcl_log_likelihood(const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                            const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs,
                            struct cb_pose2d pose, float extra_xy, float extra_theta)
{
    struct prep q;
    float conf;
    prepare(p, ext, map, obs, extra_xy, &q);
    (void)log_likelihood(&q, ext, obs, pose, extra_xy, extra_theta, p->count_scale, &conf);
    return conf;
}

/* Many poses at once (R-MCL's cells, the particles): out[i] for poses[i]. */
void cb_mcl_log_likelihoods(const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                            const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs,
                            const struct cb_pose2d *poses, int n, float extra_xy, float extra_theta, float *out)
{
    struct prep q;
    float conf;
    prepare(p, ext, map, obs, extra_xy, &q);
    for (int i = 0; i < n; i++)
        out[i] = log_likelihood(&q, ext, obs, poses[i], extra_xy, extra_theta, p->count_scale, &conf);
}

void cb_mcl_resample_low_variance(const struct cb_mcl_particle *in, int n_in, struct cb_mcl_particle *out,
                                  int n_out, struct cb_rng *rng)
{
    double total = 0.0;
    if (n_in <= 0 || n_out <= 0)
        return;
    for (int i = 0; i < n_in; i++)
        total += in[i].w > 0.0f ? (double)in[i].w : 0.0;
    if (!(total > 0.0)) {
        /* No information: keep the set as it is (cyclically). */
        for (int k = 0; k < n_out; k++) {
            out[k] = in[k % n_in];
            out[k].w = 1.0f / (float)n_out;
        }
        return;
    }
    double step = total / n_out;
    double u = (double)cb_rng_uniform(rng) * step;
    double c = in[0].w > 0.0f ? (double)in[0].w : 0.0;
    int i = 0;
    for (int k = 0; k < n_out; k++) {
        double target = u + k * step;
        while (target > c && i < n_in - 1) {
            i++;
            c += in[i].w > 0.0f ? (double)in[i].w : 0.0;
        }
        out[k] = in[i];
        out[k].w = 1.0f / (float)n_out;
    }
}

struct bounds {
    float x0, x1, y0, y1;
};

static struct bounds field_bounds(const struct cb_mcl_params *p)
{
    struct bounds b;
    b.x1 = cb_field_2008.length / 2.0f + p->field_margin;
    b.y1 = cb_field_2008.width / 2.0f + p->field_margin;
    b.x0 = -b.x1;
    b.y0 = -b.y1;
    return b;
}

static int particle_count(const struct cb_mcl_params *p)
{
    if (p->n_particles < 1)
        return 1;
    return p->n_particles > CB_MAX_PARTICLES ? CB_MAX_PARTICLES : p->n_particles;
}

static void set_particle(struct cb_mcl_particle *q, struct cb_pose2d pose, float w)
{
    q->x = pose.x;
    q->y = pose.y;
    q->theta = cb_angle_normalize(pose.theta);
    q->w = w;
    q->lik = 0.0f;
}

static struct cb_pose2d uniform_pose(const struct bounds *b, struct cb_rng *rng)
{
    return cb_pose2d_make(cb_rng_range(rng, b->x0, b->x1), cb_rng_range(rng, b->y0, b->y1),
                          cb_rng_range(rng, -CB_PI, CB_PI));
}

void cb_mcl_init_uniform(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_rng *rng)
{
    struct bounds b = field_bounds(p);
    memset(m, 0, sizeof *m);
    m->n = particle_count(p);
    for (int i = 0; i < m->n; i++)
        set_particle(&m->p[i], uniform_pose(&b, rng), 1.0f / (float)m->n);
}

void cb_mcl_init_around(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_pose2d pose, float sd_xy,
                        float sd_theta, struct cb_rng *rng)
{
    memset(m, 0, sizeof *m);
    m->n = particle_count(p);
    for (int i = 0; i < m->n; i++) {
        struct cb_pose2d q = cb_pose2d_make(cb_rng_gaussian(rng, pose.x, sd_xy), cb_rng_gaussian(rng, pose.y, sd_xy),
                                            cb_rng_gaussian(rng, pose.theta, sd_theta));
        set_particle(&m->p[i], q, 1.0f / (float)m->n);
    }
    m->valid = 1;
    m->estimate = pose;
}

static float clampf(float v, float lo, float hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

void cb_mcl_predict(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_pose2d step, struct cb_rng *rng)
{
    struct bounds b = field_bounds(p);
    float sd_t = p->odo_trans_min + p->odo_trans_rel * hypotf(step.x, step.y);
    float sd_r = p->odo_rot_min + p->odo_rot_rel * fabsf(step.theta);
    for (int i = 0; i < m->n; i++) {
        struct cb_mcl_particle *q = &m->p[i];
        float dx = step.x + cb_rng_gaussian(rng, 0.0f, sd_t);
        float dy = step.y + cb_rng_gaussian(rng, 0.0f, sd_t);
        float dt = step.theta + cb_rng_gaussian(rng, 0.0f, sd_r);
        float c = cosf(q->theta), s = sinf(q->theta);
        q->x = clampf(q->x + c * dx - s * dy, b.x0, b.x1);
        q->y = clampf(q->y + s * dx + c * dy, b.y0, b.y1);
        q->theta = cb_angle_normalize(q->theta + dt);
    }
    if (m->valid)
        m->estimate = cb_pose2d_compose(m->estimate, step);
}

void cb_mcl_weigh(struct cb_mcl *m, const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                  const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs)
{
    struct prep q;
    float best = -1e30f;
    double total = 0.0;
    prepare(p, ext, map, obs, 0.0f, &q);
    for (int i = 0; i < m->n; i++) {
        struct cb_mcl_particle *r = &m->p[i];
        float conf;
        float ll = log_likelihood(&q, ext, obs, cb_pose2d_make(r->x, r->y, r->theta), 0.0f, 0.0f, p->count_scale, &conf);
        m->scratch[i] = ll;
        r->lik = expf(conf);
        if (ll > best)
            best = ll;
    }
    for (int i = 0; i < m->n; i++) {
        struct cb_mcl_particle *r = &m->p[i];
        r->w = expf(p->obs_power * (m->scratch[i] - best));
        total += r->w;
    }
    double lik_sum = 0.0;
    for (int i = 0; i < m->n; i++) {
        m->p[i].w = (float)(m->p[i].w / total);
        lik_sum += m->p[i].lik;
    }
    /* Augmented MCL (Thrun et al.): a short-term average of the fit below the
     * long-term one means the percepts stopped agreeing with the particles. */
    m->lik_mean = m->n > 0 ? (float)(lik_sum / m->n) : 0.0f;
    if (!(m->w_slow > 0.0f)) {
        m->w_slow = m->lik_mean;
        m->w_fast = m->lik_mean;
    } else {
        m->w_slow += p->reset_alpha_slow * (m->lik_mean - m->w_slow);
        m->w_fast += p->reset_alpha_fast * (m->lik_mean - m->w_fast);
    }
}

float cb_mcl_reset_share(const struct cb_mcl *m, const struct cb_mcl_params *p)
{
    if (!(m->w_slow > 0.0f))
        return 0.0f;
    return clampf(1.0f - m->w_fast / m->w_slow, 0.0f, p->reset_share_max);
}

/* The k-th largest of a[0..n) (k from 0), reordering a (quickselect). */
static float kth_largest(float *a, int n, int k)
{
    int lo = 0, hi = n - 1;
    while (lo < hi) {
        float pivot = a[(lo + hi) / 2];
        int i = lo, j = hi;
        while (i <= j) {
            while (a[i] > pivot)
                i++;
            while (a[j] < pivot)
                j--;
            if (i <= j) {
                float t = a[i];
                a[i] = a[j];
                a[j] = t;
                i++;
                j--;
            }
        }
        if (k <= j)
            hi = j;
        else if (k >= i)
            lo = i;
        else
            return a[k];
    }
    return a[k];
}

/* Mean, covariance and mean likelihood of the particles with lik >= threshold
 * within the gate of seed, and the posterior mass (sum of w of every particle
 * within the gate) into *mass. Returns the count. */
static int subset_mean(struct cb_mcl *m, const struct cb_mcl_params *p, float threshold, struct cb_pose2d seed,
                       struct cb_pose2d *mean, float *conf, float cov[9], float *mass)
{
    double sw = 0, sx = 0, sy = 0, sc = 0, ss = 0, sl = 0, sm = 0;
    int count = 0;
    float g2 = p->best_gate * p->best_gate;
    for (int i = 0; i < m->n; i++) {
        const struct cb_mcl_particle *q = &m->p[i];
        float dx = q->x - seed.x, dy = q->y - seed.y;
        if (dx * dx + dy * dy > g2 || fabsf(cb_angle_diff(q->theta, seed.theta)) > p->best_gate_theta)
            continue;
        sm += q->w;
        if (q->lik < threshold || q->lik <= 0.0f)
            continue;
        sw += q->lik;
        sx += q->lik * q->x;
        sy += q->lik * q->y;
        sc += q->lik * cosf(q->theta);
        ss += q->lik * sinf(q->theta);
        sl += q->lik;
        count++;
    }
    *mass = (float)sm;
    if (count == 0 || !(sw > 0.0))
        return 0;
    *mean = cb_pose2d_make((float)(sx / sw), (float)(sy / sw), (float)atan2(ss, sc));
    *conf = (float)(sl / count);
    double c[9] = {0};
    for (int i = 0; i < m->n; i++) {
        const struct cb_mcl_particle *q = &m->p[i];
        if (q->lik < threshold || q->lik <= 0.0f)
            continue;
        float dx = q->x - seed.x, dy = q->y - seed.y;
        if (dx * dx + dy * dy > g2 || fabsf(cb_angle_diff(q->theta, seed.theta)) > p->best_gate_theta)
            continue;
        double e[3] = {q->x - mean->x, q->y - mean->y, cb_angle_diff(q->theta, mean->theta)};
        for (int r = 0; r < 3; r++)
            for (int k = 0; k < 3; k++)
                c[r * 3 + k] += q->lik * e[r] * e[k];
    }
    for (int r = 0; r < 9; r++)
        cov[r] = (float)(c[r] / sw);
    return count;
}

/* Whether the other cluster at mean_b has now beaten the previous estimate's
 * for switch_steps steps in a row (near where it was the step before); counts
 * this step. Without a previous estimate it wins at once. */
static int challenger_persists(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_pose2d mean_b, int have_prev)
{
    if (!have_prev)
        return 1;
    float dx = mean_b.x - m->challenger.x, dy = mean_b.y - m->challenger.y;
    int near = dx * dx + dy * dy <= p->best_gate * p->best_gate &&
               fabsf(cb_angle_diff(mean_b.theta, m->challenger.theta)) <= p->best_gate_theta;
    m->challenger_steps = m->challenger_steps > 0 && near ? m->challenger_steps + 1 : 1;
    m->challenger = mean_b;
    if (m->challenger_steps < p->switch_steps)
        return 0;
    m->challenger_steps = 0;
    return 1;
}

/* The estimate moved by track_gain of the way to the cluster's mean: the
 * mean of the best subset wanders along the ridges of a weak geometry (three
 * percepts in one direction, a fast turn spreading the particles) while the
 * odometry-moved estimate does not. */
static struct cb_pose2d track(struct cb_pose2d from, struct cb_pose2d to, float gain)
{
    float g = clampf(gain, 0.0f, 1.0f);
    return cb_pose2d_make(from.x + g * (to.x - from.x), from.y + g * (to.y - from.y),
                          cb_angle_normalize(from.theta + g * cb_angle_diff(to.theta, from.theta)));
}

void cb_mcl_estimate(struct cb_mcl *m, const struct cb_mcl_params *p, int keep_previous)
{
    int best = 0;
    for (int i = 0; i < m->n; i++) {
        m->scratch[i] = m->p[i].lik;
        if (m->p[i].lik > m->p[best].lik)
            best = i;
    }
    if (m->n <= 0 || m->p[best].lik <= 0.0f)
        return;
    int k = (int)(p->best_share * (float)m->n);
    k = k < 1 ? 1 : (k > m->n ? m->n : k);
    float threshold = kth_largest(m->scratch, m->n, k - 1);
    struct cb_pose2d mean;
    float conf = 0.0f, cov[9], mass = 0.0f;
    int got = 0;
    if (m->valid)
        got = subset_mean(m, p, threshold, m->estimate, &mean, &conf, cov, &mass);
    int tracked = got;
    if (!got && keep_previous && m->valid && p->switch_needs_post) {
        /* Lines alone (a corner of the wrong kind, the circle) support no
         * other cluster against the estimate: it keeps its odometry. */
        m->challenger_steps = 0;
        m->confidence *= p->conf_decay;
        return;
    }
    if (!keep_previous || !got) {
        /* Hysteresis on the posterior mass, not on one particle's fit: a few
         * fresh particles that happen to fit the (ambiguous) corners better
         * than the established cluster must not move the estimate across the
         * field; a better cluster first grows by resampling until it holds
         * more of the weight. A kidnap makes the old cluster's mass collapse. */
        const struct cb_mcl_particle *b = &m->p[best];
        struct cb_pose2d mean_b;
        float conf_b, cov_b[9], mass_b = 0.0f;
        int better = subset_mean(m, p, threshold, cb_pose2d_make(b->x, b->y, b->theta), &mean_b, &conf_b, cov_b,
                                 &mass_b) &&
                     (!got || mass < p->switch_ratio * mass_b);
        if (!better)
            m->challenger_steps = 0;
        else if (challenger_persists(m, p, mean_b, got)) {
            mean = mean_b;
            conf = conf_b;
            memcpy(cov, cov_b, sizeof cov);
            got = 1;
            tracked = 0;
        }
    }
    if (!got)
        return;
    if (tracked)
        mean = track(m->estimate, mean, p->track_gain);
    m->estimate = mean;
    m->confidence = clampf(conf, 0.0f, 1.0f);
    memcpy(m->cov, cov, sizeof cov);
    m->valid = 1;
}

static struct cb_pose2d window_pose(struct cb_pose2d centre, float h, float ht, const struct bounds *b,
                                    struct cb_rng *rng)
{
    float x0 = maxf(centre.x - h, b->x0), x1 = fminf(centre.x + h, b->x1);
    float y0 = maxf(centre.y - h, b->y0), y1 = fminf(centre.y + h, b->y1);
    if (x1 <= x0)
        x0 = b->x0, x1 = b->x1;
    if (y1 <= y0)
        y0 = b->y0, y1 = b->y1;
    return cb_pose2d_make(cb_rng_range(rng, x0, x1), cb_rng_range(rng, y0, y1),
                          centre.theta + cb_rng_range(rng, -ht, ht));
}

void cb_mcl_resample(struct cb_mcl *m, const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                     const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs, struct cb_rng *rng, cb_mcl_sampler sampler,
                     const void *sampler_ctx)
{
    struct bounds b = field_bounds(p);
    int n = particle_count(p);
    float keep = 1.0f - p->random_share;
    float conf = maxf(m->confidence, 1e-3f);
    if (ext->adaptive_count && m->valid)
        keep *= clampf(m->confidence / p->keep_full_conf, p->keep_min, 1.0f);
    struct cb_sensor_reset reset;
    int can_reset = cb_sensor_reset_prepare(map, obs, &p->reset, &reset) > 0;
    float aug = can_reset ? cb_mcl_reset_share(m, p) : 0.0f;
    int n_aug = (int)lroundf(aug * (float)n);
    int n_keep = (int)lroundf(keep * (1.0f - aug) * (float)n);
    n_keep = n_keep < 1 ? 1 : (n_keep > n ? n : n_keep);
    cb_mcl_resample_low_variance(m->p, m->n, m->next, n_keep, rng);
    int lines_only = obs->n_posts == 0 && m->valid;
    float h = 1e30f, ht = CB_PI;
    if (ext->adaptive_spread && m->valid) {
        h = maxf(p->spread_k / conf, p->spread_min);
        ht = fminf(p->spread_theta_k / conf, CB_PI);
    }
    if (lines_only) {
        h = fminf(h, p->lines_window);
        ht = fminf(ht, p->lines_window_theta);
    }
    /* Sensor resetting: Augmented MCL's share (the particles have lost the
     * percepts) and reset_of_fresh of the other fresh ones are drawn where the
     * percepts put the robot. */
    int n_reset = can_reset ? n_aug + (int)lroundf(p->reset_of_fresh * (float)(n - n_keep - n_aug)) : 0;
    n_reset = n_reset > n - n_keep ? n - n_keep : n_reset;
    float box[4] = {b.x0, b.x1, b.y0, b.y1};
    for (int k = n_keep; k < n_keep + n_reset; k++) {
        struct cb_pose2d q;
        (void)cb_sensor_reset_sample(&reset, &p->reset, box, rng, &q);
        q.x = clampf(q.x, b.x0, b.x1);
        q.y = clampf(q.y, b.y0, b.y1);
        set_particle(&m->next[k], q, 0.0f);
    }
    m->n_reset = n_reset;
    for (int k = n_keep + n_reset; k < n; k++) {
        struct cb_pose2d q;
        if (lines_only)
            q = window_pose(m->estimate, h, ht, &b, rng);
        else if (sampler)
            q = sampler(sampler_ctx, rng);
        else if (ext->adaptive_spread && m->valid)
            q = window_pose(m->estimate, h, ht, &b, rng);
        else
            q = uniform_pose(&b, rng);
        set_particle(&m->next[k], q, 0.0f);
    }
    for (int k = 0; k < n; k++)
        m->next[k].w = 1.0f / (float)n;
    memcpy(m->p, m->next, (size_t)n * sizeof m->p[0]);
    m->n = n;
}

void cb_mcl_step(struct cb_mcl *m, const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                 const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs, struct cb_pose2d step,
                 struct cb_rng *rng, cb_mcl_sampler sampler, const void *sampler_ctx)
{
    cb_mcl_predict(m, p, step, rng);
    if (obs->n == 0) {
        m->confidence *= p->conf_decay;
        return;
    }
    cb_mcl_weigh(m, p, ext, map, obs);
    cb_mcl_estimate(m, p, obs->n_posts == 0);
    cb_mcl_resample(m, p, ext, map, obs, rng, sampler, sampler_ctx);
}
