/* The match's play figures from the truth (sim_play_stats.h). */
#include "sim_play_stats.h"

#include <math.h>
#include <string.h>

void sim_play_stats_init(struct sim_play_stats *s)
{
    memset(s, 0, sizeof *s);
    s->reach_dist = 0.3;
    s->touch_range = 0.35;
    s->touch_dv = 0.15;
    s->touch_window_s = 2.0;
    s->kick_window_s = 6.0;
    s->lost_dist = 0.5;
    s->still_speed = 0.02;
    s->blind_dist = 0.5;
    s->mouth_dist = 0.3;
    s->push_robot = -1;
}

/* +1 when team t attacks the +x goal now. */
static double attack_sign(const struct sim_referee *ref, int t)
{
    return ref->colour[t] == CB_GC_TEAM_BLUE ? 1.0 : -1.0;
}

static void follow_push(struct sim_play_stats *s, const double ball[2], double dt)
{
    if (s->push_robot < 0)
        return;
    s->push_left_s -= dt;
    if (s->push_left_s <= 0.0) {
        s->robot[s->push_robot].push_m += s->push_sign * ball[0] - s->push_from;
        s->push_robot = -1;
    }
}

static void touch(struct sim_play_stats *s, const struct sim_world *w, const struct sim_referee *ref, const int *team,
                  const double ball[2], const double vel[2])
{
    double dvx = vel[0] - s->last_vel[0], dvy = vel[1] - s->last_vel[1];
    if (hypot(dvx, dvy) < s->touch_dv)
        return;
    int best = -1;
    double best_d = s->touch_range;
    for (int r = 0; r < w->n_robots; r++) {
        double t[3];
        sim_robot_torso_pose(w, r, t);
        double d = hypot(t[0] - ball[0], t[1] - ball[1]);
        if (!ref->robots[r].penalty && d < best_d) {
            best = r;
            best_d = d;
        }
    }
    if (best < 0)
        return;
    struct sim_play_robot *o = &s->robot[best];
    double sign = attack_sign(ref, team[best]);
    /* The attacked goal's centre is at (sign * L/2, 0). */
    double gx = sign * 0.5 * cb_field_2008.length - ball[0], gy = -ball[1];
    double speed = hypot(vel[0], vel[1]);
    o->touches++;
    if (speed > 1e-3 && (vel[0] * gx + vel[1] * gy) / (speed * hypot(gx, gy)) > cos(M_PI / 3.0))
        o->touches_fwd++;
    if (s->push_robot >= 0)
        s->robot[s->push_robot].push_m += s->push_sign * ball[0] - s->push_from;
    s->push_robot = best;
    s->push_sign = sign;
    s->push_from = sign * ball[0];
    s->push_left_s = s->touch_window_s;
}

