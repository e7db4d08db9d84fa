/* test_json_where.c: the JSON position index, FNV-1a and the error record's format. */
#include "files_testkit.h"
#include "testkit.h"

#include <jansson.h>

#include "sim/files/file_error.h"
#include "sim/files/hash.h"
#include "sim/files/json_where.h"

static json_where *build(const char *text)
{
    json_where *w = json_where_build(text, strlen(text));
    if (!w) tk_die("json_where_build returned NULL", NULL);
    return w;
}

TEST(lines_of_nested_values)
{
    const char *text = "{\n"                        /* 1 */
                       "  \"a\": 1,\n"              /* 2 */
                       "  \"b\": {\n"               /* 3 */
                       "    \"c\": \"x\",\n"        /* 4 */
                       "    \"d\": [10,\n"          /* 5 */
                       "          20,\n"            /* 6 */
                       "          [30, 31]]\n"      /* 7 */
                       "  },\n"                     /* 8 */
                       "  \"e\": [{\"f\": true},\n" /* 9 */
                       "        {\"f\": null}]\n"   /* 10 */
                       "}\n";
    json_where *w = build(text);
    CHECK(json_where_line(w, "") == 1);
    CHECK(json_where_line(w, "a") == 2);
    CHECK(json_where_line(w, "b") == 3);
    CHECK(json_where_line(w, "b.c") == 4);
    CHECK(json_where_line(w, "b.d") == 5);
    CHECK(json_where_line(w, "b.d[0]") == 5);
    CHECK(json_where_line(w, "b.d[1]") == 6);
    CHECK(json_where_line(w, "b.d[2]") == 7);
    CHECK(json_where_line(w, "b.d[2][1]") == 7);
    CHECK(json_where_line(w, "e[0].f") == 9);
    CHECK(json_where_line(w, "e[1].f") == 10);
    CHECK(json_where_line(w, "e[1]") == 10);
    CHECK(json_where_line(w, "nope") == 0);
    CHECK(json_where_line(w, "b.d[3]") == 0);
    CHECK(json_where_count(w) == 15);
    CHECK(!json_where_duplicate(w, NULL, NULL, NULL));

    json_where_pos pos;
    CHECK(json_where_find(w, "b.c", &pos));
    CHECK(pos.end - pos.begin == 3 && memcmp(text + pos.begin, "\"x\"", 3) == 0);
    CHECK(json_where_find(w, "b.d[2]", &pos));
    CHECK(pos.end - pos.begin == 8 && memcmp(text + pos.begin, "[30, 31]", 8) == 0);
    CHECK(json_where_find(w, "b", &pos));
    CHECK(text[pos.begin] == '{' && text[pos.end - 1] == '}');
    json_where_free(w);
}

TEST(strings_with_escapes_and_brackets)
{
    /* Quotes, backslashes, brackets and newlines escaped inside strings must not confuse the
     * nesting or the line count; keys are decoded like jansson decodes them. */
    const char *text = "{\"s\": \"a \\\"quoted\\\" {[ ]} \\\\\",\n"
                       " \"t\\u00e9\": \"line\\nbreak\", \"q\\\"k\": 2,\n"
                       " \"smile\\ud83d\\ude00\": [\"]\", \"}\"],\n"
                       " \"last\": -8.5e-1}";
    json_where *w = build(text);
    CHECK(json_where_line(w, "s") == 1);
    CHECK(json_where_line(w, "t\xc3\xa9") == 2);
    CHECK(json_where_line(w, "q\"k") == 2);
    CHECK(json_where_line(w, "smile\xf0\x9f\x98\x80") == 3);
    CHECK(json_where_line(w, "smile\xf0\x9f\x98\x80[1]") == 3);
    CHECK(json_where_line(w, "last") == 4);
    json_where_pos pos;
    CHECK(json_where_find(w, "last", &pos));
    CHECK(pos.end - pos.begin == 7 && memcmp(text + pos.begin, "-8.5e-1", 7) == 0);

    /* jansson agrees on the keys. */
    json_error_t je;
    json_t *root = json_loads(text, 0, &je);
    CHECK(root != NULL);
    const char *key;
    json_t *v;
    json_object_foreach(root, key, v) CHECK_MSG(json_where_line(w, key) > 0, "key %s", key);
    json_decref(root);
    json_where_free(w);
}

