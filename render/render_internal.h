/* render_internal.h: what render/'s files share and its users do not see.
 *
 * The context (render_ctx), the camera (pure functions of the def, the helicopter's geometry and
 * the pose), the GL scene (scene.c) and the HUD drawing (hud.c). Units as in render.h. */
#ifndef AUTOROT_RENDER_INTERNAL_H
#define AUTOROT_RENDER_INTERNAL_H

#include <cairo.h>

#include "render/backend.h"
#include "render/gl_loader.h"
#include "render/math3d.h"
#include "render/mesh.h"
#include "render/render.h"
#include "render/scene_geom.h"

/* A camera ready to draw with: view and projection (projection flipped in y when the scene is
 * drawn upside down for a top-row-first read-back). */
typedef struct render_view {
    m3d_mat4 view, proj, view_proj;
    m3d_vec3 eye;
    double fovy_rad, znear_m, zfar_m;
} render_view;

/* The body-to-world matrix of a pose: translate to (x, h, 0), pitch about +z. */
m3d_mat4 render_body_matrix(const render_pose *pose);
/* Main rotor frame to world: hub, shaft tilt plus flap (forward +), azimuth about the shaft. */
m3d_mat4 render_rotor_matrix(const render_heli_geom *g, const render_pose *pose);
m3d_mat4 render_tail_rotor_matrix(const render_heli_geom *g, const render_pose *pose);
/* The camera of kind (never DEFAULT) for the pose, for a width x height image. */
void render_camera_compute(render_camera_kind kind, const render_heli_geom *g,
                           const render_pose *pose, int width, int height, bool flip_y,
                           render_view *out);

typedef struct scene_gpu_mesh {
    GLuint vao, vbo;
    GLsizei count;
    GLsizeiptr capacity; /* bytes of the buffer (streamed meshes grow it, then update in place) */
} scene_gpu_mesh;

/* The lit shader's modes: each its own program (scene.c). */
typedef enum scene_mode {
    MODE_LIT = 0,     /* vertex lighting and fog */
    MODE_LIT_TEX = 1, /* and the ground's detail texture */
    MODE_FLAT = 2,    /* the tint only (the shadow, the ghost's depth prepass) */
    MODE_DECAL = 3,   /* lit, the atlas's alpha, discarding the clear texels */
    MODE_COLOR = 4,   /* vertex colour only (the sky) */
    SCENE_MODES
} scene_mode;

typedef struct scene_lit_program {
    GLuint prog;
    GLint mvp, model, eye, tint, mix, two_sided, tex, light, fog_color, fog_density;
} scene_lit_program;

typedef struct scene_uniforms {
    float mvp[16], model[16], eye[3], light[3], tint[4], mix[4];
    int two_sided;
} scene_uniforms;

typedef struct render_scene {
    const render_gl *gl;
    int width, height, samples;
    bool flip_y; /* draw upside down so that glReadPixels gives the top row first */
    render_heli_geom geom;
    scene_lit_program lit[SCENE_MODES]; /* one program a mode (scene.c) */
    scene_uniforms u;                   /* the values every lit program is given */
    scene_mode mode;                    /* the program in use, once mode_bound */
    bool mode_bound;
    GLuint prog_hud;
    struct {
        GLint tex, flip;
    } u_hud;
    scene_gpu_mesh ground, strip, objects, decals, body, rotor, tail, disc, dyn, dyn_decals, sky;
    render_chunks chunks; /* of the objects mesh */
    GLuint vao_empty;
    GLuint tex_detail, tex_atlas, tex_hud;
    GLuint fbo_draw, rb_draw_color, rb_draw_depth; /* multisampled when samples > 1 */
    GLuint target; /* the frame's framebuffer: fbo_draw, or 0 (straight into the window) */
    GLuint fbo_read, rb_read_color; /* resolve target when samples > 1 */
    mesh scratch, scratch_decals;   /* per-frame trails and touchdown zone */
} render_scene;

