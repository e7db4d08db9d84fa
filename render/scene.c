/* scene.c: the 3D scene in GL 3.3 core, every call through the context's loader table.
 *
 * Passes per frame: opaque ground, strip, objects, trails and the helicopter; decals (marks,
 * numbers, touchdown zone) blended with a polygon offset; the helicopter's shadow (planar
 * projection along the sun, stencilled so overlaps darken once); the sky behind everything
 * (drawn last among opaques so that early depth rejects most of it); the translucent rotor
 * disc; the ghost (a depth-only prepass, then one blended layer, so that only its front surface
 * shows, at ghost_alpha). Frames go into an FBO (multisampled when asked) and are resolved and
 * read back; a window's go straight into its framebuffer 0 when it can take them as they are
 * (render.c's choose_target), else through the FBO and a blit. */
#include "render/render_internal.h"
#include "sim/model/units.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Sun direction (towards the sun): ahead, high, to the right so that the side camera sees the
 * lit side and the shadow falls behind the helicopter. */
static const double sun_dir[3] = {0.25, 0.90, 0.35};
static const float sky_horizon[3] = {0.80f, 0.86f, 0.92f};
static const float sky_zenith[3] = {0.28f, 0.48f, 0.80f};
#define SKY_RADIUS_M 6000.0 /* inside the far plane (9 km), beyond the fogged-out ground */

/* The sky dome: unit radius, from 12 degrees below the horizon to the zenith, coloured by
 * elevation (horizon to zenith, pow 0.55 as the eye sees a clear sky thin out). */
static void build_sky(mesh *m)
{
    const int rings = 14, segs = 36;
    for (int r = 0; r < rings; r++)
        for (int k = 0; k < segs; k++) {
            double e[2], a[2];
            m3d_vec3 p[2][2];
            mesh_rgba c[2];
            for (int i = 0; i < 2; i++) {
                double t = (double)(r + i) / rings;
                e[i] = units_rad(-12.0) + t * (units_rad(90.0) - units_rad(-12.0));
                a[i] = 2.0 * UNITS_PI * (k + i) / segs;
                double w = pow(fmax(sin(e[i]), 0.0), 0.55);
                c[i] = (mesh_rgba){(float)(sky_horizon[0] + w * (sky_zenith[0] - sky_horizon[0])),
                                   (float)(sky_horizon[1] + w * (sky_zenith[1] - sky_horizon[1])),
                                   (float)(sky_horizon[2] + w * (sky_zenith[2] - sky_horizon[2])),
                                   1.0f};
            }
            for (int i = 0; i < 2; i++)
                for (int j = 0; j < 2; j++)
                    p[i][j] = m3d_v3(cos(e[i]) * cos(a[j]), sin(e[i]), cos(e[i]) * sin(a[j]));
            m3d_vec3 in0 = m3d_scale(p[0][0], -1.0), in1 = m3d_scale(p[1][1], -1.0);
            mesh_tri_c(m, p[0][0], p[0][1], p[1][1], in0, in0, in1, c[0], c[0], c[1]);
            mesh_tri_c(m, p[0][0], p[1][1], p[1][0], in0, in1, in1, c[0], c[1], c[1]);
        }
}
/* Exponential-squared fog: 20 % of the colour left at 2.5 km. */
static const float fog_density = 5.07e-4f;

/* Lighting per vertex (hemisphere ambient plus the sun); per pixel only the texture and the
 * fog. Per-pixel lighting cost about a third more on llvmpipe, and the meshes are fine enough
 * for Gouraud shading. Each mode is its own program, MODE a constant defined before the source
 * (render_scene_init): with one program branching on a uniform mode, llvmpipe took 15 ms for
 * the scene at 1280x720 against 8 ms (bench/render --window), and the sky and the shadow need
 * no fog at all. */
static const char *lit_vs =
    "layout(location = 0) in vec3 a_pos;\n"
    "layout(location = 1) in vec3 a_normal;\n"
    "layout(location = 2) in vec4 a_color;\n"
    "layout(location = 3) in vec2 a_uv;\n"
    "uniform mat4 u_mvp;\n"
    "uniform mat4 u_model;\n"
    "uniform vec3 u_eye;\n"
    "uniform vec3 u_light;\n"
    "uniform vec4 u_tint;\n"
    "uniform vec4 u_mix;\n"
    "uniform int u_two_sided;\n"
    "out vec4 v_color;\n"
    "out vec2 v_uv;\n"
    "out float v_dist;\n"
    "invariant gl_Position;\n"
    "void main() {\n"
    "  vec4 w = u_model * vec4(a_pos, 1.0);\n"
    "  gl_Position = u_mvp * vec4(a_pos, 1.0);\n"
    "  v_uv = a_uv;\n"
    "  v_dist = length(w.xyz - u_eye);\n"
    "#if MODE == 2\n"
    "  v_color = u_tint;\n"
    "#elif MODE == 4\n"
    "  v_color = a_color;\n"
    "#else\n"
    "  vec3 n = normalize(mat3(u_model) * a_normal);\n"
    "  float d = dot(n, u_light);\n"
    "  if (u_two_sided != 0) { if (dot(n, u_eye - w.xyz) < 0.0) { n = -n; d = -d; } }\n"
    "  float amb = mix(0.30, 0.50, 0.5 + 0.5 * n.y);\n"
    "  vec3 rgb = a_color.rgb * (amb + 0.65 * max(d, 0.0)) * u_tint.rgb;\n"
    "  v_color = vec4(mix(rgb, u_mix.rgb, u_mix.a), a_color.a * u_tint.a);\n"
    "#endif\n"
    "}\n";

