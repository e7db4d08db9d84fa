/* test_docs.c: the user's documentation, tested like code.
 *
 * Two checks over README.md and every .md file in docs/ (docs/conventions.md, "Documentation
 * tested like code", is the reference for writers):
 *
 * 1. Examples run. A fenced block whose info string is `sh example` is run, the blocks of one
 *    file in order, from one fresh temporary directory (so an example may use what an earlier one
 *    of the same file wrote), with `autorot` on PATH (the build's), HOME and the XDG directories
 *    inside that directory, and the repository's scenarios/ and assets/ linked into it. Options
 *    after `example`: `exit=N` (the status the text says it exits with; 0 by default),
 *    `timeout=S` (120 by default), `xvfb` (under xvfb-run). An HTML comment
 *    `<!-- example-setup: COMMAND -->` runs COMMAND before the next example (to make its inputs);
 *    comments `<!-- expect: CHECK -->` right after the block check what it printed:
 *      stdout contains "TEXT"     stderr contains "TEXT"
 *      json PATH = VALUE          json PATH ~ NUMBER +- TOLERANCE
 *      json@FILE PATH = VALUE     json@FILE PATH ~ NUMBER +- TOLERANCE
 *      file PATH                  (exists and is not empty)
 *      json keys documented       json@FILE keys documented
 *    PATH is `.key.key[0]` into the JSON the block printed on stdout (or FILE); VALUE is a JSON
 *    literal. Every figure the text quotes beside an example is pinned this way. `keys
 *    documented`: every key of the JSON, at any depth, is defined in docs/glossary.md (a
 *    backticked name in the first cell of one of its tables: `a.b` a key inside an object,
 *    `a[].b` inside the objects of an array, `*` any one key, `**` any keys, none included), so
 * that a command that gains a summary key fails the test until the glossary defines it. An `xvfb`
 *    example runs with SDL's video driver left to find the X server.
 * 2. References resolve (and none is to the team's issue numbers): every Markdown link to a local
 * file, and every name of a Markdown file
 *    (`docs/model.md`, `formats.md`) in the text, must exist; so must every `path` in backticks
 *    under one of the repository's own directories (a placeholder such as `scenarios/NAME.json`
 *    or `*.json` is not a path).
 *
 * Usage: test_docs [--root DIR] [--fixture] [FILE.md ...]. Default: the source tree's README.md
 * and the .md files of docs/. --fixture: the files mark every line that must give a finding with
 * `<!-- finding -->`; the test passes when the findings are exactly those lines (the harness's
 * own test: tests/docs/fixture).
 */
#define _XOPEN_SOURCE 700
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <limits.h>

#include <jansson.h>

/* ---- Findings ------------------------------------------------------------------------------ */

typedef struct finding {
    char file[512];
    int line;
} finding;

typedef struct harness {
    char root[1024];    /* the tree the documents are in */
    char bin_dir[1024]; /* where autorot is */
    bool fixture;
    finding *found;
    int n_found, cap_found;
    char **glossary; /* the key patterns of docs/glossary.md, loaded on first use */
    int n_glossary;
    bool glossary_loaded;
    int examples, checks;
} harness;