TEST(crlf_and_root_array)
{
    json_where *w = build("[\r\n1,\r\n{\"a\":\r\n2}]");
    CHECK(json_where_line(w, "") == 1);
    CHECK(json_where_line(w, "[0]") == 2);
    CHECK(json_where_line(w, "[1]") == 3);
    CHECK(json_where_line(w, "[1].a") == 4);
    json_where_free(w);
}

TEST(keys_holding_dots)
{
    /* s58.json's notes are keyed "rotor.rotor_radius_m": a lookup tries every split, and when
     * two values share a path as text the first in the text answers. */
    const char *text = "{\"notes\": {\"rotor.radius\": \"x\"},\n"
                       " \"a.b\": 1,\n"
                       " \"a\": {\"b\": 2, \"c[0]\": [3]}}";
    json_where *w = build(text);
    CHECK(json_where_line(w, "notes.rotor.radius") == 1);
    CHECK(json_where_line(w, "a.b") == 2);
    CHECK(json_where_line(w, "a") == 3);
    CHECK(json_where_line(w, "a.c[0]") == 3);
    CHECK(json_where_line(w, "a.c[0][0]") == 3);
    CHECK(json_where_line(w, "a.c") == 0);
    CHECK(json_where_count(w) == 8);
    CHECK(!json_where_duplicate(w, NULL, NULL, NULL));
    json_where_free(w);
}

TEST(duplicates)
{
    const char *text = "{\"a\": 1,\n \"b\": {\"x\": 1,\n \"x\": 2},\n \"a\": 3}";
    json_where *w = build(text);
    const char *path = NULL;
    int line = 0, first = 0;
    CHECK(json_where_duplicate(w, &path, &line, &first));
    CHECK_STR(path, "b.x");
    CHECK(line == 3 && first == 2);
    CHECK(json_where_line(w, "a") == 1); /* the first occurrence keeps its place */
    json_where_free(w);

    /* A repeated container: its values join the first one's path; new ones get a place. */
    w = build("{\"o\": {\"x\": 1},\n \"o\": {\"x\": 2,\n \"y\": [4, 5]}}");
    CHECK(json_where_duplicate(w, &path, &line, &first));
    CHECK_STR(path, "o");
    CHECK(line == 2 && first == 1);
    CHECK(json_where_line(w, "o.x") == 1);
    CHECK(json_where_line(w, "o.y[1]") == 3);
    CHECK(json_where_count(w) == 6);
    json_where_free(w);
}

/* Every value jansson sees has a position, for every shipped file. */
static void walk(const json_t *v, const char *path, const json_where *w, int *missing, int *count)
{
    (*count)++;
    if (json_where_line(w, path) <= 0) {
        (*missing)++;
        fprintf(stderr, "  no position for '%s'\n", path);
    }
    char sub[512];
    if (json_is_object(v)) {
        const char *key;
        json_t *c;
        json_object_foreach((json_t *)v, key, c)
        {
            if (path[0])
                snprintf(sub, sizeof sub, "%s.%s", path, key);
            else
                snprintf(sub, sizeof sub, "%s", key);
            walk(c, sub, w, missing, count);
        }
    } else if (json_is_array(v)) {
        for (size_t i = 0; i < json_array_size(v); i++) {
            snprintf(sub, sizeof sub, "%s[%zu]", path, i);
            walk(json_array_get(v, i), sub, w, missing, count);
        }
    }
}

