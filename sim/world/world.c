/* world.c: the ODE world (see world.h). */
#include "sim/world/world.h"

#include <assert.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ode/ode.h>

#include "sim/model/units.h"

_Static_assert(sizeof(dReal) == sizeof(double), "autorot needs ODE built for double precision");

/* The contacts are heli_gear_contacts': the two main wheels are one contact on the centre line
 * with twice a wheel's stiffness and damping: the Plane2D joint holds the roll, so they always
 * carry the same load, and two ODE contacts with rows identical but for that roll made its LCP
 * solver fail in crash roll-outs now and then ("LCP internal error, s <= 0"). One sphere with 2k
 * and 2c is the same strut pair (ERP h 2k / (h 2k + 2c) unchanged, CFM halved) and the same
 * friction (mu times the total load). Skids the same at their toes and heels, and a third
 * contact at the tail-rotor guard. */

struct world {
    model m;
    double dt;
    double ground_y;      /* ODE y of the ground plane (0) */
    double gear_height;   /* wheels' unloaded depth below the c.g. */
    double z_origin_cg_y; /* c.g. y at the start: z = origin - y */
    double x_origin;
    drivetrain engine;
    model_guess guess; /* induced-velocity continuation */
    double omega;      /* rotor speed, integrated alongside ODE */
    double azimuth;
    dWorldID ode;
    dSpaceID space;
    dGeomID ground;
    dBodyID body;
    dJointID plane;
    bool plane_on; /* the Plane2D joint is enabled (world_step says when) */
    dJointGroupID contacts;
    int n_wheels;      /* contacts: 2 (wheels) or 3 (skids: toes, heels, tail-rotor guard) */
    double mu;         /* the gear's friction coefficient */
    double gear_reach; /* the farthest a contact's sphere reaches below the c.g., m */
    dGeomID wheel[HELI_CONTACTS_MAX];
    double wheel_k[HELI_CONTACTS_MAX], wheel_c[HELI_CONTACTS_MAX];
    dJointFeedback feedback[HELI_CONTACTS_MAX];
    world_snapshot snap;
    char msg[256];
};

/* ODE reports through process-wide handlers with no user pointer. They record the message in
 * a thread-local buffer that world_step reads after each ODE call: the one piece of state the
 * ODE API forces outside a context. */
static _Thread_local char ode_last_message[256];
static _Thread_local int ode_message_count;

static void ode_message(int num, const char *msg, va_list ap)
{
    (void)num;
    vsnprintf(ode_last_message, sizeof ode_last_message, msg, ap);
    ode_message_count++;
}

static void ode_error(int num, const char *msg, va_list ap)
{
    /* dError is ODE's internal-assertion path and must not return: programmer misuse. */
    ode_message(num, msg, ap);
    fprintf(stderr, "autorot: fatal ODE error: %s\n", ode_last_message);
    abort();
}

int world_system_init(void)
{
    dSetErrorHandler(ode_error);
    dSetDebugHandler(ode_error);
    dSetMessageHandler(ode_message);
    if (!dInitODE2(0)) return -1;
    if (!dAllocateODEDataForThread(dAllocateMaskAll)) return -1;
    return 0;
}

int world_thread_init(void)
{
    return dAllocateODEDataForThread(dAllocateMaskAll) ? 0 : -1;
}

void world_thread_close(void)
{
    dCleanupODEAllDataForThread();
}

void world_system_close(void)
{
    dCloseODE();
}

void world_def_default(world_def *def)
{
    memset(def, 0, sizeof *def);
    def->step_s = 0.001;
}

double world_gear_height_m(const heli_params *p)
{
    heli_contact c[HELI_CONTACTS_MAX];
    heli_gear_contacts(p, c);
    return fmax(c[HELI_CONTACT_MAIN].z_m + c[HELI_CONTACT_MAIN].radius_m,
                c[HELI_CONTACT_TAIL].z_m + c[HELI_CONTACT_TAIL].radius_m);
}

/* A wheel's bottom below the c.g. (a positive depth) at pitch: the axle at x forward and z below
 * in the body, turned nose up by pitch as world_write_body turns the body. */
static double wheel_depth_m(double x_fwd, double z_down, double radius, double pitch_rad)
{
    return z_down * cos(pitch_rad) - x_fwd * sin(pitch_rad) + radius;
}

