/* cli.c: command-line parsing and checking (see cli.h). */
#include "app/cli/cli.h"

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int cli_find(const cli *c, const char *name, size_t len)
{
    for (int i = 0; i < c->n_opts; i++)
        if (strlen(c->opts[i].name) == len && strncmp(c->opts[i].name, name, len) == 0) return i;
    return -1;
}

static void cli_list_options(const cli *c, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; i < c->n_opts && n < size; i++) {
        const int k = snprintf(buf + n, size - n, "%s--%s", i ? ", " : "", c->opts[i].name);
        if (k > 0) n += (size_t)k;
    }
}

static bool in_list(const char *const *list, const char *name)
{
    for (; list && *list; list++)
        if (!strcmp(*list, name)) return true;
    return false;
}

static int parse(cli *c, const char *command, const cli_opt *opts, int n_opts, int argc,
                 char **argv, int min_pos, int max_pos, const char *pos_names,
                 const char *const *optional_values)
{
    memset(c, 0, sizeof *c);
    c->command = command;
    c->opts = opts;
    c->n_opts = n_opts;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            c->help = true;
            continue;
        }
        if (a[0] == '-' && a[1] == '-' && a[2]) {
            const char *name = a + 2, *eq = strchr(name, '=');
            const size_t len = eq ? (size_t)(eq - name) : strlen(name);
            const int k = cli_find(c, name, len);
            if (k < 0) {
                char allowed[256];
                cli_list_options(c, allowed, sizeof allowed);
                return file_error_set(&c->err, "command line", 0, a, NULL, allowed,
                                      "unknown option %.*s", (int)len + 2, a);
            }
            if (opts[k].takes_value) {
                const char *v = eq ? eq + 1 : (i + 1 < argc ? argv[++i] : NULL);
                if (!v)
                    return file_error_set(&c->err, "command line", 0, a, NULL, opts[k].help,
                                          "option --%s needs a value", opts[k].name);
                c->value[k] = v;
            } else if (in_list(optional_values, opts[k].name)) {
                if (eq)
                    c->value[k] = eq + 1;
                else if (i + 1 < argc && argv[i + 1][0] != '-' && c->n_pos >= max_pos)
                    c->value[k] = argv[++i];
            } else if (eq) {
                return file_error_set(&c->err, "command line", 0, a, eq + 1, NULL,
                                      "option --%s takes no value", opts[k].name);
            }
            c->present[k] = true;
            continue;
        }
        if (a[0] == '-' && a[1] && strcmp(a, "-") != 0 && !(a[1] >= '0' && a[1] <= '9')) {
            /* Short options: only -o for output files. */
            if (!strcmp(a, "-o")) {
                const int k = cli_find(c, "output", 6);
                if (k >= 0) {
                    if (i + 1 >= argc)
                        return file_error_set(&c->err, "command line", 0, "-o", NULL, NULL,
                                              "option -o needs a file name");
                    c->value[k] = argv[++i];
                    c->present[k] = true;
                    continue;
                }
            }
            char allowed[256];
            cli_list_options(c, allowed, sizeof allowed);
            return file_error_set(&c->err, "command line", 0, a, NULL, allowed, "unknown option %s",
                                  a);
        }
        if (c->n_pos >= max_pos || c->n_pos >= CLI_MAX_POS)
            return file_error_set(&c->err, "command line", 0, "argument", a, pos_names,
                                  "unexpected argument '%s'", a);
        c->pos[c->n_pos++] = a;
    }
    if (!c->help && c->n_pos < min_pos)
        return file_error_set(&c->err, "command line", 0, "argument", NULL, pos_names, "missing %s",
                              pos_names);
    return 0;
}

int cli_parse(cli *c, const char *command, const cli_opt *opts, int n_opts, int argc, char **argv,
              int min_pos, int max_pos, const char *pos_names)
{
    return parse(c, command, opts, n_opts, argc, argv, min_pos, max_pos, pos_names, NULL);
}

static int cli_index(const cli *c, const char *name)
{
    return cli_find(c, name, strlen(name));
}

bool cli_has(const cli *c, const char *name)
{
    const int k = cli_index(c, name);
    return k >= 0 && c->present[k];
}

const char *cli_str(const cli *c, const char *name, const char *def)
{
    const int k = cli_index(c, name);
    return (k >= 0 && c->present[k] && c->value[k]) ? c->value[k] : def;
}

/* A plain decimal number: an optional sign, digits with an optional decimal point (a digit on
 * at least one side), an optional exponent. Not strtod's other forms: hexadecimal ("0x1e" read
 * as 30 frames/s), "inf", "nan", leading blanks. */
static bool cli_is_decimal(const char *s)
{
    if (*s == '+' || *s == '-') s++;
    int digits = 0;
    while (*s >= '0' && *s <= '9') s++, digits++;
    if (*s == '.') {
        s++;
        while (*s >= '0' && *s <= '9') s++, digits++;
    }
    if (!digits) return false;
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-') s++;
        if (!(*s >= '0' && *s <= '9')) return false;
        while (*s >= '0' && *s <= '9') s++;
    }
    return *s == '\0';
}

