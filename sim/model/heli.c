/* heli.c: the S-58-class example and the derived rotor constants (docs/model.md 2, 7, 16.1). */
#include "sim/model/heli.h"
#include "sim/model/units.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define DEG UNITS_RAD_PER_DEG

void heli_params_s58(heli_params *p)
{
    memset(p, 0, sizeof *p);
    snprintf(p->name, sizeof p->name, "%s", "S-58 (Okuno et al. 1991, Table 1)");

    /* Table 1. */
    p->mass_kg = 5900.0;
    p->rotor_radius_m = 8.534;
    p->blade_chord_m = 0.381;
    p->blade_count = 4;
    p->rotor_speed_rad_s = 239.0 * UNITS_RADPS_PER_RPM;
    p->rotor_inertia_kg_m2 = 7107.0;
    p->hub_aft_of_cg_m = 0.0254;
    p->lift_slope_per_rad = 5.73;
    p->tip_loss_factor = 0.97;
    p->stall_angle_rad = 12.0 * DEG;
    p->stall_lift_factor = 0.5;

    /* docs/model.md 2.2 estimates. */
    p->pitch_inertia_kg_m2 = 35000.0;
    p->blade_twist_rad = -8.0 * DEG;
    p->profile_drag_coeff = 0.010;
    p->stall_drag_coeff = 0.10;
    p->hinge_offset_ratio = 0.0357; /* e = 0.305 m; docs/model.md works with the rounded ratio */
    p->blade_mass_kg = 80.0;
    p->blade_cg_ratio = 0.45;
    p->flap_inertia_kg_m2 = 1508.0;
    p->flap_spring_n_m_per_rad = 0.0;
    p->hub_above_cg_m = 2.3;
    p->shaft_tilt_rad = 3.0 * DEG;
    p->stab_area_m2 = 1.2;
    p->stab_lift_slope_per_rad = 3.5;
    p->stab_stall_rad = 15.0 * DEG;
    p->stab_incidence_rad = 0.0;
    p->stab_aft_of_cg_m = 9.5;
    p->fuselage_drag_area_m2 = 3.7;
    p->collective_min_rad = 2.0 * DEG;
    p->collective_max_rad = 18.0 * DEG;
    p->cyclic_min_rad = -10.0 * DEG;
    p->cyclic_max_rad = 10.0 * DEG;
    p->blade_aoa_max_rad = 12.0 * DEG;
    p->load_factor_max = 1.5;
    p->pitch_min_rad = -15.0 * DEG;
    p->pitch_max_rad = 20.0 * DEG;
    /* docs/model.md estimates 0.80; docs/model-notes.md says why 0.75 (5 % above the touchdown
     * minimum). */
    p->rotor_speed_min_ratio = 0.75;
    p->rotor_speed_max_ratio = 1.10;
    /* autorot estimates (s58.json notes): the collective's full travel in half a second, the
     * cyclic's in one. */
    p->collective_rate_max_rad_s = 32.0 * DEG;
    p->cyclic_rate_max_rad_s = 20.0 * DEG;

    /* Drivetrain (autorot estimates, see scenarios/helicopters/s58.json for their basis). */
    p->engine_power_max_w = 965.0e3;
    p->engine_spooldown_s = 0.0;
    p->governor_kp_n_m_s = 28400.0;
    p->governor_ki_n_m = 28400.0;
    /* The throttle (autorot estimates, s58.json's notes). */
    p->engine_spoolup_s = 1.0;
    p->engine_idle_ratio = 0.4;

    /* Landing gear (autorot estimates). */
    p->main_gear_x_m = 1.3;
    p->main_gear_z_m = 1.6;
    p->main_gear_track_m = 4.3;
    p->main_wheel_radius_m = 0.4;
    p->main_gear_stiffness_n_per_m = 166.0e3;
    p->main_gear_damping_n_s_per_m = 24.4e3;
    p->tail_gear_x_m = -7.3;
    p->tail_gear_z_m = 1.8;
    p->tail_wheel_radius_m = 0.2;
    p->tail_gear_stiffness_n_per_m = 81.0e3;
    p->tail_gear_damping_n_s_per_m = 9.7e3;
    p->wheel_friction_coeff = 0.05;

    /* Touchdown limits (paper: 30 mph, 8 ft/s). */
    p->touchdown_u_max_mps = 30.0 * UNITS_MPS_PER_MPH;
    p->touchdown_w_max_mps = 8.0 * UNITS_MPS_PER_FPS;
    p->touchdown_crash_factor = 2.25;
    p->touchdown_pitch_min_rad = -5.0 * DEG;
    p->touchdown_pitch_max_rad = 12.0 * DEG;
    p->touchdown_rotor_min_ratio = 0.70;

    /* Low-rotor warning and sound (autorot choices and estimates; s58.json's notes give the
     * basis of each, docs/audio.md the formulas). */
    p->low_rotor_warning_ratio = 0.95;
    p->low_rotor_hysteresis_ratio = 0.02;
    heli_sound_s58(&p->sound);

    /* Wheels, drawn as the S-58 (the skids and look blocks stay zero). */
    p->gear_kind = HELI_GEAR_WHEELS;
    p->look.style = HELI_LOOK_S58;
}

