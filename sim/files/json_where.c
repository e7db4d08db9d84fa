/* json_where.c: a one-pass scanner that indexes JSON values by key path.
 *
 * The scanner is a small tolerant tokenizer with a stack of open containers. Each value
 * becomes one node of a tree: its parent node and one path component (an object key, kept
 * once in a key arena, or an array index), never its whole path, so that memory and time stay
 * linear in the text whatever its shape: a 2 MB file with one 4000-byte key over 10^6 array
 * elements used to copy that key 10^6 times (2.8 GB). Nodes are found through an
 * open-addressing hash table (FNV-1a of the parent and the component, linear probing); a value
 * whose parent and component are already there is a duplicate key, and the values inside a
 * duplicate container join the first one's node as their parent. Lookups walk the path's
 * components from the root. Every allocation goes through alloc_* so that the index can state
 * its own peak use (json_where_peak_bytes).
 */
#include "sim/files/json_where.h"
#include "sim/files/hash.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define NONE      UINT32_MAX /* no node */
#define KEY_INDEX UINT32_MAX /* node.key_len of an array element: key holds the index */
#define KEY_ROOT  (UINT32_MAX - 1)

/* One indexed value: 24 bytes, whatever its path. */
typedef struct node {
    uint32_t parent;  /* NONE for the root */
    uint32_t key;     /* object member: offset of its decoded key in keys; element: its index */
    uint32_t key_len; /* object member: key length; KEY_INDEX or KEY_ROOT */
    uint32_t line;
    uint32_t begin, end;
} node;

struct json_where {
    node *nodes;
    uint32_t n, cap;
    uint32_t *slots; /* node index + 1; 0 is empty */
    uint32_t n_slots;
    char *keys; /* decoded keys of object members, back to back */
    uint32_t keys_len, keys_cap;
    char *dup_path; /* first repeated key */
    int dup_line, dup_first_line;
    size_t bytes, peak; /* allocated through alloc_*, now and at most */
};

typedef struct buf {
    char *s;
    size_t len, cap;
} buf;

/* One open container. */
typedef struct frame {
    uint32_t node;  /* its node (the first occurrence's for a duplicate key), or NONE */
    uint32_t index; /* arrays: index of the next element */
    uint8_t flags;  /* FRAME_* */
} frame;

enum { FRAME_OBJECT = 1, FRAME_OWNS = 2, FRAME_HAVE_KEY = 4 };

typedef struct scan {
    const char *t;
    size_t len, pos;
    int line;
    json_where *w;
    buf key; /* the pending key, decoded */
    frame *stack;
    size_t depth, stack_cap;
    bool root_seen;
    bool oom;
} scan;

/* ---- accounted allocation ---------------------------------------------------------------- */

static void *alloc_resize(json_where *w, void *p, size_t old_size, size_t new_size)
{
    /* A moving realloc holds both blocks for a moment: count them both. */
    size_t during = w->bytes + new_size;
    void *q = realloc(p, new_size);
    if (!q) return NULL;
    if (during > w->peak) w->peak = during;
    w->bytes = w->bytes - old_size + new_size;
    return q;
}

static void alloc_free(json_where *w, void *p, size_t size)
{
    free(p);
    if (p) w->bytes -= size;
}

/* Grows an array of elem-sized items to hold at least need, doubling. */
static bool grow(json_where *w, void **p, size_t *cap, size_t need, size_t elem, size_t max)
{
    if (need <= *cap) return true;
    size_t c = *cap ? *cap : 16;
    while (c < need) {
        if (c > max / 2) {
            c = max;
            break;
        }
        c *= 2;
    }
    if (c < need || c > SIZE_MAX / elem) return false;
    void *q = alloc_resize(w, *p, *cap * elem, c * elem);
    if (!q) return false;
    *p = q;
    *cap = c;
    return true;
}

static bool buf_append(json_where *w, buf *b, const char *s, size_t n)
{
    size_t cap = b->cap;
    void *p = b->s;
    if (!grow(w, &p, &cap, b->len + n, 1, SIZE_MAX)) return false;
    b->s = p;
    b->cap = cap;
    if (n) memcpy(b->s + b->len, s, n);
    b->len += n;
    return true;
}

