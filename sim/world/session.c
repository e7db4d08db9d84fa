/* session.c: one run of a scenario (see session.h). */
#include "sim/world/session.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/model/units.h"

struct session {
    session_def def;
    const scenario *sc;
    model m;
    world *w;
    session_summary sum;
    telemetry_row row;
    bool touched;
    bool done;
    double touchdown_t;
    /* The power recovery's steady flight: since when (negative: not now) and from where. */
    double hover_since_s, hover_height_m;
    double climb_since_s, climb_height_m;
    double touchdown_x; /* distance at the first gear contact (the ground run's start) */
};

void session_def_default(session_def *def)
{
    memset(def, 0, sizeof *def);
    def->telemetry_every = 10;
    def->settle_s = 3.0;
}

session *session_create(const session_def *def, char *err, size_t err_size)
{
    const scenario *sc = def->sc;
    if (!sc || !def->pilot) {
        snprintf(err, err_size, "a session needs a scenario and a pilot");
        return NULL;
    }
    session *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    s->def = *def;
    s->sc = sc;
    model_opts o = def->opts;
    o.dyn = MODEL_DYN_RIGID;
    model_init(&s->m, &sc->heli, sc->air_density_kg_m3, &o);

    trim_request rq = {.speed_mps = sc->initial_speed_mps,
                       .flight_path_rad = sc->initial_flight_path_rad};
    char msg[256];
    const trim_status ts = trim_solve(&s->m, &rq, &s->sum.trim, msg, sizeof msg);
    if (ts != TRIM_OK) {
        snprintf(err, err_size, "%s: cannot trim at %.0f kt, %.1f deg: %s", sc->path,
                 units_kt(sc->initial_speed_mps), units_deg(sc->initial_flight_path_rad), msg);
        /* The start the scenario asks for is one this helicopter cannot fly (its rigging or
         * its power): the scenario's speed (with its angle) names it. */
        if (def->bad_input) {
            char value[32];
            snprintf(value, sizeof value, "%.10g", units_kt(sc->initial_speed_mps));
            file_error_set(
                def->bad_input, sc->path, sc->initial_speed_line, "initial.speed_kt", value,
                "a speed and flight-path angle at which the helicopter trims inside "
                "its rigging and power",
                "cannot trim at %.0f kt, %.1f deg with %s: %s", units_kt(sc->initial_speed_mps),
                units_deg(sc->initial_flight_path_rad), sc->heli_path, msg);
        }
        free(s);
        return NULL;
    }
    const trim_result *tr = &s->sum.trim;
    /* The start is in the air: the lowest wheel clear of the ground at the trim attitude (the
     * height is the wheels' at zero pitch; a nose-up hover trim lowers the tail wheel). */
    int lowest = HELI_CONTACT_MAIN;
    const double pitch = tr->x[MODEL_PITCH];
    const double clear = world_wheel_clearance_m(&s->m.p, sc->initial_height_m, pitch, &lowest);
    const char *which = heli_contact_name(&s->m.p, lowest);
    if (!(clear > 0.0)) {
        char value[32], allowed[96];
        const double need_ft = (sc->initial_height_m - clear) / UNITS_M_PER_FT;
        snprintf(value, sizeof value, "%.10g", sc->initial_height_m / UNITS_M_PER_FT);
        snprintf(allowed, sizeof allowed, "more than %.3g and at most 10000 ft", need_ft);
        snprintf(err, err_size,
                 "%s: initial.height_ft = %s: at the trim attitude (pitch %.1f deg) the %s "
                 "starts %.2g ft into the ground; the start must be %s",
                 sc->path, value, units_deg(pitch), which, -clear / UNITS_M_PER_FT, allowed);
        if (def->bad_input)
            file_error_set(def->bad_input, sc->path, sc->initial_height_line, "initial.height_ft",
                           value, allowed,
                           "at the trim attitude (pitch %.1f deg) the %s starts %.2g ft into the "
                           "ground: must be %s",
                           units_deg(pitch), which, -clear / UNITS_M_PER_FT, allowed);
        free(s);
        return NULL;
    }
    world_def wd;
    world_def_default(&wd);
    wd.model = s->m;
    wd.step_s = sc->physics_step_s;
    wd.height_m = sc->initial_height_m;
    wd.initial = (model_state){.u_mps = tr->x[MODEL_U],
                               .w_mps = tr->x[MODEL_W],
                               .pitch_rad = tr->x[MODEL_PITCH],
                               .q_rad_s = 0.0,
                               .omega_rad_s = tr->x[MODEL_OMEGA]};
    wd.engine_torque_n_m = tr->engine_torque_n_m;
    wd.v_guess = tr->eval.v;
    s->w = world_create(&wd, err, err_size);
    if (!s->w) {
        free(s);
        return NULL;
    }
    s->sum.failure_time_s = -1.0;
    s->sum.engine_rejoined_time_s = -1.0;
    s->sum.recovery_start_s = -1.0;
    s->hover_since_s = s->climb_since_s = -1.0;
    s->sum.rotor_min_ratio = s->sum.rotor_max_ratio = 1.0;
    s->sum.max_load_factor = 1.0;
    return s;
}

