/* The game state (cb/plan_layers.h): GameController packets in, what each
 * state asks of the robot, and the kick-off positions. */
#include "cb/plan_layers.h"

#include "cb/gc_packet.h"

int cb_game_state_mode(const struct cb_game *g)
{
    if (g->penalized)
        return CB_GAME_MODE_PENALIZED;
    switch (g->state) {
    case CB_GAME_READY:
        return CB_GAME_MODE_READY;
    case CB_GAME_PLAYING:
        return CB_GAME_MODE_PLAY;
    case CB_GAME_FINISHED:
        return CB_GAME_MODE_FINISHED;
    default:
        return CB_GAME_MODE_STAND;
    }
}

int cb_game_state_packet_in(struct cb_game *game, const uint8_t *buf, size_t len, int team_number,
                            int player_number, cb_time_us now)
{
    struct cb_gc_packet pk;
    int rc = cb_gc_parse(buf, len, &pk);
    if (rc == CB_GC_OK)
        rc = cb_gc_to_game(&pk, team_number, player_number, now, game);
    if (rc == CB_GC_OK)
        game->packets_received++;
    else
        game->packets_ignored++;
    return rc;
}

int cb_game_state_return_due(struct cb_gc_return *r, cb_time_us now, uint32_t *message)
{
    if (r->has_pending) {
        *message = r->pending;
        r->has_pending = 0;
    } else if (!r->sent_any || now - r->last_sent >= CB_GC_RETURN_PERIOD_US) {
        *message = CB_GC_ALIVE;
    } else {
        return 0;
    }
    r->last_sent = now;
    r->sent_any = 1;
    r->sent++;
    return 1;
}

void cb_game_state_button(struct cb_game *game, struct cb_gc_return *r)
{
    r->pending = game->penalized ? CB_GC_MAN_UNPENALISE : CB_GC_MAN_PENALISE;
    r->has_pending = 1;
    if (game->packets_received == 0) {
        game->penalized = !game->penalized;
        game->penalty_secs = 0;
    }
}

/* Kick-off positions by player number - 1 (2008: at most 2 per team; the
 * table goes to CB_MAX_TEAM). Own half, x < 0; the kicking team's first
 * field player stands 0.55 m behind the ball (closer, the ball is below the
 * top camera's view), the other team's outside the
 * centre circle (radius 0.65 m). */
static const float kickoff_ours[CB_MAX_TEAM][3] = {
    {-2.7f, 0.0f, 0.0f}, {-0.55f, 0.0f, 0.0f}, {-1.2f, -1.0f, 0.0f},
    {-1.5f, 1.0f, 0.0f}, {-2.0f, -0.5f, 0.0f}, {-0.8f, 1.5f, 0.0f},
};
static const float kickoff_theirs[CB_MAX_TEAM][3] = {
    {-2.7f, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, {-1.5f, -1.0f, 0.0f},
    {-1.8f, 1.0f, 0.0f}, {-2.2f, -0.5f, 0.0f}, {-1.2f, 1.5f, 0.0f},
};

struct cb_pose2d cb_game_state_kickoff_pose(int number, int our_kickoff)
{
    int i = number < 1 ? 0 : number > CB_MAX_TEAM ? CB_MAX_TEAM - 1 : number - 1;
    const float *k = our_kickoff ? kickoff_ours[i] : kickoff_theirs[i];
    return cb_pose2d_make(k[0], k[1], k[2]);
}

struct cb_pose2d cb_game_state_reentry_pose(int number)
{
    int i = number < 1 ? 0 : number > CB_MAX_TEAM ? CB_MAX_TEAM - 1 : number - 1;
    return cb_pose2d_make(-0.5f - 0.4f * (float)i, -0.5f * cb_field_2008.width, 0.5f * CB_PI);
}