double world_wheel_clearance_m(const heli_params *p, double height_m, double pitch_rad, int *which)
{
    heli_contact c[HELI_CONTACTS_MAX];
    const int n = heli_gear_contacts(p, c);
    const double cg = height_m + world_gear_height_m(p);
    double lowest = HUGE_VAL;
    for (int i = 0; i < n; i++) {
        const double clear = cg - wheel_depth_m(c[i].x_m, c[i].z_m, c[i].radius_m, pitch_rad);
        if (clear < lowest) {
            lowest = clear;
            if (which) *which = i;
        }
    }
    return lowest;
}

/* ---- The one conversion between ODE's frame and the paper's state. ---- */

static void world_write_body(world *w, const model_state *s, double cg_y)
{
    dBodySetPosition(w->body, w->x_origin + s->x_m, cg_y, 0.0);
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0.0, 0.0, 1.0, s->pitch_rad);
    dBodySetRotation(w->body, r);
    dBodySetLinearVel(w->body, s->u_mps, -s->w_mps, 0.0);
    dBodySetAngularVel(w->body, 0.0, 0.0, s->q_rad_s);
}

static void world_read_body(const world *w, model_state *s, double *cg_y)
{
    const dReal *pos = dBodyGetPosition(w->body);
    const dReal *rot = dBodyGetRotation(w->body);
    const dReal *vel = dBodyGetLinearVel(w->body);
    const dReal *ang = dBodyGetAngularVel(w->body);
    s->x_m = pos[0] - w->x_origin;
    s->z_m = w->z_origin_cg_y - pos[1];
    s->u_mps = vel[0];
    s->w_mps = -vel[1];
    s->pitch_rad = atan2(rot[4], rot[0]); /* body x axis (column 0) in the world XY plane */
    s->q_rad_s = ang[2];
    s->omega_rad_s = w->omega;
    *cg_y = pos[1];
}

/* The body exactly in the vertical plane: no sideways position or speed, no roll or yaw rate. */
static bool world_in_plane(const world *w)
{
    const dReal *pos = dBodyGetPosition(w->body);
    const dReal *vel = dBodyGetLinearVel(w->body);
    const dReal *ang = dBodyGetAngularVel(w->body);
    return pos[2] == 0.0 && vel[2] == 0.0 && ang[0] == 0.0 && ang[1] == 0.0;
}

static void world_wheel(world *w, int i, double x_fwd, double z_down, double lateral, double radius,
                        double k, double c)
{
    w->wheel[i] = dCreateSphere(w->space, radius);
    dGeomSetBody(w->wheel[i], w->body);
    dGeomSetOffsetPosition(w->wheel[i], x_fwd, -z_down, lateral);
    w->wheel_k[i] = k;
    w->wheel_c[i] = c;
    /* However the body turns, the sphere's bottom is at most this far below the c.g. */
    const double reach = sqrt(x_fwd * x_fwd + z_down * z_down + lateral * lateral) + radius;
    if (reach > w->gear_reach) w->gear_reach = reach;
}