static void report(harness *h, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void report(harness *h, const char *file, int line, const char *fmt, ...)
{
    if (h->n_found == h->cap_found) {
        h->cap_found = h->cap_found ? 2 * h->cap_found : 64;
        h->found = realloc(h->found, (size_t)h->cap_found * sizeof *h->found);
        if (!h->found) abort();
    }
    finding *f = &h->found[h->n_found++];
    snprintf(f->file, sizeof f->file, "%s", file);
    f->line = line;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s:%d: ", file, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

/* ---- Small helpers ------------------------------------------------------------------------- */

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    const long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    if (b) b[n] = '\0';
    if (b && len) *len = (size_t)n;
    return b;
}

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static bool starts_with(const char *s, const char *p)
{
    return strncmp(s, p, strlen(p)) == 0;
}

/* The directory part of a path ("." for none). */
static void dir_of(const char *path, char *out, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(out, size, ".");
    else
        snprintf(out, size, "%.*s", (int)(slash - path), path);
}

/* A whole shell word in single quotes. */
static void shell_quote(const char *s, char *out, size_t size)
{
    size_t k = 0;
    if (k + 1 < size) out[k++] = '\'';
    for (; *s && k + 5 < size; s++) {
        if (*s == '\'') {
            memcpy(out + k, "'\\''", 4);
            k += 4;
        } else {
            out[k++] = *s;
        }
    }
    if (k + 1 < size) out[k++] = '\'';
    out[k] = '\0';
}

/* ---- References ---------------------------------------------------------------------------- */

/* The repository's own directories: a backticked name under one of them is a path to check. */
static const char *const repo_dirs[] = {"app/",  "assets/", "audio/",  "bench/",     "cmake/",
                                        "docs/", "input/",  "render/", "scenarios/", "scripts/",
                                        "sim/",  "tests/",  ".ci/",    NULL};

/* A placeholder, not a path: wildcards, braces, ellipses, or a segment in capitals (NAME, FILE,
 * DIR, N) that a user replaces. */
static bool placeholder(const char *p)
{
    if (strpbrk(p, "*?<>{}[]$~") || strstr(p, "...")) return true;
    const char *seg = p;
    while (*seg) {
        const char *end = seg + strcspn(seg, "/.-_");
        int upper = 0, lower = 0;
        for (const char *c = seg; c < end; c++) {
            if (isupper((unsigned char)*c)) upper++;
            if (islower((unsigned char)*c)) lower++;
        }
        if (upper >= 1 && lower == 0 && strncmp(seg, "README", 6) != 0) return true;
        seg = *end ? end + 1 : end;
    }
    return false;
}

/* Resolves a name relative to the document's directory, then the root, then docs/. */
static bool resolves(const harness *h, const char *doc_dir, const char *name)
{
    char p[2048];
    snprintf(p, sizeof p, "%s/%s", doc_dir, name);
    if (exists(p)) return true;
    snprintf(p, sizeof p, "%s/%s", h->root, name);
    if (exists(p)) return true;
    snprintf(p, sizeof p, "%s/docs/%s", h->root, name);
    return exists(p);
}

static bool path_char(char c)
{
    return isalnum((unsigned char)c) || c == '_' || c == '.' || c == '/' || c == '-';
}

/* The line with its web addresses blanked (scheme://... up to a space, ')' or '>'). */
static void strip_urls(const char *line, char *out, size_t size)
{
    snprintf(out, size, "%s", line);
    for (char *u = strstr(out, "://"); u; u = strstr(u, "://")) {
        char *b = u;
        while (b > out && isalpha((unsigned char)b[-1])) b--;
        char *e = u;
        while (*e && !isspace((unsigned char)*e) && *e != ')' && *e != '>') e++;
        memset(b, ' ', (size_t)(e - b));
        u = e;
    }
}

static void check_line_refs(harness *h, const char *file, const char *doc_dir, int ln,
                            const char *raw)
{
    char line[8192];
    strip_urls(raw, line, sizeof line);
    /* The team's issue numbers mean nothing to a user. */
    for (const char *p = line; (p = strstr(p, "issue")); p += 5) {
        const char *q = p + 5;
        if (*q == 's') q++;
        while (*q == ' ') q++;
        if (isdigit((unsigned char)*q) && (p == line || !isalpha((unsigned char)p[-1])))
            report(h, file, ln, "names an issue number, which a user cannot follow");
    }
    /* Markdown links to local files: ](target) */
    for (const char *p = strstr(line, "]("); p; p = strstr(p + 2, "](")) {
        const char *t = p + 2, *end = strchr(t, ')');
        if (!end) break;
        char target[1024];
        snprintf(target, sizeof target, "%.*s", (int)(end - t), t);
        char *hash = strchr(target, '#');
        if (hash) *hash = '\0';
        char *space = strchr(target, ' '); /* [a](file "title") */
        if (space) *space = '\0';
        if (!target[0] || strstr(target, "://") || starts_with(target, "mailto:")) continue;
        if (!resolves(h, doc_dir, target))
            report(h, file, ln, "link to '%s', which does not exist", target);
    }
    /* Names of Markdown files and backticked repository paths. */
    for (const char *p = line; *p;) {
        if (!path_char(*p)) {
            p++;
            continue;
        }
        const char *s = p;
        while (path_char(*p)) p++;
        char tok[1024];
        snprintf(tok, sizeof tok, "%.*s", (int)(p - s), s);
        /* Trailing sentence punctuation is not part of the name. */
        for (size_t n = strlen(tok); n > 0 && (tok[n - 1] == '.' || tok[n - 1] == '-'); n--)
            tok[n - 1] = '\0';
        const bool backticked = s > line && s[-1] == '`' && *p == '`';
        const size_t n = strlen(tok);
        /* A link's target was checked above (a name inside "(...)" right after "]"). */
        if (s >= line + 2 && s[-1] == '(' && s[-2] == ']') continue;
        /* A document's name in capitals (MODEL.md) is a name, not a placeholder. */
        if (n > 3 && strcmp(tok + n - 3, ".md") == 0 && !(s > line && s[-1] == '*')) {
            if (!resolves(h, doc_dir, tok))
                report(h, file, ln, "names '%s', which is not a document here", tok);
            continue;
        }
        if (placeholder(tok)) continue;
        /* A name that climbs out of the document's directory must land in the repository. */
        if (starts_with(tok, "../")) {
            char full[2048], real_root[PATH_MAX], real[PATH_MAX];
            snprintf(full, sizeof full, "%s/%s", doc_dir, tok);
            if (!realpath(full, real) || !realpath(h->root, real_root) ||
                !starts_with(real, real_root))
                report(h, file, ln, "names '%s', which is not in the repository", tok);
            continue;
        }
        if (backticked) {
            for (int i = 0; repo_dirs[i]; i++)
                if (starts_with(tok, repo_dirs[i])) {
                    char full[2048];
                    snprintf(full, sizeof full, "%s/%s", h->root, tok);
                    if (!exists(full))
                        report(h, file, ln, "names the path '%s', which does not exist", tok);
                    break;
                }
        }
    }
}

/* ---- The glossary's keys -------------------------------------------------------------------- */

/* The key patterns of docs/glossary.md: every backticked name in the first cell of a table row
 * (header and separator rows hold none that match a key). */
static void load_glossary(harness *h)
{
    h->glossary_loaded = true;
    char path[1100];
    snprintf(path, sizeof path, "%s/docs/glossary.md", h->root);
    char *text = read_file(path, NULL);
    if (!text) return;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        const char *s = line;
        while (*s == ' ') s++;
        if (*s != '|') continue;
        const char *end = strchr(s + 1, '|');
        if (!end) continue;
        for (const char *b = strchr(s + 1, '`'); b && b < end;) {
            const char *e = strchr(b + 1, '`');
            if (!e || e > end) break;
            char **g = realloc(h->glossary, (size_t)(h->n_glossary + 1) * sizeof *g);
            if (!g) abort();
            h->glossary = g;
            h->glossary[h->n_glossary++] = strndup(b + 1, (size_t)(e - b - 1));
            b = strchr(e + 1, '`');
        }
    }
    free(text);
}

