/* test_plot: the chart layer and the paper's figures (render/plot).
 *
 * Ticks are checked number by number; images are read back with cairo and sampled at known data
 * coordinates through plot_panel_to_px; the SVG is checked for well-formed XML (a strict
 * checker here, and libxml2 where the build found it) and for its text; files go to a mkdtemp
 * directory that is removed at the end.
 */
#define _POSIX_C_SOURCE 200809L

#include "testkit.h"

#include "render/plot/figures.h"
#include "render/plot/plot.h"

#include <cairo.h>
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#ifdef PLOT_TEST_LIBXML2
#include <libxml/parser.h>
#endif

static char tmpdir[256];

static const char *tmp_path(const char *name, char *buf, size_t size)
{
    snprintf(buf, size, "%s/%s", tmpdir, name);
    return buf;
}

/* Entries of a directory other than . and .. */
static int dir_entries(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) n++;
    closedir(d);
    return n;
}

static unsigned char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (buf) {
        buf[n] = '\0';
        *len = (size_t)n;
    }
    return buf;
}

/* ---- A strict XML 1.0 well-formedness check (enough for SVG: no DTD internals) ------------- */

static bool is_name_start(unsigned char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || c >= 0x80;
}

static bool is_name_char(unsigned char c)
{
    return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

/* Reads a name at *p; returns its length (0 if none). */
static size_t xml_name(const char **p)
{
    const char *s = *p;
    if (!is_name_start((unsigned char)*s)) return 0;
    while (is_name_char((unsigned char)*s)) s++;
    size_t n = (size_t)(s - *p);
    *p = s;
    return n;
}

static bool xml_reference(const char **p)
{
    const char *s = *p + 1; /* after & */
    if (*s == '#') {
        s++;
        bool hex = *s == 'x';
        if (hex) s++;
        const char *d = s;
        while ((*s >= '0' && *s <= '9') ||
               (hex && ((*s >= 'a' && *s <= 'f') || (*s >= 'A' && *s <= 'F'))))
            s++;
        if (s == d || *s != ';') return false;
    } else {
        static const char *names[] = {"lt;", "gt;", "amp;", "quot;", "apos;"};
        bool ok = false;
        for (int i = 0; i < 5 && !ok; i++)
            if (strncmp(s, names[i], strlen(names[i])) == 0) {
                s += strlen(names[i]) - 1;
                ok = true;
            }
        if (!ok) return false;
    }
    *p = s + 1;
    return true;
}

static bool skip_space(const char **p)
{
    bool any = false;
    while (**p == ' ' || **p == '\t' || **p == '\n' || **p == '\r') {
        (*p)++;
        any = true;
    }
    return any;
}

/* Returns NULL when well formed, else a short reason. */
static const char *xml_check(const char *s)
{
    const char *stack[256];
    size_t stack_len[256];
    int depth = 0, roots = 0;
    if (strncmp(s, "<?xml", 5) == 0) {
        s = strstr(s, "?>");
        if (!s) return "unterminated XML declaration";
        s += 2;
    }
    while (*s) {
        if (*s != '<') {
            if (depth == 0 && !skip_space(&s)) return "text outside the root element";
            if (depth == 0) continue;
            if (*s == '&') {
                if (!xml_reference(&s)) return "bad entity reference";
            } else if (*s == '>' && s[-1] == ']' && s[-2] == ']') {
                return "]]> in text";
            } else {
                s++;
            }
            continue;
        }
        if (strncmp(s, "<!--", 4) == 0) {
            const char *e = strstr(s + 4, "--");
            if (!e || e[2] != '>') return "bad comment";
            s = e + 3;
        } else if (strncmp(s, "<![CDATA[", 9) == 0) {
            if (depth == 0) return "CDATA outside the root";
            const char *e = strstr(s, "]]>");
            if (!e) return "unterminated CDATA";
            s = e + 3;
        } else if (strncmp(s, "<!DOCTYPE", 9) == 0) {
            if (roots) return "DOCTYPE after the root";
            const char *e = strchr(s, '>');
            if (!e || memchr(s, '[', (size_t)(e - s))) return "DOCTYPE with an internal subset";
            s = e + 1;
        } else if (s[1] == '?') {
            const char *e = strstr(s, "?>");
            if (!e) return "unterminated processing instruction";
            s = e + 2;
        } else if (s[1] == '/') {
            s += 2;
            const char *name = s;
            size_t n = xml_name(&s);
            if (n == 0 || depth == 0) return "bad end tag";
            depth--;
            if (stack_len[depth] != n || strncmp(stack[depth], name, n) != 0)
                return "mismatched end tag";
            skip_space(&s);
            if (*s != '>') return "bad end tag";
            s++;
        } else {
            s++;
            const char *name = s;
            size_t n = xml_name(&s);
            if (n == 0) return "bad start tag";
            if (depth == 0 && roots++ > 0) return "more than one root element";
            /* Attributes: distinct names, quoted values without '<'. */
            const char *attrs[128];
            size_t alen[128];
            int na = 0;
            for (;;) {
                bool space = skip_space(&s);
                if (*s == '>' || (s[0] == '/' && s[1] == '>')) break;
                if (!space) return "attributes not separated";
                const char *an = s;
                size_t al = xml_name(&s);
                if (al == 0) return "bad attribute name";
                for (int i = 0; i < na; i++)
                    if (alen[i] == al && strncmp(attrs[i], an, al) == 0)
                        return "duplicate attribute";
                if (na < 128) {
                    attrs[na] = an;
                    alen[na++] = al;
                }
                skip_space(&s);
                if (*s++ != '=') return "attribute without value";
                skip_space(&s);
                char q = *s++;
                if (q != '"' && q != '\'') return "unquoted attribute";
                while (*s && *s != q) {
                    if (*s == '<') return "< in an attribute value";
                    if (*s == '&') {
                        if (!xml_reference(&s)) return "bad entity in an attribute";
                    } else {
                        s++;
                    }
                }
                if (!*s) return "unterminated attribute";
                s++;
            }
            if (*s == '/') {
                s += 2; /* empty element */
            } else {
                s++;
                if (depth == 256) return "too deep";
                stack[depth] = name;
                stack_len[depth++] = n;
            }
        }
    }
    if (depth != 0) return "unclosed element";
    if (roots != 1) return "no root element";
    return NULL;
}

/* ---- Shared test figures -------------------------------------------------------------------- */

#define HV_N 25

/* A boundary from the low hover (0 kt, 15 ft) through the knee (40 kt, 100 ft) to the high
 * hover (0 kt, 470 ft). */
static void hv_curve(double *u, double *h)
{
    for (int i = 0; i < HV_N; i++) {
        double s = (double)i / (HV_N - 1); /* 0..1 along the boundary */
        double ang = 3.14159265358979 * s;
        u[i] = 40.0 * sin(ang);
        h[i] =
            s < 0.5 ? 15.0 + (100.0 - 15.0) * 2.0 * s : 100.0 + (470.0 - 100.0) * (2.0 * s - 1.0);
    }
}

static figures_hv_def hv_def(figures_hv_curve *curve, double *u, double *h)
{
    hv_curve(u, h);
    *curve = (figures_hv_curve){"RB-MOD", u, h, HV_N, 15.0, 470.0, 40.0, 100.0};
    figures_hv_def def = figures_hv_def_default();
    def.page.title = "H-V test";
    def.page.width_px = 800;
    def.page.height_px = 600;
    def.curves = curve;
    def.curve_count = 1;
    def.max_speed_kt = 60.0;
    def.max_height_ft = 600.0;
    return def;
}

/* ---- Tests ---------------------------------------------------------------------------------- */

TEST(nice_ticks)
{
    struct {
        double lo, hi;
        int target;
        double step;
        int count;
        const char *first, *last;
    } cases[] = {
        {0.0, 10.0, 5, 2.0, 6, "0", "10"},
        {0.0, 1.0, 5, 0.2, 6, "0.0", "1.0"},
        {0.0, 470.0, 6, 100.0, 5, "0", "400"}, /* raw 78.3: nearer 100 than 50 in ratio */
        {-3.7, 12.2, 5, 5.0, 3, "0", "10"},    /* raw 3.18: just above sqrt(10) -> 5 */
        {-3.7, 12.2, 8, 2.0, 8, "-2", "12"},   /* raw 1.99 */
        {0.0012, 0.0087, 5, 0.002, 4, "0.002", "0.008"},
        {-0.01, 0.006, 4, 0.005, 4, "-0.010", "0.005"},
        {1e5, 1e6, 5, 2e5, 5, "200000", "1000000"},
        {14.2, 14.8, 3, 0.2, 4, "14.2", "14.8"}, /* ends on ticks within tolerance */
        {0.0, 14.21, 7, 2.0, 8, "0", "14"},
        {-90.0, 90.0, 6, 20.0, 9, "-80", "80"}, /* raw 30 < sqrt(2 * 5) * 10: 20, not 50 */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        plot_ticks t;
        CHECK(plot_nice_ticks(cases[i].lo, cases[i].hi, cases[i].target, &t) == PLOT_OK);
        CHECK_REL(t.step, cases[i].step, 1e-12);
        CHECK_MSG(t.count == cases[i].count, "case %zu: %d ticks, expected %d", i, t.count,
                  cases[i].count);
        char a[64], b[64];
        plot_format_tick(t.value[0], t.decimals, a, sizeof a);
        plot_format_tick(t.value[t.count - 1], t.decimals, b, sizeof b);
        CHECK_STR(a, cases[i].first);
        CHECK_STR(b, cases[i].last);
        /* Every tick is an integer multiple of the step and lies in [lo, hi]. */
        for (int k = 0; k < t.count; k++) {
            double m = t.value[k] / t.step;
            CHECK_NEAR(m, round(m), 1e-9);
            CHECK(t.value[k] >= cases[i].lo - 1e-9 * t.step);
            CHECK(t.value[k] <= cases[i].hi + 1e-9 * t.step);
        }
    }
    /* 0.1 * 3 labels as 0.3, and no "-0". */
    plot_ticks t;
    CHECK(plot_nice_ticks(0.0, 0.5, 5, &t) == PLOT_OK);
    char buf[64];
    CHECK_STR(plot_format_tick(t.value[3], t.decimals, buf, sizeof buf), "0.3");
    CHECK_STR(plot_format_tick(-0.0001, 2, buf, sizeof buf), "0.00");
    CHECK_STR(plot_format_tick(-0.0, 0, buf, sizeof buf), "0");
    /* Bad ranges. */
    CHECK(plot_nice_ticks(1.0, 1.0, 5, &t) == PLOT_ERR_ARGUMENT);
    CHECK(plot_nice_ticks(2.0, 1.0, 5, &t) == PLOT_ERR_ARGUMENT);
    CHECK(plot_nice_ticks(NAN, 1.0, 5, &t) == PLOT_ERR_ARGUMENT);
    CHECK(plot_nice_ticks(0.0, INFINITY, 5, &t) == PLOT_ERR_ARGUMENT);
    CHECK(plot_nice_ticks(0.0, 1.0, 0, &t) == PLOT_ERR_ARGUMENT);
    CHECK(plot_nice_ticks(0.0, 1.0, PLOT_TICK_TARGET_MAX + 1, &t) == PLOT_ERR_ARGUMENT);
    CHECK(plot_nice_ticks(1e17, 1e17 + 64.0, 5, &t) == PLOT_ERR_ARGUMENT); /* no printable ticks */
    /* The largest target still fits the tick array, with a 1-2-5 step. */
    CHECK(plot_nice_ticks(0.0, 1.0, PLOT_TICK_TARGET_MAX, &t) == PLOT_OK);
    CHECK(t.count <= PLOT_TICKS_MAX);
    CHECK_REL(t.step, 0.02, 1e-12); /* raw 0.025: 0.02 in ratio (1.25 < 2) */
}

TEST(png_size_and_content)
{
    plot_figure_def fd = plot_figure_def_default();
    fd.width_px = 640;
    fd.height_px = 400;
    fd.title = "A sine";
    plot_figure *fig;
    CHECK(plot_figure_create(&fd, &fig, NULL) == PLOT_OK);
    double x[100], y[100];
    for (int i = 0; i < 100; i++) {
        x[i] = i * 0.1;
        y[i] = sin(x[i]);
    }
    plot_panel_def pd = plot_panel_def_default();
    pd.x.label = "Time (s)";
    pd.y.label = "Signal (m)";
    CHECK(plot_panel_setup(fig, 0, &pd) == PLOT_OK);
    plot_series_def s = plot_series_def_default();
    s.x = x;
    s.y = y;
    s.count = 100;
    s.label = "sin t";
    s.color = plot_palette(1);
    CHECK(plot_add_series(fig, 0, &s) == PLOT_OK);
    char path[512];
    plot_error err = {0};
    CHECK(plot_figure_write(fig, tmp_path("sine.png", path, sizeof path), &err) == PLOT_OK);
    CHECK_STR(err.message, "");

    size_t len = 0;
    unsigned char *bytes = read_file(path, &len);
    CHECK(bytes && len > 8 && memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0);
    free(bytes);

    cairo_surface_t *img = cairo_image_surface_create_from_png(path);
    CHECK(cairo_surface_status(img) == CAIRO_STATUS_SUCCESS);
    CHECK(cairo_image_surface_get_width(img) == 640);
    CHECK(cairo_image_surface_get_height(img) == 400);
    /* Not blank: a fair share of non-white pixels, and the series colour is there. */
    const unsigned char *d = cairo_image_surface_get_data(img);
    int stride = cairo_image_surface_get_stride(img);
    long ink = 0, blue = 0;
    for (int r = 0; r < 400; r++)
        for (int c = 0; c < 640; c++) {
            uint32_t px = *(const uint32_t *)(d + r * stride + 4 * c);
            int R = (px >> 16) & 0xff, G = (px >> 8) & 0xff, B = px & 0xff;
            if (R < 200 || G < 200 || B < 200) ink++;
            if (abs(R - 0) <= 8 && abs(G - 114) <= 8 && abs(B - 178) <= 8) blue++;
        }
    /* Text, frame, ticks and a 2 px line over ~500 px: well above 1 % of 256 000 pixels. */
    CHECK_MSG(ink > 2560, "only %ld ink pixels", ink);
    CHECK_MSG(blue > 300, "only %ld pixels of the series colour", blue);
    cairo_surface_destroy(img);
    plot_figure_destroy(fig);
}

TEST(svg_is_xml_with_labels)
{
    double u[HV_N], h[HV_N];
    figures_hv_curve c;
    figures_hv_def def = hv_def(&c, u, h);
    char path[512];
    plot_error err = {0};
    CHECK(figures_hv_write(&def, tmp_path("hv.svg", path, sizeof path), &err) == PLOT_OK);
    size_t len = 0;
    char *svg = (char *)read_file(path, &len);
    CHECK(svg != NULL);
    if (!svg) return;
    const char *why = xml_check(svg);
    CHECK_MSG(why == NULL, "not well-formed XML: %s", why);
#ifdef PLOT_TEST_LIBXML2
    xmlDocPtr doc = xmlReadMemory(svg, (int)len, "hv.svg", NULL,
                                  XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    CHECK_MSG(doc != NULL, "libxml2 rejects the SVG");
    if (doc) {
        xmlNodePtr root = xmlDocGetRootElement(doc);
        CHECK(root && strcmp((const char *)root->name, "svg") == 0);
        xmlFreeDoc(doc);
    }
#endif
    CHECK(strstr(svg, "<svg") != NULL);
    CHECK(strstr(svg, ">Height above ground (ft)</text>") != NULL);
    CHECK(strstr(svg, ">Speed (kt)</text>") != NULL);
    CHECK(strstr(svg, "<title>H-V test</title>") != NULL);
    CHECK(strstr(svg, ">Knee 40 kt, 100 ft</text>") != NULL);
    free(svg);

    /* Markup is flattened in the text layer; UTF-8 survives. */
    double x[3] = {0.0, 1.0, 2.0}, q[3] = {0.004, 0.001, -0.003};
    figures_torque_curve tc = {"modified", x, q, 3};
    figures_torque_def td = figures_torque_def_default();
    td.curves = &tc;
    td.curve_count = 1;
    CHECK(figures_torque_write(&td, tmp_path("torque.svg", path, sizeof path), &err) == PLOT_OK);
    svg = (char *)read_file(path, &len);
    CHECK(svg && xml_check(svg) == NULL);
    CHECK(svg && strstr(svg, ">Torque coefficient CQ/\u03c3</text>") != NULL);
    free(svg);
}

TEST(unsafe_fill_inside_not_outside)
{
    double u[HV_N], h[HV_N];
    figures_hv_curve c;
    figures_hv_def def = hv_def(&c, u, h);
    plot_figure *fig;
    plot_error err = {0};
    CHECK(figures_hv_build(&def, &fig, &err) == PLOT_OK);
    if (!fig) return;
    char path[512];
    CHECK(plot_figure_write(fig, tmp_path("hv_fill.png", path, sizeof path), &err) == PLOT_OK);
    double xmin, xmax, ymin, ymax;
    CHECK(plot_panel_range(fig, 0, &xmin, &xmax, &ymin, &ymax));
    CHECK_NEAR(xmax, 60.0, 0.0); /* fixed ranges are exact */
    CHECK_NEAR(ymax, 600.0, 0.0);

    cairo_surface_t *img = cairo_image_surface_create_from_png(path);
    CHECK(cairo_surface_status(img) == CAIRO_STATUS_SUCCESS);
    const unsigned char *d = cairo_image_surface_get_data(img);
    int stride = cairo_image_surface_get_stride(img);
    /* The fill is translucent over white: expected = 255 (1 - a) + 255 a c. */
    plot_color f = figures_unsafe_color();
    int er = (int)lround(255.0 * (1.0 - f.a + f.a * f.r));
    int eg = (int)lround(255.0 * (1.0 - f.a + f.a * f.g));
    int eb = (int)lround(255.0 * (1.0 - f.a + f.a * f.b));
    /* Data points away from grid lines (at multiples of 5 kt and 50 ft), curves and labels. */
    const double inside[][2] = {{7.3, 213.7}, {12.6, 120.4}, {21.8, 287.3}, {3.4, 410.6}};
    const double outside[][2] = {{47.3, 213.7}, {21.8, 537.3}, {52.6, 37.7}, {31.4, 412.2}};
    for (int k = 0; k < 8; k++) {
        bool in = k < 4;
        const double *pt = in ? inside[k] : outside[k - 4];
        double px, py;
        CHECK(plot_panel_to_px(fig, 0, pt[0], pt[1], &px, &py));
        int cx = (int)floor(px), cy = (int)floor(py);
        uint32_t v = *(const uint32_t *)(d + cy * stride + 4 * cx);
        int R = (v >> 16) & 0xff, G = (v >> 8) & 0xff, B = v & 0xff;
        /* Within 3 levels: rounding of the alpha blend in 8 bits. */
        bool fill = abs(R - er) <= 3 && abs(G - eg) <= 3 && abs(B - eb) <= 3;
        CHECK_MSG(fill == in,
                  "(%g kt, %g ft) at pixel (%d, %d) is #%02x%02x%02x, fill #%02x%02x%02x", pt[0],
                  pt[1], cx, cy, R, G, B, er, eg, eb);
        if (!in)
            CHECK_MSG(R == 255 && G == 255 && B == 255, "outside (%g, %g) not white", pt[0], pt[1]);
    }
    /* The transform: the range ends map to the frame corners, y grows downward. */
    double x0, y0, x1, y1;
    CHECK(plot_panel_to_px(fig, 0, 0.0, 0.0, &x0, &y0));
    CHECK(plot_panel_to_px(fig, 0, 60.0, 600.0, &x1, &y1));
    CHECK(x1 > x0 && y1 < y0);
    CHECK(x0 > 0.0 && x1 < 800.0 && y1 > 0.0 && y0 < 600.0);
    cairo_surface_destroy(img);
    plot_figure_destroy(fig);
}

TEST(bad_paths_leave_nothing)
{
    char dir[512], path[600];
    snprintf(dir, sizeof dir, "%s/bad", tmpdir);
    CHECK(mkdir(dir, 0755) == 0);
    double u[HV_N], h[HV_N];
    figures_hv_curve c;
    figures_hv_def def = hv_def(&c, u, h);
    plot_figure *fig;
    CHECK(figures_hv_build(&def, &fig, NULL) == PLOT_OK);
    if (!fig) return;

    const char *bad_names[] = {"x.jpg", "x", "x.png.txt", ".png", "x.pdf"};
    for (size_t i = 0; i < sizeof bad_names / sizeof bad_names[0]; i++) {
        plot_error err = {0};
        snprintf(path, sizeof path, "%s/%s", dir, bad_names[i]);
        CHECK(plot_figure_write(fig, path, &err) == PLOT_ERR_FORMAT);
        CHECK(err.status == PLOT_ERR_FORMAT && strstr(err.message, bad_names[i]) != NULL);
    }
    CHECK(dir_entries(dir) == 0);

    /* A parent that is a file, a parent that does not exist. */
    snprintf(path, sizeof path, "%s/file", dir);
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (f) fclose(f);
    const char *unwritable[] = {"file/x.png", "file/x.svg", "missing/x.png"};
    for (size_t i = 0; i < 3; i++) {
        plot_error err = {0};
        snprintf(path, sizeof path, "%s/%s", dir, unwritable[i]);
        CHECK(plot_figure_write(fig, path, &err) == PLOT_ERR_IO);
        CHECK(strstr(err.message, unwritable[i]) != NULL);
    }
    /* A target that is a directory: the rename fails after the temporary file was written,
     * which must then be gone. Works as root too (permissions would not). */
    snprintf(path, sizeof path, "%s/dir.png", dir);
    CHECK(mkdir(path, 0755) == 0);
    plot_error err = {0};
    CHECK(plot_figure_write(fig, path, &err) == PLOT_ERR_IO);
    CHECK(strstr(err.message, "rename") != NULL);
    CHECK(dir_entries(dir) == 2); /* "file" and "dir.png" only */
    snprintf(path, sizeof path, "%s/dir.png", dir);
    CHECK(dir_entries(path) == 0);
    /* Write errors are not sticky: the same figure still writes elsewhere. */
    snprintf(path, sizeof path, "%s/ok.png", dir);
    CHECK(plot_figure_write(fig, path, NULL) == PLOT_OK);
    /* The mode of an ordinary new file (0666 less the umask), not mkstemp's 0600. */
    mode_t mask = umask(0);
    umask(mask);
    struct stat st;
    CHECK(stat(path, &st) == 0 && (st.st_mode & 0777) == (0666 & ~mask));
    plot_figure_destroy(fig);
}

static bool same_bytes(const char *a, const char *b)
{
    size_t na = 0, nb = 0;
    unsigned char *x = read_file(a, &na), *y = read_file(b, &nb);
    bool same = x && y && na == nb && memcmp(x, y, na) == 0;
    free(x);
    free(y);
    return same;
}

TEST(deterministic_bytes)
{
    double u[HV_N], h[HV_N];
    figures_hv_curve c;
    figures_hv_def def = hv_def(&c, u, h);
    char a[512], b[512];
    const char *ext[2] = {"png", "svg"};
    for (int k = 0; k < 2; k++) {
        char na[32], nb[32];
        snprintf(na, sizeof na, "det1.%s", ext[k]);
        snprintf(nb, sizeof nb, "det2.%s", ext[k]);
        /* Two separate builds of the same input. */
        CHECK(figures_hv_write(&def, tmp_path(na, a, sizeof a), NULL) == PLOT_OK);
        CHECK(figures_hv_write(&def, tmp_path(nb, b, sizeof b), NULL) == PLOT_OK);
        CHECK_MSG(same_bytes(a, b), "%s differs between two renders", ext[k]);
    }
    /* One figure written twice. */
    plot_figure *fig;
    CHECK(figures_hv_build(&def, &fig, NULL) == PLOT_OK);
    CHECK(plot_figure_write(fig, tmp_path("det3.svg", a, sizeof a), NULL) == PLOT_OK);
    CHECK(plot_figure_write(fig, tmp_path("det4.svg", b, sizeof b), NULL) == PLOT_OK);
    CHECK(same_bytes(a, b));
    plot_figure_destroy(fig);
}

TEST(errors_are_returned)
{
    plot_figure_def fd = plot_figure_def_default();
    plot_figure *fig = NULL;
    plot_error err = {0};
    fd.width_px = 10;
    CHECK(plot_figure_create(&fd, &fig, &err) == PLOT_ERR_ARGUMENT && fig == NULL);
    CHECK(strstr(err.message, "10") != NULL);
    fd = plot_figure_def_default();
    fd.rows = 0;
    CHECK(plot_figure_create(&fd, &fig, &err) == PLOT_ERR_ARGUMENT);

    /* Sticky build errors: an infinite value, then the write reports it. */
    fd = plot_figure_def_default();
    CHECK(plot_figure_create(&fd, &fig, NULL) == PLOT_OK);
    double x[3] = {0.0, 1.0, 2.0}, y[3] = {0.0, INFINITY, 1.0};
    plot_series_def s = plot_series_def_default();
    s.x = x;
    s.y = y;
    s.count = 3;
    s.label = "bad";
    CHECK(plot_add_series(fig, 0, &s) == PLOT_ERR_DATA);
    y[1] = 1.0;
    CHECK(plot_add_series(fig, 0, &s) == PLOT_ERR_DATA); /* still failed */
    char path[512];
    CHECK(plot_figure_write(fig, tmp_path("sticky.png", path, sizeof path), &err) == PLOT_ERR_DATA);
    CHECK(strstr(err.message, "infinite") != NULL);
    CHECK(access(path, F_OK) != 0);
    plot_figure_destroy(fig);

    /* NaN is a gap, not an error; a fixed empty range is. */
    CHECK(plot_figure_create(&fd, &fig, NULL) == PLOT_OK);
    y[1] = NAN;
    CHECK(plot_add_series(fig, 0, &s) == PLOT_OK);
    plot_panel_def pd = plot_panel_def_default();
    pd.x.fix_min = pd.x.fix_max = true;
    pd.x.min = pd.x.max = 3.0;
    CHECK(plot_panel_setup(fig, 0, &pd) == PLOT_ERR_ARGUMENT);
    plot_figure_destroy(fig);

    /* A constant signal far from zero still gets a range and ticks. */
    CHECK(plot_figure_create(&fd, &fig, NULL) == PLOT_OK);
    double cx[2] = {0.0, 1.0}, cy[2] = {1e6, 1e6};
    s.x = cx;
    s.y = cy;
    s.count = 2;
    CHECK(plot_add_series(fig, 0, &s) == PLOT_OK);
    CHECK(plot_figure_write(fig, tmp_path("constant.png", path, sizeof path), &err) == PLOT_OK);
    double ylo, yhi;
    CHECK(plot_panel_range(fig, 0, NULL, NULL, &ylo, &yhi) && ylo < 1e6 && yhi > 1e6);
    plot_figure_destroy(fig);

    /* Too many panels for the size. */
    fd = plot_figure_def_default();
    fd.width_px = 200;
    fd.height_px = 200;
    fd.rows = 8;
    fd.cols = 8;
    CHECK(plot_figure_create(&fd, &fig, NULL) == PLOT_OK);
    CHECK(plot_figure_layout(fig, &err) == PLOT_ERR_ARGUMENT);
    CHECK(strstr(err.message, "too small") != NULL);
    plot_figure_destroy(fig);

    /* A figure with a required array missing. */
    figures_hv_def hv = figures_hv_def_default();
    CHECK(figures_hv_write(&hv, tmp_path("none.png", path, sizeof path), &err) ==
          PLOT_ERR_ARGUMENT);
    CHECK(access(path, F_OK) != 0);
    CHECK_STR(plot_status_name(PLOT_ERR_IO), "PLOT_ERR_IO");
}

TEST(every_figure_builds)
{
    /* Small synthetic inputs through every figure of figures.h, both formats. */
    enum { N = 50 };
    double t[N], hm[N], um[N], wm[N], th[N], om[N], n[N], r[N], a[N];
    for (int i = 0; i < N; i++) {
        t[i] = 0.2 * i;
        hm[i] = 140.0 * (1.0 - (double)i / (N - 1));
        um[i] = 10.0 * sin(0.06 * i);
        wm[i] = 8.0 * sin(0.064 * i);
        th[i] = 0.1 * sin(0.1 * i);
        om[i] = 25.0 * (1.0 - 0.1 * sin(0.05 * i));
        n[i] = 1.0 + 0.3 * sin(0.1 * i);
        r[i] = 1.5 * sin(0.06 * i);
        a[i] = 1.2 * (1.0 - (double)i / N) + 0.2;
    }
    figures_run run = {"run", N, t, hm, um, wm, th, om, th, th, n, th, NAN, NULL, NULL, 0};
    figures_time_def td = figures_time_def_default();
    td.runs = &run;
    td.run_count = 1;
    td.nominal_rotor_speed_rad_s = 25.0;
    td.load_factor_max = 1.5;
    figures_vrs_locus loc = {"locus", N, t, r, a};
    figures_vrs_def vd = figures_vrs_def_default();
    vd.loci = &loc;
    vd.locus_count = 1;
    figures_path pa = {"path", N, hm, um, wm};
    figures_path_def pd = figures_path_def_default();
    pd.paths = &pa;
    pd.path_count = 1;
    figures_inflow_curve ic[2] = {{1.5707963, false, r, n, N}, {1.5707963, true, r, a, N}};
    figures_inflow_def id = figures_inflow_def_default();
    id.curves = ic;
    id.curve_count = 2;
    const char *ext[2] = {"png", "svg"};
    for (int k = 0; k < 2; k++) {
        char path[512], name[64];
        plot_error err = {0};
        snprintf(name, sizeof name, "time.%s", ext[k]);
        CHECK(figures_time_write(&td, tmp_path(name, path, sizeof path), &err) == PLOT_OK);
        snprintf(name, sizeof name, "vrs.%s", ext[k]);
        CHECK(figures_vrs_write(&vd, tmp_path(name, path, sizeof path), &err) == PLOT_OK);
        snprintf(name, sizeof name, "path.%s", ext[k]);
        CHECK(figures_path_write(&pd, tmp_path(name, path, sizeof path), &err) == PLOT_OK);
        snprintf(name, sizeof name, "inflow.%s", ext[k]);
        CHECK(figures_inflow_write(&id, tmp_path(name, path, sizeof path), &err) == PLOT_OK);
        CHECK_MSG(err.status == PLOT_OK, "%s", err.message);
    }
    /* Rotor speed without the nominal value is an argument error. */
    td.nominal_rotor_speed_rad_s = NAN;
    char path[512];
    CHECK(figures_time_write(&td, tmp_path("bad_time.png", path, sizeof path), NULL) ==
          PLOT_ERR_ARGUMENT);

    /* The default VRS region: closed at alpha = 90 deg between 0.3 and 1.5 v_h. */
    double dr[FIGURES_VRS_REGION_POINTS], al[FIGURES_VRS_REGION_POINTS];
    size_t m = figures_vrs_default_region(dr, al, FIGURES_VRS_REGION_POINTS);
    CHECK(m == FIGURES_VRS_REGION_POINTS);
    CHECK_NEAR(dr[0], 0.3, 1e-12);
    CHECK_NEAR(dr[m - 1], 1.5, 1e-12);
    CHECK_NEAR(al[0], 1.5707963267948966, 1e-12);
    CHECK_NEAR(al[m - 1], 1.5707963267948966, 1e-12);
}

static void remove_tree(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    char path[1024];
    while ((e = readdir(d))) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        struct stat st;
        if (lstat(path, &st) == 0 && S_ISDIR(st.st_mode))
            remove_tree(path);
        else
            unlink(path);
    }
    closedir(d);
    rmdir(dir);
}

int main(void)
{
    const char *base = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/autorot-plot-XXXXXX", base && *base ? base : "/tmp");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 1;
    }
    RUN(nice_ticks);
    RUN(png_size_and_content);
    RUN(svg_is_xml_with_labels);
    RUN(unsafe_fill_inside_not_outside);
    RUN(bad_paths_leave_nothing);
    RUN(deterministic_bytes);
    RUN(errors_are_returned);
    RUN(every_figure_builds);
    if (getenv("AUTOROT_KEEP_TEST_FILES"))
        printf("files kept in %s\n", tmpdir);
    else
        remove_tree(tmpdir);
    cairo_debug_reset_static_data(); /* so that valgrind sees cairo's caches freed */
    return TESTKIT_DONE();
}