static const char *lit_fs = "in vec4 v_color;\n"
                            "in vec2 v_uv;\n"
                            "in float v_dist;\n"
                            "uniform sampler2D u_tex;\n"
                            "uniform vec3 u_fog_color;\n"
                            "uniform float u_fog_density;\n"
                            "out vec4 o_color;\n"
                            "void main() {\n"
                            "  vec4 c = v_color;\n"
                            "#if MODE == 2 || MODE == 4\n"
                            "  o_color = c;\n"
                            "#else\n"
                            "#if MODE == 1\n"
                            "  c.rgb *= texture(u_tex, v_uv).rgb;\n"
                            "#elif MODE == 3\n"
                            "  c.a *= texture(u_tex, v_uv).a;\n"
                            "  if (c.a < 0.01) discard;\n"
                            "#endif\n"
                            "  float fd = v_dist * u_fog_density;\n"
                            "  o_color = vec4(mix(u_fog_color, c.rgb, exp(-fd * fd)), c.a);\n"
                            "#endif\n"
                            "}\n";

static const char *fullscreen_vs =
    "uniform int u_flip;\n"
    "out vec2 v_ndc;\n"
    "out vec2 v_uv;\n"
    "void main() {\n"
    "  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);\n"
    "  v_ndc = p;\n"
    "  v_uv = vec2(0.5 * p.x + 0.5, u_flip != 0 ? 0.5 * p.y + 0.5 : 0.5 - 0.5 * p.y);\n"
    "  gl_Position = vec4(p, 1.0, 1.0);\n"
    "}\n";

static const char *hud_fs = "in vec2 v_ndc;\n"
                            "in vec2 v_uv;\n"
                            "uniform sampler2D u_tex;\n"
                            "out vec4 o_color;\n"
                            "void main() { o_color = texture(u_tex, v_uv); }\n";

/* Compiles prelude (the #version line and any #defines) followed by src. */
static GLuint compile(const render_gl *gl, GLenum type, const char *prelude, const char *src,
                      char *err, size_t n)
{
    GLuint sh = gl->CreateShader(type);
    const char *parts[2] = {prelude, src};
    gl->ShaderSource(sh, 2, parts, NULL);
    gl->CompileShader(sh);
    GLint ok = 0;
    gl->GetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        gl->GetShaderInfoLog(sh, sizeof log, NULL, log);
        snprintf(err, n, "shader compile: %s", log);
        gl->DeleteShader(sh);
        return 0;
    }
    return sh;
}

static GLuint program(const render_gl *gl, const char *prelude, const char *vs, const char *fs,
                      char *err, size_t n)
{
    GLuint v = compile(gl, GL_VERTEX_SHADER, prelude, vs, err, n);
    if (!v) return 0;
    GLuint f = compile(gl, GL_FRAGMENT_SHADER, prelude, fs, err, n);
    if (!f) {
        gl->DeleteShader(v);
        return 0;
    }
    GLuint p = gl->CreateProgram();
    gl->AttachShader(p, v);
    gl->AttachShader(p, f);
    gl->LinkProgram(p);
    gl->DeleteShader(v);
    gl->DeleteShader(f);
    GLint ok = 0;
    gl->GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        gl->GetProgramInfoLog(p, sizeof log, NULL, log);
        snprintf(err, n, "shader link: %s", log);
        gl->DeleteProgram(p);
        return 0;
    }
    return p;
}

static void upload(const render_gl *gl, scene_gpu_mesh *g, const mesh *m, GLenum usage)
{
    if (!g->vao) {
        gl->GenVertexArrays(1, &g->vao);
        gl->GenBuffers(1, &g->vbo);
        gl->BindVertexArray(g->vao);
        gl->BindBuffer(GL_ARRAY_BUFFER, g->vbo);
        const GLsizei st = (GLsizei)sizeof(mesh_vertex);
        gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, st, (void *)offsetof(mesh_vertex, pos));
        gl->VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, st,
                                (void *)offsetof(mesh_vertex, normal));
        gl->VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, st, (void *)offsetof(mesh_vertex, color));
        gl->VertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, st, (void *)offsetof(mesh_vertex, uv));
        for (GLuint i = 0; i < 4; i++) gl->EnableVertexAttribArray(i);
    }
    gl->BindBuffer(GL_ARRAY_BUFFER, g->vbo);
    const GLsizeiptr bytes = (GLsizeiptr)(m->count * sizeof(mesh_vertex));
    if (usage != GL_STREAM_DRAW) {
        gl->BufferData(GL_ARRAY_BUFFER, bytes, m->v, usage);
        g->capacity = bytes;
    } else {
        /* A mesh rebuilt every frame (trails, the touchdown zone): the buffer grows by doubling
         * and is updated in place, instead of a new one a frame (which the driver allocates,
         * and llvmpipe touches afresh). */
        if (bytes > g->capacity) {
            g->capacity = bytes < 65536 ? 65536 : 2 * bytes;
            gl->BufferData(GL_ARRAY_BUFFER, g->capacity, NULL, usage);
        }
        if (bytes > 0) gl->BufferSubData(GL_ARRAY_BUFFER, 0, bytes, m->v);
    }
    g->count = (GLsizei)m->count;
}

