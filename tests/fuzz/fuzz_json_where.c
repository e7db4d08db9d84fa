/* fuzz_json_where.c: the JSON position index (sim/files/json_where.h) from any bytes: it never
 * reads outside the text, its memory stays linear in it (at most 132 bytes of index per byte:
 * tests/files/test_json_where.c's 132 bytes per container, 66 per byte of balanced brackets,
 * for text that only opens them, "[[[{{{..." unclosed), and when jansson accepts the text (without
 * duplicate keys) every value it sees has a position whose first byte fits the value's type,
 * for every path without '.' or '[' in its keys (those may share a path with another value). */
#include "fuzz_util.h"

#include <jansson.h>

#include "sim/files/json_where.h"

enum { PATH_MAX_FUZZ = 1024 };

static bool plain_key(const char *k)
{
    return !strpbrk(k, ".[") && k[0];
}

static void walk(const json_t *v, char *path, size_t len, const json_where *w, const char *text,
                 size_t size)
{
    json_where_pos pos;
    FUZZ_ASSERT(json_where_find(w, path, &pos), "no position for '%s'", path);
    FUZZ_ASSERT(pos.begin < pos.end && pos.end <= size && pos.line >= 1, "'%s': %zu..%zu of %zu",
                path, pos.begin, pos.end, size);
    const char c = text[pos.begin];
    switch (json_typeof(v)) {
    case JSON_OBJECT:
        FUZZ_ASSERT(c == '{', "'%s' is an object at '%c'", path, c);
        break;
    case JSON_ARRAY:
        FUZZ_ASSERT(c == '[', "'%s' is an array at '%c'", path, c);
        break;
    case JSON_STRING:
        FUZZ_ASSERT(c == '"', "'%s' is a string at '%c'", path, c);
        break;
    default:
        FUZZ_ASSERT(c != '{' && c != '[' && c != '"', "'%s' is a scalar at '%c'", path, c);
    }
    if (json_is_object(v)) {
        const char *key;
        json_t *c2;
        json_object_foreach((json_t *)v, key, c2)
        {
            const size_t k = strlen(key);
            if (!plain_key(key) || len + k + 2 >= PATH_MAX_FUZZ) continue;
            size_t n = len;
            if (len) path[n++] = '.';
            memcpy(path + n, key, k + 1);
            walk(c2, path, n + k, w, text, size);
            path[len] = '\0';
        }
    } else if (json_is_array(v)) {
        for (size_t i = 0; i < json_array_size(v); i++) {
            if (len + 24 >= PATH_MAX_FUZZ) break;
            const int n = snprintf(path + len, PATH_MAX_FUZZ - len, "[%zu]", i);
            walk(json_array_get(v, i), path, len + (size_t)n, w, text, size);
            path[len] = '\0';
        }
    }
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *text = (const char *)data; /* not NUL-terminated: the index must not need it */
    json_where *w = json_where_build(text, size);
    FUZZ_ASSERT(w != NULL, "not indexed (%zu bytes)", size);
    FUZZ_ASSERT(json_where_peak_bytes(w) <= 132 * size + 4096, "%zu bytes of index for %zu",
                json_where_peak_bytes(w), size);
    /* Lookups of paths made of the text's own bytes: no crash, whatever they are. */
    char q[65];
    const size_t nq = size < 64 ? size : 64;
    memcpy(q, text, nq);
    q[nq] = '\0';
    json_where_pos pos;
    (void)json_where_find(w, q, &pos);
    (void)json_where_line(w, "");
    const char *dup;
    int line, first;
    if (json_where_duplicate(w, &dup, &line, &first))
        FUZZ_ASSERT(dup && line >= 1 && first >= 1 && first <= line, "duplicate '%s' %d %d",
                    dup ? dup : "", line, first);
    json_error_t je;
    json_t *root = json_loadb(text, size, JSON_REJECT_DUPLICATES | JSON_DECODE_ANY, &je);
    if (root) {
        char path[PATH_MAX_FUZZ] = "";
        walk(root, path, 0, w, text, size);
        json_decref(root);
    }
    json_where_free(w);
    return 0;
}