/* Whether the key path (components split by '.', "a[]" an array's objects) matches the pattern:
 * `*` is any one component, `**` any number of them (none included). */
static bool key_matches(const char *pat, const char *key)
{
    if (!*pat) return !*key;
    const size_t pn = strcspn(pat, ".");
    const char *prest = pat[pn] ? pat + pn + 1 : pat + pn;
    const size_t kn = strcspn(key, ".");
    const char *krest = key[kn] ? key + kn + 1 : key + kn;
    if (pn == 2 && !strncmp(pat, "**", 2))
        return key_matches(prest, key) || (*key && key_matches(pat, krest));
    if (!*key) return false;
    if (!(pn == 1 && *pat == '*') && (pn != kn || strncmp(pat, key, pn))) return false;
    return key_matches(prest, krest);
}

static bool documented(const harness *h, const char *key)
{
    for (int i = 0; i < h->n_glossary; i++)
        if (key_matches(h->glossary[i], key)) return true;
    return false;
}

/* Appends to missing (up to size) every key path under v the glossary lacks. */
static void undocumented_keys(const harness *h, const json_t *v, const char *path, char *missing,
                              size_t size, int *n)
{
    if (json_is_object(v)) {
        const char *k;
        const json_t *x;
        json_object_foreach((json_t *)v, k, x)
        {
            char p[1024];
            snprintf(p, sizeof p, "%s%s%s", path, *path ? "." : "", k);
            if (!documented(h, p)) {
                const size_t len = strlen(missing);
                if (*n < 12) snprintf(missing + len, size - len, "%s%s", *n ? ", " : "", p);
                (*n)++;
            }
            undocumented_keys(h, x, p, missing, size, n);
        }
    } else if (json_is_array(v)) {
        char p[1024];
        snprintf(p, sizeof p, "%s[]", path);
        size_t i;
        const json_t *x;
        json_array_foreach((json_t *)v, i, x) undocumented_keys(h, x, p, missing, size, n);
    }
}