static void free_mesh(const render_gl *gl, scene_gpu_mesh *g)
{
    if (g->vao) gl->DeleteVertexArrays(1, &g->vao);
    if (g->vbo) gl->DeleteBuffers(1, &g->vbo);
    memset(g, 0, sizeof *g);
}

/* Integer hash for the ground's value noise (no state). */
static uint32_t hash2(uint32_t x, uint32_t y)
{
    uint32_t h = x * 374761393u + y * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return h ^ (h >> 16);
}

/* Periodic value noise on a lattice of period cells, at (u, v) in cells. */
static double value_noise(double u, double v, int period)
{
    int x0 = (int)floor(u), y0 = (int)floor(v);
    double fx = u - x0, fy = v - y0;
    fx = fx * fx * (3.0 - 2.0 * fx);
    fy = fy * fy * (3.0 - 2.0 * fy);
    double c[2][2];
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            uint32_t xi = (uint32_t)(((x0 + i) % period + period) % period);
            uint32_t yi = (uint32_t)(((y0 + j) % period + period) % period);
            c[j][i] = (hash2(xi, yi) & 0xffff) / 65535.0;
        }
    double a = c[0][0] + fx * (c[0][1] - c[0][0]), b = c[1][0] + fx * (c[1][1] - c[1][0]);
    return a + fy * (b - a);
}

/* The ground detail texture: grey mottling around 0.9 (it multiplies the vertex colour). */
static void make_detail_texture(const render_gl *gl, GLuint *tex)
{
    enum { N = 128 };
    uint8_t *px = malloc(N * N * 4);
    if (!px) return;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            /* Two octaves (2 m and 0.5 m blobs); a per-texel octave made the frames half as
             * compressible again for little to see. */
            double n = 0.65 * value_noise(x / 16.0, y / 16.0, N / 16) +
                       0.35 * value_noise(x / 4.0, y / 4.0, N / 4);
            uint8_t l = (uint8_t)(255.0 * (0.80 + 0.20 * n));
            uint8_t *p = px + 4 * (y * N + x);
            p[0] = p[1] = p[2] = l;
            p[3] = 255;
        }
    gl->GenTextures(1, tex);
    gl->BindTexture(GL_TEXTURE_2D, *tex);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    gl->GenerateMipmap(GL_TEXTURE_2D);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    free(px);
}

/* The digit atlas, drawn with cairo: white digits on transparent, then a white cell. */
static int make_atlas_texture(const render_gl *gl, GLuint *tex, char *err, size_t n)
{
    const int w = RENDER_ATLAS_CELLS * RENDER_ATLAS_CELL_W, h = RENDER_ATLAS_H;
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        snprintf(err, n, "atlas: %s", cairo_status_to_string(cairo_surface_status(s)));
        cairo_surface_destroy(s);
        return -1;
    }
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgba(cr, 1, 1, 1, 1);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 0.95 * h);
    for (int d = 0; d < 10; d++) {
        char t[2] = {(char)('0' + d), 0};
        cairo_text_extents_t e;
        cairo_text_extents(cr, t, &e);
        double cx = (d + 0.5) * RENDER_ATLAS_CELL_W, cy = 0.5 * h;
        cairo_move_to(cr, cx - e.x_bearing - 0.5 * e.width, cy - e.y_bearing - 0.5 * e.height);
        cairo_show_text(cr, t);
    }
    cairo_rectangle(cr, RENDER_ATLAS_WHITE * RENDER_ATLAS_CELL_W, 0, RENDER_ATLAS_CELL_W, h);
    cairo_fill(cr);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    gl->GenTextures(1, tex);
    gl->BindTexture(GL_TEXTURE_2D, *tex);
    gl->PixelStorei(GL_UNPACK_ROW_LENGTH, cairo_image_surface_get_stride(s) / 4);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_BGRA, GL_UNSIGNED_BYTE,
                   cairo_image_surface_get_data(s));
    gl->PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl->GenerateMipmap(GL_TEXTURE_2D);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    cairo_surface_destroy(s);
    return 0;
}

