/* testkit.h: a minimal test harness for autorot's ctest executables.
 *
 * A test file defines cases with TEST(name) and lists them in main with RUN(name). Each check
 * prints the file, line, expression and the numbers involved when it fails, and the process
 * exits non-zero if any check failed. TESTKIT_NEAR takes an absolute tolerance and
 * TESTKIT_REL a relative one; say in a comment why the tolerance is what it is.
 */
#ifndef AUTOROT_TESTKIT_H
#define AUTOROT_TESTKIT_H

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

typedef struct testkit_state {
    int checks;
    int failures;
    const char *current;
    int n_only; /* TESTKIT_ONLY: run only these cases (0: all) */
    char **only;
} testkit_state;

static testkit_state testkit_g; /* test-process state: the one exception to "no globals" */

#define TEST(name) static void test_##name(void)
/* Wall time for RUN's report (C11 timespec_get: no POSIX needed). */
static inline double testkit_now_s(void)
{
    struct timespec ts;
    timespec_get(&ts, TIME_UTC);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int testkit_selected(const char *name)
{
    int positives = 0, named = 0;
    for (int i = 0; i < testkit_g.n_only; i++) {
        const char *a = testkit_g.only[i];
        if (a[0] == '-') {
            if (strcmp(a + 1, name) == 0) return 0;
        } else {
            positives++;
            if (strcmp(a, name) == 0) named = 1;
        }
    }
    return positives == 0 || named;
}

/* In main, before the RUNs: the cases named on the command line run, those named with a
 * leading '-' do not (all when none is named), so that a heavy test file can be registered as
 * several ctest entries that run in parallel without listing every case twice. */
#define TESTKIT_ONLY(argc, argv) (testkit_g.n_only = (argc)-1, testkit_g.only = (argv) + 1)

#define RUN(name)                                                                                  \
    do {                                                                                           \
        if (!testkit_selected(#name)) break;                                                       \
        int before_ = testkit_g.failures;                                                          \
        testkit_g.current = #name;                                                                 \
        const double t0_ = testkit_now_s();                                                        \
        test_##name();                                                                             \
        printf("%s %s (%.1f s)\n", testkit_g.failures == before_ ? "ok  " : "FAIL", #name,         \
               testkit_now_s() - t0_);                                                             \
        fflush(stdout);                                                                            \
    } while (0)
#define TESTKIT_DONE()                                                                             \
    (printf("%d checks, %d failed\n", testkit_g.checks, testkit_g.failures),                       \
     testkit_g.failures ? 1 : 0)

#define CHECK(cond)                                                                                \
    do {                                                                                           \
        testkit_g.checks++;                                                                        \
        if (!(cond)) {                                                                             \
            testkit_g.failures++;                                                                  \
            fprintf(stderr, "%s:%d: [%s] check failed: %s\n", __FILE__, __LINE__,                  \
                    testkit_g.current, #cond);                                                     \
        }                                                                                          \
    } while (0)

#define CHECK_MSG(cond, ...)                                                                       \
    do {                                                                                           \
        testkit_g.checks++;                                                                        \
        if (!(cond)) {                                                                             \
            testkit_g.failures++;                                                                  \
            fprintf(stderr, "%s:%d: [%s] check failed: %s: ", __FILE__, __LINE__,                  \
                    testkit_g.current, #cond);                                                     \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
        }                                                                                          \
    } while (0)

/* |actual - expected| <= tol */
#define CHECK_NEAR(actual, expected, tol)                                                          \
    do {                                                                                           \
        double a_ = (actual), e_ = (expected), t_ = (tol);                                         \
        testkit_g.checks++;                                                                        \
        if (!(fabs(a_ - e_) <= t_)) {                                                              \
            testkit_g.failures++;                                                                  \
            fprintf(stderr, "%s:%d: [%s] %s = %.10g, expected %.10g +- %.3g (off by %.3g)\n",      \
                    __FILE__, __LINE__, testkit_g.current, #actual, a_, e_, t_, a_ - e_);          \
        }                                                                                          \
    } while (0)

/* |actual - expected| <= rel * |expected| */
#define CHECK_REL(actual, expected, rel)                                                           \
    do {                                                                                           \
        double a_ = (actual), e_ = (expected), r_ = (rel);                                         \
        testkit_g.checks++;                                                                        \
        if (!(fabs(a_ - e_) <= r_ * fabs(e_))) {                                                   \
            testkit_g.failures++;                                                                  \
            fprintf(stderr, "%s:%d: [%s] %s = %.10g, expected %.10g within %.3g%% (off %.3g%%)\n", \
                    __FILE__, __LINE__, testkit_g.current, #actual, a_, e_, 100.0 * r_,            \
                    100.0 * (a_ - e_) / e_);                                                       \
        }                                                                                          \
    } while (0)

#define CHECK_STR(actual, expected)                                                                \
    do {                                                                                           \
        const char *a_ = (actual), *e_ = (expected);                                               \
        testkit_g.checks++;                                                                        \
        if (!a_ || strcmp(a_, e_) != 0) {                                                          \
            testkit_g.failures++;                                                                  \
            fprintf(stderr, "%s:%d: [%s] %s = \"%s\", expected \"%s\"\n", __FILE__, __LINE__,      \
                    testkit_g.current, #actual, a_ ? a_ : "(null)", e_);                           \
        }                                                                                          \
    } while (0)

#endif
