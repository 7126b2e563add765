/* The robot's GameController link (platform/naoqi/gc_link.c) over loopback
 * UDP: a scripted GameController sends packets to the link's port, the
 * player takes them and the return packets come back to the sender. */
#define _POSIX_C_SOURCE 200809L
#include "cb_test.h"

#include <arpa/inet.h>
#include <poll.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "cb/gc_packet.h"
#include "gc_link.h"

static struct cb_player player;

/* A GameController: an ephemeral UDP socket on loopback. */
static int gc_socket(uint16_t *port)
{
    int fd = socket(AF_INET, SOCK_DGRAM, 0);
    struct sockaddr_in a;
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    assert_int_equal(bind(fd, (const struct sockaddr *)&a, sizeof a), 0);
    socklen_t n = sizeof a;
    getsockname(fd, (struct sockaddr *)&a, &n);
    *port = ntohs(a.sin_port);
    return fd;
}

static void send_to(int fd, uint16_t port, const uint8_t *b, size_t len)
{
    struct sockaddr_in to;
    memset(&to, 0, sizeof to);
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to.sin_port = htons(port);
    assert_int_equal(sendto(fd, b, len, 0, (const struct sockaddr *)&to, sizeof to), (ssize_t)len);
}

/* Waits up to 1 s for a datagram on fd; returns its length or -1. */
static ssize_t receive(int fd, uint8_t *b, size_t size)
{
    struct pollfd p = {fd, POLLIN, 0};
    if (poll(&p, 1, 1000) != 1)
        return -1;
    return recv(fd, b, size, 0);
}

/* Calls the link's cycle until it has read `want` datagrams (loopback
 * delivers at once, but give the kernel a moment). */
static void cycle_until(struct cb_gc_link *l, uint64_t want, cb_time_us now)
{
    for (int i = 0; i < 100 && l->datagrams < want; i++) {
        cb_gc_link_cycle(l, &player, now);
        if (l->datagrams < want)
            poll(NULL, 0, 1); /* 1 ms */
    }
}

static void playing_packet(uint8_t b[CB_GC_PACKET_SIZE])
{
    struct cb_gc_packet pk;
    memset(&pk, 0, sizeof pk);
    pk.version = CB_GC_VERSION;
    pk.players_per_team = 2;
    pk.state = CB_GC_PLAYING;
    pk.first_half = 1;
    pk.drop_in_time = 0xFFFF;
    pk.secs_remaining = 300;
    pk.teams[0].team_number = (uint8_t)player.robot.team_number;
    pk.teams[0].team_colour = CB_GC_TEAM_BLUE;
    pk.teams[1].team_number = 99;
    pk.teams[1].team_colour = CB_GC_TEAM_RED;
    cb_gc_encode(&pk, b);
}

static void init_player(void)
{
    static struct cb_player_config c;
    cb_player_default_config(&c);
    c.player.player_number = 2;
    cb_player_init(&player, &c, 1);
}

/* A fresh player, a GameController socket and a link that answers it. */
static int open_pair(struct cb_gc_link *l, uint16_t *link_port)
{
    init_player();
    uint16_t gc_port;
    int gc = gc_socket(&gc_port);
    char err[200];
    assert_int_equal(cb_gc_link_open(l, 0, gc_port, err, sizeof err), 0);
    *link_port = cb_gc_link_port(l);
    assert_true(*link_port > 0);
    return gc;
}

static void test_packets_reach_the_game_and_returns_come_back(void **state)
{
    (void)state;
    struct cb_gc_link l;
    uint16_t port;
    int gc = open_pair(&l, &port);

    assert_int_equal(cb_gc_link_cycle(&l, &player, 1000), 0); /* nothing yet, nobody to answer */
    assert_int_equal(l.returns_sent, 0);

    uint8_t b[CB_GC_PACKET_SIZE];
    playing_packet(b);
    send_to(gc, port, b, sizeof b);
    cycle_until(&l, 1, 2000);
    assert_int_equal(player.robot.game.state, CB_GAME_PLAYING);
    assert_int_equal(player.robot.game.packets_received, 1);
    assert_int_equal(l.returns_sent, 1);

    uint8_t r[64];
    assert_int_equal(receive(gc, r, sizeof r), CB_GC_RETURN_SIZE);
    int team = 0, number = 0;
    uint32_t msg = 99;
    assert_int_equal(cb_gc_parse_return(r, CB_GC_RETURN_SIZE, &team, &number, &msg), CB_GC_OK);
    assert_int_equal(team, player.robot.team_number);
    assert_int_equal(number, 2);
    assert_int_equal(msg, CB_GC_ALIVE);
    cb_gc_link_close(&l);
    close(gc);
}

static void test_bad_datagrams_are_counted_and_answer_nothing(void **state)
{
    (void)state;
    struct cb_gc_link l;
    uint16_t port;
    int gc = open_pair(&l, &port);
    uint8_t b[CB_GC_PACKET_SIZE + 8];
    playing_packet(b);
    send_to(gc, port, b, 40);                     /* short */
    send_to(gc, port, b, sizeof b);               /* oversized */
    b[0] = 'X';
    send_to(gc, port, b, CB_GC_PACKET_SIZE);      /* wrong header */
    cycle_until(&l, 3, 1000);
    assert_int_equal(l.datagrams, 3);
    assert_int_equal(player.robot.game.packets_ignored, 3);
    assert_int_equal(player.robot.game.packets_received, 0);
    assert_int_equal(player.robot.game.state, CB_GAME_INITIAL);
    assert_int_equal(l.returns_sent, 0); /* no GameController heard: nobody to tell */
    cb_gc_link_close(&l);
    close(gc);
}

static void test_open_on_a_taken_port_fails_with_a_reason(void **state)
{
    (void)state;
    /* An exclusive holder: a socket bound without SO_REUSEADDR. */
    uint16_t port;
    int holder = gc_socket(&port);
    struct cb_gc_link l;
    char err[200] = "";
    assert_int_equal(cb_gc_link_open(&l, port, port, err, sizeof err), -1);
    assert_non_null(strstr(err, "bind"));
    assert_int_equal(l.fd, -1);
    assert_int_equal(cb_gc_link_port(&l), 0);
    assert_int_equal(cb_gc_link_cycle(&l, &player, 0), -1);
    close(holder);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_packets_reach_the_game_and_returns_come_back),
        cmocka_unit_test(test_bad_datagrams_are_counted_and_answer_nothing),
        cmocka_unit_test(test_open_on_a_taken_port_fails_with_a_reason),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
