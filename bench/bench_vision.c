/* Bench driver: scanlines + classification + ball (cb_scan_run and
 * cb_ball_detect, what cb_vision_step does per frame) on the frames of
 * `cerberus-eval vision --dump FILE` with the shipped colour table.
 * bench/vision.sh counts the instructions inside bench_vision_frame under
 * callgrind. Usage: bench-vision FRAMES_FILE [TABLE] */
#include <stdio.h>
#include <stdlib.h>

#include "cb/ball_percept.h"
#include "cb/scanlines.h"
#include "cb/vision.h"
#include "vision_frames.h"

static struct cb_scan scan;
static struct cb_colortable table;

/* One frame: the work counted. */
__attribute__((noinline)) int bench_vision_frame(const struct cb_vision_params *p, const struct cb_camera *cam,
                                                 const struct cb_image *img, struct cb_ball_percept *balls)
{
    cb_scan_run(&p->scan, cam, img, &table, &scan);
    return cb_ball_detect(&p->ball, &p->distance.model[CB_DIST_BALL_RADIUS], &scan, cam, img, &table, balls, CB_MAX_BALLS);
}

int main(int argc, char **argv)
{
    struct bench_frames f;
    struct cb_config_error err;
    struct cb_vision_params p;
    struct cb_ball_percept balls[CB_MAX_BALLS];
    char msg[512];
    if (argc < 2) {
        fprintf(stderr, "usage: bench-vision FRAMES_FILE [TABLE]\n");
        return 2;
    }
    if (bench_frames_load(argv[1], &f) != 0)
        return 1;
    if (cb_colortable_load_file(argc > 2 ? argv[2] : "config/colortable.bin", &table, &err) != 0) {
        fprintf(stderr, "bench-vision: %s\n", cb_config_error_format(&err, msg, sizeof msg));
        return 1;
    }
    cb_vision_default_params(&p);
    if (cb_config_load_file("config/vision.ini", &cb_vision_param_table, &p, &err) != 0) {
        fprintf(stderr, "bench-vision: %s\n", cb_config_error_format(&err, msg, sizeof msg));
        return 1;
    }
    long found = 0, pixels = 0;
    for (int k = 0; k < f.n; k++) {
        struct cb_image img = {f.pixels + (size_t)k * (size_t)f.width * (size_t)f.height * 2, f.width, f.height, 0,
                               (uint32_t)k};
        found += bench_vision_frame(&p, &f.cams[k], &img, balls);
        pixels += scan.pixels;
    }
    printf("bench-vision: frames=%d balls=%ld pixels_per_frame=%ld\n", f.n, found, pixels / f.n);
    return 0;
}