/* ---- the table --------------------------------------------------------------------------- */

static uint64_t mix(uint64_t h)
{
    /* MurmurHash3's 64-bit finaliser: every input bit reaches the slot bits. */
    h ^= h >> 33;
    h *= UINT64_C(0xff51afd7ed558ccd);
    h ^= h >> 33;
    h *= UINT64_C(0xc4ceb9fe1a85ec53);
    h ^= h >> 33;
    return h;
}

/* The hash of a child of parent: a key (key_len bytes), an index (key_len KEY_INDEX) or the
 * root (KEY_ROOT). */
static uint64_t child_hash(uint32_t parent, const char *key, uint32_t key_len, uint32_t index)
{
    uint64_t h = hash_fnv1a(HASH_FNV1A_INIT, &parent, sizeof parent);
    if (key_len == KEY_ROOT) {
        h = hash_fnv1a(h, "$", 1);
    } else if (key_len == KEY_INDEX) {
        h = hash_fnv1a(h, "[", 1);
        h = hash_fnv1a(h, &index, sizeof index);
    } else {
        h = hash_fnv1a(h, ".", 1);
        h = hash_fnv1a(h, key, key_len);
    }
    return mix(h);
}

static bool node_is(const json_where *w, const node *nd, uint32_t parent, const char *key,
                    uint32_t key_len, uint32_t index)
{
    if (nd->parent != parent || nd->key_len != key_len) return false;
    if (key_len == KEY_INDEX) return nd->key == index;
    return key_len == 0 || key_len == KEY_ROOT || memcmp(w->keys + nd->key, key, key_len) == 0;
}

/* The node that is parent's child (key or index), or NONE. */
static uint32_t table_find(const json_where *w, uint32_t parent, const char *key, uint32_t key_len,
                           uint32_t index)
{
    if (w->n_slots == 0) return NONE;
    const uint32_t mask = w->n_slots - 1;
    for (uint32_t i = (uint32_t)child_hash(parent, key, key_len, index) & mask;;
         i = (i + 1) & mask) {
        const uint32_t e = w->slots[i];
        if (e == 0) return NONE;
        if (node_is(w, &w->nodes[e - 1], parent, key, key_len, index)) return e - 1;
    }
}

static uint64_t node_hash(const json_where *w, const node *nd)
{
    /* Only a member's key is in the arena (which is NULL until the first key). */
    const bool member = nd->key_len != KEY_INDEX && nd->key_len != KEY_ROOT && w->keys;
    return child_hash(nd->parent, member ? w->keys + nd->key : NULL, nd->key_len, nd->key);
}

static void table_put(json_where *w, uint32_t e)
{
    const uint32_t mask = w->n_slots - 1;
    uint32_t i = (uint32_t)node_hash(w, &w->nodes[e]) & mask;
    while (w->slots[i]) i = (i + 1) & mask;
    w->slots[i] = e + 1;
}

/* Keeps the load at most one half (n_slots a power of two). */
static bool table_reserve(json_where *w, uint32_t n)
{
    if (w->n_slots && (uint64_t)2 * n <= w->n_slots) return true;
    uint64_t want = w->n_slots ? 2 * (uint64_t)w->n_slots : 64;
    while (want < 2 * (uint64_t)n) want *= 2;
    if (want > UINT32_MAX) return false;
    const size_t size = (size_t)want * sizeof(uint32_t);
    uint32_t *slots = alloc_resize(w, NULL, 0, size);
    if (!slots) return false;
    memset(slots, 0, size);
    alloc_free(w, w->slots, (size_t)w->n_slots * sizeof(uint32_t));
    w->slots = slots;
    w->n_slots = (uint32_t)want;
    for (uint32_t e = 0; e < w->n; e++) table_put(w, e);
    return true;
}

/* ---- recording values -------------------------------------------------------------------- */

/* The text of node nd's own path component: "key" (under the root), ".key" or "[i]". The key's
 * bytes stay in w->keys; tmp holds the rest. */