TEST(agrees_with_jansson_on_shipped_files)
{
    const char *names[] = {"scenarios/helicopters/s58.json", "scenarios/default.json",
                           "scenarios/hover-30ft.json", "scenarios/climb-60kt.json"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        char *path = tk_path(tk_source_dir(), names[i]);
        size_t len;
        char *text = tk_read(path, &len);
        json_error_t je;
        json_t *root = json_loadb(text, len, JSON_REJECT_DUPLICATES, &je);
        CHECK_MSG(root != NULL, "%s: %s", names[i], je.text);
        json_where *w = json_where_build(text, len);
        CHECK(w != NULL);
        if (root && w) {
            int missing = 0, count = 0;
            walk(root, "", w, &missing, &count);
            CHECK_MSG(missing == 0, "%s: %d of %d values without a position", names[i], missing,
                      count);
            CHECK(json_where_count(w) == (size_t)count);
        }
        json_decref(root);
        json_where_free(w);
        free(text);
        free(path);
    }
}

TEST(survives_malformed_text)
{
    /* Truncations at every byte, stray closers, unterminated strings and escapes, binary junk:
     * no crash, no read outside the text (the ASan and valgrind runs check that). */
    const char *doc = "{\"a\": [1, {\"b\": \"c\\\"\\u12\"}], \"d\\u00\": tru, \"e\": 1e5}";
    size_t n = strlen(doc);
    for (size_t k = 0; k <= n; k++) {
        char *cut = malloc(k ? k : 1);
        memcpy(cut, doc, k);
        json_where *w = json_where_build(cut, k);
        CHECK(w != NULL);
        json_where_free(w);
        free(cut);
    }
    const char *junk[] = {"}}]]",   "\"unterminated",   "\\",
                          "{\"k\"", "{\"k\":",          "[,,,]",
                          "{:1}",   "\x01\xff\x00\x80", "{\"a\":1}{\"b\":2}",
                          ""};
    for (size_t i = 0; i < sizeof junk / sizeof junk[0]; i++) {
        json_where *w = json_where_build(junk[i], strlen(junk[i]));
        CHECK(w != NULL);
        json_where_free(w);
    }
    json_where *w = json_where_build(NULL, 0);
    CHECK(w != NULL && json_where_count(w) == 0);
    json_where_free(w);
}

TEST(large_array)
{
    /* The table grows; lookups stay right. 20000 values on 20000 lines. */
    enum { N = 20000 };
    char *text = malloc((size_t)N * 8 + 16);
    size_t n = 0;
    text[n++] = '[';
    for (int i = 0; i < N; i++) n += (size_t)sprintf(text + n, "%s\n%d", i ? "," : "", i);
    text[n++] = ']';
    json_where *w = json_where_build(text, n);
    CHECK(w && json_where_count(w) == N + 1);
    CHECK(json_where_line(w, "[0]") == 2);
    CHECK(json_where_line(w, "[12345]") == 12347);
    CHECK(json_where_line(w, "[19999]") == N + 1);
    json_where_free(w);
    free(text);
}

/* ---- bounded cost whatever the shape ---------------------------------------------------- */

/* A growable text for the generated documents. */
typedef struct gen {
    char *s;
    size_t n, cap;
} gen;

static void gen_put(gen *g, const char *s, size_t n)
{
    if (g->n + n + 1 > g->cap) {
        g->cap = 2 * (g->n + n + 1);
        g->s = realloc(g->s, g->cap);
        if (!g->s) tk_die("out of memory", NULL);
    }
    memcpy(g->s + g->n, s, n);
    g->n += n;
    g->s[g->n] = '\0';
}

static void gen_str(gen *g, const char *s)
{
    gen_put(g, s, strlen(s));
}

static void gen_key(gen *g, char c, size_t len)
{
    gen_put(g, "\"", 1);
    for (size_t i = 0; i < len; i++) gen_put(g, &c, 1);
    gen_put(g, "\": ", 3);
}