world *world_create(const world_def *def, char *err, size_t err_size)
{
    const heli_params *p = &def->model.p;
    const char *bad = heli_params_check(p);
    if (bad) {
        snprintf(err, err_size, "helicopter parameter %s is out of range", bad);
        return NULL;
    }
    if (def->model.opts.dyn != MODEL_DYN_RIGID) {
        snprintf(err, err_size, "the ODE world flies the rigid-body model only");
        return NULL;
    }
    if (!(def->step_s >= 1e-5 && def->step_s <= 0.02)) {
        snprintf(err, err_size, "physics step %g s is outside 0.00001 to 0.02 s", def->step_s);
        return NULL;
    }
    world *w = calloc(1, sizeof *w);
    if (!w) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    w->m = def->model;
    w->dt = def->step_s;
    w->gear_height = world_gear_height_m(p);
    w->omega = def->initial.omega_rad_s;
    w->guess.v = def->v_guess;
    drivetrain_init(&w->engine, def->engine_torque_n_m);

    w->ode = dWorldCreate();
    dWorldSetGravity(w->ode, 0.0, -HELI_G_MPS2, 0.0);
    /* Keep ODE from damping or freezing the body: the model supplies all the damping. */
    dWorldSetAutoDisableFlag(w->ode, 0);
    dWorldSetLinearDamping(w->ode, 0.0);
    dWorldSetAngularDamping(w->ode, 0.0);
    w->space = dSimpleSpaceCreate(0);
    w->ground = dCreatePlane(w->space, 0.0, 1.0, 0.0, 0.0);
    w->contacts = dJointGroupCreate(0);

    w->body = dBodyCreate(w->ode);
    dMass mass;
    const double iy = p->pitch_inertia_kg_m2;
    /* Only the z (pitch) inertia matters: the Plane2D joint holds roll and yaw. */
    dMassSetParameters(&mass, p->mass_kg, 0, 0, 0, iy, iy, iy, 0, 0, 0);
    dBodySetMass(w->body, &mass);
    dBodySetGyroscopicMode(w->body, 0);
    w->plane = dJointCreatePlane2D(w->ode, 0);
    dJointAttach(w->plane, w->body, 0);
    dJointDisable(w->plane);

    heli_contact gear[HELI_CONTACTS_MAX];
    w->n_wheels = heli_gear_contacts(p, gear);
    w->mu = heli_gear_friction_coeff(p);
    for (int i = 0; i < w->n_wheels; i++)
        world_wheel(w, i, gear[i].x_m, gear[i].z_m, 0.0, gear[i].radius_m,
                    gear[i].stiffness_n_per_m, gear[i].damping_n_s_per_m);

    const double cg_y = def->height_m + w->gear_height;
    w->z_origin_cg_y = cg_y;
    w->x_origin = 0.0;
    world_write_body(w, &def->initial, cg_y);

    world_snapshot *sn = &w->snap;
    sn->t_s = 0.0;
    world_read_body(w, &sn->s, &sn->cg_height_m);
    sn->height_m = sn->cg_height_m - w->gear_height;
    sn->engine_torque_n_m = def->engine_torque_n_m;
    sn->load_factor = 1.0;
    sn->throttle = 1.0;
    sn->engine_speed_rad_s = def->initial.omega_rad_s;
    sn->engine_joined = true;
    return w;
}

void world_destroy(world *w)
{
    if (!w) return;
    dJointGroupDestroy(w->contacts);
    dSpaceDestroy(w->space); /* destroys the geoms it holds */
    dWorldDestroy(w->ode);   /* destroys the body and the plane joint */
    free(w);
}

void world_fail_engine(world *w)
{
    if (w->engine.failed) return;
    drivetrain_fail(&w->engine, w->snap.t_s);
    w->snap.engine_failed = true;
    w->snap.failure_time_s = w->snap.t_s;
}

void world_fail_engine_simulated(world *w)
{
    if (w->snap.engine_failed) return;
    drivetrain_cut(&w->engine);
    w->snap.engine_failed = true;
    w->snap.failure_simulated = true;
    w->snap.failure_time_s = w->snap.t_s;
}

void world_set_throttle(world *w, double throttle)
{
    drivetrain_set_throttle(&w->engine, throttle);
}

const world_snapshot *world_get(const world *w)
{
    return &w->snap;
}
const char *world_message(const world *w)
{
    return w->msg;
}