void heli_sound_s58(heli_sound *s)
{
    memset(s, 0, sizeof *s);
    s->tail_rotor_gear_ratio = 4.6;
    s->tail_rotor_blade_count = 4;
    s->engine_gear_ratio = 11.72;
    s->engine_firings_per_rev = 4.5;
    s->horn_hz = 1150.0;
    s->horn_level_dbfs = -18.0;
    s->rotor_level_dbfs = -12.0;
    s->blade_slap_level_dbfs = -14.0;
    s->tail_rotor_level_dbfs = -26.0;
    s->engine_level_dbfs = -14.0;
    s->wind_level_dbfs = -24.0;
    s->touchdown_level_dbfs = -6.0;
    s->crash_level_dbfs = -3.0;
}

void heli_derive(const heli_params *p, double rho_kg_m3, heli_derived *d)
{
    const double R = p->rotor_radius_m, B = p->tip_loss_factor, xb = p->hinge_offset_ratio;
    d->rho_kg_m3 = rho_kg_m3;
    d->disk_area_m2 = UNITS_PI * R * R;
    d->solidity = p->blade_count * p->blade_chord_m / (UNITS_PI * R);
    d->lock_number =
        rho_kg_m3 * p->lift_slope_per_rad * p->blade_chord_m * pow(R, 4) / p->flap_inertia_kg_m2;
    d->mass_ratio = p->blade_count * p->blade_mass_kg / (rho_kg_m3 * d->disk_area_m2 * R);
    const double gl2 = 0.5 * d->lock_number;
    d->k_gamma = gl2 * (pow(B, 4) / 4.0 - 2.0 / 3.0 * pow(B, 3) * xb);
    d->k1 = gl2 * (pow(B, 4) / 4.0 - pow(B, 3) * xb / 3.0);
    d->k2 = gl2 * (pow(B, 3) / 3.0 - B * B * xb / 2.0);
    d->k3 = gl2 * (B * B / 2.0 - B * xb);
    d->k_beta_offset =
        xb * (p->blade_cg_ratio - xb) / (p->flap_inertia_kg_m2 / (p->blade_mass_kg * R * R));
    d->weight_n = p->mass_kg * HELI_G_MPS2;
}

/* ---- Skids and look (the light trainer). ---- */

/* The skids at rest and in the air: toes ahead of the c.g., heels behind, each pair sinking
 * less than the tube's radius under its share of the weight (heli_gear_limits_of), and the
 * tail-rotor guard behind the heels and above the skid bottoms (off the ground at rest). */
static const char *skids_check(const heli_params *p)
{
    const heli_skids *k = &p->skids;
    if (!(isfinite(k->front_x_m) && k->front_x_m > 0.0)) return "skids.front_x_m";
    if (!(isfinite(k->rear_x_m) && k->rear_x_m < k->front_x_m)) return "skids.rear_x_m";
    if (!(isfinite(k->z_m) && k->z_m > 0.0)) return "skids.z_m";
    if (!(isfinite(k->track_m) && k->track_m >= 0.0)) return "skids.track_m";
    if (!(isfinite(k->tube_radius_m) && k->tube_radius_m > 0.0)) return "skids.tube_radius_m";
    if (!(isfinite(k->stiffness_n_per_m) && k->stiffness_n_per_m > 0.0))
        return "skids.stiffness_n_per_m";
    if (!(isfinite(k->damping_n_s_per_m) && k->damping_n_s_per_m >= 0.0))
        return "skids.damping_n_s_per_m";
    if (!(isfinite(k->friction_coeff) && k->friction_coeff >= 0.0)) return "skids.friction_coeff";
    if (!(isfinite(k->guard_x_m) && k->guard_x_m < k->rear_x_m)) return "skids.guard_x_m";
    if (!(isfinite(k->guard_z_m) && k->guard_z_m < k->z_m + k->tube_radius_m))
        return "skids.guard_z_m";
    heli_gear_limits g;
    heli_gear_limits_of(p, &g);
    if (!(k->rear_x_m > g.tail_x_min_m && k->rear_x_m < g.tail_x_max_m)) return "skids.rear_x_m";
    return NULL;
}

