/* The robot runner: the two threads of the report's §2.3.5 around one
 * robot's core.
 *
 *   image thread   the image-fetching algorithm of Figure 2.4: fetch; while
 *                  the frame is the one already seen, sleep poll (2 ms) and
 *                  fetch again; process (cb_player_cognition); sleep the rest
 *                  of image_period (1/15 s);
 *   motion thread  at the actuator rate (paced by the body, LoLA's 12 ms, or
 *                  by the runner's own clock): read sensors, cb_player_motion,
 *                  always send the newest servo commands; a body that paces
 *                  itself is also the motion's clock (one period per cycle,
 *                  skipped cycles included), so read jitter never reaches
 *                  the walk; deadlines and the watchdog stay on the clock;
 *   watchdog       every stiffness to 0 when cognition or motion has missed
 *                  its deadline for longer than its watchdog time.
 *
 * They meet only in the exchange (exchange.h, Figure 2.5): motion request
 * down, odometry, motion status and sensors up. cb_player keeps both halves of
 * a robot in one struct and each entry reads and writes p->exchange, so the
 * runner gives each thread its own cb_player (the same config and seed): the
 * image thread only ever calls cb_player_cognition on `cognition`, the motion
 * thread only cb_player_motion on `motion`, and p->exchange of each is that
 * thread's private view, filled from the guarded exchange before each call
 * and copied out after it. No memory is shared but the exchange and the
 * runner's counters (state_lock).
 *
 * Camera and body sit behind small backends (function pointers) so tests can
 * script them; lola.h is the Nao V6 body. */
#ifndef CB_NAOQI_RUNNER_H
#define CB_NAOQI_RUNNER_H

#include <pthread.h>
#include <stdint.h>

#include "cb/image.h"
#include "cb/player.h"
#include "cb/sensors.h"
#include "exchange.h"

struct cb_telemetry_out;
struct cb_gc_link;

/* Time source; the default is CLOCK_MONOTONIC. A test may script it for a
 * single-threaded cb_runner_image_cycle. */
struct cb_runner_clock {
    void *ctx;
    cb_time_us (*now)(void *ctx);
    void (*sleep_until)(void *ctx, cb_time_us t);
};

struct cb_camera_backend {
    void *ctx;
    /* Writes the newest frame the driver holds into img (pixels valid until
     * the next fetch); the same frame again has the same img->frame. Returns
     * 0, or -1 when there is none (counted, and polled again). */
    int (*fetch)(void *ctx, struct cb_image *img);
};

struct cb_body_backend {
    void *ctx;
    int paced;            /* read blocks until the body's next cycle (LoLA) */
    cb_time_us period_us; /* the body's cycle */
    /* Reads one cycle's sensors. *skipped: cycles the body ran since the last
     * read that were never answered (0 normally). Returns 0, 1 when the body
     * closed (a clean end), or -1 on error. */
    int (*read)(void *ctx, struct cb_sensors *s, int *skipped);
    /* Sends one cycle's commands. Returns 0 or -1. */
    int (*write)(void *ctx, const struct cb_actuators *act);
};

struct cb_runner_params {
    cb_time_us image_period_us;  /* Figure 2.4's 1000/15 ms */
    cb_time_us image_poll_us;    /* Figure 2.4's 2 ms */
    cb_time_us motion_period_us; /* for a body that does not pace itself */
    float cognition_watchdog_s;  /* late this long: every stiffness 0 */
    float motion_watchdog_s;
    float shutdown_s;            /* stiffness lowered to 0 over this on stop */
    float stats_period_s;        /* CB_RUNNER telemetry period */
    int max_body_errors;         /* consecutive read/write errors before stopping */
    int realtime;                /* try SCHED_FIFO for the motion thread */
};

enum cb_runner_stop { CB_STOP_NONE, CB_STOP_REQUESTED, CB_STOP_BODY_CLOSED, CB_STOP_BODY_ERROR };

struct cb_runner_stats {
    uint64_t motion_cycles;     /* sensor reads answered */
    uint64_t frames;            /* camera frames processed */
    uint64_t duplicate_frames;  /* fetches that returned the frame already seen */
    uint64_t fetch_errors;
    uint64_t cognition_misses;  /* frames whose processing took longer than image_period */
    uint64_t motion_misses;     /* cycles answered late, plus cycles skipped */
    uint64_t skipped_cycles;    /* body cycles never answered */
    uint64_t body_errors;
    uint64_t watchdog_writes;   /* limp commands the watchdog sent itself */
    cb_time_us cognition_max_us;
    cb_time_us motion_max_us;
    cb_time_us sleep_us;        /* image thread: total time slept after processing */
    uint64_t polls;             /* image thread: 2 ms sleeps waiting for a new frame */
    int watchdog;               /* 1 once tripped (latched) */
    int stop;                   /* enum cb_runner_stop */
};