void sim_play_stats_step(struct sim_play_stats *s, const struct sim_world *w, const struct sim_referee *ref,
                         const int *team, const double *loc_err, const int *kick, const int *action, double dt)
{
    double ball[2];
    sim_ball_pos(w, ball);
    const dReal *v = dBodyGetLinearVel(w->ball);
    double vel[2] = {v[0], v[1]};
    int playing = ref->state == CB_GC_PLAYING;
    for (int r = 0; r < w->n_robots; r++) {
        struct sim_play_robot *o = &s->robot[r];
        double sign = attack_sign(ref, team[r]);
        if (kick[r] && !o->was_kick) {
            o->kicks++;
            if (playing && o->kick_left_s <= 0.0) {
                o->kick_from = o->kick_last = sign * ball[0];
                o->kick_left_s = s->kick_window_s;
            }
        }
        o->was_kick = kick[r];
        if (o->kick_left_s > 0.0) {
            o->kick_left_s -= dt;
            if (!playing) {
                /* A goal or the half's end: the ball was replaced; the
                 * gain is where it last was in play. */
                o->kick_m += o->kick_last - o->kick_from;
                o->kick_left_s = 0.0;
            } else if (o->kick_left_s <= 0.0) {
                o->kick_m += sign * ball[0] - o->kick_from;
            }
            o->kick_last = sign * ball[0];
        }
        if (!playing)
            continue;
        if (ref->robots[r].penalty) {
            o->removed_s += dt;
            continue;
        }
        o->play_s += dt;
        if (w->robots[r].fallen)
            o->fallen_s += dt;
        else if (action[r] >= 0 && action[r] < CB_ACTION_NUM)
            o->action_s[action[r]] += dt;
        if (loc_err[r] > s->lost_dist)
            o->lost_s += dt;
        double t[3];
        sim_robot_torso_pose(w, r, t);
        double d = hypot(t[0] - ball[0], t[1] - ball[1]);
        if (!w->robots[r].fallen && action[r] == CB_ACTION_SEARCH_BALL && d < s->blind_dist)
            o->search_near_s += dt;
        if (d < s->reach_dist) {
            o->near_s += dt;
            if (!o->was_near)
                o->reaches++;
            o->was_near = 1;
        } else if (d > 2.0 * s->reach_dist) {
            o->was_near = 0;
        }
    }
    if (playing) {
        /* Home's half: the one it defends, opposite its attack direction. */
        if (ball[0] * attack_sign(ref, 0) < 0.0)
            s->ball_home_half_s += dt;
        else
            s->ball_away_half_s += dt;
        if (hypot(vel[0], vel[1]) < s->still_speed)
            s->ball_still_s += dt;
        const struct cb_field *f = &cb_field_2008;
        if (fabs(ball[0]) > 0.5 * f->length - s->mouth_dist && fabs(ball[1]) < 0.5 * f->goal_width) {
            /* The goal at ball[0]'s end is the home team's when home attacks the other one. */
            if (ball[0] * attack_sign(ref, 0) < 0.0)
                s->ball_home_mouth_s += dt;
            else
                s->ball_away_mouth_s += dt;
        }
        touch(s, w, ref, team, ball, vel);
        follow_push(s, ball, dt);
    } else if (s->push_robot >= 0) {
        s->push_robot = -1; /* a goal or the half's end: the ball was replaced */
    }
    s->last_vel[0] = vel[0];
    s->last_vel[1] = vel[1];
}

void sim_play_stats_print(FILE *f, const struct sim_play_stats *s, int n_robots, const int *team, const int *number)
{
    fprintf(f,
            "play: ball_home_half_s=%.0f ball_away_half_s=%.0f ball_still_s=%.0f ball_home_mouth_s=%.0f "
            "ball_away_mouth_s=%.0f\n",
            s->ball_home_half_s, s->ball_away_half_s, s->ball_still_s, s->ball_home_mouth_s, s->ball_away_mouth_s);
    for (int r = 0; r < n_robots; r++) {
        const struct sim_play_robot *o = &s->robot[r];
        fprintf(f,
                "play_robot: team=%s number=%d reaches=%d touches=%d touches_fwd=%d push_m=%.1f kicks=%d kick_m=%.1f "
                "near_s=%.0f search_near_s=%.0f fallen_s=%.0f removed_s=%.0f lost_s=%.0f play_s=%.0f\n",
                team[r] ? "away" : "home", number[r], o->reaches, o->touches, o->touches_fwd, o->push_m, o->kicks,
                o->kick_m, o->near_s, o->search_near_s, o->fallen_s, o->removed_s, o->lost_s, o->play_s);
    }
    for (int r = 0; r < n_robots; r++) {
        fprintf(f, "play_actions: team=%s number=%d", team[r] ? "away" : "home", number[r]);
        for (int a = 0; a < CB_ACTION_NUM; a++)
            if (s->robot[r].action_s[a] >= 0.5)
                fprintf(f, " %s=%.0f", cb_action_names[a], s->robot[r].action_s[a]);
        fputc('\n', f);
    }
}