static const char *look_check(const heli_look *l)
{
    if (l->style == HELI_LOOK_S58) return NULL;
    if (l->style != HELI_LOOK_BUBBLE) return "look.style";
#define LPOS(f)                                                                                    \
    if (!(isfinite(l->f) && l->f > 0.0)) return "look." #f
    LPOS(cabin_length_m);
    LPOS(cabin_width_m);
    LPOS(cabin_height_m);
    LPOS(tail_boom_radius_m);
    LPOS(tail_rotor_radius_m);
#undef LPOS
    if (!(isfinite(l->cabin_front_x_m) && l->cabin_front_x_m > 0.0)) return "look.cabin_front_x_m";
    if (!isfinite(l->cabin_floor_z_m)) return "look.cabin_floor_z_m";
    if (!(isfinite(l->tail_rotor_x_m) &&
          l->tail_rotor_x_m < l->cabin_front_x_m - l->cabin_length_m))
        return "look.tail_rotor_x_m";
    if (!isfinite(l->tail_rotor_z_m)) return "look.tail_rotor_z_m";
    return NULL;
}

int heli_gear_contacts(const heli_params *p, heli_contact c[HELI_CONTACTS_MAX])
{
    if (p->gear_kind == HELI_GEAR_SKIDS) {
        const heli_skids *k = &p->skids;
        const double k2 = 2.0 * k->stiffness_n_per_m, c2 = 2.0 * k->damping_n_s_per_m;
        c[HELI_CONTACT_MAIN] = (heli_contact){k->front_x_m, k->z_m, k->tube_radius_m, k2, c2};
        c[HELI_CONTACT_TAIL] = (heli_contact){k->rear_x_m, k->z_m, k->tube_radius_m, k2, c2};
        /* The guard's lowest point is guard_z_m down: a sphere of the tube's radius above it. */
        c[HELI_CONTACT_GUARD] =
            (heli_contact){k->guard_x_m, k->guard_z_m - k->tube_radius_m, k->tube_radius_m, k2, c2};
        return 3;
    }
    c[HELI_CONTACT_MAIN] =
        (heli_contact){p->main_gear_x_m, p->main_gear_z_m, p->main_wheel_radius_m,
                       2.0 * p->main_gear_stiffness_n_per_m, 2.0 * p->main_gear_damping_n_s_per_m};
    c[HELI_CONTACT_TAIL] =
        (heli_contact){p->tail_gear_x_m, p->tail_gear_z_m, p->tail_wheel_radius_m,
                       p->tail_gear_stiffness_n_per_m, p->tail_gear_damping_n_s_per_m};
    return 2;
}

double heli_gear_friction_coeff(const heli_params *p)
{
    return p->gear_kind == HELI_GEAR_SKIDS ? p->skids.friction_coeff : p->wheel_friction_coeff;
}

const char *heli_contact_name(const heli_params *p, int i)
{
    static const char *const wheels[] = {"main wheel", "tail wheel"};
    static const char *const skids[] = {"skid toes", "skid heels", "tail-rotor guard"};
    if (p->gear_kind == HELI_GEAR_SKIDS) return i >= 0 && i < 3 ? skids[i] : "gear";
    return i >= 0 && i < 2 ? wheels[i] : "gear";
}