/* Hook on the image thread after cb_player_cognition: may replace the motion
 * request (a scripted task) from the cognition view (odometry, status). */
typedef void (*cb_runner_request_hook)(void *ctx, const struct cb_exchange *view, cb_time_us now,
                                       struct cb_motion_request *req);

struct cb_runner {
    struct cb_runner_params params;
    struct cb_player *cognition; /* the image thread's */
    struct cb_player *motion;    /* the motion thread's */
    struct cb_camera_backend camera;
    struct cb_body_backend body;
    struct cb_runner_clock clock;
    struct cb_telemetry_out *telemetry; /* image thread only; NULL: none */
    struct cb_gc_link *gc;       /* image thread only: the GameController link; NULL: none */
    cb_runner_request_hook hook;
    void *hook_ctx;
    struct cb_runner_exchange exchange;

    pthread_mutex_t state_lock; /* guards everything below to body_lock */
    struct cb_runner_stats stats;
    int stopping;
    int motion_done;
    cb_time_us cognition_ontime; /* end of the last cognition cycle within its deadline */
    cb_time_us motion_ontime;
    cb_time_us motion_beat;      /* end of the last motion cycle */
    struct cb_actuators last_act;

    pthread_mutex_t body_lock;   /* body->write: motion thread, watchdog */

    /* image thread only */
    uint32_t last_frame;
    int have_frame;
    cb_time_us next_stats;

    pthread_t image_thread, motion_thread, watchdog_thread;
    int threads;                 /* threads started */
};

void cb_runner_default_params(struct cb_runner_params *p);

/* Sets up r (players allocated, exchange, locks) with the CLOCK_MONOTONIC
 * clock. Returns 0, or -1 when out of memory or a lock failed. */
int cb_runner_init(struct cb_runner *r, const struct cb_runner_params *params, const struct cb_player_config *config,
                   uint64_t seed, const struct cb_camera_backend *camera, const struct cb_body_backend *body);
/* Starts the image, motion and watchdog threads. Returns 0 or -1. */
int cb_runner_start(struct cb_runner *r);
/* Asks the threads to stop: the motion thread lowers every stiffness to 0
 * over shutdown_s first. Safe from any thread (not from a signal handler). */
void cb_runner_request_stop(struct cb_runner *r);
/* 1 once the motion thread has ended (stopped, or the body closed or failed). */
int cb_runner_done(struct cb_runner *r);
/* Waits for the threads. */
void cb_runner_join(struct cb_runner *r);
void cb_runner_get_stats(struct cb_runner *r, struct cb_runner_stats *out);
/* deadline_misses as printed: cognition and motion misses. */
uint64_t cb_runner_deadline_misses(const struct cb_runner_stats *s);
/* Publishes the counters on CB_RUNNER (when r->telemetry is set). */
int cb_runner_publish_stats(struct cb_runner *r, cb_time_us now);
/* Frees what init took; the threads must have been joined. */
void cb_runner_destroy(struct cb_runner *r);

/* One pass of Figure 2.4 on the calling thread: waits for a new frame,
 * processes it, sleeps the rest of the period. Returns 1 when a frame was
 * processed, 0 when stopping. The image thread is this in a loop. */
int cb_runner_image_cycle(struct cb_runner *r);

/* The default clock. */
cb_time_us cb_runner_monotonic_now(void *ctx);
void cb_runner_monotonic_sleep_until(void *ctx, cb_time_us t);

/* A camera without pixels for a body without one (LoLA has no camera): a
 * new empty frame (yuyv NULL) every period_us, as a 15 fps driver would. */
struct cb_null_camera {
    cb_time_us start;
    cb_time_us period_us;
    int width, height;
};
void cb_null_camera_init(struct cb_null_camera *c, cb_time_us period_us);
void cb_null_camera_backend(struct cb_null_camera *c, struct cb_camera_backend *out);

#define CB_CH_RUNNER "CB_RUNNER"

#endif
