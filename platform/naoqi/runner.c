#define _POSIX_C_SOURCE 200809L
#include "runner.h"

#include <errno.h>
#include <sched.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cb/telemetry.h"
#include "cblcm_runner_t.h"
#include "gc_link.h"

void cb_runner_default_params(struct cb_runner_params *p)
{
    p->image_period_us = CB_US_PER_S / 15;
    p->image_poll_us = 2 * CB_US_PER_MS;
    p->motion_period_us = 10 * CB_US_PER_MS;
    p->cognition_watchdog_s = 1.0f;
    p->motion_watchdog_s = 0.1f;
    p->shutdown_s = 0.5f;
    p->stats_period_s = 1.0f;
    p->max_body_errors = 25;
    p->realtime = 0;
}

cb_time_us cb_runner_monotonic_now(void *ctx)
{
    (void)ctx;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (cb_time_us)ts.tv_sec * CB_US_PER_S + ts.tv_nsec / 1000;
}

void cb_runner_monotonic_sleep_until(void *ctx, cb_time_us t)
{
    (void)ctx;
    struct timespec ts;
    ts.tv_sec = (time_t)(t / CB_US_PER_S);
    ts.tv_nsec = (long)(t % CB_US_PER_S) * 1000;
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
}

static cb_time_us now_us(const struct cb_runner *r)
{
    return r->clock.now(r->clock.ctx);
}

static void sleep_for(const struct cb_runner *r, cb_time_us d)
{
    if (d > 0)
        r->clock.sleep_until(r->clock.ctx, now_us(r) + d);
}

int cb_runner_init(struct cb_runner *r, const struct cb_runner_params *params, const struct cb_player_config *config,
                   uint64_t seed, const struct cb_camera_backend *camera, const struct cb_body_backend *body)
{
    memset(r, 0, sizeof *r);
    r->params = *params;
    r->camera = *camera;
    r->body = *body;
    r->clock.now = cb_runner_monotonic_now;
    r->clock.sleep_until = cb_runner_monotonic_sleep_until;
    r->cognition = calloc(1, sizeof *r->cognition);
    r->motion = calloc(1, sizeof *r->motion);
    if (!r->cognition || !r->motion)
        goto fail;
    cb_player_init(r->cognition, config, seed);
    cb_player_init(r->motion, config, seed);
    if (cb_exchange_init(&r->exchange, &r->cognition->exchange.request) != 0)
        goto fail;
    if (pthread_mutex_init(&r->state_lock, NULL) != 0) {
        cb_exchange_destroy(&r->exchange);
        goto fail;
    }
    if (pthread_mutex_init(&r->body_lock, NULL) != 0) {
        pthread_mutex_destroy(&r->state_lock);
        cb_exchange_destroy(&r->exchange);
        goto fail;
    }
    return 0;
fail:
    free(r->cognition);
    free(r->motion);
    r->cognition = r->motion = NULL;
    return -1;
}

void cb_runner_destroy(struct cb_runner *r)
{
    if (!r->cognition)
        return;
    pthread_mutex_destroy(&r->body_lock);
    pthread_mutex_destroy(&r->state_lock);
    cb_exchange_destroy(&r->exchange);
    free(r->cognition);
    free(r->motion);
    r->cognition = r->motion = NULL;
}

static int stopping(struct cb_runner *r)
{
    pthread_mutex_lock(&r->state_lock);
    int s = r->stopping;
    pthread_mutex_unlock(&r->state_lock);
    return s;
}

void cb_runner_request_stop(struct cb_runner *r)
{
    pthread_mutex_lock(&r->state_lock);
    r->stopping = 1;
    if (r->stats.stop == CB_STOP_NONE)
        r->stats.stop = CB_STOP_REQUESTED;
    pthread_mutex_unlock(&r->state_lock);
}

int cb_runner_done(struct cb_runner *r)
{
    pthread_mutex_lock(&r->state_lock);
    int d = r->motion_done;
    pthread_mutex_unlock(&r->state_lock);
    return d;
}

void cb_runner_get_stats(struct cb_runner *r, struct cb_runner_stats *out)
{
    pthread_mutex_lock(&r->state_lock);
    *out = r->stats;
    pthread_mutex_unlock(&r->state_lock);
}

uint64_t cb_runner_deadline_misses(const struct cb_runner_stats *s)
{
    return s->cognition_misses + s->motion_misses;
}