void session_destroy(session *s)
{
    if (!s) return;
    world_destroy(s->w);
    free(s);
}

void session_trigger_failure(session *s)
{
    if (s->sc->failure_simulated)
        world_fail_engine_simulated(s->w);
    else
        world_fail_engine(s->w);
    if (s->sum.failure_time_s < 0.0) {
        s->sum.failure_time_s = world_get(s->w)->t_s;
        s->sum.failure_distance_m = world_get(s->w)->s.x_m;
    }
}

const session_summary *session_get_summary(const session *s)
{
    return &s->sum;
}
const world_snapshot *session_snapshot(const session *s)
{
    return world_get(s->w);
}
const model *session_model(const session *s)
{
    return &s->m;
}
const telemetry_row *session_last_row(const session *s)
{
    return &s->row;
}

static double session_time_since_failure(const session *s, double t)
{
    if (s->sum.failure_time_s >= 0.0) return t - s->sum.failure_time_s;
    /* A countdown only to a failure the scenario announces: an external one (a key, a random
     * time) is a surprise, and its row must not depend on how it will be triggered. */
    if (s->def.failure_source == SESSION_FAILURE_SCENARIO &&
        s->sc->failure_kind == SCENARIO_FAILURE_AT_TIME)
        return t - s->sc->failure_time_s;
    return 0.0;
}

static void session_fill_row(session *s, const world_snapshot *sn)
{
    telemetry_row *r = &s->row;
    const model_eval *e = &sn->eval;
    const double omr = sn->s.omega_rad_s * s->m.p.rotor_radius_m;
    r->time_s = sn->t_s;
    r->time_since_failure_s = session_time_since_failure(s, sn->t_s);
    r->distance_m = sn->s.x_m;
    r->height_m = sn->height_m;
    r->u_mps = sn->s.u_mps;
    r->w_mps = sn->s.w_mps;
    r->pitch_rad = sn->s.pitch_rad;
    r->q_rad_s = sn->s.q_rad_s;
    r->rotor_rad_s = sn->s.omega_rad_s;
    r->collective_rad = sn->collective_rad;
    r->cyclic_rad = sn->cyclic_rad;
    r->thrust_n = e->thrust_n;
    r->hforce_n = e->hforce_n;
    r->torque_n_m = e->torque_n_m;
    r->engine_torque_n_m = sn->engine_torque_n_m;
    r->induced_velocity_mps = e->v * omr;
    r->x_s = e->x_b;
    r->beta_c_rad = e->beta_c;
    r->alpha_r_rad = atan2(e->nu_t, e->mu_t);
    r->lambda = e->lambda_t;
    r->mu = e->mu_t;
    r->nu = e->nu_t;
    r->alpha_e_rad = e->alpha_e_rad;
    r->load_factor = sn->load_factor;
    r->power_w = e->torque_n_m * sn->s.omega_rad_s;
    r->gear_force_n = sn->gear_force_n;
    r->engine_failed = sn->engine_failed ? 1.0 : 0.0;
    r->throttle = sn->throttle;
    r->engine_rad_s = sn->engine_speed_rad_s;
}

/* The power recovery (session.h): steady powered flight after a simulated failure, a hover or
 * a climb, ends the run once held long enough. Returns true when it ends it. */
static bool session_recovery(session *s, const world_snapshot *sn)
{
    session_summary *sum = &s->sum;
    if (!sn->failure_simulated || s->touched) return false;
    const heli_params *p = &s->m.p;
    if (sn->engine_joined && sum->engine_rejoined_time_s < 0.0)
        sum->engine_rejoined_time_s = sn->t_s;
    const bool powered =
        sn->engine_joined && sn->s.omega_rad_s >= p->low_rotor_warning_ratio * p->rotor_speed_rad_s;
    const bool hover = powered && fabs(sn->s.u_mps) <= SESSION_HOVER_SPEED_MPS &&
                       fabs(sn->s.w_mps) <= SESSION_RECOVERY_SINK_MPS;
    const bool climb = powered && sn->s.w_mps <= -SESSION_RECOVERY_SINK_MPS;
    if (!hover) s->hover_since_s = -1.0;
    if (!climb) s->climb_since_s = -1.0;
    if (hover && s->hover_since_s < 0.0) {
        s->hover_since_s = sn->t_s;
        s->hover_height_m = sn->height_m;
    }
    if (climb && s->climb_since_s < 0.0) {
        s->climb_since_s = sn->t_s;
        s->climb_height_m = sn->height_m;
    }
    const double hold = SESSION_RECOVERY_HOLD_S - 1e-9;
    if (hover && sn->t_s - s->hover_since_s >= hold) {
        sum->recovery_hover = true;
        sum->recovery_start_s = s->hover_since_s;
        sum->recovery_height_m = s->hover_height_m;
    } else if (climb && sn->t_s - s->climb_since_s >= hold) {
        sum->recovery_hover = false;
        sum->recovery_start_s = s->climb_since_s;
        sum->recovery_height_m = s->climb_height_m;
    } else {
        return false;
    }
    sum->power_recovered = true;
    return true;
}