static void component(const json_where *w, const node *nd, char tmp[16], const char **key,
                      size_t *key_len, size_t *tmp_len)
{
    *tmp_len = 0;
    *key = NULL;
    *key_len = 0;
    if (nd->key_len == KEY_INDEX) {
        char rev[12];
        size_t r = 0;
        uint32_t v = nd->key;
        do {
            rev[r++] = (char)('0' + v % 10);
            v /= 10;
        } while (v);
        tmp[(*tmp_len)++] = '[';
        while (r) tmp[(*tmp_len)++] = rev[--r];
        tmp[(*tmp_len)++] = ']';
        return;
    }
    if (nd->parent != NONE && w->nodes[nd->parent].key_len != KEY_ROOT) tmp[(*tmp_len)++] = '.';
    *key = nd->key_len ? w->keys + nd->key : "";
    *key_len = nd->key_len;
}

/* The dotted path of node e into out (len + 1 bytes, len from a first call with out NULL).
 * Returns the path's length. */
static size_t path_text(const json_where *w, uint32_t e, char *out)
{
    size_t len = 0;
    for (uint32_t k = e; w->nodes[k].key_len != KEY_ROOT; k = w->nodes[k].parent) {
        char tmp[16];
        const char *key;
        size_t key_len, tmp_len;
        component(w, &w->nodes[k], tmp, &key, &key_len, &tmp_len);
        len += key_len + tmp_len;
    }
    if (!out) return len;
    char *end = out + len;
    *end = '\0';
    for (uint32_t k = e; w->nodes[k].key_len != KEY_ROOT; k = w->nodes[k].parent) {
        char tmp[16];
        const char *key;
        size_t key_len, tmp_len;
        component(w, &w->nodes[k], tmp, &key, &key_len, &tmp_len);
        end -= key_len;
        if (key_len) memcpy(end, key, key_len);
        end -= tmp_len;
        memcpy(end, tmp, tmp_len);
    }
    return len;
}

static void note_duplicate(scan *sc, uint32_t old)
{
    json_where *w = sc->w;
    if (w->dup_path) return;
    const size_t len = path_text(w, old, NULL);
    char *p = alloc_resize(w, NULL, 0, len + 1);
    if (!p) {
        sc->oom = true;
        return;
    }
    path_text(w, old, p);
    w->dup_path = p;
    w->dup_line = sc->line;
    w->dup_first_line = (int)w->nodes[old].line;
}

/* Records the value starting at begin, the child of parent named by the pending key (objects)
 * or index (arrays); fresh_parent: the parent's first occurrence is the one open. Sets *node_out to
 * its node and returns true if this occurrence owns it; a repeated key gives the first occurrence's
 * node and false. */
static bool record(scan *sc, uint32_t parent, bool is_root, bool fresh_parent, uint32_t index,
                   size_t begin, uint32_t *node_out)
{
    json_where *w = sc->w;
    *node_out = NONE;
    const char *key = NULL;
    uint32_t key_len = KEY_INDEX;
    if (is_root) {
        key_len = KEY_ROOT;
    } else if (index == NONE) {
        if (sc->key.len >= KEY_ROOT) { /* a key of 4 GiB: the text is too large anyway */
            sc->oom = true;
            return false;
        }
        key = sc->key.s;
        key_len = (uint32_t)sc->key.len;
    }
    /* An element of an array seen for the first time cannot be there yet (keys can repeat). */
    const bool new_for_sure = is_root || (fresh_parent && key_len == KEY_INDEX);
    const uint32_t old = new_for_sure ? NONE : table_find(w, parent, key, key_len, index);
    if (old != NONE) {
        note_duplicate(sc, old);
        *node_out = old;
        return false;
    }
    if (w->n == NONE - 1 || !table_reserve(w, w->n + 1)) {
        sc->oom = true;
        return false;
    }
    size_t cap = w->cap;
    void *p = w->nodes;
    if (!grow(w, &p, &cap, (size_t)w->n + 1, sizeof(node), UINT32_MAX)) {
        sc->oom = true;
        return false;
    }
    w->nodes = p;
    w->cap = (uint32_t)cap;
    uint32_t key_at = index;
    if (key_len != KEY_INDEX && key_len != KEY_ROOT) {
        size_t kcap = w->keys_cap;
        void *k = w->keys;
        if ((uint64_t)w->keys_len + key_len >= UINT32_MAX ||
            !grow(w, &k, &kcap, (size_t)w->keys_len + key_len, 1, UINT32_MAX)) {
            sc->oom = true;
            return false;
        }
        w->keys = k;
        w->keys_cap = (uint32_t)kcap;
        if (key_len) memcpy(w->keys + w->keys_len, key, key_len);
        key_at = w->keys_len;
        w->keys_len += key_len;
    }
    const uint32_t e = w->n++;
    w->nodes[e] = (node){.parent = parent,
                         .key = key_at,
                         .key_len = key_len,
                         .line = (uint32_t)sc->line,
                         .begin = (uint32_t)begin,
                         .end = (uint32_t)begin};
    table_put(w, e);
    *node_out = e;
    return true;
}