int cli_number(cli *c, const char *name, double lo, double hi, const char *unit, double def,
               double *out)
{
    const char *v = cli_str(c, name, NULL);
    if (!v) {
        *out = def;
        return 0;
    }
    char field[64], allowed[96];
    snprintf(field, sizeof field, "--%s", name);
    snprintf(allowed, sizeof allowed, "%g to %g %s", lo, hi, unit);
    errno = 0;
    char *end;
    const double x = cli_is_decimal(v) ? strtod(v, &end) : NAN;
    if (!cli_is_decimal(v) || end == v || *end || errno == ERANGE || !isfinite(x))
        return file_error_set(&c->err, "command line", 0, field, v, allowed,
                              "must be a decimal number from %s", allowed);
    if (x < lo || x > hi)
        return file_error_set(&c->err, "command line", 0, field, v, allowed,
                              "must be a number from %s", allowed);
    *out = x;
    return 0;
}

int cli_whole(cli *c, const char *name, long long lo, long long hi, const char *unit, long long def,
              long long *out)
{
    *out = def;
    if (!cli_str(c, name, NULL)) return 0;
    double x;
    if (cli_number(c, name, (double)lo, (double)hi, unit, (double)def, &x)) return -1;
    if (x != floor(x)) {
        char field[64], allowed[96];
        snprintf(field, sizeof field, "--%s", name);
        snprintf(allowed, sizeof allowed, "a whole number from %lld to %lld%s%s", lo, hi,
                 unit[0] ? " " : "", unit);
        return file_error_set(&c->err, "command line", 0, field, cli_str(c, name, ""), allowed,
                              "must be %s", allowed);
    }
    *out = (long long)x;
    return 0;
}

const char *cli_required(cli *c, const char *name, const char *what)
{
    const char *v = cli_str(c, name, NULL);
    if (!v) {
        char field[64];
        snprintf(field, sizeof field, "--%s", name);
        file_error_set(&c->err, "command line", 0, field, NULL, "a file name", "%s", what);
    }
    return v;
}

int cli_start(cli *c, const cli_command *cmd, int argc, char **argv, int *status)
{
    if (parse(c, cmd->name, cmd->opts, cmd->n_opts, argc, argv, cmd->min_pos, cmd->max_pos,
              cmd->pos_names, cmd->optional_values)) {
        cli_print_error(c);
        *status = 2;
        return -1;
    }
    if (c->help) {
        cli_print_help(c, cmd->usage, cmd->what);
        *status = 0;
        return -1;
    }
    return 0;
}

int cli_choice(cli *c, const char *name, const char *const *choices, int def, int *out)
{
    const char *v = cli_str(c, name, NULL);
    if (!v) {
        *out = def;
        return 0;
    }
    char allowed[192];
    size_t n = 0;
    allowed[0] = '\0';
    for (int i = 0; choices[i]; i++) {
        if (!strcmp(v, choices[i])) {
            *out = i;
            return 0;
        }
        const int k = snprintf(allowed + n, sizeof allowed - n, "%s%s", i ? ", " : "", choices[i]);
        if (k > 0 && (size_t)k < sizeof allowed - n) n += (size_t)k;
    }
    char field[64];
    snprintf(field, sizeof field, "--%s", name);
    return file_error_set(&c->err, "command line", 0, field, v, allowed, "must be one of %s",
                          allowed);
}

void cli_print_help(const cli *c, const char *usage, const char *what)
{
    printf("usage: autorot %s %s\n\n%s\n\noptions:\n", c->command, usage, what);
    for (int i = 0; i < c->n_opts; i++) printf("  --%-22s %s\n", c->opts[i].name, c->opts[i].help);
    printf("  --%-22s %s\n", "help", "this text");
}

void cli_report(const char *command, const file_error *e)
{
    char buf[1600];
    fprintf(stderr, "autorot %s: %s\n", command, file_error_format(e, buf, sizeof buf));
}

void cli_print_error(const cli *c)
{
    cli_report(c->command, &c->err);
}

int cli_size(cli *c, const char *name, int lo, int hi, int def_w, int def_h, int *w, int *h)
{
    const char *v = cli_str(c, name, NULL);
    *w = def_w;
    *h = def_h;
    if (!v) return 0;
    char field[64], allowed[96];
    snprintf(field, sizeof field, "--%s", name);
    snprintf(allowed, sizeof allowed, "WxH, each %d to %d pixels, e.g. %dx%d", lo, hi, def_w,
             def_h);
    char *end;
    errno = 0;
    /* Digits only on both sides (strtol would take blanks and signs). */
    const char *x = strpbrk(v, "xX");
    bool digits = x && x > v && x[1];
    for (const char *p = v; digits && *p; p++)
        if (p != x && !(*p >= '0' && *p <= '9')) digits = false;
    if (!digits)
        return file_error_set(&c->err, "command line", 0, field, v, allowed,
                              "must be WIDTHxHEIGHT");
    const long a = strtol(v, &end, 10);
    if (end == v || (*end != 'x' && *end != 'X') || errno)
        return file_error_set(&c->err, "command line", 0, field, v, allowed,
                              "must be WIDTHxHEIGHT");
    const char *s2 = end + 1;
    const long b = strtol(s2, &end, 10);
    if (end == s2 || *end || errno)
        return file_error_set(&c->err, "command line", 0, field, v, allowed,
                              "must be WIDTHxHEIGHT");
    if (a < lo || a > hi || b < lo || b > hi)
        return file_error_set(&c->err, "command line", 0, field, v, allowed,
                              "each side must be %d to %d pixels", lo, hi);
    *w = (int)a;
    *h = (int)b;
    return 0;
}