int cb_runner_publish_stats(struct cb_runner *r, cb_time_us now)
{
    if (!r->telemetry)
        return 0;
    struct cb_runner_stats s;
    cb_runner_get_stats(r, &s);
    cblcm_runner_t m;
    memset(&m, 0, sizeof m);
    m.team = r->cognition->robot.team_number;
    m.player = r->cognition->robot.player_number;
    m.stamp_us = now;
    m.motion_cycles = (int64_t)s.motion_cycles;
    m.frames = (int64_t)s.frames;
    m.duplicate_frames = (int64_t)s.duplicate_frames;
    m.fetch_errors = (int64_t)s.fetch_errors;
    m.deadline_misses = (int64_t)cb_runner_deadline_misses(&s);
    m.cognition_misses = (int64_t)s.cognition_misses;
    m.motion_misses = (int64_t)s.motion_misses;
    m.skipped_cycles = (int64_t)s.skipped_cycles;
    m.body_errors = (int64_t)s.body_errors;
    m.cognition_max_us = s.cognition_max_us;
    m.motion_max_us = s.motion_max_us;
    m.watchdog = (int8_t)s.watchdog;
    return CB_TELEMETRY_SEND(r->telemetry, CB_CH_RUNNER, cblcm_runner_t, &m);
}

/* ---------------------------------------------------------------- image thread */

int cb_runner_image_cycle(struct cb_runner *r)
{
    struct cb_image img;
    memset(&img, 0, sizeof img);
    /* Figure 2.4, lines 4-8: fetch until the frame is a new one. */
    for (;;) {
        if (stopping(r))
            return 0;
        int rc = r->camera.fetch(r->camera.ctx, &img);
        int fresh = rc == 0 && (!r->have_frame || img.frame != r->last_frame);
        if (fresh)
            break;
        pthread_mutex_lock(&r->state_lock);
        if (rc != 0)
            r->stats.fetch_errors++;
        else
            r->stats.duplicate_frames++;
        r->stats.polls++;
        pthread_mutex_unlock(&r->state_lock);
        sleep_for(r, r->params.image_poll_us);
    }
    r->last_frame = img.frame;
    r->have_frame = 1;

    /* Lines 9-11: process. */
    cb_time_us b = now_us(r);
    struct cb_player *p = r->cognition;
    cb_exchange_get_motion(&r->exchange, &p->exchange.odometry, &p->exchange.status);
    struct cb_sensors sensors;
    int have_sensors = cb_exchange_sensors_at(&r->exchange, img.stamp, &sensors) == 0;
    if (r->gc)
        cb_gc_link_cycle(r->gc, p, b); /* the game state for this cycle, the return packet when due */
    cb_player_cognition(p, &img, have_sensors ? &sensors : NULL, b);
    if (r->hook)
        r->hook(r->hook_ctx, &p->exchange, b, &p->exchange.request);
    cb_exchange_put_request(&r->exchange, &p->exchange.request);
    if (r->telemetry) {
        cb_telemetry_publish_robot(r->telemetry, &p->robot, CB_TELEM_COGNITION);
        if (b >= r->next_stats) {
            cb_runner_publish_stats(r, b);
            r->next_stats = b + cb_time_from_s(r->params.stats_period_s);
        }
    }
    cb_time_us end = now_us(r);
    cb_time_us elapsed = end - b;
    int ontime = elapsed <= r->params.image_period_us;

    pthread_mutex_lock(&r->state_lock);
    r->stats.frames++;
    if (!ontime)
        r->stats.cognition_misses++;
    else
        r->cognition_ontime = end;
    if (elapsed > r->stats.cognition_max_us)
        r->stats.cognition_max_us = elapsed;
    if (ontime)
        r->stats.sleep_us += r->params.image_period_us - elapsed;
    pthread_mutex_unlock(&r->state_lock);

    /* Lines 12-14: sleep the rest of the period. */
    if (ontime)
        sleep_for(r, r->params.image_period_us - elapsed);
    return 1;
}

static void *image_main(void *arg)
{
    struct cb_runner *r = arg;
    while (cb_runner_image_cycle(r)) {
    }
    return NULL;
}

/* ---------------------------------------------------------------- motion thread */

static int body_write(struct cb_runner *r, const struct cb_actuators *act)
{
    pthread_mutex_lock(&r->body_lock);
    int rc = r->body.write(r->body.ctx, act);
    pthread_mutex_unlock(&r->body_lock);
    return rc;
}

static int watchdog_tripped(struct cb_runner *r)
{
    pthread_mutex_lock(&r->state_lock);
    int w = r->stats.watchdog;
    pthread_mutex_unlock(&r->state_lock);
    return w;
}

static void limp(struct cb_actuators *act)
{
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        act->stiffness[j] = 0.0f;
}

/* Waits for the next cycle: the body's own pacing, or the runner's clock. */
static int read_cycle(struct cb_runner *r, cb_time_us *next, struct cb_sensors *s, int *skipped)
{
    *skipped = 0;
    if (!r->body.paced) {
        cb_time_us now = now_us(r);
        if (*next == 0)
            *next = now;
        *next += r->params.motion_period_us;
        if (*next < now) { /* overran: skip the lost ticks */
            cb_time_us lost = (now - *next) / r->params.motion_period_us + 1;
            *skipped = (int)lost;
            *next += lost * r->params.motion_period_us;
        }
        r->clock.sleep_until(r->clock.ctx, *next);
    }
    int extra = 0;
    int rc = r->body.read(r->body.ctx, s, &extra);
    *skipped += extra;
    return rc;
}

