#define _POSIX_C_SOURCE 200809L
#include "gc_link.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "cb/gc_packet.h"
#include "cb/plan_layers.h"

static int fail(struct cb_gc_link *l, const char *what, char *err, size_t err_size)
{
    snprintf(err, err_size, "GameController link: %s: %s", what, strerror(errno));
    cb_gc_link_close(l);
    return -1;
}

int cb_gc_link_open(struct cb_gc_link *l, uint16_t port, uint16_t return_port, char *err, size_t err_size)
{
    memset(l, 0, sizeof *l);
    l->return_port = return_port;
    l->fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (l->fd < 0)
        return fail(l, "socket", err, err_size);
    int on = 1;
    /* Shared, so a second process on the host (a test, a monitor) can hear
     * the same broadcasts. */
    if (setsockopt(l->fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on) != 0)
        return fail(l, "SO_REUSEADDR", err, err_size);
    if (setsockopt(l->fd, SOL_SOCKET, SO_BROADCAST, &on, sizeof on) != 0)
        return fail(l, "SO_BROADCAST", err, err_size);
    struct sockaddr_in a;
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    a.sin_port = htons(port);
    if (bind(l->fd, (const struct sockaddr *)&a, sizeof a) != 0)
        return fail(l, "bind", err, err_size);
    int flags = fcntl(l->fd, F_GETFL);
    if (flags < 0 || fcntl(l->fd, F_SETFL, flags | O_NONBLOCK) != 0)
        return fail(l, "O_NONBLOCK", err, err_size);
    return 0;
}

uint16_t cb_gc_link_port(const struct cb_gc_link *l)
{
    struct sockaddr_in a;
    socklen_t n = sizeof a;
    if (l->fd < 0 || getsockname(l->fd, (struct sockaddr *)&a, &n) != 0)
        return 0;
    return ntohs(a.sin_port);
}

static void send_return(struct cb_gc_link *l, struct cb_player *p, cb_time_us now)
{
    uint8_t out[CB_GC_RETURN_SIZE];
    if (!l->have_gc || cb_player_gc_return_out(p, now, out) == 0)
        return;
    struct sockaddr_in to = l->gc;
    to.sin_port = htons(l->return_port);
    if (sendto(l->fd, out, sizeof out, 0, (const struct sockaddr *)&to, sizeof to) == (ssize_t)sizeof out)
        l->returns_sent++;
    else
        l->send_errors++;
}

int cb_gc_link_cycle(struct cb_gc_link *l, struct cb_player *p, cb_time_us now)
{
    if (l->fd < 0)
        return -1;
    int n = 0;
    for (;;) {
        /* One byte more than a packet, so an oversized datagram is seen as such. */
        uint8_t buf[CB_GC_PACKET_SIZE + 1];
        struct sockaddr_in from;
        socklen_t from_len = sizeof from;
        ssize_t len = recvfrom(l->fd, buf, sizeof buf, 0, (struct sockaddr *)&from, &from_len);
        if (len < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK)
                break;
            if (errno == EINTR)
                continue;
            return -1;
        }
        n++;
        l->datagrams++;
        struct cb_game g = p->robot.game;
        if (cb_game_state_packet_in(&g, buf, (size_t)len, p->robot.team_number, p->robot.player_number, now) ==
            CB_GC_OK) {
            l->gc = from;
            l->have_gc = 1;
            cb_player_game_in(p, &g, now);
        } else {
            p->robot.game.packets_ignored = g.packets_ignored;
        }
    }
    send_return(l, p, now);
    return n;
}

void cb_gc_link_close(struct cb_gc_link *l)
{
    if (l->fd >= 0)
        close(l->fd);
    l->fd = -1;
}