/* ---- Examples ------------------------------------------------------------------------------ */

typedef struct example {
    int line;        /* the opening fence */
    char *body;      /* the commands */
    int exit_status; /* expected */
    int timeout_s;
    bool xvfb;
    char *setup;    /* the example-setup commands before it, or NULL */
    char **expect;  /* the checks after it */
    int *expect_ln; /* their lines */
    int n_expect;
} example;

typedef struct run_output {
    int status;
    char *out, *err;
} run_output;

/* The JSON value at a path ".a.b[2].c" (borrowed), or NULL. */
static json_t *json_at(json_t *j, const char *path)
{
    const char *p = path;
    while (j && *p) {
        if (*p == '.') {
            p++;
            const size_t n = strcspn(p, ".[");
            char key[256];
            snprintf(key, sizeof key, "%.*s", (int)n, p);
            j = json_object_get(j, key);
            p += n;
        } else if (*p == '[') {
            char *end;
            const long i = strtol(p + 1, &end, 10);
            if (*end != ']') return NULL;
            j = json_array_get(j, (size_t)i);
            p = end + 1;
        } else {
            return NULL;
        }
    }
    return j;
}

static char *skip_ws(char *s)
{
    while (isspace((unsigned char)*s)) s++;
    return s;
}

/* A quoted "TEXT" (with \" inside) into out; returns the rest, or NULL. */
static char *quoted(char *s, char *out, size_t size)
{
    s = skip_ws(s);
    if (*s != '"') return NULL;
    size_t k = 0;
    for (s++; *s && *s != '"'; s++) {
        if (*s == '\\' && s[1]) s++;
        if (k + 1 < size) out[k++] = *s;
    }
    out[k] = '\0';
    return *s == '"' ? s + 1 : NULL;
}