const char *heli_params_check(const heli_params *p)
{
#define POS(f)                                                                                     \
    if (!(isfinite(p->f) && p->f > 0.0)) return #f
#define FIN(f)                                                                                     \
    if (!isfinite(p->f)) return #f
    POS(mass_kg);
    POS(pitch_inertia_kg_m2);
    POS(rotor_radius_m);
    POS(blade_chord_m);
    if (p->blade_count < 2 || p->blade_count > 8) return "blade_count";
    POS(rotor_speed_rad_s);
    POS(rotor_inertia_kg_m2);
    POS(lift_slope_per_rad);
    if (!(p->tip_loss_factor > 0.8 && p->tip_loss_factor <= 1.0)) return "tip_loss_factor";
    /* docs/model.md 6.2 requires a negative twist of at least 1 degree for the stall edges. */
    if (!(p->blade_twist_rad <= -UNITS_PI / 180.0 && p->blade_twist_rad > -0.5))
        return "blade_twist_rad";
    POS(profile_drag_coeff);
    POS(stall_drag_coeff);
    POS(stall_angle_rad);
    if (!(p->stall_lift_factor >= 0.0 && p->stall_lift_factor < 1.0)) return "stall_lift_factor";
    if (!(p->hinge_offset_ratio >= 0.0 && p->hinge_offset_ratio < 0.2)) return "hinge_offset_ratio";
    POS(blade_mass_kg);
    if (!(p->blade_cg_ratio > p->hinge_offset_ratio && p->blade_cg_ratio < 1.0))
        return "blade_cg_ratio";
    POS(flap_inertia_kg_m2);
    if (!(p->flap_spring_n_m_per_rad >= 0.0)) return "flap_spring_n_m_per_rad";
    FIN(hub_aft_of_cg_m);
    FIN(hub_above_cg_m);
    FIN(shaft_tilt_rad);
    if (!(p->stab_area_m2 >= 0.0)) return "stab_area_m2";
    if (!(p->stab_lift_slope_per_rad >= 0.0)) return "stab_lift_slope_per_rad";
    POS(stab_stall_rad);
    FIN(stab_incidence_rad);
    FIN(stab_aft_of_cg_m);
    if (!(p->fuselage_drag_area_m2 >= 0.0)) return "fuselage_drag_area_m2";
    if (!(p->collective_min_rad < p->collective_max_rad)) return "collective_max_rad";
    if (!(p->cyclic_min_rad < p->cyclic_max_rad)) return "cyclic_max_rad";
    POS(blade_aoa_max_rad);
    if (!(p->load_factor_max > 1.0)) return "load_factor_max";
    if (!(p->pitch_min_rad < p->pitch_max_rad)) return "pitch_max_rad";
    if (!(p->rotor_speed_min_ratio > 0.0 && p->rotor_speed_min_ratio < 1.0))
        return "rotor_speed_min_ratio";
    if (!(p->rotor_speed_max_ratio > 1.0)) return "rotor_speed_max_ratio";
    if (!(p->collective_rate_max_rad_s >= 0.0 && isfinite(p->collective_rate_max_rad_s)))
        return "collective_rate_max_rad_s";
    if (!(p->cyclic_rate_max_rad_s >= 0.0 && isfinite(p->cyclic_rate_max_rad_s)))
        return "cyclic_rate_max_rad_s";
    POS(engine_power_max_w);
    if (!(p->engine_spooldown_s >= 0.0)) return "engine_spooldown_s";
    if (!(p->governor_kp_n_m_s >= 0.0)) return "governor_kp_n_m_s";
    if (!(p->governor_ki_n_m >= 0.0)) return "governor_ki_n_m";
    if (!(p->engine_spoolup_s >= 0.0 && isfinite(p->engine_spoolup_s))) return "engine_spoolup_s";
    if (!(p->engine_idle_ratio >= 0.0 && p->engine_idle_ratio < 1.0)) return "engine_idle_ratio";
    if (p->gear_kind == HELI_GEAR_WHEELS) {
        FIN(main_gear_x_m);
        POS(main_gear_z_m);
        if (!(p->main_gear_track_m >= 0.0)) return "main_gear_track_m";
        POS(main_wheel_radius_m);
        POS(main_gear_stiffness_n_per_m);
        if (!(p->main_gear_damping_n_s_per_m >= 0.0)) return "main_gear_damping_n_s_per_m";
        if (!(p->tail_gear_x_m < p->main_gear_x_m)) return "tail_gear_x_m";
        if (!(p->main_gear_x_m > 0.0)) return "main_gear_x_m";
        POS(tail_gear_z_m);
        POS(tail_wheel_radius_m);
        POS(tail_gear_stiffness_n_per_m);
        if (!(p->tail_gear_damping_n_s_per_m >= 0.0)) return "tail_gear_damping_n_s_per_m";
        if (!(p->wheel_friction_coeff >= 0.0)) return "wheel_friction_coeff";
        heli_gear_limits g;
        heli_gear_limits_of(p, &g);
        if (!(p->tail_gear_x_m > g.tail_x_min_m && p->tail_gear_x_m < g.tail_x_max_m))
            return "tail_gear_x_m";
    } else if (p->gear_kind == HELI_GEAR_SKIDS) {
        const char *bad = skids_check(p);
        if (bad) return bad;
    } else {
        return "gear_kind";
    }
    POS(touchdown_u_max_mps);
    POS(touchdown_w_max_mps);
    if (!(p->touchdown_crash_factor > 1.0)) return "touchdown_crash_factor";
    if (!(p->touchdown_pitch_min_rad < p->touchdown_pitch_max_rad))
        return "touchdown_pitch_max_rad";
    if (!(p->touchdown_rotor_min_ratio > 0.0 && p->touchdown_rotor_min_ratio < 1.0))
        return "touchdown_rotor_min_ratio";
    if (!(p->low_rotor_warning_ratio > 0.0 && p->low_rotor_warning_ratio < 1.0))
        return "low_rotor_warning_ratio";
    if (!(p->low_rotor_hysteresis_ratio >= 0.0 && p->low_rotor_hysteresis_ratio <= 0.2))
        return "low_rotor_hysteresis_ratio";
    const heli_sound *s = &p->sound;
    POS(sound.tail_rotor_gear_ratio);
    if (s->tail_rotor_blade_count < 2 || s->tail_rotor_blade_count > 8)
        return "sound.tail_rotor_blade_count";
    POS(sound.engine_gear_ratio);
    POS(sound.engine_firings_per_rev);
    POS(sound.horn_hz);
#define LEVEL(f)                                                                                   \
    if (!(isfinite(s->f) && s->f <= 0.0)) return "sound." #f
    LEVEL(horn_level_dbfs);
    LEVEL(rotor_level_dbfs);
    LEVEL(blade_slap_level_dbfs);
    LEVEL(tail_rotor_level_dbfs);
    LEVEL(engine_level_dbfs);
    LEVEL(wind_level_dbfs);
    LEVEL(touchdown_level_dbfs);
    LEVEL(crash_level_dbfs);
#undef LEVEL
#undef POS
#undef FIN
    return look_check(&p->look);
}

