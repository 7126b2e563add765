/* GameController v7 packets (see cb/gc_packet.h). Offsets from
 * shared/reference/spl-protocols.md §2.1-2.2: a 20-byte header, then two
 * 48-byte TeamInfo blocks of four uint8 and eleven (uint16, uint16). */
#include "cb/gc_packet.h"

#include <string.h>

#include "cb/byte_order.h"

#define TEAM_OFFSET 20
#define TEAM_SIZE 48

static const char gc_header[4] = {'R', 'G', 'm', 'e'};
static const char return_header[4] = {'R', 'G', 'r', 't'};

int cb_gc_parse(const uint8_t *buf, size_t len, struct cb_gc_packet *out)
{
    struct cb_gc_packet p;
    if (!buf || len < CB_GC_PACKET_SIZE)
        return CB_GC_SHORT;
    if (len > CB_GC_PACKET_SIZE)
        return CB_GC_OVERSIZED;
    if (memcmp(buf, gc_header, 4) != 0)
        return CB_GC_BAD_HEADER;
    p.version = cb_le32(buf + 4);
    if (p.version != CB_GC_VERSION)
        return CB_GC_BAD_VERSION;
    p.players_per_team = buf[8];
    p.state = buf[9];
    p.first_half = buf[10];
    p.kick_off_team = buf[11];
    p.secondary_state = buf[12];
    p.drop_in_team = buf[13];
    p.drop_in_time = cb_le16(buf + 14);
    p.secs_remaining = cb_le32(buf + 16);
    if (p.state > CB_GC_FINISHED || p.first_half > 1 || p.kick_off_team > 1 || p.secondary_state > 2 ||
        p.players_per_team > CB_GC_MAX_PLAYERS)
        return CB_GC_BAD_FIELD;
    for (int t = 0; t < 2; t++) {
        const uint8_t *b = buf + TEAM_OFFSET + t * TEAM_SIZE;
        struct cb_gc_team_info *ti = &p.teams[t];
        ti->team_number = b[0];
        ti->team_colour = b[1];
        ti->goal_colour = b[2];
        ti->score = b[3];
        if (ti->team_colour > 1 || ti->goal_colour > 1)
            return CB_GC_BAD_FIELD;
        for (int i = 0; i < CB_GC_MAX_PLAYERS; i++) {
            ti->players[i].penalty = cb_le16(b + 4 + 4 * i);
            ti->players[i].secs_till_unpenalised = cb_le16(b + 6 + 4 * i);
        }
    }
    *out = p;
    return CB_GC_OK;
}

void cb_gc_encode(const struct cb_gc_packet *p, uint8_t out[CB_GC_PACKET_SIZE])
{
    memset(out, 0, CB_GC_PACKET_SIZE);
    memcpy(out, gc_header, 4);
    cb_put_le32(out + 4, p->version);
    out[8] = p->players_per_team;
    out[9] = p->state;
    out[10] = p->first_half;
    out[11] = p->kick_off_team;
    out[12] = p->secondary_state;
    out[13] = p->drop_in_team;
    cb_put_le16(out + 14, p->drop_in_time);
    cb_put_le32(out + 16, p->secs_remaining);
    for (int t = 0; t < 2; t++) {
        uint8_t *b = out + TEAM_OFFSET + t * TEAM_SIZE;
        const struct cb_gc_team_info *ti = &p->teams[t];
        b[0] = ti->team_number;
        b[1] = ti->team_colour;
        b[2] = ti->goal_colour;
        b[3] = ti->score;
        for (int i = 0; i < CB_GC_MAX_PLAYERS; i++) {
            cb_put_le16(b + 4 + 4 * i, ti->players[i].penalty);
            cb_put_le16(b + 6 + 4 * i, ti->players[i].secs_till_unpenalised);
        }
    }
}

static int game_state(uint8_t s)
{
    switch (s) {
    case CB_GC_READY:
        return CB_GAME_READY;
    case CB_GC_SET:
        return CB_GAME_SET;
    case CB_GC_PLAYING:
        return CB_GAME_PLAYING;
    case CB_GC_FINISHED:
        return CB_GAME_FINISHED;
    default:
        return CB_GAME_INITIAL;
    }
}

int cb_gc_to_game(const struct cb_gc_packet *p, int team_number, int player_number, cb_time_us now,
                  struct cb_game *game)
{
    int us = -1;
    for (int t = 0; t < 2; t++)
        if (p->teams[t].team_number == team_number)
            us = t;
    if (us < 0)
        return CB_GC_OTHER_TEAMS;
    const struct cb_gc_team_info *mine = &p->teams[us], *theirs = &p->teams[1 - us];
    game->stamp = now;
    game->state = game_state(p->state);
    game->first_half = p->first_half;
    game->our_kickoff = p->kick_off_team == mine->team_colour;
    game->team_color = mine->team_colour == CB_GC_TEAM_RED ? CB_TEAM_RED : CB_TEAM_BLUE;
    game->team_number = team_number;
    game->our_score = mine->score;
    game->their_score = theirs->score;
    game->secs_remaining = (int)(p->secs_remaining > 100000u ? 100000u : p->secs_remaining);
    game->penalized = 0;
    game->penalty_secs = 0;
    if (player_number >= 1 && player_number <= CB_GC_MAX_PLAYERS) {
        const struct cb_gc_robot_info *ri = &mine->players[player_number - 1];
        game->penalized = ri->penalty != 0;
        game->penalty_secs = game->penalized ? ri->secs_till_unpenalised : 0;
    }
    return CB_GC_OK;
}

void cb_gc_encode_return(int team_number, int player_number, uint32_t message, uint8_t out[CB_GC_RETURN_SIZE])
{
    memcpy(out, return_header, 4);
    cb_put_le32(out + 4, CB_GC_RETURN_VERSION);
    cb_put_le16(out + 8, (uint16_t)team_number);
    cb_put_le16(out + 10, (uint16_t)player_number);
    cb_put_le32(out + 12, message);
}

int cb_gc_parse_return(const uint8_t *buf, size_t len, int *team_number, int *player_number, uint32_t *message)
{
    if (!buf || len < CB_GC_RETURN_SIZE)
        return CB_GC_SHORT;
    if (len > CB_GC_RETURN_SIZE)
        return CB_GC_OVERSIZED;
    if (memcmp(buf, return_header, 4) != 0)
        return CB_GC_BAD_HEADER;
    if (cb_le32(buf + 4) != CB_GC_RETURN_VERSION)
        return CB_GC_BAD_VERSION;
    uint32_t msg = cb_le32(buf + 12);
    if (msg > CB_GC_ALIVE)
        return CB_GC_BAD_FIELD;
    *team_number = cb_le16(buf + 8);
    *player_number = cb_le16(buf + 10);
    *message = msg;
    return CB_GC_OK;
}

const char *cb_gc_result_name(int result)
{
    static const char *const names[CB_GC_RESULT_NUM] = {"ok", "short", "oversized", "bad header",
                                                        "bad version", "bad field", "other teams"};
    if (result < 0 || result >= CB_GC_RESULT_NUM)
        return "?";
    return names[result];
}