static void check_expect(harness *h, const char *file, int ln, const char *tmp, char *check,
                         const run_output *r)
{
    h->checks++;
    char *c = skip_ws(check);
    char text[1024];
    if (starts_with(c, "stdout contains") || starts_with(c, "stderr contains")) {
        const bool out = c[3] == 'o';
        if (!quoted(c + 15, text, sizeof text)) {
            report(h, file, ln, "expect: a quoted text after 'contains': %s", check);
            return;
        }
        if (!strstr(out ? r->out : r->err, text))
            report(h, file, ln, "the example's %s does not contain \"%s\"",
                   out ? "stdout" : "stderr", text);
        return;
    }
    if (starts_with(c, "file ")) {
        char path[2048];
        snprintf(path, sizeof path, "%s/%s", tmp, skip_ws(c + 5));
        for (size_t n = strlen(path); n > 0 && isspace((unsigned char)path[n - 1]); n--)
            path[n - 1] = '\0';
        struct stat st;
        if (stat(path, &st) || st.st_size == 0)
            report(h, file, ln, "the example wrote no file %s", skip_ws(c + 5));
        return;
    }
    if (starts_with(c, "json")) {
        c += 4;
        json_t *doc = NULL;
        json_error_t je;
        char src[1024] = "stdout";
        if (*c == '@') {
            const size_t n = strcspn(c + 1, " \t");
            snprintf(src, sizeof src, "%.*s", (int)n, c + 1);
            char path[2048];
            snprintf(path, sizeof path, "%s/%s", tmp, src);
            doc = json_load_file(path, 0, &je);
            c += 1 + n;
        } else {
            doc = json_loads(r->out, 0, &je);
        }
        if (!doc) {
            report(h, file, ln, "the example's %s is not JSON (%s)", src, je.text);
            return;
        }
        c = skip_ws(c);
        if (starts_with(c, "keys documented")) {
            if (!h->glossary_loaded) load_glossary(h);
            char missing[2048] = "";
            int n = 0;
            undocumented_keys(h, doc, "", missing, sizeof missing, &n);
            if (n)
                report(h, file, ln, "the example's %s has %d key%s docs/glossary.md lacks: %s%s",
                       src, n, n == 1 ? "" : "s", missing, n > 12 ? ", ..." : "");
            json_decref(doc);
            return;
        }
        const size_t pn = strcspn(c, " \t");
        char path[256];
        snprintf(path, sizeof path, "%.*s", (int)pn, c);
        c = skip_ws(c + pn);
        json_t *v = json_at(doc, path);
        if (!v) {
            report(h, file, ln, "the example's %s has no %s", src, path);
        } else if (*c == '=') {
            json_t *want = json_loads(skip_ws(c + 1), JSON_DECODE_ANY, &je);
            if (!want)
                report(h, file, ln, "expect: '%s' is not a JSON value", skip_ws(c + 1));
            else if (!json_equal(v, want)) {
                char *got = json_dumps(v, JSON_ENCODE_ANY);
                report(h, file, ln, "the example's %s %s is %s, the text says %s", src, path,
                       got ? got : "?", skip_ws(c + 1));
                free(got);
            }
            json_decref(want);
        } else if (*c == '~') {
            char *end;
            const double want = strtod(c + 1, &end);
            char *pm = strstr(end, "+-");
            const double tol = pm ? strtod(pm + 2, NULL) : 0.0;
            if (!json_is_number(v))
                report(h, file, ln, "the example's %s %s is not a number", src, path);
            else if (!(fabs(json_number_value(v) - want) <= tol))
                report(h, file, ln, "the example's %s %s is %.9g, the text says %g (+- %g)", src,
                       path, json_number_value(v), want, tol);
        } else {
            report(h, file, ln, "expect: '= VALUE' or '~ NUMBER +- TOL' after %s", path);
        }
        json_decref(doc);
        return;
    }
    report(h, file, ln, "expect: unknown check '%s'", check);
}

