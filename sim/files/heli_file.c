/* heli_file.c: the helicopter file's field table, loader and checks. */
#include "sim/files/heli_file.h"
#include "sim/files/json_doc.h"
#include "sim/model/units.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG UNITS_RAD_PER_DEG
#define RPM UNITS_RADPS_PER_RPM

// clang-format off
#define FIELD(sec, name, member, to_si, lo, hi, unit) \
    {sec, name, #member, offsetof(heli_params, member), false, to_si, lo, hi, unit, false, 0.0}
#define OPTIONAL(sec, name, member, to_si, lo, hi, unit, def) \
    {sec, name, #member, offsetof(heli_params, member), false, to_si, lo, hi, unit, true, def}
// clang-format on

/* The ranges are wide enough for any single-rotor helicopter and stay inside
 * heli_params_check's physical limits, so that every accepted file passes it. */
static const heli_file_field fields[] = {
    FIELD("mass", "mass_kg", mass_kg, 1.0, 100.0, 50000.0, "kg"),
    FIELD("mass", "pitch_inertia_kg_m2", pitch_inertia_kg_m2, 1.0, 10.0, 1.0e6, "kg m^2"),

    FIELD("rotor", "rotor_radius_m", rotor_radius_m, 1.0, 1.0, 30.0, "m"),
    FIELD("rotor", "blade_chord_m", blade_chord_m, 1.0, 0.05, 2.0, "m"),
    {"rotor", "blade_count", "blade_count", offsetof(heli_params, blade_count), true, 1.0, 2.0, 8.0,
     "", false, 0.0},
    FIELD("rotor", "rotor_speed_rpm", rotor_speed_rad_s, RPM, 50.0, 1000.0, "rpm"),
    FIELD("rotor", "rotor_inertia_kg_m2", rotor_inertia_kg_m2, 1.0, 1.0, 1.0e6, "kg m^2"),
    FIELD("rotor", "lift_slope_per_rad", lift_slope_per_rad, 1.0, 2.0, 7.0, "1/rad"),
    FIELD("rotor", "tip_loss_factor", tip_loss_factor, 1.0, 0.85, 1.0, ""),
    FIELD("rotor", "blade_twist_deg", blade_twist_rad, DEG, -25.0, -1.0, "deg"),
    FIELD("rotor", "profile_drag_coeff", profile_drag_coeff, 1.0, 0.004, 0.05, ""),
    FIELD("rotor", "stall_drag_coeff", stall_drag_coeff, 1.0, 0.02, 2.0, ""),
    FIELD("rotor", "stall_angle_deg", stall_angle_rad, DEG, 5.0, 25.0, "deg"),
    FIELD("rotor", "stall_lift_factor", stall_lift_factor, 1.0, 0.0, 0.95, ""),
    FIELD("rotor", "hinge_offset_ratio", hinge_offset_ratio, 1.0, 0.0, 0.15, ""),
    FIELD("rotor", "blade_mass_kg", blade_mass_kg, 1.0, 0.5, 1000.0, "kg"),
    FIELD("rotor", "blade_cg_ratio", blade_cg_ratio, 1.0, 0.1, 0.9, ""),
    FIELD("rotor", "flap_inertia_kg_m2", flap_inertia_kg_m2, 1.0, 0.1, 1.0e5, "kg m^2"),
    FIELD("rotor", "flap_spring_n_m_per_rad", flap_spring_n_m_per_rad, 1.0, 0.0, 1.0e7, "N m/rad"),

    FIELD("geometry", "hub_aft_of_cg_m", hub_aft_of_cg_m, 1.0, -2.0, 2.0, "m"),
    FIELD("geometry", "hub_above_cg_m", hub_above_cg_m, 1.0, 0.0, 5.0, "m"),
    FIELD("geometry", "shaft_tilt_deg", shaft_tilt_rad, DEG, -10.0, 15.0, "deg"),

    FIELD("stabilizer", "stab_area_m2", stab_area_m2, 1.0, 0.0, 20.0, "m^2"),
    FIELD("stabilizer", "stab_lift_slope_per_rad", stab_lift_slope_per_rad, 1.0, 0.0, 7.0, "1/rad"),
    FIELD("stabilizer", "stab_stall_deg", stab_stall_rad, DEG, 5.0, 30.0, "deg"),
    FIELD("stabilizer", "stab_incidence_deg", stab_incidence_rad, DEG, -20.0, 20.0, "deg"),
    FIELD("stabilizer", "stab_aft_of_cg_m", stab_aft_of_cg_m, 1.0, 0.0, 30.0, "m"),

    FIELD("fuselage", "fuselage_drag_area_m2", fuselage_drag_area_m2, 1.0, 0.0, 20.0, "m^2"),

    FIELD("limits", "collective_min_deg", collective_min_rad, DEG, -10.0, 20.0, "deg"),
    FIELD("limits", "collective_max_deg", collective_max_rad, DEG, 0.0, 30.0, "deg"),
    FIELD("limits", "cyclic_min_deg", cyclic_min_rad, DEG, -30.0, 0.0, "deg"),
    FIELD("limits", "cyclic_max_deg", cyclic_max_rad, DEG, 0.0, 30.0, "deg"),
    FIELD("limits", "blade_aoa_max_deg", blade_aoa_max_rad, DEG, 5.0, 25.0, "deg"),
    FIELD("limits", "load_factor_max", load_factor_max, 1.0, 1.05, 4.0, ""),
    FIELD("limits", "pitch_min_deg", pitch_min_rad, DEG, -60.0, 0.0, "deg"),
    FIELD("limits", "pitch_max_deg", pitch_max_rad, DEG, 0.0, 60.0, "deg"),
    FIELD("limits", "rotor_speed_min_ratio", rotor_speed_min_ratio, 1.0, 0.5, 0.99, ""),
    FIELD("limits", "rotor_speed_max_ratio", rotor_speed_max_ratio, 1.0, 1.01, 1.5, ""),
    FIELD("limits", "collective_rate_max_deg_s", collective_rate_max_rad_s, DEG, 0.0, 200.0,
          "deg/s"),
    FIELD("limits", "cyclic_rate_max_deg_s", cyclic_rate_max_rad_s, DEG, 0.0, 200.0, "deg/s"),

    FIELD("engine", "engine_power_max_w", engine_power_max_w, 1.0, 1.0e3, 2.0e7, "W"),
    FIELD("engine", "engine_spooldown_s", engine_spooldown_s, 1.0, 0.0, 30.0, "s"),
    FIELD("engine", "governor_kp_n_m_s", governor_kp_n_m_s, 1.0, 0.0, 1.0e8, "N m s/rad"),
    FIELD("engine", "governor_ki_n_m", governor_ki_n_m, 1.0, 0.0, 1.0e8, "N m/rad"),

    FIELD("landing_gear", "main_gear_x_m", main_gear_x_m, 1.0, 0.0, 5.0, "m"),
    FIELD("landing_gear", "main_gear_z_m", main_gear_z_m, 1.0, 0.1, 5.0, "m"),
    FIELD("landing_gear", "main_gear_track_m", main_gear_track_m, 1.0, 0.0, 10.0, "m"),
    FIELD("landing_gear", "main_wheel_radius_m", main_wheel_radius_m, 1.0, 0.05, 1.5, "m"),
    FIELD("landing_gear", "main_gear_stiffness_n_per_m", main_gear_stiffness_n_per_m, 1.0, 1.0e3,
          1.0e8, "N/m"),
    FIELD("landing_gear", "main_gear_damping_n_s_per_m", main_gear_damping_n_s_per_m, 1.0, 0.0,
          1.0e7, "N s/m"),
    FIELD("landing_gear", "tail_gear_x_m", tail_gear_x_m, 1.0, -30.0, 0.0, "m"),
    FIELD("landing_gear", "tail_gear_z_m", tail_gear_z_m, 1.0, 0.1, 5.0, "m"),
    FIELD("landing_gear", "tail_wheel_radius_m", tail_wheel_radius_m, 1.0, 0.05, 1.5, "m"),
    FIELD("landing_gear", "tail_gear_stiffness_n_per_m", tail_gear_stiffness_n_per_m, 1.0, 1.0e3,
          1.0e8, "N/m"),
    FIELD("landing_gear", "tail_gear_damping_n_s_per_m", tail_gear_damping_n_s_per_m, 1.0, 0.0,
          1.0e7, "N s/m"),
    FIELD("landing_gear", "wheel_friction_coeff", wheel_friction_coeff, 1.0, 0.0, 1.5, ""),

    FIELD("touchdown", "touchdown_u_max_mps", touchdown_u_max_mps, 1.0, 0.5, 50.0, "m/s"),
    FIELD("touchdown", "touchdown_w_max_mps", touchdown_w_max_mps, 1.0, 0.3, 20.0, "m/s"),
    FIELD("touchdown", "touchdown_crash_factor", touchdown_crash_factor, 1.0, 1.1, 10.0, ""),
    FIELD("touchdown", "touchdown_pitch_min_deg", touchdown_pitch_min_rad, DEG, -45.0, 0.0, "deg"),
    FIELD("touchdown", "touchdown_pitch_max_deg", touchdown_pitch_max_rad, DEG, 0.0, 45.0, "deg"),
    FIELD("touchdown", "touchdown_rotor_min_ratio", touchdown_rotor_min_ratio, 1.0, 0.3, 0.99, ""),

    /* Optional: the low-rotor warning and the sound (docs/audio.md). The defaults are the
     * S-58's (heli_params_s58); test_heli_file checks that they agree. The horn's range is
     * MIL-STD-1472's for audio warnings (200 to 5000 Hz). */
    OPTIONAL("warnings", "low_rotor_warning_ratio", low_rotor_warning_ratio, 1.0, 0.5, 0.99, "",
             0.95),
    OPTIONAL("warnings", "low_rotor_hysteresis_ratio", low_rotor_hysteresis_ratio, 1.0, 0.0, 0.1,
             "", 0.02),
    OPTIONAL("warnings", "low_rotor_horn_hz", sound.horn_hz, 1.0, 200.0, 5000.0, "Hz", 1150.0),
    OPTIONAL("warnings", "low_rotor_horn_level_dbfs", sound.horn_level_dbfs, 1.0, -60.0, 0.0,
             "dBFS", -18.0),
    OPTIONAL("sound", "tail_rotor_gear_ratio", sound.tail_rotor_gear_ratio, 1.0, 1.0, 10.0, "",
             4.6),
    {"sound", "tail_rotor_blade_count", "sound.tail_rotor_blade_count",
     offsetof(heli_params, sound.tail_rotor_blade_count), true, 1.0, 2.0, 8.0, "", true, 4.0},
    OPTIONAL("sound", "engine_gear_ratio", sound.engine_gear_ratio, 1.0, 1.0, 100.0, "", 11.72),
    OPTIONAL("sound", "engine_firings_per_rev", sound.engine_firings_per_rev, 1.0, 0.5, 12.0, "",
             4.5),
    OPTIONAL("sound", "rotor_level_dbfs", sound.rotor_level_dbfs, 1.0, -60.0, 0.0, "dBFS", -12.0),
    OPTIONAL("sound", "blade_slap_level_dbfs", sound.blade_slap_level_dbfs, 1.0, -60.0, 0.0, "dBFS",
             -14.0),
    OPTIONAL("sound", "tail_rotor_level_dbfs", sound.tail_rotor_level_dbfs, 1.0, -60.0, 0.0, "dBFS",
             -26.0),
    OPTIONAL("sound", "engine_level_dbfs", sound.engine_level_dbfs, 1.0, -60.0, 0.0, "dBFS", -14.0),
    OPTIONAL("sound", "wind_level_dbfs", sound.wind_level_dbfs, 1.0, -60.0, 0.0, "dBFS", -24.0),
    OPTIONAL("sound", "touchdown_level_dbfs", sound.touchdown_level_dbfs, 1.0, -60.0, 0.0, "dBFS",
             -6.0),
    OPTIONAL("sound", "crash_level_dbfs", sound.crash_level_dbfs, 1.0, -60.0, 0.0, "dBFS", -3.0),

    /* ---- The throttle and the power recovery (sim/model/drivetrain.h) ----------------------
     * Optional fields of the "engine" section, the S-58's by default (heli_params_s58). The
     * spool-up is any engine's from a piston's second to a turbine's several; the idle at most
     * 90 % of the rotor's nominal speed, so that the needles split at idle. */
    OPTIONAL("engine", "engine_spoolup_s", engine_spoolup_s, 1.0, 0.0, 30.0, "s", 1.0),
    OPTIONAL("engine", "engine_idle_ratio", engine_idle_ratio, 1.0, 0.0, 0.9, "", 0.4),
    /* ---- end of the throttle's fields -------------------------------------------------------- */

    /* ---- Skids: the section a skid helicopter has instead of landing_gear (exactly one of the
     * two; heli.h's heli_skids). Required within it. ---- */
    FIELD("skids", "skid_front_x_m", skids.front_x_m, 1.0, 0.0, 5.0, "m"),
    FIELD("skids", "skid_rear_x_m", skids.rear_x_m, 1.0, -10.0, 0.0, "m"),
    FIELD("skids", "skid_z_m", skids.z_m, 1.0, 0.1, 5.0, "m"),
    FIELD("skids", "skid_track_m", skids.track_m, 1.0, 0.0, 10.0, "m"),
    FIELD("skids", "skid_tube_radius_m", skids.tube_radius_m, 1.0, 0.01, 0.5, "m"),
    FIELD("skids", "skid_stiffness_n_per_m", skids.stiffness_n_per_m, 1.0, 1.0e3, 1.0e8, "N/m"),
    FIELD("skids", "skid_damping_n_s_per_m", skids.damping_n_s_per_m, 1.0, 0.0, 1.0e7, "N s/m"),
    FIELD("skids", "skid_friction_coeff", skids.friction_coeff, 1.0, 0.0, 1.5, ""),
    FIELD("skids", "tail_guard_x_m", skids.guard_x_m, 1.0, -30.0, 0.0, "m"),
    FIELD("skids", "tail_guard_z_m", skids.guard_z_m, 1.0, -5.0, 5.0, "m"),

    /* ---- Look: how the helicopter is drawn (heli.h's heli_look). The section is optional
     * (absent: the S-58's loft); its "style" string picks the style, and the lengths below
     * are required with "bubble" and refused with "s58" (look_parse). ---- */
    FIELD("look", "cabin_front_x_m", look.cabin_front_x_m, 1.0, 0.1, 10.0, "m"),
    FIELD("look", "cabin_length_m", look.cabin_length_m, 1.0, 0.3, 20.0, "m"),
    FIELD("look", "cabin_width_m", look.cabin_width_m, 1.0, 0.3, 10.0, "m"),
    FIELD("look", "cabin_height_m", look.cabin_height_m, 1.0, 0.3, 10.0, "m"),
    FIELD("look", "cabin_floor_z_m", look.cabin_floor_z_m, 1.0, -5.0, 5.0, "m"),
    FIELD("look", "tail_boom_radius_m", look.tail_boom_radius_m, 1.0, 0.02, 2.0, "m"),
    FIELD("look", "tail_rotor_x_m", look.tail_rotor_x_m, 1.0, -30.0, 0.0, "m"),
    FIELD("look", "tail_rotor_z_m", look.tail_rotor_z_m, 1.0, -10.0, 5.0, "m"),
    FIELD("look", "tail_rotor_radius_m", look.tail_rotor_radius_m, 1.0, 0.1, 5.0, "m"),
};
#undef FIELD
#undef OPTIONAL

#define N_FIELDS (sizeof fields / sizeof fields[0])

static const char *const sections[] = {"mass",   "rotor",  "geometry",     "stabilizer", "fuselage",
                                       "limits", "engine", "landing_gear", "touchdown",  "warnings",
                                       "sound",  "skids",  "look"};
#define N_SECTIONS (sizeof sections / sizeof sections[0])

/* The gear is one of two sections; the look's presence and fields go by its style. */
static bool section_special(const char *section)
{
    return !strcmp(section, "landing_gear") || !strcmp(section, "skids") ||
           !strcmp(section, "look");
}

/* A section may be left out when all its fields are optional. */
static bool section_optional(const char *section)
{
    for (size_t i = 0; i < N_FIELDS; i++)
        if (strcmp(fields[i].section, section) == 0 && !fields[i].optional) return false;
    return true;
}

static void set_member(heli_params *p, const heli_file_field *f, double file_value)
{
    char *member = (char *)p + f->offset;
    if (f->integer) {
        int n = (int)file_value;
        memcpy(member, &n, sizeof n);
    } else {
        double x = file_value * f->to_si;
        memcpy(member, &x, sizeof x);
    }
}

/* Pairs that must be ordered: lower < upper. The later field in the file takes the blame. */
typedef struct ordered_pair {
    const char *lower, *upper;
} ordered_pair;

static const ordered_pair ordered[] = {
    {"rotor.hinge_offset_ratio", "rotor.blade_cg_ratio"},
    {"limits.collective_min_deg", "limits.collective_max_deg"},
    {"limits.cyclic_min_deg", "limits.cyclic_max_deg"},
    {"limits.pitch_min_deg", "limits.pitch_max_deg"},
    {"landing_gear.tail_gear_x_m", "landing_gear.main_gear_x_m"},
    {"touchdown.touchdown_pitch_min_deg", "touchdown.touchdown_pitch_max_deg"},
    /* Skids: the heels behind the toes, the guard behind the heels. */
    {"skids.skid_rear_x_m", "skids.skid_front_x_m"},
    {"skids.tail_guard_x_m", "skids.skid_rear_x_m"},
};

size_t heli_file_field_count(void)
{
    return N_FIELDS;
}

const heli_file_field *heli_file_field_at(size_t i)
{
    return i < N_FIELDS ? &fields[i] : NULL;
}

const heli_file_field *heli_file_field_find(const char *section_dot_name)
{
    for (size_t i = 0; i < N_FIELDS; i++) {
        size_t ns = strlen(fields[i].section);
        if (strncmp(section_dot_name, fields[i].section, ns) == 0 && section_dot_name[ns] == '.' &&
            strcmp(section_dot_name + ns + 1, fields[i].name) == 0)
            return &fields[i];
    }
    return NULL;
}

static size_t field_index(const heli_file_field *f)
{
    return (size_t)(f - fields);
}

static int check_order(const json_doc *d, const double *value, const bool *given)
{
    for (size_t k = 0; k < sizeof ordered / sizeof ordered[0]; k++) {
        const heli_file_field *lo = heli_file_field_find(ordered[k].lower);
        const heli_file_field *hi = heli_file_field_find(ordered[k].upper);
        assert(lo && hi);
        size_t il = field_index(lo), ih = field_index(hi);
        if (!given[il] || !given[ih]) continue; /* a section the file does not have */
        if (value[il] < value[ih]) continue;
        char path[JSON_DOC_PATH_MAX], allowed[160], other[32], bound[32];
        bool blame_upper = json_doc_line(d, ordered[k].upper) >= json_doc_line(d, ordered[k].lower);
        const heli_file_field *f = blame_upper ? hi : lo;
        const char *other_path = blame_upper ? ordered[k].lower : ordered[k].upper;
        snprintf(path, sizeof path, "%s.%s", f->section, f->name);
        snprintf(other, sizeof other, "%.10g", value[blame_upper ? il : ih]);
        const char *u = f->unit[0] ? " " : "";
        if (blame_upper) {
            snprintf(bound, sizeof bound, "%.10g", f->max);
            snprintf(allowed, sizeof allowed, "more than %s and at most %s%s%s", other, bound, u,
                     f->unit);
        } else {
            snprintf(bound, sizeof bound, "%.10g", f->min);
            snprintf(allowed, sizeof allowed, "at least %s and less than %s%s%s", bound, other, u,
                     f->unit);
        }
        return json_doc_error(d, path, allowed, "must be %s (%s %s = %s)", allowed,
                              blame_upper ? "above" : "below", other_path, other);
    }
    return 0;
}

/* The gear at rest (heli_gear_limits_of): the c.g. between the axles, each tyre sinking less
 * than its radius under its static share of the file's mass. */
static int check_gear(const json_doc *d, const heli_params *p)
{
    const heli_file_field *tf = heli_file_field_find("landing_gear.tail_gear_x_m");
    const heli_file_field *mf = heli_file_field_find("landing_gear.main_gear_x_m");
    assert(tf && mf);
    char allowed[160];
    if (!(p->main_gear_x_m > 0.0)) {
        snprintf(allowed, sizeof allowed, "more than 0 and at most %.10g m", mf->max);
        return json_doc_error(d, "landing_gear.main_gear_x_m", allowed,
                              "must be %s: the main wheels must be ahead of the c.g. (the c.g. "
                              "between the axles), or the helicopter cannot rest on its wheels",
                              allowed);
    }
    heli_gear_limits g;
    heli_gear_limits_of(p, &g);
    const double xt = p->tail_gear_x_m, xm = p->main_gear_x_m;
    if (xt > g.tail_x_min_m && xt < g.tail_x_max_m) return 0;
    const double w = p->mass_kg * HELI_G_MPS2;
    if (!(g.tail_x_min_m < g.tail_x_max_m))
        return json_doc_error(d, "landing_gear.tail_gear_x_m",
                              "none for this mass and these struts",
                              "has no position that works (none for this mass and these "
                              "struts): wherever it is, to carry %.0f N the tail wheel (%.10g N/m, "
                              "%.10g m) or the mains (%.10g N/m, "
                              "%.10g m) sink into the ground by more than their radius; stiffen "
                              "the struts or lower mass.mass_kg",
                              w, p->tail_gear_stiffness_n_per_m, p->tail_wheel_radius_m,
                              p->main_gear_stiffness_n_per_m, p->main_wheel_radius_m);
    const double lo = fmax(g.tail_x_min_m, tf->min);
    if (lo > tf->min)
        snprintf(allowed, sizeof allowed, "more than %.6g and less than %.6g m", lo,
                 g.tail_x_max_m);
    else
        snprintf(allowed, sizeof allowed, "at least %.10g and less than %.6g m", lo,
                 g.tail_x_max_m);
    if (!(xt < 0.0))
        return json_doc_error(d, "landing_gear.tail_gear_x_m", allowed,
                              "must be %s: the tail wheel must be behind the c.g. (negative), "
                              "the c.g. between the axles; %s",
                              allowed,
                              xt == 0.0 ? "at 0 it would carry all the weight, the helicopter "
                                          "balanced on it"
                                        : "ahead of it the helicopter would tip back onto its "
                                          "tail");
    if (xt >= g.tail_x_max_m) {
        const double share = xm / (xm - xt);
        return json_doc_error(d, "landing_gear.tail_gear_x_m", allowed,
                              "must be %s: the tail wheel would carry %.0f %% of the weight "
                              "(%.0f N) and sink %.3g m into the ground at %.10g N/m, more than "
                              "its %.10g m radius (the axle underground): move it further aft or "
                              "stiffen it",
                              allowed, 100.0 * share, share * w,
                              share * w / p->tail_gear_stiffness_n_per_m,
                              p->tail_gear_stiffness_n_per_m, p->tail_wheel_radius_m);
    }
    const double share = -xt / (xm - xt);
    return json_doc_error(d, "landing_gear.tail_gear_x_m", allowed,
                          "must be %s: each main wheel would carry %.0f %% of the weight (%.0f N) "
                          "and sink %.3g m into the ground at %.10g N/m, more than its %.10g m "
                          "radius (the axle underground)",
                          allowed, 50.0 * share, 0.5 * share * w,
                          0.5 * share * w / p->main_gear_stiffness_n_per_m,
                          p->main_gear_stiffness_n_per_m, p->main_wheel_radius_m);
}

static int check_notes(const json_doc *d)
{
    const json_t *notes;
    int found = json_doc_get_object(d, d->root, "", "notes", false, &notes);
    if (found <= 0) return found;
    const char *key;
    const json_t *v;
    json_object_foreach((json_t *)notes, key, v)
    {
        char path[JSON_DOC_PATH_MAX];
        json_doc_path(path, sizeof path, "notes", key);
        if (!heli_file_field_find(key) && strcmp(key, "look.style") != 0)
            return json_doc_error(d, path, "\"<section>.<field>\" of a field of this format",
                                  "note for an unknown field: keys are \"<section>.<field>\", "
                                  "e.g. \"rotor.rotor_radius_m\"");
        if (!json_is_string(v) || json_string_length(v) == 0)
            return json_doc_error(d, path, "a non-empty string",
                                  "is %s; must be a non-empty string",
                                  json_is_string(v) ? "empty" : json_doc_type_name(v));
    }
    return 0;
}

/* ---- Skids and look: which gear section the file has, the look's style (their own block). ---- */

#define LOOK_STYLES "\"s58\" or \"bubble\""

/* Exactly one of landing_gear and skids: sets p->gear_kind. */
static int gear_section(const json_doc *d, heli_params *p)
{
    const bool wheels = json_object_get(d->root, "landing_gear") != NULL;
    const bool skids = json_object_get(d->root, "skids") != NULL;
    if (wheels && skids)
        return json_doc_error(d, "skids", "either landing_gear (wheels) or skids",
                              "is given beside landing_gear: a helicopter has either wheels "
                              "(landing_gear) or skids (skids), not both");
    if (!wheels && !skids)
        return json_doc_error(d, "landing_gear", "an object landing_gear (wheels) or skids",
                              "missing: the landing gear is required, as an object "
                              "landing_gear (wheels) or skids");
    p->gear_kind = skids ? HELI_GEAR_SKIDS : HELI_GEAR_WHEELS;
    return 0;
}

/* The look section's style and which of its lengths the file must give: all of them with
 * "bubble", none with "s58" (the S-58's loft scales with the rotor radius). Returns 1 when its
 * lengths are to be read, 0 when not, -1 on error. */
static int look_style(const json_doc *d, const json_t *obj, heli_params *p)
{
    char style[16] = "s58";
    if (json_doc_get_string(d, obj, "look", "style", false, style, sizeof style) < 0) return -1;
    if (!strcmp(style, "s58")) {
        p->look.style = HELI_LOOK_S58;
        for (size_t i = 0; i < N_FIELDS; i++) {
            if (strcmp(fields[i].section, "look") != 0 || !json_object_get(obj, fields[i].name))
                continue;
            char path[JSON_DOC_PATH_MAX];
            json_doc_path(path, sizeof path, "look", fields[i].name);
            return json_doc_error(d, path, "absent with look.style \"s58\"",
                                  "applies to look.style \"bubble\" only: the \"s58\" style "
                                  "is the S-58's loft, scaled with the rotor radius");
        }
        return 0;
    }
    if (!strcmp(style, "bubble")) {
        p->look.style = HELI_LOOK_BUBBLE;
        return 1;
    }
    return json_doc_error(d, "look.style", LOOK_STYLES, "must be %s", LOOK_STYLES);
}

/* The skids at rest (heli_gear_limits_of on their contacts) and the tail-rotor guard off the
 * ground: above the skids' bottoms. */
static int check_skids(const json_doc *d, const heli_params *p)
{
    const heli_skids *k = &p->skids;
    const heli_file_field *ff = heli_file_field_find("skids.skid_front_x_m");
    const heli_file_field *rf = heli_file_field_find("skids.skid_rear_x_m");
    const heli_file_field *gf = heli_file_field_find("skids.tail_guard_z_m");
    assert(ff && rf && gf);
    char allowed[160];
    if (!(k->front_x_m > 0.0)) {
        snprintf(allowed, sizeof allowed, "more than 0 and at most %.10g m", ff->max);
        return json_doc_error(d, "skids.skid_front_x_m", allowed,
                              "must be %s: the skids' front ends must be ahead of the c.g., or "
                              "the helicopter tips forward onto its nose",
                              allowed);
    }
    if (!(k->rear_x_m < 0.0)) {
        snprintf(allowed, sizeof allowed, "at least %.10g and less than 0 m", rf->min);
        return json_doc_error(d, "skids.skid_rear_x_m", allowed,
                              "must be %s: the skids' rear ends must be behind the c.g., or the "
                              "helicopter tips back onto its tail",
                              allowed);
    }
    heli_gear_limits g;
    heli_gear_limits_of(p, &g);
    const double w = p->mass_kg * HELI_G_MPS2, xf = k->front_x_m, xr = k->rear_x_m;
    if (!(xr > g.tail_x_min_m && xr < g.tail_x_max_m)) {
        const bool heels = xr >= g.tail_x_max_m;
        const double share = heels ? xf / (xf - xr) : -xr / (xf - xr);
        snprintf(allowed, sizeof allowed, "more than %.6g and less than %.6g m",
                 fmax(g.tail_x_min_m, rf->min), g.tail_x_max_m);
        return json_doc_error(
            d, "skids.skid_rear_x_m", allowed,
            "must be %s: the skids' %s would carry %.0f %% of the weight (%.0f N) and sink %.3g m "
            "into the ground at 2 x %.10g N/m, more than the tube's %.10g m radius: move them, or "
            "stiffen skids.skid_stiffness_n_per_m",
            allowed, heels ? "rear ends" : "front ends", 100.0 * share, share * w,
            share * w / (2.0 * k->stiffness_n_per_m), k->stiffness_n_per_m, k->tube_radius_m);
    }
    const double bottom = k->z_m + k->tube_radius_m;
    if (!(k->guard_z_m < bottom)) {
        snprintf(allowed, sizeof allowed, "at least %.10g and less than %.6g m", gf->min, bottom);
        return json_doc_error(d, "skids.tail_guard_z_m", allowed,
                              "must be %s: the tail-rotor guard must be above the skids' "
                              "bottoms (skid_z_m + skid_tube_radius_m = %.6g m below the c.g.), "
                              "or it is on the ground at rest",
                              allowed, bottom);
    }
    return 0;
}

/* A bubble's tail rotor behind its cabin (the boom runs from the cabin's back to it). */
static int check_look(const json_doc *d, const heli_params *p)
{
    const heli_look *l = &p->look;
    if (l->style != HELI_LOOK_BUBBLE) return 0;
    const double back = l->cabin_front_x_m - l->cabin_length_m;
    if (l->tail_rotor_x_m < back) return 0;
    const heli_file_field *tf = heli_file_field_find("look.tail_rotor_x_m");
    assert(tf);
    char allowed[160];
    snprintf(allowed, sizeof allowed, "at least %.10g and less than %.6g m", tf->min, back);
    return json_doc_error(d, "look.tail_rotor_x_m", allowed,
                          "must be %s: the tail rotor must be behind the cabin's back "
                          "(look.cabin_front_x_m - look.cabin_length_m = %.6g m), at the tail "
                          "boom's end",
                          allowed, back);
}

static int parse_doc(const json_doc *d, heli_params *p)
{
    memset(p, 0, sizeof *p);
    if (json_doc_check_format(d, HELI_FILE_FORMAT, HELI_FILE_VERSION)) return -1;

    const char *top[N_SECTIONS + 5];
    size_t nt = 0;
    top[nt++] = "format";
    top[nt++] = "format_version";
    top[nt++] = "name";
    for (size_t s = 0; s < N_SECTIONS; s++) top[nt++] = sections[s];
    top[nt++] = "notes";
    top[nt] = NULL;
    if (json_doc_check_keys(d, d->root, "", top)) return -1;
    if (json_doc_get_string(d, d->root, "", "name", true, p->name, sizeof p->name) < 0) return -1;

    double value[N_FIELDS] = {0};
    bool given[N_FIELDS] = {false};
    for (size_t s = 0; s < N_SECTIONS; s++) {
        const char *sec = sections[s];
        const bool special = section_special(sec);
        if (!strcmp(sec, "landing_gear") && gear_section(d, p)) return -1;
        if ((!strcmp(sec, "landing_gear") && p->gear_kind != HELI_GEAR_WHEELS) ||
            (!strcmp(sec, "skids") && p->gear_kind != HELI_GEAR_SKIDS))
            continue; /* the other kind of gear: its members stay zero */
        const json_t *obj = NULL;
        const int found =
            json_doc_get_object(d, d->root, "", sec, !special && !section_optional(sec), &obj);
        if (found < 0) return -1;
        if (found == 0) {
            if (special) continue; /* no look section: the S-58's loft */
            for (size_t i = 0; i < N_FIELDS; i++)
                if (strcmp(fields[i].section, sec) == 0) {
                    value[i] = fields[i].default_value;
                    given[i] = true;
                    set_member(p, &fields[i], value[i]);
                }
            continue;
        }
        const char *names[N_FIELDS + 2];
        size_t nn = 0;
        if (!strcmp(sec, "look")) names[nn++] = "style";
        for (size_t i = 0; i < N_FIELDS; i++)
            if (strcmp(fields[i].section, sec) == 0) names[nn++] = fields[i].name;
        names[nn] = NULL;
        if (json_doc_check_keys(d, obj, sec, names)) return -1;
        if (!strcmp(sec, "look")) {
            const int lengths = look_style(d, obj, p);
            if (lengths < 0) return -1;
            if (!lengths) continue;
        }
        for (size_t i = 0; i < N_FIELDS; i++) {
            const heli_file_field *f = &fields[i];
            if (strcmp(f->section, sec) != 0) continue;
            json_doc_range r = {f->min, f->max, f->unit, f->integer, NULL};
            value[i] = f->default_value;
            if (json_doc_get_number(d, obj, f->section, f->name, &r, !f->optional, &value[i]) < 0)
                return -1;
            given[i] = true;
            set_member(p, f, value[i]);
        }
    }
    if (check_order(d, value, given)) return -1;
    if (p->gear_kind == HELI_GEAR_SKIDS ? check_skids(d, p) : check_gear(d, p)) return -1;
    if (check_look(d, p) || check_notes(d)) return -1;

    const char *bad = heli_params_check(p);
    if (bad)
        return file_error_set(d->err, d->file, 0, bad, NULL, NULL,
                              "the helicopter fails the model's physical check of %s", bad);
    return 0;
}

int heli_file_parse(const char *text, size_t len, const char *file, heli_params *out,
                    file_error *err)
{
    json_doc d;
    if (json_doc_parse(&d, file, text, len, err)) return -1;
    heli_params p;
    int rc = parse_doc(&d, &p);
    json_doc_free(&d);
    if (rc == 0) *out = p;
    return rc;
}

int heli_file_load(const char *path, heli_params *out, file_error *err)
{
    char *text;
    size_t len;
    if (json_doc_read_file(path, &text, &len, err)) return -1;
    int rc = heli_file_parse(text, len, path, out, err);
    free(text);
    return rc;
}
