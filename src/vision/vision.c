#include "cb/vision.h"

#include <stddef.h>
#include <string.h>

static const struct cb_param_desc vision_params[] = {
    CB_PARAM_I(struct cb_vision_params, "scanlines", "spacing", scan.spacing, 1, 64),
    CB_PARAM_I(struct cb_vision_params, "scanlines", "levels", scan.levels, 1, CB_SCAN_MAX_LEVELS),
    CB_PARAM_F(struct cb_vision_params, "scanlines", "ball_lines", scan.ball_lines, 0.5, 16.0),
    CB_PARAM_I(struct cb_vision_params, "scanlines", "above_horizon", scan.above_horizon, 0, 480),
    CB_PARAM_F(struct cb_vision_params, "scanlines", "ball_radius", scan.ball_radius, 0.01, 0.5),
    CB_PARAM_F(struct cb_vision_params, "scanlines", "fine_radius", scan.fine_radius, 0.0, 100.0),
    CB_PARAM_I(struct cb_vision_params, "scanlines", "step", scan.step, 1, 16),
    CB_PARAM_F(struct cb_vision_params, "ball", "radius", ball.radius, 0.01, 0.5),
    CB_PARAM_I(struct cb_vision_params, "ball", "min_radius", ball.min_radius, 1, 100),
    CB_PARAM_F(struct cb_vision_params, "ball", "min_fill", ball.min_fill, 0.0, 1.0),
    CB_PARAM_F(struct cb_vision_params, "ball", "max_rms", ball.max_rms, 0.0, 1.0),
    CB_PARAM_F(struct cb_vision_params, "ball", "sigma_radius", ball.sigma_radius, 0.01, 10.0),
    CB_PARAM_F(struct cb_vision_params, "ball", "sigma_angle", ball.sigma_angle, 0.0001, 0.5),
    CB_PARAM_I(struct cb_vision_params, "ball", "rays", ball.rays, 8, 32),
    CB_PARAM_F(struct cb_vision_params, "ball", "min_agreement", ball.min_agreement, 0.0, 1.0),
    CB_PARAM_F(struct cb_vision_params, "ball", "min_confidence", ball.min_confidence, 0.0, 1.0),
    CB_PARAM_I(struct cb_vision_params, "goal", "max_gap", goal.max_gap, 0, 64),
    CB_PARAM_I(struct cb_vision_params, "goal", "min_base", goal.min_base, 1, 480),
    CB_PARAM_I(struct cb_vision_params, "goal", "rangers", goal.rangers, 3, CB_GOAL_MAX_RANGERS),
    CB_PARAM_I(struct cb_vision_params, "goal", "ranger_gap", goal.ranger_gap, 0, 16),
    CB_PARAM_F(struct cb_vision_params, "goal", "min_aspect", goal.min_aspect, 0.0, 20.0),
    CB_PARAM_I(struct cb_vision_params, "goal", "min_width", goal.min_width, 1, 100),
    CB_PARAM_F(struct cb_vision_params, "goal", "min_confidence", goal.min_confidence, 0.0, 1.0),
    CB_PARAM_F(struct cb_vision_params, "goal", "min_confidence_lines", goal.min_confidence_lines, 0.0, 1.0),
    CB_PARAM_F(struct cb_vision_params, "goal", "post_radius", goal.post_radius, 0.0, 0.5),
    CB_PARAM_F(struct cb_vision_params, "goal", "sigma_px", goal.sigma_px, 0.01, 10.0),
    CB_PARAM_F(struct cb_vision_params, "goal", "sigma_angle", goal.sigma_angle, 0.0001, 0.5),
    CB_PARAM_F(struct cb_vision_params, "lines", "max_run", line.max_run_m, 0.01, 2.0),
    CB_PARAM_F(struct cb_vision_params, "lines", "max_dist", line.max_dist_m, 0.1, 20.0),
    CB_PARAM_F(struct cb_vision_params, "lines", "link", line.link_m, 0.01, 2.0),
    CB_PARAM_F(struct cb_vision_params, "lines", "split", line.split_m, 0.001, 0.5),
    CB_PARAM_I(struct cb_vision_params, "lines", "min_points", line.min_points, 2, 64),
    CB_PARAM_I(struct cb_vision_params, "lines", "row_spacing", line.row_spacing, 0, 64),
    CB_PARAM_F(struct cb_vision_params, "lines", "merge_deg", line.merge_deg, 0.1, 45.0),
    CB_PARAM_F(struct cb_vision_params, "circle", "radius", line.circle_radius, 0.1, 5.0),
    CB_PARAM_F(struct cb_vision_params, "circle", "tolerance", line.circle_tol, 0.01, 1.0),
    CB_PARAM_F(struct cb_vision_params, "circle", "max_rms", line.circle_rms_m, 0.001, 0.5),
    CB_PARAM_F(struct cb_vision_params, "circle", "min_arc", line.circle_min_arc, 0.1, 6.3),
    CB_PARAM_F(struct cb_vision_params, "corners", "angle_tol_deg", line.corner_tol_deg, 1.0, 45.0),
    CB_PARAM_F(struct cb_vision_params, "corners", "gap", line.corner_gap_m, 0.01, 2.0),
    CB_PARAM_F(struct cb_vision_params, "goal_target", "min_side", target.min_side, 0.0, 1.0),
    CB_PARAM_F(struct cb_vision_params, "goal_target", "min_gap", target.min_gap_m, 0.0, 2.0),
    CB_PARAM_I(struct cb_vision_params, "goal_target", "window", target.window, 0, 16),
    CB_PARAM_F(struct cb_vision_params, "goal_line", "window", goal_line.window_s, 0.1, 60.0),
    CB_PARAM_F(struct cb_vision_params, "goal_line", "hold", goal_line.hold_s, 0.0, 60.0),
    CB_PARAM_F(struct cb_vision_params, "robots", "marker_height", robot.marker_height, 0.0, 1.0),
    CB_PARAM_F(struct cb_vision_params, "robots", "marker_radius", robot.marker_radius, 0.0, 0.5),
    CB_PARAM_F(struct cb_vision_params, "robots", "cluster_dist", robot.cluster_dist, 0.01, 2.0),
    CB_PARAM_F(struct cb_vision_params, "robots", "max_dist", robot.max_dist, 0.1, 20.0),
    CB_PARAM_I(struct cb_vision_params, "robots", "min_lines", robot.min_lines, 1, CB_MAX_SCANLINES),
};