/* Runs the commands in tmp; fills r (the caller frees out and err). */
static void run_commands(const harness *h, const char *tmp, const char *commands, int timeout_s,
                         bool xvfb, int k, run_output *r)
{
    char script[1024], out[1024], err[1024];
    snprintf(script, sizeof script, "%s/example-%d.sh", tmp, k);
    snprintf(out, sizeof out, "%s/example-%d.out", tmp, k);
    snprintf(err, sizeof err, "%s/example-%d.err", tmp, k);
    FILE *f = fopen(script, "w");
    if (f) {
        fputs(commands, f);
        fclose(f);
    }
    char qt[1200], qs[1200], qb[1200], qo[1200], qe[1200];
    shell_quote(tmp, qt, sizeof qt);
    shell_quote(script, qs, sizeof qs);
    shell_quote(h->bin_dir, qb, sizeof qb);
    shell_quote(out, qo, sizeof qo);
    shell_quote(err, qe, sizeof qe);
    char cmd[16384];
    snprintf(cmd, sizeof cmd,
             "cd %s && env %s PATH=%s:\"$PATH\" HOME=%s/home XDG_DATA_HOME=%s/home/.local/share "
             "XDG_CONFIG_HOME=%s/home/.config XDG_CACHE_HOME=%s/home/.cache "
             "XDG_DATA_DIRS=/nonexistent timeout %d %s sh -e %s >%s 2>%s </dev/null",
             qt, xvfb ? "-u SDL_VIDEODRIVER" : "", qb, qt, qt, qt, qt, timeout_s,
             xvfb ? "xvfb-run -a -s '-screen 0 1280x720x24'" : "", qs, qo, qe);
    const int st = system(cmd);
    r->status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r->out = read_file(out, NULL);
    r->err = read_file(err, NULL);
    if (!r->out) r->out = strdup("");
    if (!r->err) r->err = strdup("");
}

static int make_tmp(const harness *h, const char *file, char *tmp, size_t size)
{
    const char *base = strrchr(file, '/');
    base = base ? base + 1 : file;
    const char *t = getenv("TMPDIR");
    snprintf(tmp, size, "%s/autorot-docs-%s-XXXXXX", t && *t ? t : "/tmp", base);
    if (!mkdtemp(tmp)) return -1;
    char link[2048], target[2048];
    const char *const dirs[] = {"scenarios", "assets"};
    for (int i = 0; i < 2; i++) {
        snprintf(link, sizeof link, "%s/%s", tmp, dirs[i]);
        snprintf(target, sizeof target, "%s/%s", h->root, dirs[i]);
        if (exists(target) && symlink(target, link)) return -1;
    }
    snprintf(link, sizeof link, "%s/home", tmp);
    return mkdir(link, 0700);
}

static void run_examples(harness *h, const char *file, example *ex, int n)
{
    if (n == 0) return;
    char tmp[1024];
    if (make_tmp(h, file, tmp, sizeof tmp)) {
        report(h, file, ex[0].line, "cannot make a temporary directory: %s", strerror(errno));
        return;
    }
    for (int i = 0; i < n; i++) {
        example *e = &ex[i];
        h->examples++;
        if (e->setup) {
            run_output s;
            run_commands(h, tmp, e->setup, e->timeout_s, e->xvfb, 1000 + i, &s);
            if (s.status != 0)
                report(h, file, e->line, "the example's setup exited %d: %.400s", s.status, s.err);
            free(s.out);
            free(s.err);
        }
        run_output r;
        run_commands(h, tmp, e->body, e->timeout_s, e->xvfb, i, &r);
        if (r.status != e->exit_status)
            report(h, file, e->line, "the example exited %d, the text says %d; stderr: %.600s",
                   r.status, e->exit_status, r.err);
        for (int k = 0; k < e->n_expect; k++)
            check_expect(h, file, e->expect_ln[k], tmp, e->expect[k], &r);
        free(r.out);
        free(r.err);
    }
    char cmd[2200], q[2100];
    shell_quote(tmp, q, sizeof q);
    snprintf(cmd, sizeof cmd, "rm -rf %s", q);
    if (system(cmd) != 0) fprintf(stderr, "test_docs: could not remove %s\n", tmp);
}

