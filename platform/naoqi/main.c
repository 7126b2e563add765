/* cerberus-robot: the robot runner (runner.h) on a body backend.
 *   cerberus-robot --backend lola --socket PATH [--config DIR] [--duration S] ...
 * Stops on SIGINT/SIGTERM (every stiffness lowered to 0 first), after
 * --duration, or when the body closes; then prints
 *   robot: cycles=N deadline_misses=N frames=N duplicate_frames=N ... */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cb/config.h"
#include "cb/player.h"
#include "cb/telemetry.h"
#include "gc_link.h"
#include "lola.h"
#include "runner.h"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: cerberus-robot --backend lola [--socket PATH] [options]\n"
            "Runs one robot's core on a body: an image thread (the camera loop of the\n"
            "report's Figure 2.4), a motion thread at the body's rate, a watchdog.\n"
            "  --backend NAME         lola (Nao V6 LoLA; also cerberus-sim --lola PATH)\n"
            "  --socket PATH          LoLA's socket (default " CB_LOLA_SOCKET ")\n"
            "  --config DIR           player configuration directory (default: built-in defaults)\n"
            "  --duration S           stop after S seconds (default: until SIGINT/SIGTERM or the body closes)\n"
            "  --seed N               random seed (default 1)\n"
            "  --lcm URL              publish telemetry (CB_RUNNER, cognition) on this LCM URL\n"
            "  --gc-port N            GameController UDP port: its packets in, return packets out\n"
            "                         (default 3838; 0: no GameController link)\n"
            "  --walk M               scripted task instead of the planner's request: stand,\n"
            "                         walk M metres forward by odometry, stand\n"
            "  --cognition-watchdog S every stiffness 0 when cognition is late this long (default 1)\n"
            "  --motion-watchdog S    the same for motion (default 0.1)\n"
            "  --shutdown S           time to lower the stiffness on stop (default 0.5)\n"
            "  --realtime             SCHED_FIFO for the motion thread (best effort)\n"
            "  --help\n"
            "Prints: robot: cycles=... deadline_misses=... frames=... duplicate_frames=...\n"
            "Exit: 0 stopped, 1 runtime error, 2 bad arguments.\n");
}

static int bad(const char *msg, const char *arg)
{
    fprintf(stderr, "cerberus-robot: %s%s%s (see --help)\n", msg, arg ? ": " : "", arg ? arg : "");
    return 2;
}

static int parse_double(const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || errno != 0 || !(v >= lo && v <= hi))
        return -1;
    *out = v;
    return 0;
}

/* --walk: stand until the stand is reached, walk forward by odometry, stand. */
struct walk_task {
    float distance;
    int phase; /* 0 standing up, 1 walking, 2 done */
    cb_time_us standing_since;
    struct cb_pose2d start;
    float walked;
};

static void walk_hook(void *ctx, const struct cb_exchange *view, cb_time_us now, struct cb_motion_request *req)
{
    struct walk_task *w = ctx;
    const struct cb_motion_status *st = &view->status;
    struct cb_motion_request r = *req;
    r.type = CB_MOTION_STAND;
    r.walk.vx = r.walk.vy = r.walk.vturn = 0.0f;
    if (w->phase == 0) {
        if (st->active == CB_MOTION_STAND && !st->fallen) {
            if (w->standing_since == 0)
                w->standing_since = now;
            if (now - w->standing_since > CB_US_PER_S) {
                w->phase = 1;
                w->start = view->odometry.pose;
            }
        } else {
            w->standing_since = 0;
        }
    }
    if (w->phase == 1) {
        w->walked = cb_pose2d_between(w->start, view->odometry.pose).x;
        if (w->walked >= w->distance)
            w->phase = 2;
        else {
            r.type = CB_MOTION_WALK;
            r.walk.vx = 1.0f;
        }
    }
    *req = r;
}
/* Closes the network side: telemetry and the GameController link. */
static void release_links(struct cb_telemetry_out *telemetry, struct cb_gc_link *gc)
{
    cb_gc_link_close(gc);
    cb_telemetry_out_release(telemetry);
    if (telemetry->lcm)
        lcm_destroy(telemetry->lcm);
}