static world_status world_fail(world *w, world_status st, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static world_status world_fail(world *w, world_status st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(w->msg, sizeof w->msg, fmt, ap);
    va_end(ap);
    return st;
}

/* Contact joints for the wheels touching the ground this step. The strut is a spring and a
 * damper: ODE's soft contact with ERP = h k/(h k + c) and CFM = 1/(h k + c) is exactly a
 * spring k and damper c integrated implicitly over the step. */
static void world_contacts(world *w, int *n_main, int *n_tail, int *n_guard, double *depth)
{
    *n_main = *n_tail = *n_guard = 0;
    *depth = 0.0;
    /* No sphere can reach the ground: nothing to collide (dCollide would find nothing). The
     * centimetre covers the rounding of ODE's geom positions, many orders over. */
    if (dBodyGetPosition(w->body)[1] - w->ground_y > w->gear_reach + 0.01) return;
    for (int i = 0; i < w->n_wheels; i++) {
        dContact ct;
        memset(&ct, 0, sizeof ct);
        if (dCollide(w->wheel[i], w->ground, 1, &ct.geom, sizeof ct) <= 0) continue;
        const double hk = w->dt * w->wheel_k[i], c = w->wheel_c[i];
        ct.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
        ct.surface.mu = w->mu;
        ct.surface.soft_erp = hk / (hk + c);
        ct.surface.soft_cfm = 1.0 / (hk + c);
        dJointID j = dJointCreateContact(w->ode, w->contacts, &ct);
        dJointAttach(j, w->body, 0);
        memset(&w->feedback[i], 0, sizeof w->feedback[i]);
        dJointSetFeedback(j, &w->feedback[i]);
        if (i == HELI_CONTACT_TAIL)
            (*n_tail)++;
        else if (i == HELI_CONTACT_GUARD)
            (*n_guard)++;
        else
            (*n_main)++;
        if (ct.geom.depth > *depth) *depth = ct.geom.depth;
    }
}

/* The body's state in ODE, to put back when a step fails. */
typedef struct body_state {
    dReal pos[3], quat[4], vel[3], ang[3];
} body_state;

static void body_save(const world *w, body_state *b)
{
    memcpy(b->pos, dBodyGetPosition(w->body), sizeof b->pos);
    memcpy(b->quat, dBodyGetQuaternion(w->body), sizeof b->quat);
    memcpy(b->vel, dBodyGetLinearVel(w->body), sizeof b->vel);
    memcpy(b->ang, dBodyGetAngularVel(w->body), sizeof b->ang);
}

static void body_restore(world *w, const body_state *b)
{
    dBodySetPosition(w->body, b->pos[0], b->pos[1], b->pos[2]);
    dBodySetQuaternion(w->body, b->quat);
    dBodySetLinearVel(w->body, b->vel[0], b->vel[1], b->vel[2]);
    dBodySetAngularVel(w->body, b->ang[0], b->ang[1], b->ang[2]);
}

/* Names what is wrong with a stepped state (non-finite, out of the envelope), or WORLD_OK. */
static world_status world_check(world *w, const world_snapshot *sn)
{
    const heli_params *p = &w->m.p;
    const model_state *s = &sn->s;
    if (!isfinite(s->x_m) || !isfinite(s->z_m) || !isfinite(s->u_mps) || !isfinite(s->w_mps) ||
        !isfinite(s->pitch_rad) || !isfinite(s->q_rad_s) || !isfinite(s->omega_rad_s))
        return world_fail(w, WORLD_NONFINITE, "non-finite state at t = %.3f s", sn->t_s);
    const double om_ratio = s->omega_rad_s / p->rotor_speed_rad_s;
    if (om_ratio < 0.25)
        return world_fail(w, WORLD_ENVELOPE,
                          "rotor speed %.0f %% at t = %.3f s: below 25 %% the rotor has stopped "
                          "lifting and the model no longer applies",
                          100.0 * om_ratio, sn->t_s);
    if (om_ratio > 1.5)
        return world_fail(w, WORLD_ENVELOPE, "rotor speed %.0f %% at t = %.3f s exceeds 150 %%",
                          100.0 * om_ratio, sn->t_s);
    if (fabs(s->pitch_rad) > units_rad(75.0))
        return world_fail(w, WORLD_ENVELOPE, "pitch attitude %.0f deg at t = %.3f s exceeds 75 deg",
                          units_deg(s->pitch_rad), sn->t_s);
    if (fabs(s->u_mps) > 150.0 || fabs(s->w_mps) > 150.0)
        return world_fail(w, WORLD_ENVELOPE,
                          "speed (u %.0f, w %.0f m/s) at t = %.3f s exceeds 150 m/s", s->u_mps,
                          s->w_mps, sn->t_s);
    if (sn->height_m > 20000.0)
        return world_fail(w, WORLD_ENVELOPE, "height %.0f m at t = %.3f s exceeds 20 km",
                          sn->height_m, sn->t_s);
    return WORLD_OK;
}

world_status world_step(world *w, double collective_rad, double cyclic_rad)
{
    const world_snapshot *last = &w->snap;
    const heli_params *p = &w->m.p;
    if (!isfinite(collective_rad) || !isfinite(cyclic_rad))
        return world_fail(w, WORLD_NONFINITE, "non-finite controls at t = %.3f s", last->t_s);

    const double qe = drivetrain_torque(&w->engine, p, last->t_s, w->omega, w->dt);
    double x[MODEL_NX_KERNEL];
    model_state_kernel(&last->s, x);
    const double c[MODEL_NU] = {collective_rad, cyclic_rad};
    model_eval e;
    const model_status ms = model_eval_full(&w->m, x, c, qe, &w->guess, &e);
    if (ms != MODEL_OK)
        return world_fail(w, WORLD_MODEL_ERROR, "rotor model at t = %.3f s: %s", last->t_s,
                          model_status_message(ms));

    /* What a failing step must put back: the world keeps its last good state. */
    body_state before;
    body_save(w, &before);

    /* The model's accelerations as forces at the c.g.: ODE adds gravity itself. */
    const double mass = p->mass_kg;
    dBodyAddForce(w->body, mass * e.du, mass * (HELI_G_MPS2 - e.dw), 0.0);
    dBodyAddTorque(w->body, 0.0, 0.0, p->pitch_inertia_kg_m2 * e.dq);

    int n_main, n_tail, n_guard;
    double depth;
    world_contacts(w, &n_main, &n_tail, &n_guard, &depth);
    /* The Plane2D joint only while a contact touches or the body is not exactly in the plane.
     * In the air nothing takes it out of the plane (the model's forces lie in it, its torque is
     * about z, the inertia is the same about every axis and the gyroscopic term off), so the
     * joint's rows there carry exact zeros, and ODE's step without them gives the same bits at
     * half the cost (its LCP is most of a step: bench_physics, floor b against floor a). On the
     * ground it holds the body against the contacts' friction, as before. */
    const bool plane = n_main + n_tail + n_guard > 0 || !world_in_plane(w);
    if (plane != w->plane_on) {
        if (plane)
            dJointEnable(w->plane);
        else
            dJointDisable(w->plane);
        w->plane_on = plane;
    }

    const int msgs = ode_message_count;
    world_status st = WORLD_OK;
    if (!dWorldStep(w->ode, w->dt))
        st = world_fail(w, WORLD_ODE_ERROR, "ODE step failed at t = %.3f s (out of memory)",
                        last->t_s);
    dJointGroupEmpty(w->contacts);
    if (st == WORLD_OK && ode_message_count != msgs)
        st = world_fail(w, WORLD_ODE_ERROR, "ODE at t = %.3f s: %s", last->t_s, ode_last_message);

    /* The new state, published only once it is checked. */
    world_snapshot sn = *last;
    const double omega = w->omega + w->dt * e.domega;
    const double azimuth = fmod(w->azimuth + w->dt * omega, 2.0 * UNITS_PI);
    sn.step++;
    sn.t_s = sn.step * w->dt;
    world_read_body(w, &sn.s, &sn.cg_height_m);
    sn.s.omega_rad_s = omega;
    sn.height_m = sn.cg_height_m - w->gear_height;
    sn.rotor_azimuth_rad = azimuth;
    sn.collective_rad = collective_rad;
    sn.cyclic_rad = cyclic_rad;
    sn.engine_torque_n_m = qe;
    sn.throttle = w->engine.throttle;
    sn.engine_speed_rad_s = w->engine.engine_speed_rad_s;
    sn.engine_joined = !w->engine.failed && w->engine.joined;
    sn.eval = e;
    sn.load_factor = 1.0 - (sn.s.w_mps - last->s.w_mps) / (w->dt * HELI_G_MPS2);
    sn.main_contact = n_main > 0;
    sn.tail_contact = n_tail > 0;
    sn.guard_contact = n_guard > 0;
    sn.gear_compression_m = depth;
    double fy = 0.0;
    for (int i = 0; i < w->n_wheels; i++) {
        fy += w->feedback[i].f1[1];
        memset(&w->feedback[i], 0, sizeof w->feedback[i]);
    }
    sn.gear_force_n = fy;
    if (st == WORLD_OK) st = world_check(w, &sn);
    if (st != WORLD_OK) {
        body_restore(w, &before);
        return st;
    }
    w->omega = omega;
    w->azimuth = azimuth;
    w->snap = sn;
    return WORLD_OK;
}
