/* Market-driven task allocation (see cb/market.h). */
#include "cb/market.h"

#include <math.h>
#include <stddef.h>

void cb_market_default_params(struct cb_market_params *p)
{
    /* The report gives no values for the mu: time terms weigh 1, a fully
     * blocked path costs as much as 2 s of walking. */
    static const float mu[8] = {0.0f, 1.0f, 1.0f, 2.0f, 0.0f, 1.0f, 1.0f, 2.0f};
    for (int i = 0; i < 8; i++)
        p->mu[i] = mu[i];
    p->walk_speed = 0.15f;
    p->turn_speed = 0.8f;
    p->approach_dist = 0.6f;
    p->clear_width = 0.25f;
    p->goalkeeper_number = 1;
}

static float dist_to_segment(struct cb_vec2 p, struct cb_vec2 a, struct cb_vec2 b)
{
    struct cb_vec2 ab = cb_vec2_sub(b, a);
    float len2 = cb_vec2_dot(ab, ab);
    float t = len2 > 0.0f ? cb_vec2_dot(cb_vec2_sub(p, a), ab) / len2 : 0.0f;
    t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
    return cb_vec2_dist(p, cb_vec2_add(a, cb_vec2_scale(ab, t)));
}

float cb_market_clearance(struct cb_vec2 a, struct cb_vec2 b, const struct cb_vec2 *obstacles, int n_obstacles,
                          float width)
{
    float sum = 0.0f;
    for (int i = 0; i < n_obstacles; i++) {
        float d = dist_to_segment(obstacles[i], a, b);
        sum += expf(-d * d / (2.0f * width * width));
    }
    return sum;
}

/* Time to walk from pose to target and then to turn to heading. */
static void move_times(const struct cb_market_params *p, struct cb_pose2d pose, struct cb_vec2 target, float heading,
                       float *t_dist, float *t_align)
{
    *t_dist = cb_vec2_dist(cb_vec2_make(pose.x, pose.y), target) / p->walk_speed;
    *t_align = fabsf(cb_angle_diff(heading, pose.theta)) / p->turn_speed;
}

float cb_market_cost_es(const struct cb_market_params *p, struct cb_pose2d pose, struct cb_vec2 ball,
                        struct cb_vec2 goal, const struct cb_vec2 *obstacles, int n_obstacles)
{
    float heading = cb_vec2_angle(cb_vec2_sub(goal, ball));
    struct cb_vec2 approach = cb_vec2_sub(ball, cb_vec2_polar(p->approach_dist, heading));
    float t_dist, t_align;
    move_times(p, pose, approach, heading, &t_dist, &t_align);
    return p->mu[1] * t_dist + p->mu[2] * t_align +
           p->mu[3] * cb_market_clearance(ball, goal, obstacles, n_obstacles, p->clear_width);
}

float cb_market_cost_defender(const struct cb_market_params *p, struct cb_pose2d pose, struct cb_vec2 ball,
                              struct cb_vec2 own_goal, const struct cb_vec2 *obstacles, int n_obstacles)
{
    struct cb_vec2 spot = cb_vec2_scale(cb_vec2_add(own_goal, ball), 0.5f);
    float heading = cb_vec2_angle(cb_vec2_sub(ball, spot));
    float t_dist, t_align;
    move_times(p, pose, spot, heading, &t_dist, &t_align);
    return p->mu[5] * t_dist + p->mu[6] * t_align +
           p->mu[7] * cb_market_clearance(cb_vec2_make(pose.x, pose.y), spot, obstacles, n_obstacles,
                                          p->clear_width);
}

float cb_market_cost_bidder(const struct cb_market_params *p, struct cb_pose2d pose, struct cb_pose2d mate,
                            float mate_cost_es, const struct cb_vec2 *obstacles, int n_obstacles)
{
    struct cb_vec2 from = cb_vec2_make(pose.x, pose.y), to = cb_vec2_make(mate.x, mate.y);
    float t_dist = cb_vec2_dist(from, to) / p->walk_speed;
    float t_align = fabsf(cb_angle_diff(cb_vec2_angle(cb_vec2_sub(to, from)), pose.theta)) / p->turn_speed;
    return p->mu[1] * t_dist + p->mu[2] * t_align +
           p->mu[3] * cb_market_clearance(from, to, obstacles, n_obstacles, p->clear_width) + mate_cost_es;
}

/* The available non-goalkeeper robot with the lowest cost (ties: lower
 * number), skipping skip; 0 when there is none. */
static int lowest(const struct cb_market_params *p, const struct cb_market_robot *robots, int n, int defender_cost,
                  int skip)
{
    int best = 0;
    float best_cost = 0.0f;
    for (int i = 0; i < n; i++) {
        const struct cb_market_robot *r = &robots[i];
        if (!r->number || !r->available || r->number == p->goalkeeper_number || r->number == skip)
            continue;
        float c = defender_cost ? r->cost_defender : r->cost_es;
        if (!best || c < best_cost || (c == best_cost && r->number < best)) {
            best = r->number;
            best_cost = c;
        }
    }
    return best;
}

void cb_market_assign(const struct cb_market_params *p, const struct cb_market_robot *robots, int n,
                      struct cb_market_assignment *out)
{
    for (int i = 0; i < CB_MAX_TEAM; i++)
        out->role[i] = CB_ROLE_NONE;
    out->attacker = lowest(p, robots, n, 0, 0);
    out->defender = lowest(p, robots, n, 1, out->attacker);
    for (int i = 0; i < n; i++) {
        const struct cb_market_robot *r = &robots[i];
        if (r->number < 1 || r->number > CB_MAX_TEAM || !r->available)
            continue;
        int role = CB_ROLE_SUPPORTER;
        if (r->number == p->goalkeeper_number)
            role = CB_ROLE_GOALKEEPER;
        else if (r->number == out->attacker)
            role = CB_ROLE_ATTACKER;
        else if (r->number == out->defender)
            role = CB_ROLE_DEFENDER;
        out->role[r->number - 1] = role;
    }
}

int cb_market_shoot_or_pass(float cost_auctioneer, const float *bidders, const int *numbers, int n)
{
    int lowest = -1, above_all = 1;
    for (int i = 0; i < n; i++) {
        if (cost_auctioneer <= bidders[i])
            above_all = 0;
        if (lowest < 0 || bidders[i] < bidders[lowest] ||
            (bidders[i] == bidders[lowest] && numbers[i] < numbers[lowest]))
            lowest = i;
    }
    if (n == 0 || above_all)
        return 0; /* shoot: the report's rule */
    return numbers[lowest];
}