int main(int argc, char **argv)
{
    const char *backend = NULL, *socket_path = CB_LOLA_SOCKET, *config_dir = NULL, *lcm_url = NULL;
    double duration = 0.0, seed = 1.0, walk = -1.0, gc_port = CB_GC_PORT;
    struct cb_runner_params params;
    cb_runner_default_params(&params);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (strcmp(a, "--realtime") == 0) {
            params.realtime = 1;
            continue;
        }
        if (i + 1 >= argc)
            return bad(strncmp(a, "--", 2) == 0 ? "missing value for" : "unknown argument", a);
        const char *v = argv[++i];
        double d;
        if (strcmp(a, "--backend") == 0) {
            if (strcmp(v, "lola") != 0)
                return bad("unknown backend (known: lola)", v);
            backend = v;
        } else if (strcmp(a, "--socket") == 0) {
            socket_path = v;
        } else if (strcmp(a, "--config") == 0) {
            config_dir = v;
        } else if (strcmp(a, "--lcm") == 0) {
            lcm_url = v;
        } else if (strcmp(a, "--duration") == 0) {
            if (parse_double(v, 1e-3, 1e9, &duration) != 0)
                return bad("--duration wants seconds > 0", v);
        } else if (strcmp(a, "--seed") == 0) {
            if (parse_double(v, 0, 4294967295.0, &seed) != 0 || seed != floor(seed))
                return bad("--seed wants an integer >= 0", v);
        } else if (strcmp(a, "--gc-port") == 0) {
            if (parse_double(v, 0, 65535, &gc_port) != 0 || gc_port != floor(gc_port))
                return bad("--gc-port wants a port in 0..65535", v);
        } else if (strcmp(a, "--walk") == 0) {
            if (parse_double(v, 0, 100, &walk) != 0)
                return bad("--walk wants metres in 0..100", v);
        } else if (strcmp(a, "--cognition-watchdog") == 0 || strcmp(a, "--motion-watchdog") == 0 ||
                   strcmp(a, "--shutdown") == 0) {
            if (parse_double(v, 0, 60, &d) != 0)
                return bad("wants seconds in 0..60", a);
            if (a[2] == 'c')
                params.cognition_watchdog_s = (float)d;
            else if (a[2] == 'm')
                params.motion_watchdog_s = (float)d;
            else
                params.shutdown_s = (float)d;
        } else {
            return bad("unknown argument", a);
        }
    }
    if (!backend)
        return bad("--backend is required", NULL);

    static struct cb_player_config config;
    cb_player_default_config(&config);
    if (config_dir) {
        struct cb_config_error err;
        if (cb_player_load_config(config_dir, &config, &err) != 0) {
            char msg[512];
            fprintf(stderr, "cerberus-robot: config: %s\n", cb_config_error_format(&err, msg, sizeof msg));
            return 1;
        }
    }

    struct cb_telemetry_out telemetry;
    memset(&telemetry, 0, sizeof telemetry);
    if (lcm_url) {
        telemetry.lcm = lcm_create(lcm_url);
        if (!telemetry.lcm) {
            fprintf(stderr, "cerberus-robot: cannot open LCM %s\n", lcm_url);
            return 1;
        }
    }

    static struct cb_lola lola;
    char err[256];
    struct cb_gc_link gc = {.fd = -1};
    if (gc_port > 0 && cb_gc_link_open(&gc, (uint16_t)gc_port, (uint16_t)gc_port, err, sizeof err) != 0) {
        fprintf(stderr, "cerberus-robot: %s\n", err);
        release_links(&telemetry, &gc);
        return 1;
    }
    struct cb_body_backend body;
    cb_lola_backend(&lola, &body);
    struct cb_null_camera null_camera;
    cb_null_camera_init(&null_camera, params.image_period_us);
    struct cb_camera_backend camera;
    cb_null_camera_backend(&null_camera, &camera);

    /* The threads inherit a mask with SIGINT/SIGTERM blocked: only the main
     * thread takes them, with sigtimedwait. */
    sigset_t sigs;
    sigemptyset(&sigs);
    sigaddset(&sigs, SIGINT);
    sigaddset(&sigs, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &sigs, NULL);

    /* The runner is set up before connecting: LoLA sends its maps from the
     * first moment, and the players' set-up would make the first ones late. */
    static struct cb_runner runner;
    if (cb_runner_init(&runner, &params, &config, (uint64_t)seed, &camera, &body) != 0) {
        fprintf(stderr, "cerberus-robot: out of memory\n");
        return 1;
    }
    if (cb_lola_open(&lola, socket_path, err, sizeof err) != 0) {
        fprintf(stderr, "cerberus-robot: lola: %s\n", err);
        cb_runner_destroy(&runner);
        release_links(&telemetry, &gc);
        return 1;
    }
    struct walk_task task;
    memset(&task, 0, sizeof task);
    if (walk >= 0) {
        task.distance = (float)walk;
        runner.hook = walk_hook;
        runner.hook_ctx = &task;
    }
    if (lcm_url)
        runner.telemetry = &telemetry;
    if (gc.fd >= 0)
        runner.gc = &gc;
    if (cb_runner_start(&runner) != 0) {
        fprintf(stderr, "cerberus-robot: cannot start the threads\n");
        cb_runner_destroy(&runner);
        cb_lola_close(&lola);
        release_links(&telemetry, &gc);
        return 1;
    }
    cb_time_us t0 = cb_runner_monotonic_now(NULL);
    int signalled = 0;
    while (!cb_runner_done(&runner)) {
        struct timespec ts = {0, 20 * 1000 * 1000};
        int sig = sigtimedwait(&sigs, NULL, &ts);
        if (sig == SIGINT || sig == SIGTERM) {
            if (!signalled)
                cb_runner_request_stop(&runner);
            signalled = 1;
        }
        if (duration > 0 && cb_runner_monotonic_now(NULL) - t0 >= cb_time_from_s(duration))
            cb_runner_request_stop(&runner);
    }
    cb_runner_join(&runner);
    double wall = cb_time_to_s(cb_runner_monotonic_now(NULL) - t0);
    struct cb_runner_stats s;
    cb_runner_get_stats(&runner, &s);
    cb_runner_publish_stats(&runner, cb_runner_monotonic_now(NULL));
    static const char *const stops[] = {"none", "requested", "body_closed", "body_error"};
    const char *stop = signalled ? "signal" : stops[s.stop];
    uint64_t refused = 0;
    for (int k = 1; k < CB_LOLA_E_NUM_; k++)
        refused += lola.counters.refused[k];
    printf("robot: cycles=%llu deadline_misses=%llu frames=%llu duplicate_frames=%llu cognition_misses=%llu "
           "motion_misses=%llu skipped_cycles=%llu watchdog=%d refused_maps=%llu unknown_keys=%llu "
           "cognition_max_ms=%.2f motion_max_ms=%.2f wall_s=%.2f stop=%s",
           (unsigned long long)s.motion_cycles, (unsigned long long)cb_runner_deadline_misses(&s),
           (unsigned long long)s.frames, (unsigned long long)s.duplicate_frames,
           (unsigned long long)s.cognition_misses, (unsigned long long)s.motion_misses,
           (unsigned long long)s.skipped_cycles, s.watchdog, (unsigned long long)refused,
           (unsigned long long)lola.counters.unknown_keys, cb_time_to_s(s.cognition_max_us) * 1e3,
           cb_time_to_s(s.motion_max_us) * 1e3, wall, stop);
    printf(" gc_received=%u gc_ignored=%u gc_returns=%llu", runner.cognition->robot.game.packets_received,
           runner.cognition->robot.game.packets_ignored, (unsigned long long)gc.returns_sent);
    if (walk >= 0)
        printf(" walked_odometry_m=%.3f walk_done=%d", task.walked, task.phase == 2);
    printf("\n");
    fflush(stdout);
    cb_runner_destroy(&runner);
    cb_lola_close(&lola);
    release_links(&telemetry, &gc);
    return s.stop == CB_STOP_BODY_ERROR ? 1 : 0;
}
