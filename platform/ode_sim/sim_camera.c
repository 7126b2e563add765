/* The robots' cameras (sim_camera.h). */
#include "sim_camera.h"

#include <string.h>

#include "cb/field.h"
#include "render_sim.h"

int sim_camera_init(struct sim_camera *c, int width, const struct render_realism *realism, uint64_t seed)
{
    if (width != 320 && width != 640)
        return -1;
    struct render_realism r;
    if (realism)
        r = *realism;
    else
        render_realism_default(&r);
    memset(c->frames, 0, sizeof c->frames);
    c->width = width;
    c->last_robot = -1;
    c->rendered = 0;
    c->per_robot = 0;
    c->bodies = 1;
    c->off = NULL;
    c->off_ctx = NULL;
    renderer_init(&c->renderer[0], &r, seed);
    render_scene_init(&c->scene, &cb_field_2008, seed);
    return 0;
}

int sim_camera_init_match(struct sim_camera *c, int width, const struct render_realism *realism, uint64_t seed,
                          int bodies, int (*off)(const void *ctx, int r), const void *off_ctx)
{
    if (sim_camera_init(c, width, realism, seed) != 0)
        return -1;
    c->per_robot = 1;
    c->bodies = bodies;
    c->off = off;
    c->off_ctx = off_ctx;
    for (int r = 0; r < CB_MAX_ROBOTS; r++) {
        renderer_init(&c->renderer[r], &c->renderer[0].realism, seed * 7919u + (uint64_t)r);
        c->renderer[r].truth = 0;
    }
    return 0;
}

/* The scene robot r sees with simple robots: the ball, and every other
 * robot as render_scene_add_simple_robot at its torso's ground pose (the
 * viewer's own body is not drawn). Drawing every ODE link instead
 * (render_sim_scene) ray-casts ~20 solids per robot and the viewer's own
 * legs fill the lower image: 5-10x the frame. */
static int simple_scene(struct render_scene *s, const struct sim_world *w, int viewer)
{
    render_scene_clear_dynamic(s);
    const dReal *bp = dBodyGetPosition(w->ball);
    if (render_scene_set_ball(s, cb_vec3_make((float)bp[0], (float)bp[1], (float)bp[2])) != 0)
        return -1;
    for (int r = 0; r < w->n_robots; r++) {
        if (r == viewer)
            continue;
        double t[3];
        sim_robot_torso_pose(w, r, t);
        struct cb_pose2d pose = cb_pose2d_make((float)t[0], (float)t[1], (float)t[2]);
        if (render_scene_add_simple_robot(s, pose, w->robots[r].player.config.player.team_color) < 0)
            return -1;
    }
    return 0;
}

int sim_camera_frame(void *ctx, const struct sim_world *w, int r, struct cb_image *img)
{
    struct sim_camera *c = ctx;
    if (r < 0 || r >= CB_MAX_ROBOTS || (c->off && c->off(c->off_ctx, r)))
        return -1;
    const struct cb_camera_params *p = &w->robots[r].player.config.camera;
    struct renderer *rd = &c->renderer[c->per_robot ? r : 0];
    int rc;
    if (c->bodies) {
        rc = render_sim_view(rd, &c->scene, w, r, p, c->width, &c->frame);
    } else {
        struct render_camera cam;
        rc = render_sim_camera(&cam, w, r, p, c->width) != 0 || simple_scene(&c->scene, w, r) != 0
                 ? -1
                 : render_frame_render(rd, &c->scene, &cam, &c->frame);
    }
    if (rc != 0)
        return -1;
    c->last_robot = r;
    c->rendered++;
    img->yuyv = c->frame.yuyv;
    img->width = c->frame.width;
    img->height = c->frame.height;
    img->stamp = w->now;
    img->frame = ++c->frames[r];
    return 0;
}

void sim_world_set_camera(struct sim_world *w, struct sim_camera *c)
{
    w->camera = c ? sim_camera_frame : NULL;
    w->camera_ctx = c;
}