const struct cb_param_table cb_vision_param_table = {
    "vision", vision_params, (int)(sizeof vision_params / sizeof vision_params[0]), sizeof(struct cb_vision_params)};

void cb_vision_default_params(struct cb_vision_params *p)
{
    memset(p, 0, sizeof *p);
    p->scan.spacing = 4;
    p->scan.levels = 3;
    p->scan.ball_lines = 2.0f;
    p->scan.above_horizon = 8;
    p->scan.ball_radius = 0.043f;
    p->scan.fine_radius = 0.0f;
    p->scan.step = 2;
    p->ball.radius = 0.043f;
    p->ball.min_radius = 2;
    p->ball.min_fill = 0.6f;
    p->ball.max_rms = 0.15f;
    p->ball.sigma_radius = 0.5f;
    p->ball.sigma_angle = 0.0175f;
    p->ball.rays = 16;
    p->ball.min_agreement = 0.5f;
    p->ball.min_confidence = 0.3f;
    cb_goal_default_params(&p->goal);
    cb_line_default_params(&p->line);
    cb_goal_target_default_params(&p->target);
    cb_goal_line_default_params(&p->goal_line);
    cb_robot_default_params(&p->robot);
    cb_distance_default_params(&p->distance);
}

void cb_vision_init(struct cb_vision *v, const struct cb_vision_params *p)
{
    (void)p;
    memset(v, 0, sizeof *v);
    cb_colortable_clear(&v->table);
    v->opponent_goal_yellow = 1;
    cb_goal_line_init(&v->goal_line);
}

void cb_vision_set_opponent_goal(struct cb_vision *v, int opponent_goal_yellow)
{
    v->opponent_goal_yellow = opponent_goal_yellow != 0;
}

void cb_vision_set_colortable(struct cb_vision *v, const struct cb_colortable *t)
{
    v->table = *t;
    v->table_set = 1;
}

int cb_vision_load_colortable(struct cb_vision *v, const char *path, struct cb_config_error *err)
{
    if (cb_colortable_load_file(path, &v->table, err) != 0)
        return -1;
    v->table_set = 1;
    return 0;
}

void cb_vision_step(struct cb_vision *v, const struct cb_vision_params *p, const struct cb_image *image,
                    const struct cb_camera *camera, struct cb_percepts *out)
{
    memset(out, 0, sizeof *out);
    out->stamp = image->stamp;
    out->frame = image->frame;
    if (!image->yuyv) {
        v->frames_without_image++;
        return;
    }
    v->frames++;
    if (!camera->valid || camera->width != image->width || camera->height != image->height) {
        v->frames_without_camera++;
        v->scan.n_lines = 0;
        v->scan.n_runs = 0;
        return;
    }
    cb_scan_run(&p->scan, camera, image, &v->table, &v->scan);
    out->n_balls = cb_ball_detect(&p->ball, &p->distance.model[CB_DIST_BALL_RADIUS], &v->scan, camera, image, &v->table, out->balls, CB_MAX_BALLS);
    out->n_posts = cb_goal_detect(&p->goal, &p->distance, &v->scan, camera, image, &v->table, &v->goals, out->posts,
                                  CB_MAX_POSTS);
    struct cb_vec2 feet[2 * CB_GOAL_CANDIDATES];
    int n_feet = cb_goal_bar_feet(&p->goal, &p->distance, camera, &v->goals, feet, 2 * CB_GOAL_CANDIDATES);
    cb_line_detect(&p->line, &v->scan, camera, image, &v->table, feet, n_feet, out);
    cb_goal_detect_line_sides(&p->goal, &p->distance, camera, &v->goals, out);
    out->goal_target_known = cb_goal_target_detect(&p->target, &v->goals, v->opponent_goal_yellow, camera, image,
                                                   &v->table, &out->goal_target);
    out->on_goal_line = cb_goal_line_step(&v->goal_line, &p->goal_line, out, !v->opponent_goal_yellow);
    out->n_robots = cb_robot_detect(&p->robot, &v->scan, camera, out->balls, out->n_balls, out->robots, CB_MAX_ROBOT_PERCEPTS);
}