static int make_targets(render_scene *s, char *err, size_t n)
{
    const render_gl *gl = s->gl;
    gl->GenFramebuffers(1, &s->fbo_draw);
    gl->GenRenderbuffers(1, &s->rb_draw_color);
    gl->GenRenderbuffers(1, &s->rb_draw_depth);
    const GLsizei samples = s->samples > 1 ? s->samples : 0;
    gl->BindRenderbuffer(GL_RENDERBUFFER, s->rb_draw_color);
    gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, s->width, s->height);
    gl->BindRenderbuffer(GL_RENDERBUFFER, s->rb_draw_depth);
    gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, s->width,
                                       s->height);
    gl->BindFramebuffer(GL_FRAMEBUFFER, s->fbo_draw);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                s->rb_draw_color);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                s->rb_draw_depth);
    if (gl->CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        snprintf(err, n, "framebuffer with %d samples incomplete", s->samples);
        return -1;
    }
    if (samples) {
        gl->GenFramebuffers(1, &s->fbo_read);
        gl->GenRenderbuffers(1, &s->rb_read_color);
        gl->BindRenderbuffer(GL_RENDERBUFFER, s->rb_read_color);
        gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, s->width, s->height);
        gl->BindFramebuffer(GL_FRAMEBUFFER, s->fbo_read);
        gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                    s->rb_read_color);
        if (gl->CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            snprintf(err, n, "resolve framebuffer incomplete");
            return -1;
        }
    }
    gl->BindFramebuffer(GL_FRAMEBUFFER, 0);
    return 0;
}

int render_scene_init(render_scene *s, const render_gl *gl, const heli_params *hp, int width,
                      int height, int samples, bool flip_y, char *err, size_t err_size)
{
    memset(s, 0, sizeof *s);
    s->gl = gl;
    s->width = width;
    s->height = height;
    s->samples = samples > 1 ? samples : 1;
    s->flip_y = flip_y;
    mesh_init(&s->scratch);
    mesh_init(&s->scratch_decals);

    GLint max_samples = 1;
    gl->GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (s->samples > max_samples) s->samples = max_samples;

    for (int m = 0; m < SCENE_MODES; m++) {
        char prelude[64];
        snprintf(prelude, sizeof prelude, "#version 330 core\n#define MODE %d\n", m);
        scene_lit_program *lp = &s->lit[m];
        lp->prog = program(gl, prelude, lit_vs, lit_fs, err, err_size);
        if (!lp->prog) return -1;
#define LOC(field, name) lp->field = gl->GetUniformLocation(lp->prog, name)
        LOC(mvp, "u_mvp");
        LOC(model, "u_model");
        LOC(eye, "u_eye");
        LOC(tint, "u_tint");
        LOC(mix, "u_mix");
        LOC(two_sided, "u_two_sided");
        LOC(tex, "u_tex");
        LOC(light, "u_light");
        LOC(fog_color, "u_fog_color");
        LOC(fog_density, "u_fog_density");
#undef LOC
    }
    s->prog_hud = program(gl, "#version 330 core\n", fullscreen_vs, hud_fs, err, err_size);
    if (!s->prog_hud) return -1;
    s->u_hud.tex = gl->GetUniformLocation(s->prog_hud, "u_tex");
    s->u_hud.flip = gl->GetUniformLocation(s->prog_hud, "u_flip");

    /* Geometry. */
    mesh ground, strip, objects, decals, sky;
    mesh *all[] = {&ground, &strip, &objects, &decals, &sky};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) mesh_init(all[i]);
    build_sky(&sky);
    int rc = sky.failed ? -1 : render_world_build(&ground, &strip, &objects, &s->chunks, &decals);
    if (rc == 0) rc = render_scene_set_heli(s, hp);
    if (rc == 0) {
        upload(gl, &s->ground, &ground, GL_STATIC_DRAW);
        upload(gl, &s->strip, &strip, GL_STATIC_DRAW);
        upload(gl, &s->objects, &objects, GL_STATIC_DRAW);
        upload(gl, &s->decals, &decals, GL_STATIC_DRAW);
        upload(gl, &s->sky, &sky, GL_STATIC_DRAW);
        upload(gl, &s->dyn, &s->scratch, GL_STREAM_DRAW);
        upload(gl, &s->dyn_decals, &s->scratch_decals, GL_STREAM_DRAW);
    } else {
        snprintf(err, err_size, "out of memory building the scene's meshes");
    }
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) mesh_free(all[i]);
    if (rc != 0) return -1;
    gl->GenVertexArrays(1, &s->vao_empty);

    make_detail_texture(gl, &s->tex_detail);
    if (!s->tex_detail) {
        snprintf(err, err_size, "out of memory for the ground texture");
        return -1;
    }
    if (make_atlas_texture(gl, &s->tex_atlas, err, err_size) != 0) return -1;
    gl->GenTextures(1, &s->tex_hud);
    gl->BindTexture(GL_TEXTURE_2D, s->tex_hud);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_BGRA, GL_UNSIGNED_BYTE, NULL);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    if (make_targets(s, err, err_size) != 0) return -1;
    s->target = s->fbo_draw;
    GLenum e = gl->GetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, err_size, "GL error 0x%04x setting up the scene", (unsigned)e);
        return -1;
    }
    return 0;
}