static void session_track(session *s, const world_snapshot *sn)
{
    session_summary *sum = &s->sum;
    const heli_params *p = &s->m.p;
    if (sn->engine_failed && !s->touched) {
        const double ratio = sn->s.omega_rad_s / p->rotor_speed_rad_s;
        sum->rotor_min_ratio = fmin(sum->rotor_min_ratio, ratio);
        sum->rotor_max_ratio = fmax(sum->rotor_max_ratio, ratio);
        if (ratio < p->rotor_speed_min_ratio) sum->rotor_low_s += s->sc->physics_step_s;
        if (ratio > p->rotor_speed_max_ratio) sum->rotor_high_s += s->sc->physics_step_s;
    }
    if (!s->touched) {
        sum->max_load_factor = fmax(sum->max_load_factor, sn->load_factor);
        sum->max_descent_rate_mps = fmax(sum->max_descent_rate_mps, sn->s.w_mps);
    }
}

/* After the first contact: the ground run's length, and for skids what can still crash it
 * (touchdown.h): the tail-rotor guard on the ground, or the nose dug in. A crash stays one. */
static void session_ground_run(session *s, const world_snapshot *sn)
{
    s->sum.ground_run_m = sn->s.x_m - s->touchdown_x;
    const heli_params *p = &s->m.p;
    touchdown_result *td = &s->sum.touchdown;
    if (p->gear_kind != HELI_GEAR_SKIDS || td->verdict == TOUCHDOWN_CRASH) return;
    const double after = sn->t_s - s->touchdown_t;
    if (sn->guard_contact)
        touchdown_ground_crash(p, TOUCHDOWN_GUARD_STRIKE, after, sn->s.pitch_rad, td);
    else if (sn->s.pitch_rad < p->touchdown_pitch_min_rad)
        touchdown_ground_crash(p, TOUCHDOWN_NOSE_OVER, after, sn->s.pitch_rad, td);
}

