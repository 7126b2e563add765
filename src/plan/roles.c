/* The roles (cb/plan_layers.h): the factory that builds a role from its
 * action chain in config/plan.ini, and the market's choice of role from the
 * costs every robot broadcasts (report §6, eq. 6.1-6.4, src/plan/market.c). */
#include "cb/plan_layers.h"

static const int role_of_kind[CB_PLAN_ROLE_KIND_NUM] = {
    [CB_PLAN_ROLE_GOALKEEPER] = CB_ROLE_GOALKEEPER,
    [CB_PLAN_ROLE_ATTACKER] = CB_ROLE_ATTACKER,
    [CB_PLAN_ROLE_DEFENDER] = CB_ROLE_DEFENDER,
    [CB_PLAN_ROLE_SUPPORTER] = CB_ROLE_SUPPORTER,
    [CB_PLAN_ROLE_CHASER] = CB_ROLE_ATTACKER,
};

#define NO_BID 1e4f /* s: the cost of a robot that cannot play the ball */

int cb_roles_make(const struct cb_plan_params *p, int kind, struct cb_plan_role *out)
{
    if (kind < 0 || kind >= CB_PLAN_ROLE_KIND_NUM)
        return -1;
    out->kind = kind;
    out->role = role_of_kind[kind];
    out->n_chain = 0;
    for (int i = 0; i < CB_PLAN_MAX_CHAIN; i++) {
        int a = p->chain[kind][i];
        if (a <= CB_ACTION_NONE || a >= CB_ACTION_NUM)
            break;
        out->chain[out->n_chain++] = a;
    }
    return 0;
}

int cb_roles_kind_of(int role)
{
    switch (role) {
    case CB_ROLE_GOALKEEPER:
        return CB_PLAN_ROLE_GOALKEEPER;
    case CB_ROLE_ATTACKER:
        return CB_PLAN_ROLE_ATTACKER;
    case CB_ROLE_DEFENDER:
        return CB_PLAN_ROLE_DEFENDER;
    default:
        return CB_PLAN_ROLE_SUPPORTER;
    }
}

void cb_roles_costs(const struct cb_plan_params *p, const struct cb_plan_view *v, int attacker_now, float *es,
                    float *defender)
{
    if (!v->ball_known || !v->me_valid) {
        *es = *defender = NO_BID;
        return;
    }
    *es = cb_market_cost_es(&p->market, v->me, v->ball, v->goal_opp, v->obstacles, v->n_obstacles);
    *defender = cb_market_cost_defender(&p->market, v->me, v->ball, v->goal_own, v->obstacles, v->n_obstacles);
    /* Hysteresis in the broadcast cost itself, so every robot sees the same
     * numbers and still reaches the same assignment. */
    if (attacker_now)
        *es -= p->role_hysteresis;
}

int cb_roles_assign(const struct cb_plan_params *p, const struct cb_plan_view *v, const struct cb_team *team,
                    float my_es, float my_defender, int fallen, struct cb_market_assignment *out)
{
    struct cb_market_robot robots[CB_MAX_TEAM];
    struct cb_market_params mp = p->market;
    int n = 0, in_play = 1;
    robots[n].number = v->number;
    robots[n].available = !fallen;
    robots[n].pose = v->me;
    robots[n].cost_es = my_es;
    robots[n].cost_defender = my_defender;
    n++;
    for (int i = 0; i < CB_MAX_TEAM && n < CB_MAX_TEAM; i++) {
        const struct cb_teammate *m = &team->mates[i];
        if (!m->active || i + 1 == v->number)
            continue;
        robots[n].number = i + 1;
        robots[n].available = !m->last.penalized && !m->last.fallen;
        robots[n].pose = m->last.pose;
        robots[n].cost_es = m->last.cost_es;
        robots[n].cost_defender = m->last.cost_defender;
        in_play += !m->last.penalized;
        n++;
    }
    /* Two robots are better off both in the field: the one that does not
     * attack defends, and takes over the attack when it is nearer. */
    if (in_play < p->keeper_min)
        mp.goalkeeper_number = 0;
    cb_market_assign(&mp, robots, n, out);
    if (v->number < 1 || v->number > CB_MAX_TEAM)
        return CB_ROLE_NONE;
    int role = out->role[v->number - 1];
    return role == CB_ROLE_NONE ? CB_ROLE_SUPPORTER : role;
}

int cb_roles_shoot_or_pass(const struct cb_plan_params *p, const struct cb_plan_view *v, float my_es)
{
    float bids[CB_MAX_TEAM];
    int numbers[CB_MAX_TEAM], n = 0;
    if (!v->ball_known)
        return 0;
    for (int i = 0; i < v->n_mates; i++) {
        if (v->mate_number[i] == p->market.goalkeeper_number || v->mate_cost_es[i] >= NO_BID)
            continue;
        /* Only a teammate nearer the opponent goal than the ball bids: a
         * pass back towards the own goal is no pass. */
        struct cb_vec2 mate = cb_vec2_make(v->mate_pose[i].x, v->mate_pose[i].y);
        if (cb_vec2_dist(mate, v->goal_opp) >= cb_vec2_dist(v->ball, v->goal_opp))
            continue;
        bids[n] = cb_market_cost_bidder(&p->market, v->me, v->mate_pose[i], v->mate_cost_es[i], v->obstacles,
                                        v->n_obstacles);
        numbers[n++] = v->mate_number[i];
    }
    /* The auctioneer's own cost without the hysteresis it broadcasts. */
    return cb_market_shoot_or_pass(my_es + p->role_hysteresis, bids, numbers, n);
}