void heli_gear_limits_of(const heli_params *p, heli_gear_limits *out)
{
    heli_contact c[HELI_CONTACTS_MAX];
    heli_gear_contacts(p, c);
    const heli_contact *cm = &c[HELI_CONTACT_MAIN], *ct = &c[HELI_CONTACT_TAIL];
    const double w = p->mass_kg * HELI_G_MPS2, xm = cm->x_m, xt = ct->x_m;
    /* Loads at which each sphere sinks to its radius: r k of its pair (the S-58's tail wheel
     * r k, its mains r 2k). */
    const double tail_cap = ct->radius_m * ct->stiffness_n_per_m;
    const double main_cap = cm->radius_m * cm->stiffness_n_per_m;
    out->tail_x_min_m = -HUGE_VAL;
    out->tail_x_max_m = 0.0;
    out->weight_max_n = HUGE_VAL;
    if (!(xm > 0.0)) {
        out->tail_x_min_m = out->tail_x_max_m = out->weight_max_n = 0.0;
        return;
    }
    /* Tail share x_m / (x_m - x_t) < a and main share -x_t / (x_m - x_t) < b. */
    const double a = tail_cap / w, b = main_cap / w;
    if (a < 1.0) out->tail_x_max_m = xm * (1.0 - 1.0 / a);
    if (b < 1.0) out->tail_x_min_m = -b * xm / (1.0 - b);
    if (xt < 0.0) out->weight_max_n = fmin(tail_cap * (xm - xt) / xm, main_cap * (xm - xt) / -xt);
}

double heli_collective_position(const heli_params *p, double collective_rad)
{
    return (collective_rad - p->collective_min_rad) /
           (p->collective_max_rad - p->collective_min_rad);
}

double heli_cyclic_position(const heli_params *p, double cyclic_rad)
{
    return 2.0 * (cyclic_rad - p->cyclic_min_rad) / (p->cyclic_max_rad - p->cyclic_min_rad) - 1.0;
}

double heli_collective_rad(const heli_params *p, double lever_position)
{
    return p->collective_min_rad + lever_position * (p->collective_max_rad - p->collective_min_rad);
}

double heli_cyclic_rad(const heli_params *p, double stick_position)
{
    return p->cyclic_min_rad +
           0.5 * (stick_position + 1.0) * (p->cyclic_max_rad - p->cyclic_min_rad);
}