/* The index of text, checked to hold count values, with its peak bytes per byte of text. */
static double peak_per_byte(const gen *g, size_t count, const char *what)
{
    json_where *w = json_where_build(g->s, g->n);
    CHECK_MSG(w != NULL, "%s: not indexed", what);
    if (!w) return 0.0;
    CHECK_MSG(json_where_count(w) == count, "%s: %zu values, expected %zu", what,
              json_where_count(w), count);
    const double r = (double)json_where_peak_bytes(w) / (double)g->n;
    printf("  %s: %zu bytes, %zu values, index peak %zu bytes (%.1f per byte of text)\n", what,
           g->n, count, json_where_peak_bytes(w), r);
    json_where_free(w);
    return r;
}

TEST(memory_linear_in_the_text_whatever_its_shape)
{
    /* The index used to copy every value's whole dotted path: the wide document below (the
     * issue's reproducer at a tenth of its size: one 4000-byte key over 10^5 numbers) took
     * 2000 bytes per byte of text, the deep one (1000 objects nested under 100-byte keys) 3800,
     * and 10^5 nested arrays 15 GB in 3 minutes. Now a value costs one 24-byte node and at most
     * 16 bytes of hash table (load 1/4 to 1/2), each key is kept once, an open container a
     * 12-byte stack frame, and arrays grow by doubling (up to twice their size, three times
     * while a block moves). The bounds are those worst cases over the text's fewest bytes per
     * value (2 for "0,", 1 for "[" and 1 for "]"); a file of autorot's shape (keys and numbers)
     * costs a few bytes per byte. The counts are the index's own, the same in every build. */
    enum { WIDE = 100000, DEEP = 1000, KEY = 100, BRACKETS = 100000 };
    gen g = {0};

    gen_str(&g, "{");
    gen_key(&g, 'k', 4000);
    gen_str(&g, "[");
    for (int i = 0; i < WIDE; i++) gen_str(&g, i ? ",0" : "0");
    gen_str(&g, "]}");
    /* Per 2 bytes of text: 3 x 24 (nodes) + 24 (slots, old and new tables) = 96. */
    const double wide = peak_per_byte(&g, WIDE + 2, "wide: a 4000-byte key over 10^5 numbers");
    CHECK_MSG(wide <= 48.0, "wide: %.1f bytes of index per byte of text", wide);

    g.n = 0;
    for (int i = 0; i < DEEP; i++) {
        gen_str(&g, "{");
        gen_key(&g, (char)('a' + i % 26), KEY);
    }
    gen_str(&g, "1");
    for (int i = 0; i < DEEP; i++) gen_str(&g, "}");
    /* Per 105 bytes of text: the key's 100 bytes (three times while the arena grows), plus
     * the pending key's buffer and a node: under 4 per byte. */
    const double deep = peak_per_byte(&g, DEEP + 1, "deep: 1000 objects under 100-byte keys");
    CHECK_MSG(deep <= 4.0, "deep: %.1f bytes of index per byte of text", deep);

    g.n = 0;
    for (int i = 0; i < BRACKETS; i++) gen_str(&g, "[");
    for (int i = 0; i < BRACKETS; i++) gen_str(&g, "]");
    /* The worst shape, a container per opening byte: per 2 bytes of text 3 x 24 (nodes) + 24
     * (slots) + 3 x 12 (stack frames) = 132. */
    const double brackets = peak_per_byte(&g, BRACKETS, "deepest: 10^5 nested arrays");
    CHECK_MSG(brackets <= 66.0, "deepest: %.1f bytes of index per byte of text", brackets);

    /* A shipped file: a few bytes of index per byte. */
    char *path = tk_path(tk_source_dir(), "scenarios/helicopters/s58.json");
    size_t len;
    char *text = tk_read(path, &len);
    json_where *w = json_where_build(text, len);
    CHECK(w != NULL);
    if (w) {
        const double r = (double)json_where_peak_bytes(w) / (double)len;
        printf("  s58.json: %zu bytes, index peak %zu bytes (%.1f per byte)\n", len,
               json_where_peak_bytes(w), r);
        CHECK_MSG(r <= 4.0, "s58.json: %.1f bytes of index per byte of text", r);
    }
    json_where_free(w);
    free(text);
    free(path);
    free(g.s);
}