/* The comment's text after "<!-- key:" up to "-->", or NULL. */
static char *comment_value(const char *line, const char *key, char *out, size_t size)
{
    const char *s = line;
    while (isspace((unsigned char)*s)) s++;
    if (!starts_with(s, "<!--")) return NULL;
    s += 4;
    while (isspace((unsigned char)*s)) s++;
    if (!starts_with(s, key)) return NULL;
    s += strlen(key);
    const char *end = strstr(s, "-->");
    if (!end) return NULL;
    snprintf(out, size, "%.*s", (int)(end - s), s);
    for (size_t n = strlen(out); n > 0 && isspace((unsigned char)out[n - 1]); n--) out[n - 1] = 0;
    return out;
}

static void append(char **buf, const char *text)
{
    const size_t a = *buf ? strlen(*buf) : 0, b = strlen(text);
    *buf = realloc(*buf, a + b + 2);
    if (!*buf) abort();
    memcpy(*buf + a, text, b);
    (*buf)[a + b] = '\n';
    (*buf)[a + b + 1] = '\0';
}

static void check_document(harness *h, const char *path, const char *shown)
{
    char *text = read_file(path, NULL);
    if (!text) {
        report(h, shown, 0, "cannot read: %s", strerror(errno));
        return;
    }
    char doc_dir[1024];
    dir_of(path, doc_dir, sizeof doc_dir);
    example *ex = NULL;
    int n_ex = 0;
    char *setup = NULL;
    bool in_fence = false, in_example = false;
    char fence[16] = "";
    int ln = 0;
    example *last = NULL; /* the example whose expectations may follow */
    char *cur = text;
    while (cur) {
        char *nl = strchr(cur, '\n');
        if (nl) *nl = '\0';
        char *line = cur;
        cur = nl ? nl + 1 : NULL;
        ln++;
        const char *s = line;
        while (*s == ' ') s++;
        if (starts_with(s, "```") || starts_with(s, "~~~")) {
            if (!in_fence) {
                in_fence = true;
                snprintf(fence, sizeof fence, "%.3s", s);
                const char *info = s + 3;
                in_example = starts_with(info, "sh example");
                last = NULL;
                if (in_example) {
                    ex = realloc(ex, (size_t)(n_ex + 1) * sizeof *ex);
                    if (!ex) abort();
                    example *e = &ex[n_ex++];
                    memset(e, 0, sizeof *e);
                    e->line = ln;
                    e->timeout_s = 120;
                    e->setup = setup;
                    setup = NULL;
                    const char *o;
                    if ((o = strstr(info, "exit="))) e->exit_status = atoi(o + 5);
                    if ((o = strstr(info, "timeout="))) e->timeout_s = atoi(o + 8);
                    e->xvfb = strstr(info, " xvfb") != NULL;
                    e->body = strdup("");
                }
            } else if (starts_with(s, fence)) {
                in_fence = false;
                if (in_example) last = &ex[n_ex - 1];
                in_example = false;
            }
            continue;
        }
        if (in_fence) {
            if (in_example) append(&ex[n_ex - 1].body, line);
            continue;
        }
        char v[2048];
        if (last && comment_value(line, "expect:", v, sizeof v)) {
            last->expect = realloc(last->expect, (size_t)(last->n_expect + 1) * sizeof(char *));
            last->expect_ln = realloc(last->expect_ln, (size_t)(last->n_expect + 1) * sizeof(int));
            if (!last->expect || !last->expect_ln) abort();
            last->expect[last->n_expect] = strdup(v);
            last->expect_ln[last->n_expect++] = ln;
            continue;
        }
        if (comment_value(line, "example-setup:", v, sizeof v)) {
            append(&setup, v);
            continue;
        }
        if (*s) last = NULL;
        check_line_refs(h, shown, doc_dir, ln, line);
    }
    if (in_fence) report(h, shown, ln, "a fenced block is not closed");
    run_examples(h, shown, ex, n_ex);
    for (int i = 0; i < n_ex; i++) {
        free(ex[i].body);
        free(ex[i].setup);
        for (int k = 0; k < ex[i].n_expect; k++) free(ex[i].expect[k]);
        free(ex[i].expect);
        free(ex[i].expect_ln);
    }
    free(ex);
    free(setup);
    free(text);
}