session_status session_step(session *s)
{
    if (s->done) return SESSION_DONE;
    const scenario *sc = s->sc;
    const world_snapshot *sn = world_get(s->w);

    /* The failure happens at the start of the step in which its condition is met. */
    if (!sn->engine_failed && s->def.failure_at_step_set && sn->step == s->def.failure_at_step)
        session_trigger_failure(s);
    if (!sn->engine_failed && s->def.failure_source == SESSION_FAILURE_SCENARIO) {
        if ((sc->failure_kind == SCENARIO_FAILURE_AT_TIME &&
             sn->t_s >= sc->failure_time_s - 1e-9) ||
            (sc->failure_kind == SCENARIO_FAILURE_BELOW_HEIGHT &&
             sn->height_m < sc->failure_height_m))
            session_trigger_failure(s);
    }

    pilot_obs obs = {
        .t_s = sn->t_s,
        .step_s = sc->physics_step_s,
        .t_since_failure_s = session_time_since_failure(s, sn->t_s),
        .engine_failed = sn->engine_failed,
        .failure_simulated = sn->failure_simulated,
        .throttle = sn->throttle,
        .engine_joined = sn->engine_joined,
        .pilot_delay_s = sc->pilot_delay_s,
        .snap = sn,
        .heli = &s->m.p,
        .trim_collective_rad = s->sum.trim.c[MODEL_COLLECTIVE],
        .trim_cyclic_rad = s->sum.trim.c[MODEL_CYCLIC],
        .trim_pitch_rad = s->sum.trim.x[MODEL_PITCH],
        .on_ground = s->touched,
    };
    double th0, ths;
    pilot *pl = s->def.pilot;
    if (pl->controls(pl->self, &obs, &th0, &ths) != 0) {
        snprintf(s->sum.message, sizeof s->sum.message, "pilot %s: %s", pl->name,
                 pl->error ? pl->error(pl->self) : "failed");
        return SESSION_ERROR;
    }
    pilot_clamp_to_rigging(&s->m.p, &th0, &ths);
    /* The throttle: where the flight puts it (open, closed after a simulated failure), or the
     * pilot's. */
    double throttle = sn->failure_simulated ? 0.0 : 1.0;
    if (pl->throttle && pl->throttle(pl->self, &obs, &throttle) != 0) {
        snprintf(s->sum.message, sizeof s->sum.message, "pilot %s: %s", pl->name,
                 pl->error ? pl->error(pl->self) : "failed");
        return SESSION_ERROR;
    }
    if (!isfinite(throttle)) {
        snprintf(s->sum.message, sizeof s->sum.message,
                 "pilot %s: non-finite throttle at t = %.3f s", pl->name, sn->t_s);
        return SESSION_ERROR;
    }
    world_set_throttle(s->w, throttle);

    const world_status ws = world_step(s->w, th0, ths);
    s->sum.steps++;
    s->sum.end_time_s = world_get(s->w)->t_s;
    if (ws != WORLD_OK) {
        snprintf(s->sum.message, sizeof s->sum.message, "%s", world_message(s->w));
        if (ws == WORLD_ENVELOPE) {
            s->sum.out_of_envelope = true;
            s->done = true;
            if (!s->touched) {
                touchdown_result *td = &s->sum.touchdown;
                memset(td, 0, sizeof *td);
                td->verdict = TOUCHDOWN_CRASH;
                snprintf(td->reason, sizeof td->reason, "out of envelope in flight: %.150s",
                         world_message(s->w));
                td->t_s = sn->t_s;
            }
            return SESSION_DONE;
        }
        return SESSION_ERROR;
    }
    sn = world_get(s->w);
    session_fill_row(s, sn);
    s->sum.telemetry_hash = telemetry_hash_row(
        s->sum.steps == 1 ? TELEMETRY_HASH_INIT : s->sum.telemetry_hash, &s->row);
    session_track(s, sn);

    const bool contact = sn->main_contact || sn->tail_contact || sn->guard_contact;
    if (!s->touched && contact && !sn->engine_failed) {
        /* Not a power-failure landing: nothing to grade. */
        char due[48] = "";
        if (sc->failure_kind == SCENARIO_FAILURE_AT_TIME)
            snprintf(due, sizeof due, " (due at %.3f s)", sc->failure_time_s);
        snprintf(s->sum.message, sizeof s->sum.message,
                 "the %s touched the ground at t = %.3f s, before the power failure%s: no "
                 "autorotation to grade",
                 heli_contact_name(&s->m.p, sn->main_contact   ? HELI_CONTACT_MAIN
                                            : sn->tail_contact ? HELI_CONTACT_TAIL
                                                               : HELI_CONTACT_GUARD),
                 sn->t_s, due);
        s->done = true;
        return SESSION_ERROR;
    }
    if (!s->touched && contact) {
        s->touched = true;
        s->touchdown_t = sn->t_s;
        s->touchdown_x = sn->s.x_m;
        touchdown_grade(&s->m.p, sn->t_s, sn->s.u_mps, sn->s.w_mps, sn->s.pitch_rad,
                        sn->s.omega_rad_s, &s->sum.touchdown);
        if (sn->guard_contact)
            touchdown_ground_crash(&s->m.p, TOUCHDOWN_GUARD_STRIKE, 0.0, sn->s.pitch_rad,
                                   &s->sum.touchdown);
    } else if (s->touched) {
        session_ground_run(s, sn);
    }
    if (s->def.telemetry_every > 0 && s->def.on_row &&
        (s->sum.steps % s->def.telemetry_every == 0 || s->sum.steps == 1))
        s->def.on_row(s->def.row_ctx, &s->row);

    if (s->touched && sn->t_s - s->touchdown_t >= s->def.settle_s - 1e-9) s->done = true;
    if (session_recovery(s, sn)) s->done = true;
    if (s->def.max_steps > 0 && s->sum.steps >= s->def.max_steps && !s->done) {
        s->done = true;
        if (!s->touched)
            snprintf(s->sum.message, sizeof s->sum.message,
                     "the inputs end after %ld steps (%.3f s), before a touchdown", s->sum.steps,
                     sn->t_s);
    }
    if (sn->t_s >= sc->time_limit_s - 1e-9) {
        s->done = true;
        if (!s->touched)
            snprintf(s->sum.message, sizeof s->sum.message,
                     "no touchdown within the %.0f s time limit", sc->time_limit_s);
    }
    return s->done ? SESSION_DONE : SESSION_RUNNING;
}

session_status session_run(session *s)
{
    session_status st;
    while ((st = session_step(s)) == SESSION_RUNNING) {
    }
    return st;
}