static void end_motion(struct cb_runner *r, int stop)
{
    pthread_mutex_lock(&r->state_lock);
    r->stopping = 1;
    if (r->stats.stop == CB_STOP_NONE)
        r->stats.stop = stop;
    r->motion_done = 1;
    pthread_mutex_unlock(&r->state_lock);
}

/* Lowers every stiffness from the last command to 0 over shutdown_s, holding
 * the last targets, then sends one limp command. */
static void shutdown_body(struct cb_runner *r, const struct cb_actuators *last, cb_time_us *next)
{
    cb_time_us period = r->body.paced && r->body.period_us > 0 ? r->body.period_us : r->params.motion_period_us;
    int n = (int)(cb_time_from_s(r->params.shutdown_s) / (period > 0 ? period : 1));
    struct cb_actuators act = *last;
    for (int k = 1; k <= n; k++) {
        struct cb_sensors s;
        int skipped;
        if (read_cycle(r, next, &s, &skipped) != 0)
            break;
        float f = 1.0f - (float)k / (float)n;
        for (int j = 0; j < CB_JOINT_COUNT; j++)
            act.stiffness[j] = last->stiffness[j] * f;
        act.stamp = now_us(r);
        body_write(r, &act);
    }
    limp(&act);
    act.stamp = now_us(r);
    body_write(r, &act);
}

/* The motion's time for a cycle read at clock time t0: a body that paces
 * itself is its own clock (LoLA: exactly one period per map, one more for
 * each skipped map; B-Human likewise runs its motion on a fixed 12 ms), so
 * the walk never sees the scheduling jitter of the read; otherwise t0. The
 * body's time starts at the clock's at the first read and stays with it
 * while the body keeps its period. */
static cb_time_us body_time(const struct cb_runner *r, cb_time_us *body_now, cb_time_us t0, int skipped)
{
    if (!r->body.paced || r->body.period_us <= 0)
        return t0;
    if (*body_now == 0)
        *body_now = t0;
    else
        *body_now += (cb_time_us)(1 + skipped) * r->body.period_us;
    return *body_now;
}

static void *motion_main(void *arg)
{
    struct cb_runner *r = arg;
    struct cb_player *p = r->motion;
    struct cb_actuators act;
    memset(&act, 0, sizeof act);
    cb_time_us next = 0;
    cb_time_us period = r->body.paced && r->body.period_us > 0 ? r->body.period_us : r->params.motion_period_us;
    int errors = 0;
    int stop = CB_STOP_REQUESTED;
    int have_act = 0;
    cb_time_us body_now = 0;
    while (!stopping(r)) {
        struct cb_sensors s;
        int skipped;
        int rc = read_cycle(r, &next, &s, &skipped);
        cb_time_us t0 = now_us(r);
        if (rc == 1) {
            stop = CB_STOP_BODY_CLOSED;
            break;
        }
        if (rc != 0) {
            pthread_mutex_lock(&r->state_lock);
            r->stats.body_errors++;
            pthread_mutex_unlock(&r->state_lock);
            if (++errors >= r->params.max_body_errors) {
                stop = CB_STOP_BODY_ERROR;
                break;
            }
            continue;
        }
        cb_time_us t = body_time(r, &body_now, t0, skipped);
        s.stamp = t;
        cb_exchange_get_request(&r->exchange, &p->exchange.request);
        cb_player_motion(p, &s, t, &act);
        act.stamp = t;
        if (watchdog_tripped(r))
            limp(&act);
        int wrc = body_write(r, &act);
        have_act = 1;
        cb_exchange_put_motion(&r->exchange, &p->exchange.odometry, &p->exchange.status, &s);
        cb_time_us end = now_us(r);
        cb_time_us elapsed = end - t0;
        int ontime = elapsed <= period && skipped == 0 && wrc == 0;
        errors = wrc == 0 ? 0 : errors + 1;
        pthread_mutex_lock(&r->state_lock);
        r->stats.motion_cycles++;
        r->stats.skipped_cycles += (uint64_t)skipped;
        if (wrc != 0)
            r->stats.body_errors++;
        if (!ontime)
            r->stats.motion_misses += 1 + (uint64_t)skipped;
        else
            r->motion_ontime = end;
        r->motion_beat = end;
        if (elapsed > r->stats.motion_max_us)
            r->stats.motion_max_us = elapsed;
        r->last_act = act;
        pthread_mutex_unlock(&r->state_lock);
        if (errors >= r->params.max_body_errors) {
            stop = CB_STOP_BODY_ERROR;
            break;
        }
    }
    if (stop == CB_STOP_REQUESTED && have_act)
        shutdown_body(r, &act, &next);
    end_motion(r, stop);
    return NULL;
}