/* ---- The fixture: findings exactly on the marked lines -------------------------------------- */

static int check_fixture(const harness *h, const char *const *paths, const char *const *shown,
                         int n)
{
    int bad = 0;
    for (int i = 0; i < n; i++) {
        char *text = read_file(paths[i], NULL);
        if (!text) return 1;
        int ln = 0;
        for (char *cur = text; cur;) {
            char *nl = strchr(cur, '\n');
            if (nl) *nl = '\0';
            ln++;
            const bool marked = strstr(cur, "<!-- finding -->") != NULL;
            bool found = false;
            for (int k = 0; k < h->n_found; k++)
                if (!strcmp(h->found[k].file, shown[i]) && h->found[k].line == ln) found = true;
            if (marked != found) {
                fprintf(stderr, "fixture %s:%d: %s\n", shown[i], ln,
                        marked ? "marked, but no finding" : "a finding on an unmarked line");
                bad++;
            }
            cur = nl ? nl + 1 : NULL;
        }
        free(text);
    }
    return bad;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int main(int argc, char **argv)
{
    harness h;
    memset(&h, 0, sizeof h);
    const char *src = getenv("AUTOROT_SOURCE_DIR"), *bin = getenv("AUTOROT_BINARY_DIR");
    snprintf(h.root, sizeof h.root, "%s", src ? src : ".");
    snprintf(h.bin_dir, sizeof h.bin_dir, "%s/app", bin ? bin : "build");
    char *files[512];
    int n = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--root") && i + 1 < argc)
            snprintf(h.root, sizeof h.root, "%s", argv[++i]);
        else if (!strcmp(argv[i], "--fixture"))
            h.fixture = true;
        else if (n < 512)
            files[n++] = strdup(argv[i]);
    }
    if (n == 0) {
        files[n++] = strdup("README.md");
        char docs[1100];
        snprintf(docs, sizeof docs, "%s/docs", h.root);
        DIR *d = opendir(docs);
        for (struct dirent *e; d && (e = readdir(d)) && n < 512;) {
            const size_t len = strlen(e->d_name);
            if (len > 3 && !strcmp(e->d_name + len - 3, ".md") && e->d_name[0] != '.') {
                char p[1300];
                snprintf(p, sizeof p, "docs/%s", e->d_name);
                files[n++] = strdup(p);
            }
        }
        if (d) closedir(d);
        qsort(files + 1, (size_t)(n - 1), sizeof files[0], cmp_str);
    }
    char *paths[512];
    for (int i = 0; i < n; i++) {
        paths[i] = malloc(2200);
        snprintf(paths[i], 2200, "%s/%s", h.root, files[i]);
        check_document(&h, paths[i], files[i]);
    }
    int rc;
    if (h.fixture) {
        const int bad =
            check_fixture(&h, (const char *const *)paths, (const char *const *)files, n);
        printf("fixture: %d findings, %d lines disagree with the marks\n", h.n_found, bad);
        rc = bad ? 1 : 0;
    } else {
        printf("%d documents, %d examples, %d checks, %d findings\n", n, h.examples, h.checks,
               h.n_found);
        rc = h.n_found ? 1 : 0;
    }
    for (int i = 0; i < n; i++) {
        free(files[i]);
        free(paths[i]);
    }
    free(h.found);
    for (int i = 0; i < h.n_glossary; i++) free(h.glossary[i]);
    free(h.glossary);
    return rc;
}
