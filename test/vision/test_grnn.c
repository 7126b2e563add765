/* GRNN colour-table training on synthetic clusters. */
#include "cb_test.h"

#include <stdlib.h>
#include <string.h>

#include "cb/grnn.h"
#include "cb/rng.h"

#define N_SAMPLES 100000

static struct cb_sample samples[N_SAMPLES];
static struct cb_grnn_work work;
static struct cb_colortable table;

struct cluster {
    int cls;
    float y, u, v, sy, suv;
};

static const struct cluster clusters[] = {
    {CB_COLOR_GREEN, 80, 110, 110, 10, 4},   {CB_COLOR_WHITE, 200, 128, 128, 12, 4},
    {CB_COLOR_ORANGE, 120, 90, 180, 12, 6},  {CB_COLOR_YELLOW, 170, 50, 150, 12, 5},
    {CB_COLOR_BLUE, 110, 170, 90, 12, 5},    {CB_COLOR_RED, 90, 110, 190, 10, 5},
};

static uint8_t clamp8(float x)
{
    return (uint8_t)(x < 0.0f ? 0 : (x > 255.0f ? 255 : (int)(x + 0.5f)));
}

static int make_samples(int n, uint64_t seed)
{
    struct cb_rng rng;
    int k = (int)(sizeof clusters / sizeof clusters[0]);
    cb_rng_seed(&rng, seed, 0);
    for (int i = 0; i < n; i++) {
        const struct cluster *c = &clusters[i % k];
        samples[i].y = clamp8(cb_rng_gaussian(&rng, c->y, c->sy));
        samples[i].u = clamp8(cb_rng_gaussian(&rng, c->u, c->suv));
        samples[i].v = clamp8(cb_rng_gaussian(&rng, c->v, c->suv));
        samples[i].cls = (uint8_t)c->cls;
    }
    return n;
}

static void test_clusters_train_to_their_classes(void **state)
{
    struct cb_grnn_params p;
    struct cb_grnn_accuracy acc;
    int n = make_samples(N_SAMPLES, 1), labelled;
    (void)state;
    cb_grnn_default_params(&p);
    cb_grnn_bin(&work, samples, n, 0, 0, 0);
    labelled = cb_grnn_train(&p, &work, &table);
    assert_true(labelled > 0);
    for (size_t i = 0; i < sizeof clusters / sizeof clusters[0]; i++) {
        const struct cluster *c = &clusters[i];
        assert_int_equal(cb_colortable_classify(&table, (int)c->y, (int)c->u, (int)c->v), c->cls);
    }
    /* Far from every sample: none. */
    assert_int_equal(cb_colortable_classify(&table, 10, 250, 10), CB_COLOR_NONE);
    assert_int_equal(cb_colortable_classify(&table, 250, 0, 0), CB_COLOR_NONE);
    cb_grnn_accuracy(&table, samples, n, 0, 0, 0, &acc);
    print_message("grnn: synthetic accuracy overall=%.4f balanced=%.4f cells=%d\n", acc.overall, acc.balanced,
                  labelled);
    assert_true(acc.overall > 0.97f);
}

static void test_sigma_is_chosen_by_held_out_accuracy(void **state)
{
    const float sigmas[] = {0.5f, 2.0f, 6.0f, 12.0f, 60.0f};
    float acc[5];
    struct cb_grnn_params p;
    int n = make_samples(20000, 2), best;
    (void)state;
    cb_grnn_default_params(&p);
    best = cb_grnn_select_sigma(&p, sigmas, 5, samples, n, 5, 7, &work, &table, acc);
    for (int j = 0; j < 5; j++)
        print_message("grnn: sigma=%.1f heldout_balanced=%.4f\n", sigmas[j], acc[j]);
    assert_in_range(best, 0, 4);
    assert_true(p.sigma == sigmas[best]);
    for (int j = 0; j < 5; j++)
        assert_true(acc[best] >= acc[j]);
    /* A tiny kernel leaves the held-out samples' cells "none"; ties go to
     * the smaller width. */
    assert_true(acc[0] < 0.5f);
    assert_true(best != 0);
    assert_true(acc[best] > 0.95f);
    assert_int_equal(cb_colortable_classify(&table, 120, 90, 180), CB_COLOR_ORANGE);
}

static void test_folds_partition_the_samples(void **state)
{
    int counts[5] = {0};
    (void)state;
    for (int i = 0; i < 10000; i++) {
        int in = 0;
        for (int f = 0; f < 5; f++)
            if (cb_grnn_in_fold(i, 5, f, 3)) {
                counts[f]++;
                in++;
            }
        assert_int_equal(in, 1);
    }
    for (int f = 0; f < 5; f++)
        assert_in_range(counts[f], 1800, 2200);
    assert_false(cb_grnn_in_fold(5, 1, 0, 3));
}

/* 100 sky-blue and 200 robot-blue samples at one (Y, U, V), unbalanced:
 * robot-blue's 200 outweigh; a robot-blue prior of 0.4 makes them weigh 80
 * against 100 and the cell goes to sky-blue. */
static void test_a_lowered_prior_hands_a_shared_cell_to_the_other_class(void **state)
{
    struct cb_grnn_params p;
    (void)state;
    for (int i = 0; i < 300; i++) {
        samples[i].y = 60;
        samples[i].u = 152;
        samples[i].v = 104;
        samples[i].cls = (uint8_t)(i < 100 ? CB_COLOR_BLUE : CB_COLOR_ROBOT_BLUE);
    }
    cb_grnn_default_params(&p);
    p.sigma = 4.0f;
    p.balance = 0;
    cb_grnn_bin(&work, samples, 300, 0, 0, 0);
    cb_grnn_train(&p, &work, &table);
    assert_int_equal(cb_colortable_classify(&table, 60, 152, 104), CB_COLOR_ROBOT_BLUE);
    p.prior[CB_COLOR_ROBOT_BLUE] = 0.4f;
    cb_grnn_train(&p, &work, &table);
    assert_int_equal(cb_colortable_classify(&table, 60, 152, 104), CB_COLOR_BLUE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_clusters_train_to_their_classes),
        cmocka_unit_test(test_sigma_is_chosen_by_held_out_accuracy),
        cmocka_unit_test(test_folds_partition_the_samples),
        cmocka_unit_test(test_a_lowered_prior_hands_a_shared_cell_to_the_other_class),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