int render_scene_set_heli(render_scene *s, const heli_params *hp)
{
    mesh body, rotor, tail, disc;
    mesh *all[] = {&body, &rotor, &tail, &disc};
    for (size_t i = 0; i < 4; i++) mesh_init(all[i]);
    render_heli_geom geom;
    const int rc = render_heli_build(hp, &body, &rotor, &tail, &disc, &geom);
    if (rc == 0) {
        /* The same buffers, their data replaced. */
        upload(s->gl, &s->body, &body, GL_STATIC_DRAW);
        upload(s->gl, &s->rotor, &rotor, GL_STATIC_DRAW);
        upload(s->gl, &s->tail, &tail, GL_STATIC_DRAW);
        upload(s->gl, &s->disc, &disc, GL_STATIC_DRAW);
        s->geom = geom;
    }
    for (size_t i = 0; i < 4; i++) mesh_free(all[i]);
    return rc;
}

void render_scene_free(render_scene *s)
{
    const render_gl *gl = s->gl;
    if (!gl) return;
    scene_gpu_mesh *all[] = {&s->ground, &s->strip,      &s->objects, &s->decals,
                             &s->body,   &s->rotor,      &s->tail,    &s->disc,
                             &s->dyn,    &s->dyn_decals, &s->sky};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) free_mesh(gl, all[i]);
    if (s->vao_empty) gl->DeleteVertexArrays(1, &s->vao_empty);
    GLuint tex[] = {s->tex_detail, s->tex_atlas, s->tex_hud};
    gl->DeleteTextures(3, tex);
    GLuint fb[] = {s->fbo_draw, s->fbo_read};
    gl->DeleteFramebuffers(2, fb);
    GLuint rb[] = {s->rb_draw_color, s->rb_draw_depth, s->rb_read_color};
    gl->DeleteRenderbuffers(3, rb);
    for (int m = 0; m < SCENE_MODES; m++)
        if (s->lit[m].prog) gl->DeleteProgram(s->lit[m].prog);
    if (s->prog_hud) gl->DeleteProgram(s->prog_hud);
    mesh_free(&s->scratch);
    mesh_free(&s->scratch_decals);
    memset(s, 0, sizeof *s);
}

/* The lit programs' uniforms live in s->u (every program has them all); the current
 * program's are sent as they change, and all of them when the mode changes. */
static void send_uniforms(render_scene *s)
{
    const render_gl *gl = s->gl;
    const scene_lit_program *lp = &s->lit[s->mode];
    const scene_uniforms *u = &s->u;
    gl->UniformMatrix4fv(lp->mvp, 1, GL_FALSE, u->mvp);
    gl->UniformMatrix4fv(lp->model, 1, GL_FALSE, u->model);
    gl->Uniform3f(lp->eye, u->eye[0], u->eye[1], u->eye[2]);
    gl->Uniform3f(lp->light, u->light[0], u->light[1], u->light[2]);
    gl->Uniform4f(lp->tint, u->tint[0], u->tint[1], u->tint[2], u->tint[3]);
    gl->Uniform4f(lp->mix, u->mix[0], u->mix[1], u->mix[2], u->mix[3]);
    gl->Uniform1i(lp->two_sided, u->two_sided);
    gl->Uniform1i(lp->tex, 0);
    gl->Uniform3f(lp->fog_color, sky_horizon[0], sky_horizon[1], sky_horizon[2]);
    gl->Uniform1f(lp->fog_density, fog_density);
}

static void use_mode(render_scene *s, scene_mode m)
{
    if (s->mode == m && s->mode_bound) return;
    s->mode = m;
    s->mode_bound = true;
    s->gl->UseProgram(s->lit[m].prog);
    send_uniforms(s);
}

/* Sets the model and model-view-projection matrices. */
static void set_model(render_scene *s, const render_view *v, const m3d_mat4 *model)
{
    m3d_mat4 mvp = m3d_mul(&v->view_proj, model);
    m3d_to_float(&mvp, s->u.mvp);
    m3d_to_float(model, s->u.model);
    s->gl->UniformMatrix4fv(s->lit[s->mode].mvp, 1, GL_FALSE, s->u.mvp);
    s->gl->UniformMatrix4fv(s->lit[s->mode].model, 1, GL_FALSE, s->u.model);
}

static void set_two_sided(render_scene *s, bool two)
{
    s->u.two_sided = two;
    s->gl->Uniform1i(s->lit[s->mode].two_sided, two);
}

/* A vec4 uniform: kept in v (for the next program) and sent to the current one at loc. */
static void set_vec4(render_scene *s, float v[4], GLint loc, float r, float g, float b, float a)
{
    v[0] = r;
    v[1] = g;
    v[2] = b;
    v[3] = a;
    s->gl->Uniform4f(loc, r, g, b, a);
}