/* ---------------------------------------------------------------- watchdog */

static void *watchdog_main(void *arg)
{
    struct cb_runner *r = arg;
    cb_time_us cog_limit = r->params.image_period_us + cb_time_from_s(r->params.cognition_watchdog_s);
    cb_time_us period = r->body.paced && r->body.period_us > 0 ? r->body.period_us : r->params.motion_period_us;
    cb_time_us mot_limit = period + cb_time_from_s(r->params.motion_watchdog_s);
    cb_time_us tick = period / 2 > 0 ? period / 2 : 1;
    for (;;) {
        sleep_for(r, tick);
        cb_time_us now = now_us(r);
        pthread_mutex_lock(&r->state_lock);
        if (r->motion_done) {
            pthread_mutex_unlock(&r->state_lock);
            break;
        }
        if (r->stopping) { /* the shutdown lowers the stiffness itself */
            pthread_mutex_unlock(&r->state_lock);
            continue;
        }
        int cog_late = now - r->cognition_ontime > cog_limit;
        int mot_late = now - r->motion_ontime > mot_limit;
        /* The motion thread stuck: it cannot send, so send limp from here. */
        int mot_stuck = now - r->motion_beat > mot_limit;
        if (cog_late || mot_late)
            r->stats.watchdog = 1;
        int send = r->stats.watchdog && mot_stuck;
        struct cb_actuators act = r->last_act;
        pthread_mutex_unlock(&r->state_lock);
        if (send && pthread_mutex_trylock(&r->body_lock) == 0) {
            limp(&act);
            act.stamp = now;
            r->body.write(r->body.ctx, &act);
            pthread_mutex_unlock(&r->body_lock);
            pthread_mutex_lock(&r->state_lock);
            r->stats.watchdog_writes++;
            pthread_mutex_unlock(&r->state_lock);
        }
    }
    return NULL;
}

/* ---------------------------------------------------------------- start, join */

int cb_runner_start(struct cb_runner *r)
{
    cb_time_us now = now_us(r);
    pthread_mutex_lock(&r->state_lock);
    r->cognition_ontime = r->motion_ontime = r->motion_beat = now;
    pthread_mutex_unlock(&r->state_lock);
    if (pthread_create(&r->motion_thread, NULL, motion_main, r) != 0)
        return -1;
    r->threads = 1;
    if (r->params.realtime) {
        struct sched_param sp;
        memset(&sp, 0, sizeof sp);
        sp.sched_priority = sched_get_priority_max(SCHED_FIFO) - 1;
        pthread_setschedparam(r->motion_thread, SCHED_FIFO, &sp); /* best effort */
    }
    if (pthread_create(&r->image_thread, NULL, image_main, r) != 0) {
        cb_runner_request_stop(r);
        pthread_join(r->motion_thread, NULL);
        r->threads = 0;
        return -1;
    }
    r->threads = 2;
    if (pthread_create(&r->watchdog_thread, NULL, watchdog_main, r) != 0) {
        cb_runner_request_stop(r);
        cb_runner_join(r);
        return -1;
    }
    r->threads = 3;
    return 0;
}

void cb_runner_join(struct cb_runner *r)
{
    if (r->threads >= 1)
        pthread_join(r->motion_thread, NULL);
    /* The motion thread ends the run (stop or body gone): the image thread follows. */
    cb_runner_request_stop(r);
    if (r->threads >= 2)
        pthread_join(r->image_thread, NULL);
    if (r->threads >= 3)
        pthread_join(r->watchdog_thread, NULL);
    r->threads = 0;
}

/* ---------------------------------------------------------------- null camera */

static int null_fetch(void *ctx, struct cb_image *img)
{
    struct cb_null_camera *c = ctx;
    cb_time_us now = cb_runner_monotonic_now(NULL);
    if (c->start == 0)
        c->start = now;
    cb_time_us k = (now - c->start) / c->period_us;
    memset(img, 0, sizeof *img);
    img->yuyv = NULL;
    img->width = c->width;
    img->height = c->height;
    img->frame = (uint32_t)k + 1;
    img->stamp = c->start + k * c->period_us;
    return 0;
}

void cb_null_camera_init(struct cb_null_camera *c, cb_time_us period_us)
{
    c->start = 0;
    c->period_us = period_us > 0 ? period_us : CB_US_PER_S / 15;
    c->width = 320;
    c->height = 240;
}

void cb_null_camera_backend(struct cb_null_camera *c, struct cb_camera_backend *out)
{
    out->ctx = c;
    out->fetch = null_fetch;
}