TEST(fnv1a_vectors)
{
    /* Reference values of FNV-1a 64 (Fowler/Noll/Vo test suite). */
    CHECK(hash_fnv1a(HASH_FNV1A_INIT, "", 0) == UINT64_C(0xcbf29ce484222325));
    CHECK(hash_fnv1a(HASH_FNV1A_INIT, "a", 1) == UINT64_C(0xaf63dc4c8601ec8c));
    CHECK(hash_fnv1a(HASH_FNV1A_INIT, "foobar", 6) == UINT64_C(0x85944171f73967e8));
    uint64_t h = hash_fnv1a(hash_fnv1a(HASH_FNV1A_INIT, "foo", 3), "bar", 3);
    CHECK(h == UINT64_C(0x85944171f73967e8));
    CHECK(hash_fnv1a(HASH_FNV1A_INIT, NULL, 0) == HASH_FNV1A_INIT);
    /* Eight bytes a turn (hash.c) against one byte a call, over every length to 40 at every
     * alignment: the same bytes in the same order, whatever the split. */
    unsigned char buf[48];
    uint64_t x = 88172645463325252u;
    for (size_t i = 0; i < sizeof buf; i++) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        buf[i] = (unsigned char)x;
    }
    for (size_t off = 0; off < 8; off++)
        for (size_t n = 0; n <= 40; n++) {
            uint64_t one = HASH_FNV1A_INIT;
            for (size_t i = 0; i < n; i++) one = hash_fnv1a(one, buf + off + i, 1);
            CHECK_MSG(hash_fnv1a(HASH_FNV1A_INIT, buf + off, n) == one, "%zu bytes at %zu", n, off);
        }
}

TEST(error_format)
{
    file_error e;
    char buf[1024];
    file_error_set(&e, "s58.json", 12, "rotor.rotor_radius_m", "-8.5", "1 to 30 m",
                   "must be a number from %s", "1 to 30 m");
    CHECK_STR(file_error_format(&e, buf, sizeof buf),
              "s58.json:12: field 'rotor.rotor_radius_m' = -8.5: must be a number from 1 to 30 m");
    file_error_set(&e, "x.json", 3, "a.b", NULL, "true or false", "is missing");
    CHECK_STR(file_error_format(&e, buf, sizeof buf),
              "x.json:3: field 'a.b': is missing (allowed: true or false)");
    file_error_set(&e, "x.json", 0, NULL, NULL, NULL, "cannot open: %s", "No such file");
    CHECK_STR(file_error_format(&e, buf, sizeof buf), "x.json: cannot open: No such file");
    CHECK(e.line == 0 && e.field[0] == '\0');
    file_error_clear(&e);
    CHECK_STR(file_error_format(&e, buf, sizeof buf), "bad input");
    CHECK(file_error_set(NULL, "f", 1, NULL, NULL, NULL, "x") == -1);
    /* Truncation is safe. */
    file_error_set(&e, "a-long-file-name.json", 100, "f", "v", NULL, "message");
    CHECK(strlen(file_error_format(&e, buf, 10)) == 9);
}

int main(void)
{
    RUN(lines_of_nested_values);
    RUN(strings_with_escapes_and_brackets);
    RUN(crlf_and_root_array);
    RUN(keys_holding_dots);
    RUN(duplicates);
    RUN(agrees_with_jansson_on_shipped_files);
    RUN(survives_malformed_text);
    RUN(large_array);
    RUN(memory_linear_in_the_text_whatever_its_shape);
    RUN(fnv1a_vectors);
    RUN(error_format);
    return TESTKIT_DONE();
}