int render_scene_init(render_scene *s, const render_gl *gl, const heli_params *hp, int width,
                      int height, int samples, bool flip_y, char *err, size_t err_size);
void render_scene_free(render_scene *s);
/* Replaces the helicopter's meshes and geometry with hp's. Returns 0 or -1 (out of memory; the
 * old ones stay). */
int render_scene_set_heli(render_scene *s, const heli_params *hp);
/* Draws the 3D scene of frame into the scene's framebuffer. */
void render_scene_draw(render_scene *s, const render_def *def, const render_frame *f,
                       const render_view *v);
/* A rectangle of the image in pixels, top-left origin. */
typedef struct render_rect {
    int x, y, w, h;
} render_rect;
#define RENDER_HUD_RECTS 8 /* at most */

/* Blends a premultiplied B,G,R,A overlay (top row first, stride_bytes) over the frame, only
 * inside the n rectangles (uploaded and drawn there alone). */
void render_scene_overlay(render_scene *s, const uint8_t *bgra, int stride_bytes,
                          const render_rect *rects, int n);
/* Resolves multisampling into the read target, or shows the frame in framebuffer 0 of a window
 * of window_w x window_h (scaled to fit, aspect kept, when that is not the frame's size);
 * nothing when the frame was drawn straight into the window (target 0). */
void render_scene_resolve(render_scene *s, bool to_window, int window_w, int window_h);
/* Clears the frame to a colour (and the depth). */
void render_scene_clear(render_scene *s, float r, float g, float b);
/* Reads the resolved frame as B,G,R,A rows in GL order (bottom first unless flip_y); drawn
 * straight into the window, from its back buffer (before the swap). */
void render_scene_read(render_scene *s, uint8_t *bgra, int stride_bytes);

/* Draws the HUD of frame on cr over a width x height area (cairo user units = pixels). */
void render_hud_draw(cairo_t *cr, int width, int height, const render_def *def,
                     const render_frame *f);
/* The rectangles (pixels) that hold everything render_hud_draw draws for frame f (the notice
 * panel only when it has notices, the gauge only when it is on); returns how many, at most
 * RENDER_HUD_RECTS. */
int render_hud_rects(int width, int height, const render_frame *f,
                     render_rect out[RENDER_HUD_RECTS]);

/* What render_hud_draw draws where, in pixels (tests: the panels' share of the frame, the text
 * inside its panels, everything inside render_hud_rects'). A panel is a dark box (or a
 * warning's red one); a text's box is its ink. */
#define RENDER_HUD_LAYOUT_MAX 64
typedef struct render_hud_box {
    double x, y, w, h;
} render_hud_box;
typedef struct render_hud_layout {
    bool compact; /* the compact HUD (frames smaller than 640 x 360) */
    render_hud_box panels[RENDER_HUD_LAYOUT_MAX];
    int n_panels;
    render_hud_box texts[RENDER_HUD_LAYOUT_MAX];
    char text[RENDER_HUD_LAYOUT_MAX][RENDER_NOTICE_LEN];
    int n_texts;
} render_hud_layout;
/* Lays the HUD of f out over width x height as render_hud_draw would draw it, onto a scratch
 * surface. Returns 0, or -1 (cairo could not make its surface). */
int render_hud_layout_of(int width, int height, const render_def *def, const render_frame *f,
                         render_hud_layout *out);

struct render_ctx {
    render_def def;
    char window_title[128];
    heli_params heli;
    render_backend *backend;
    render_gl gl;
    render_scene scene;
    bool scene_ready;
    bool presented;  /* the window was swapped since the last frame was drawn */
    uint8_t *pixels; /* width x height B,G,R,X, top row first */
    int stride;
    cairo_surface_t *hud_surface; /* GL mode: the overlay; CPU mode: wraps pixels */
    render_timing timing;
    char gl_version[128], gl_renderer[128];
    char error[RENDER_ERROR_MAX];
};

#endif