/* ---- the tokenizer ----------------------------------------------------------------------- */

static int hex_digit(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* Reads 4 hex digits at t[p..p+4) into *u; false if they are not there. */
static bool read_hex4(const scan *sc, size_t p, unsigned *u)
{
    if (p + 4 > sc->len) return false;
    unsigned v = 0;
    for (size_t i = 0; i < 4; i++) {
        int d = hex_digit(sc->t[p + i]);
        if (d < 0) return false;
        v = v * 16u + (unsigned)d;
    }
    *u = v;
    return true;
}

static bool append_utf8(json_where *w, buf *b, unsigned cp)
{
    char out[4];
    size_t n;
    if (cp < 0x80) {
        out[0] = (char)cp;
        n = 1;
    } else if (cp < 0x800) {
        out[0] = (char)(0xC0 | (cp >> 6));
        out[1] = (char)(0x80 | (cp & 0x3F));
        n = 2;
    } else if (cp < 0x10000) {
        out[0] = (char)(0xE0 | (cp >> 12));
        out[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[2] = (char)(0x80 | (cp & 0x3F));
        n = 3;
    } else {
        out[0] = (char)(0xF0 | (cp >> 18));
        out[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
        out[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[3] = (char)(0x80 | (cp & 0x3F));
        n = 4;
    }
    return buf_append(w, b, out, n);
}

/* Scans the string starting at the opening quote at sc->pos, leaving sc->pos after the closing
 * quote (or at the end of the text). If out is not NULL the decoded contents go there. */
static void scan_string(scan *sc, buf *out)
{
    json_where *w = sc->w;
    if (out) out->len = 0;
    sc->pos++;
    while (sc->pos < sc->len) {
        char c = sc->t[sc->pos];
        if (c == '"') {
            sc->pos++;
            return;
        }
        if (c == '\n') sc->line++;
        if (c != '\\') {
            /* The run of plain bytes up to the next quote, backslash or newline at once. */
            size_t end = sc->pos + 1;
            while (end < sc->len && sc->t[end] != '"' && sc->t[end] != '\\' && sc->t[end] != '\n')
                end++;
            if (out && !buf_append(w, out, sc->t + sc->pos, end - sc->pos)) sc->oom = true;
            sc->pos = end;
            continue;
        }
        if (sc->pos + 1 >= sc->len) {
            sc->pos = sc->len;
            return;
        }
        char e = sc->t[sc->pos + 1];
        sc->pos += 2;
        if (e == 'u') {
            unsigned cp;
            if (!read_hex4(sc, sc->pos, &cp)) continue; /* malformed: jansson says so */
            sc->pos += 4;
            unsigned lo;
            if (cp >= 0xD800 && cp < 0xDC00 && sc->pos + 6 <= sc->len && sc->t[sc->pos] == '\\' &&
                sc->t[sc->pos + 1] == 'u' && read_hex4(sc, sc->pos + 2, &lo) && lo >= 0xDC00 &&
                lo < 0xE000) {
                cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                sc->pos += 6;
            }
            if (out && !append_utf8(w, out, cp)) sc->oom = true;
            continue;
        }
        char d = e;
        switch (e) {
        case 'b':
            d = '\b';
            break;
        case 'f':
            d = '\f';
            break;
        case 'n':
            d = '\n';
            break;
        case 'r':
            d = '\r';
            break;
        case 't':
            d = '\t';
            break;
        default:
            break; /* '"', '\\', '/' and anything malformed stand for themselves */
        }
        if (e == '\n') sc->line++;
        if (out && !buf_append(w, out, &d, 1)) sc->oom = true;
    }
}

static bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

static bool is_delimiter(char c)
{
    return is_space(c) || c == ',' || c == ':' || c == '[' || c == ']' || c == '{' || c == '}' ||
           c == '"';
}

static bool push(scan *sc, bool is_object, uint32_t nd, bool owns)
{
    size_t cap = sc->stack_cap;
    void *p = sc->stack;
    if (!grow(sc->w, &p, &cap, sc->depth + 1, sizeof(frame), SIZE_MAX)) return false;
    sc->stack = p;
    sc->stack_cap = cap;
    sc->stack[sc->depth++] =
        (frame){nd, 0, (uint8_t)((is_object ? FRAME_OBJECT : 0) | (owns ? FRAME_OWNS : 0))};
    return true;
}

static void pop(scan *sc)
{
    if (sc->depth == 0) return; /* a stray closer: jansson reports it */
    frame *f = &sc->stack[--sc->depth];
    if ((f->flags & FRAME_OWNS) && f->node != NONE) sc->w->nodes[f->node].end = (uint32_t)sc->pos;
}

/* A value starts at sc->pos: records it under the innermost container. */
static void value(scan *sc, char c)
{
    const size_t begin = sc->pos;
    uint32_t nd = NONE;
    bool owns = false;
    if (sc->depth == 0) {
        if (!sc->root_seen) owns = record(sc, NONE, true, false, 0, begin, &nd);
        sc->root_seen = true; /* a second root value is not indexed */
    } else {
        frame *f = &sc->stack[sc->depth - 1];
        const bool is_object = f->flags & FRAME_OBJECT;
        const bool keyed = f->flags & FRAME_HAVE_KEY;
        f->flags &= (uint8_t)~FRAME_HAVE_KEY;
        if (f->node != NONE) {
            if (is_object && !keyed) sc->key.len = 0; /* a value without a key: the key "" */
            owns = record(sc, f->node, false, f->flags & FRAME_OWNS, is_object ? NONE : f->index,
                          begin, &nd);
        }
    }
    if (sc->oom) return;
    if (c == '{' || c == '[') {
        sc->pos++;
        if (!push(sc, c == '{', nd, owns)) sc->oom = true;
        return;
    }
    if (c == '"') {
        scan_string(sc, NULL);
    } else {
        while (sc->pos < sc->len && !is_delimiter(sc->t[sc->pos])) sc->pos++;
        if (sc->pos == begin) sc->pos++; /* never stall on a stray byte */
    }
    if (owns) sc->w->nodes[nd].end = (uint32_t)sc->pos;
}

static void run(scan *sc)
{
    while (sc->pos < sc->len && !sc->oom) {
        char c = sc->t[sc->pos];
        if (is_space(c)) {
            if (c == '\n') sc->line++;
            sc->pos++;
            continue;
        }
        frame *top = sc->depth ? &sc->stack[sc->depth - 1] : NULL;
        if (c == ',' || c == ':') {
            if (c == ',' && top) {
                if (top->flags & FRAME_OBJECT)
                    top->flags &= (uint8_t)~FRAME_HAVE_KEY;
                else if (top->index < NONE - 1)
                    top->index++;
            }
            sc->pos++;
            continue;
        }
        if (c == '}' || c == ']') {
            sc->pos++;
            pop(sc);
            continue;
        }
        if (c == '"' && top && (top->flags & FRAME_OBJECT) && !(top->flags & FRAME_HAVE_KEY)) {
            scan_string(sc, &sc->key);
            top->flags |= FRAME_HAVE_KEY;
            continue;
        }
        value(sc, c);
    }
}

json_where *json_where_build(const char *text, size_t len)
{
    if (!text) len = 0;
    if (len >= UINT32_MAX) return NULL; /* positions are 32-bit */
    json_where *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->bytes = w->peak = sizeof *w;
    scan sc = {.t = text, .len = len, .line = 1, .w = w};
    run(&sc);
    /* Containers left open by a truncated text end at the end of the text. */
    sc.pos = sc.len;
    while (sc.depth) pop(&sc);
    alloc_free(w, sc.key.s, sc.key.cap);
    alloc_free(w, sc.stack, sc.stack_cap * sizeof(frame));
    if (sc.oom) {
        json_where_free(w);
        return NULL;
    }
    return w;
}

void json_where_free(json_where *w)
{
    if (!w) return;
    free(w->nodes);
    free(w->slots);
    free(w->keys);
    free(w->dup_path);
    free(w);
}

/* Reads "[digits]" at *p into *index. */
static bool parse_index(const char **p, uint32_t *index)
{
    const char *s = *p + 1;
    uint64_t v = 0;
    if (*s < '0' || *s > '9') return false;
    while (*s >= '0' && *s <= '9') {
        v = v * 10 + (uint64_t)(*s - '0');
        if (v >= NONE) return false;
        s++;
    }
    if (*s != ']') return false;
    *index = (uint32_t)v;
    *p = s + 1;
    return true;
}

/* The first node (in the text's order) below e whose path continues as p: the next component
 * is "[i]" or a key ending at any later '.' or '[' (keys may hold those: s58.json's notes do),
 * so every split is tried. Each node is reached by one split at most (its path fixes where it
 * ends in p), so the search visits at most the nodes whose paths are prefixes of the query. */
static uint32_t find_below(const json_where *w, uint32_t e, const char *p, bool first)
{
    if (!*p) return e;
    if (*p == '[') {
        const char *q = p;
        uint32_t index;
        if (!parse_index(&q, &index)) return NONE;
        const uint32_t c = table_find(w, e, NULL, KEY_INDEX, index);
        return c == NONE ? NONE : find_below(w, c, q, false);
    }
    if (!first) {
        if (*p != '.') return NONE;
        p++;
    }
    uint32_t best = NONE;
    for (const char *q = p;; q++) {
        if (*q == '\0' || *q == '.' || *q == '[') {
            const size_t key_len = (size_t)(q - p);
            const uint32_t c =
                key_len < KEY_ROOT ? table_find(w, e, p, (uint32_t)key_len, NONE) : NONE;
            if (c != NONE) {
                const uint32_t r = find_below(w, c, q, false);
                if (r < best) best = r;
            }
        }
        if (*q == '\0') break;
    }
    return best;
}

bool json_where_find(const json_where *w, const char *path, json_where_pos *pos)
{
    if (!w || w->n == 0 || w->nodes[0].key_len != KEY_ROOT) return false;
    const char *p = path ? path : "";
    /* The search recurses once per component: longer paths than any file's are not found. */
    if (strlen(p) > JSON_WHERE_PATH_MAX) return false;
    const uint32_t e = find_below(w, 0, p, true);
    if (e == NONE) return false;
    const node *nd = &w->nodes[e];
    *pos = (json_where_pos){(int)nd->line, nd->begin, nd->end};
    return true;
}

int json_where_line(const json_where *w, const char *path)
{
    json_where_pos p;
    return json_where_find(w, path, &p) ? p.line : 0;
}

bool json_where_duplicate(const json_where *w, const char **path, int *line, int *first_line)
{
    if (!w->dup_path) return false;
    if (path) *path = w->dup_path;
    if (line) *line = w->dup_line;
    if (first_line) *first_line = w->dup_first_line;
    return true;
}

size_t json_where_count(const json_where *w)
{
    return w->n;
}

size_t json_where_peak_bytes(const json_where *w)
{
    return w->peak;
}