static void set_mix(render_scene *s, float r, float g, float b, float a)
{
    set_vec4(s, s->u.mix, s->lit[s->mode].mix, r, g, b, a);
}

static void draw_mesh(render_scene *s, const scene_gpu_mesh *g)
{
    if (g->count == 0) return;
    s->gl->BindVertexArray(g->vao);
    s->gl->DrawArrays(GL_TRIANGLES, 0, g->count);
}

/* True when the box lo..hi is certainly outside the view (all corners beyond one clip plane). */
static bool box_outside(const m3d_mat4 *vp, m3d_vec3 lo, m3d_vec3 hi)
{
    int out[6] = {0, 0, 0, 0, 0, 0};
    for (int k = 0; k < 8; k++) {
        m3d_vec3 p = m3d_v3((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
        double w;
        m3d_vec3 c = m3d_project(vp, p, &w);
        out[0] += c.x < -w;
        out[1] += c.x > w;
        out[2] += c.y < -w;
        out[3] += c.y > w;
        out[4] += c.z < -w;
        out[5] += c.z > w;
    }
    for (int i = 0; i < 6; i++)
        if (out[i] == 8) return true;
    return false;
}

/* The objects' chunks that may be in view, neighbouring ranges drawn together. */
static void draw_objects(render_scene *s, const render_view *v)
{
    s->gl->BindVertexArray(s->objects.vao);
    size_t first = 0, count = 0;
    for (int i = 0; i <= s->chunks.n; i++) {
        const render_chunk *c = i < s->chunks.n ? &s->chunks.chunk[i] : NULL;
        bool show = c && c->count && !box_outside(&v->view_proj, c->lo, c->hi);
        if (show && count && first + count == c->first) {
            count += c->count;
            continue;
        }
        if (count) s->gl->DrawArrays(GL_TRIANGLES, (GLint)first, (GLsizei)count);
        count = 0;
        if (show) {
            first = c->first;
            count = c->count;
        }
    }
}

/* The helicopter's three parts at pose; pre multiplies every model matrix (shadow). */
static void draw_heli(render_scene *s, const render_view *v, const render_pose *pose,
                      const m3d_mat4 *pre, bool cull_body)
{
    const render_gl *gl = s->gl;
    m3d_mat4 parts[3] = {render_body_matrix(pose), render_rotor_matrix(&s->geom, pose),
                         render_tail_rotor_matrix(&s->geom, pose)};
    const scene_gpu_mesh *meshes[3] = {&s->body, &s->rotor, &s->tail};
    for (int i = 0; i < 3; i++) {
        m3d_mat4 m = pre ? m3d_mul(pre, &parts[i]) : parts[i];
        if (i == 0 && cull_body)
            gl->Enable(GL_CULL_FACE);
        else
            gl->Disable(GL_CULL_FACE);
        set_two_sided(s, i != 0);
        set_model(s, v, &m);
        draw_mesh(s, meshes[i]);
    }
    gl->Disable(GL_CULL_FACE);
    set_two_sided(s, false);
}

static void set_tint(render_scene *s, float r, float g, float b, float a)
{
    set_vec4(s, s->u.tint, s->lit[s->mode].tint, r, g, b, a);
}

void render_scene_draw(render_scene *s, const render_def *def, const render_frame *f,
                       const render_view *v)
{
    const render_gl *gl = s->gl;
    const m3d_mat4 ident = m3d_identity();

    /* Per-frame geometry: trails and the touchdown zone. */
    mesh_clear(&s->scratch);
    mesh_clear(&s->scratch_decals);
    if (def->trails) {
        if (f->trail && f->trail_count > 1)
            render_trail_build(&s->scratch, f->trail, f->trail_count, 0.35,
                               mesh_rgb(1.0f, 0.45f, 0.05f));
        if (def->ghost && f->ghost_visible && f->ghost_trail && f->ghost_trail_count > 1)
            render_trail_build(&s->scratch, f->ghost_trail, f->ghost_trail_count, 0.35,
                               mesh_rgb(0.15f, 0.75f, 1.0f));
    }
    if (f->touchdown_end_m > f->touchdown_begin_m)
        render_touchdown_build(&s->scratch_decals, f->touchdown_begin_m, f->touchdown_end_m);
    if (!s->scratch.failed) upload(gl, &s->dyn, &s->scratch, GL_STREAM_DRAW);
    if (!s->scratch_decals.failed) upload(gl, &s->dyn_decals, &s->scratch_decals, GL_STREAM_DRAW);

    gl->BindFramebuffer(GL_FRAMEBUFFER, s->target);
    gl->Viewport(0, 0, s->width, s->height);
    gl->FrontFace(s->flip_y ? GL_CW : GL_CCW);
    gl->CullFace(GL_BACK);
    gl->ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl->DepthMask(GL_TRUE);
    gl->StencilMask(0xff);
    gl->ClearColor(sky_horizon[0], sky_horizon[1], sky_horizon[2], 1.0f);
    gl->ClearDepth(1.0);
    gl->ClearStencil(0);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (!def->draw_scene) return;
    gl->Enable(GL_DEPTH_TEST);
    gl->DepthFunc(GL_LESS);
    gl->Disable(GL_BLEND);
    gl->Disable(GL_STENCIL_TEST);
    gl->Disable(GL_POLYGON_OFFSET_FILL);
    gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    /* Lit program state. */
    m3d_vec3 sun = m3d_normalize(m3d_v3(sun_dir[0], sun_dir[1], sun_dir[2]));
    s->u = (scene_uniforms){.eye = {(float)v->eye.x, (float)v->eye.y, (float)v->eye.z},
                            .light = {(float)sun.x, (float)sun.y, (float)sun.z},
                            .tint = {1, 1, 1, 1}};
    s->mode_bound = false;
    gl->ActiveTexture(GL_TEXTURE0);

    /* Opaque, nearest first so that early depth rejects what they hide: helicopter, trails,
     * objects, then the strip (offset towards the eye) and the ground under it. */
    use_mode(s, MODE_LIT);
    draw_heli(s, v, &f->heli, NULL, true);
    set_two_sided(s, true);
    set_model(s, v, &ident);
    draw_mesh(s, &s->dyn);
    set_two_sided(s, false);
    gl->Enable(GL_CULL_FACE);
    draw_objects(s, v);
    gl->BindTexture(GL_TEXTURE_2D, s->tex_detail);
    use_mode(s, MODE_LIT_TEX);
    gl->Enable(GL_POLYGON_OFFSET_FILL);
    gl->PolygonOffset(-1.0f, -1.0f);
    draw_mesh(s, &s->strip);
    gl->Disable(GL_POLYGON_OFFSET_FILL);
    draw_mesh(s, &s->ground);
    gl->Disable(GL_CULL_FACE);

    /* Decals: blended, no depth writes, offset further than the strip. */
    gl->Enable(GL_BLEND);
    gl->DepthMask(GL_FALSE);
    gl->DepthFunc(GL_LEQUAL);
    gl->Enable(GL_POLYGON_OFFSET_FILL);
    gl->PolygonOffset(-2.0f, -2.0f);
    gl->BindTexture(GL_TEXTURE_2D, s->tex_atlas);
    use_mode(s, MODE_DECAL);
    set_model(s, v, &ident);
    draw_mesh(s, &s->decals);
    draw_mesh(s, &s->dyn_decals);

    /* Shadow: the helicopter flattened onto the ground along the sun, each pixel once. */
    if (def->shadow && f->heli.height_m < 2000.0) {
        /* p' = p - (p.y / L.y) L: onto y = 0 along the sun; the polygon offset lifts it. */
        const double lx = sun.x / sun.y, lz = sun.z / sun.y;
        m3d_mat4 S = m3d_identity();
        S.m[4] = -lx;
        S.m[5] = 0.0;
        S.m[6] = -lz;
        gl->PolygonOffset(-3.0f, -3.0f);
        gl->Enable(GL_STENCIL_TEST);
        gl->StencilFunc(GL_EQUAL, 0, 0xff);
        gl->StencilOp(GL_KEEP, GL_KEEP, GL_INCR);
        use_mode(s, MODE_FLAT);
        set_tint(s, 0.0f, 0.0f, 0.0f, 0.40f);
        draw_heli(s, v, &f->heli, &S, false);
        gl->Disable(GL_STENCIL_TEST);
        set_tint(s, 1, 1, 1, 1);
    }
    gl->Disable(GL_POLYGON_OFFSET_FILL);
    gl->Disable(GL_BLEND);

    /* Sky where nothing was drawn: the dome around the eye, vertex colours only (a per-pixel
     * sky shader cost a third of the frame on llvmpipe). */
    {
        m3d_mat4 t = m3d_translate(v->eye.x, v->eye.y, v->eye.z);
        m3d_mat4 sc = m3d_scale4(SKY_RADIUS_M, SKY_RADIUS_M, SKY_RADIUS_M);
        m3d_mat4 m = m3d_mul(&t, &sc);
        use_mode(s, MODE_COLOR);
        set_model(s, v, &m);
        draw_mesh(s, &s->sky);
    }

    /* Translucent: the rotor disc, then the ghost. */
    gl->Enable(GL_BLEND);
    use_mode(s, MODE_LIT);
    {
        m3d_mat4 m = render_rotor_matrix(&s->geom, &f->heli);
        set_model(s, v, &m);
        set_two_sided(s, true);
        draw_mesh(s, &s->disc);
        set_two_sided(s, false);
    }
    if (def->ghost && f->ghost_visible) {
        /* Depth prepass so that one layer of the ghost blends, not all its overlaps; its
         * fragments need no colour (gl_Position is invariant across the programs). */
        use_mode(s, MODE_FLAT);
        gl->ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        gl->DepthMask(GL_TRUE);
        gl->DepthFunc(GL_LESS);
        draw_heli(s, v, &f->ghost, NULL, true);
        gl->ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        use_mode(s, MODE_LIT);
        gl->DepthMask(GL_FALSE);
        gl->DepthFunc(GL_LEQUAL);
        /* Pale blue-white, keeping half of the shading so that its shape still reads. */
        set_tint(s, 1.0f, 1.0f, 1.0f, (float)def->ghost_alpha);
        set_mix(s, 0.78f, 0.92f, 1.0f, 0.5f);
        draw_heli(s, v, &f->ghost, NULL, true);
        set_mix(s, 0, 0, 0, 0);
        set_tint(s, 1, 1, 1, 1);
    }
    gl->Disable(GL_BLEND);
    gl->DepthMask(GL_TRUE);
    gl->DepthFunc(GL_LESS);
    gl->BindVertexArray(0);
}

void render_scene_overlay(render_scene *s, const uint8_t *bgra, int stride_bytes,
                          const render_rect *rects, int n)
{
    const render_gl *gl = s->gl;
    gl->BindFramebuffer(GL_FRAMEBUFFER, s->target);
    gl->ActiveTexture(GL_TEXTURE0);
    gl->BindTexture(GL_TEXTURE_2D, s->tex_hud);
    gl->PixelStorei(GL_UNPACK_ROW_LENGTH, stride_bytes / 4);
    for (int i = 0; i < n; i++) {
        const render_rect *r = &rects[i];
        if (r->w <= 0 || r->h <= 0) continue;
        /* Texture rows as image rows (top first); the shader maps them either way up. */
        gl->TexSubImage2D(GL_TEXTURE_2D, 0, r->x, r->y, r->w, r->h, GL_BGRA, GL_UNSIGNED_BYTE,
                          bgra + (size_t)r->y * (size_t)stride_bytes + 4 * (size_t)r->x);
    }
    gl->PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl->UseProgram(s->prog_hud);
    gl->Uniform1i(s->u_hud.tex, 0);
    gl->Uniform1i(s->u_hud.flip, s->flip_y ? 1 : 0);
    gl->Disable(GL_DEPTH_TEST);
    gl->Disable(GL_CULL_FACE);
    gl->Enable(GL_BLEND);
    gl->Enable(GL_SCISSOR_TEST);
    gl->BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl->BindVertexArray(s->vao_empty);
    for (int i = 0; i < n; i++) {
        const render_rect *r = &rects[i];
        if (r->w <= 0 || r->h <= 0) continue;
        /* Window rows count from the bottom, unless the frame is drawn upside down. */
        gl->Scissor(r->x, s->flip_y ? r->y : s->height - r->y - r->h, r->w, r->h);
        gl->DrawArrays(GL_TRIANGLES, 0, 3);
    }
    gl->Disable(GL_SCISSOR_TEST);
    gl->BindVertexArray(0);
    gl->Disable(GL_BLEND);
    gl->Enable(GL_DEPTH_TEST);
}

void render_scene_resolve(render_scene *s, bool to_window, int window_w, int window_h)
{
    const render_gl *gl = s->gl;
    if ((!to_window && s->samples <= 1) || s->target == 0) return;
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, s->fbo_draw);
    gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, to_window ? 0 : s->fbo_read);
    if (to_window && (window_w != s->width || window_h != s->height) && window_w > 0 &&
        window_h > 0 && s->samples <= 1) {
        /* A full-screen window larger or smaller than the frame: scaled, aspect kept, the
         * rest black. */
        const double k = fmin((double)window_w / s->width, (double)window_h / s->height);
        const int w = (int)(k * s->width), h = (int)(k * s->height);
        const int x0 = (window_w - w) / 2, y0 = (window_h - h) / 2;
        gl->ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        gl->Clear(GL_COLOR_BUFFER_BIT);
        gl->BlitFramebuffer(0, 0, s->width, s->height, x0, y0, x0 + w, y0 + h, GL_COLOR_BUFFER_BIT,
                            GL_LINEAR);
    } else {
        gl->BlitFramebuffer(0, 0, s->width, s->height, 0, 0, s->width, s->height,
                            GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    gl->BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void render_scene_clear(render_scene *s, float r, float g, float b)
{
    const render_gl *gl = s->gl;
    gl->BindFramebuffer(GL_FRAMEBUFFER, s->target);
    gl->ClearColor(r, g, b, 1.0f);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl->BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void render_scene_read(render_scene *s, uint8_t *bgra, int stride_bytes)
{
    const render_gl *gl = s->gl;
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, s->target == 0   ? 0
                                             : s->samples > 1 ? s->fbo_read
                                                              : s->fbo_draw);
    gl->PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl->PixelStorei(GL_PACK_ROW_LENGTH, stride_bytes / 4);
    gl->ReadPixels(0, 0, s->width, s->height, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
    gl->PixelStorei(GL_PACK_ROW_LENGTH, 0);
    gl->BindFramebuffer(GL_FRAMEBUFFER, 0);
}
