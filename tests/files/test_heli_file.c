/* test_heli_file.c: scenarios/helicopters/s58.json against heli_params_s58(), the light
 * trainer's r22.json (skids and look), and every kind of bad helicopter file (each numeric field
 * out of range on both sides, wrong type, missing, unknown, duplicate, malformed, wrong format,
 * ordering and notes; the gear sections, the look's style, the skids at rest). The fields of the
 * skids and look sections are tried in r22.json, the others in s58.json. */
#include "files_testkit.h"
#include "testkit.h"

#include <jansson.h>

#include "sim/files/heli_file.h"
#include "sim/model/heli.h"

/* Every member of heli_params, listed by hand (not from the loader's table), so that the
 * comparison also catches a table entry that points at the wrong member. */
// clang-format off
#define HELI_DOUBLES(X) \
    X(mass_kg) X(pitch_inertia_kg_m2) X(rotor_radius_m) X(blade_chord_m) X(rotor_speed_rad_s) \
    X(rotor_inertia_kg_m2) X(lift_slope_per_rad) X(tip_loss_factor) X(blade_twist_rad) \
    X(profile_drag_coeff) X(stall_drag_coeff) X(stall_angle_rad) X(stall_lift_factor) \
    X(hinge_offset_ratio) X(blade_mass_kg) X(blade_cg_ratio) X(flap_inertia_kg_m2) \
    X(flap_spring_n_m_per_rad) X(hub_aft_of_cg_m) X(hub_above_cg_m) X(shaft_tilt_rad) \
    X(stab_area_m2) X(stab_lift_slope_per_rad) X(stab_stall_rad) X(stab_incidence_rad) \
    X(stab_aft_of_cg_m) X(fuselage_drag_area_m2) X(collective_min_rad) X(collective_max_rad) \
    X(cyclic_min_rad) X(cyclic_max_rad) X(blade_aoa_max_rad) X(load_factor_max) X(pitch_min_rad) \
    X(pitch_max_rad) X(rotor_speed_min_ratio) X(rotor_speed_max_ratio) X(collective_rate_max_rad_s) X(cyclic_rate_max_rad_s) X(engine_power_max_w) \
    X(engine_spooldown_s) X(governor_kp_n_m_s) X(governor_ki_n_m) X(engine_spoolup_s) \
    X(engine_idle_ratio) X(main_gear_x_m) \
    X(main_gear_z_m) X(main_gear_track_m) X(main_wheel_radius_m) X(main_gear_stiffness_n_per_m) \
    X(main_gear_damping_n_s_per_m) X(tail_gear_x_m) X(tail_gear_z_m) X(tail_wheel_radius_m) \
    X(tail_gear_stiffness_n_per_m) X(tail_gear_damping_n_s_per_m) X(wheel_friction_coeff) \
    X(touchdown_u_max_mps) X(touchdown_w_max_mps) X(touchdown_crash_factor) \
    X(touchdown_pitch_min_rad) X(touchdown_pitch_max_rad) X(touchdown_rotor_min_ratio) \
    X(low_rotor_warning_ratio) X(low_rotor_hysteresis_ratio) X(sound.tail_rotor_gear_ratio) \
    X(sound.engine_gear_ratio) X(sound.engine_firings_per_rev) X(sound.horn_hz) \
    X(sound.horn_level_dbfs) X(sound.rotor_level_dbfs) X(sound.blade_slap_level_dbfs) \
    X(sound.tail_rotor_level_dbfs) X(sound.engine_level_dbfs) X(sound.wind_level_dbfs) \
    X(sound.touchdown_level_dbfs) X(sound.crash_level_dbfs) \
    X(skids.front_x_m) X(skids.rear_x_m) X(skids.z_m) X(skids.track_m) X(skids.tube_radius_m) \
    X(skids.stiffness_n_per_m) X(skids.damping_n_s_per_m) X(skids.friction_coeff) \
    X(skids.guard_x_m) X(skids.guard_z_m) \
    X(look.cabin_front_x_m) X(look.cabin_length_m) X(look.cabin_width_m) X(look.cabin_height_m) \
    X(look.cabin_floor_z_m) X(look.tail_boom_radius_m) X(look.tail_rotor_x_m) \
    X(look.tail_rotor_z_m) X(look.tail_rotor_radius_m)
#define HELI_INTS(X) X(blade_count) X(sound.tail_rotor_blade_count)
/* Set by which sections the file has and by look.style, not by a numeric field. */
#define HELI_ENUMS(X) X(gear_kind) X(look.style)
// clang-format on

typedef struct member {
    const char *name;
    size_t offset;
} member;

#define MEMBER(m) {#m, offsetof(heli_params, m)},
static const member doubles[] = {HELI_DOUBLES(MEMBER)};
static const member ints[] = {HELI_INTS(MEMBER)};
static const member enums[] = {HELI_ENUMS(MEMBER)};
#undef MEMBER
#define N_DOUBLES (sizeof doubles / sizeof doubles[0])
#define N_INTS    (sizeof ints / sizeof ints[0])
#define N_ENUMS   (sizeof enums / sizeof enums[0])

static int member_int(const heli_params *p, size_t offset)
{
    int n;
    memcpy(&n, (const char *)p + offset, sizeof n);
    return n;
}

static double member_value(const heli_params *p, size_t offset)
{
    double x;
    memcpy(&x, (const char *)p + offset, sizeof x);
    return x;
}

/* Shared state of this test process: the temp dir and the pristine s58.json and r22.json. */
typedef struct fixture {
    char *dir;
    char *bad_path;
    char *s58_path;
    char *s58_text;
    char *r22_path;
    char *r22_text;
    heli_params r22; /* r22.json as loaded */
} fixture;

/* The sections only the light trainer's file has. */
static bool trainer_section(const char *section)
{
    return !strcmp(section, "skids") || !strcmp(section, "look");
}

/* The file a field is tried in: r22.json for the skids and look sections, else s58.json. */
static const char *base_text(const fixture *fx, const heli_file_field *f)
{
    return trainer_section(f->section) ? fx->r22_text : fx->s58_text;
}

static void base_params(const fixture *fx, const heli_file_field *f, heli_params *p)
{
    if (trainer_section(f->section))
        *p = fx->r22;
    else
        heli_params_s58(p);
}

static int load_text(const fixture *fx, const char *text, heli_params *p, file_error *e)
{
    tk_write(fx->bad_path, text);
    file_error_clear(e);
    return heli_file_load(fx->bad_path, p, e);
}

/* Loads text and checks the error: its field, line, that the message contains `in_message` and,
 * for range errors, that `allowed` is the allowed range and the message states it. */
static void expect_error(const fixture *fx, const char *what, const char *text, const char *field,
                         int line, const char *in_message, const char *allowed)
{
    heli_params p;
    heli_params_s58(&p);
    const heli_params before = p;
    file_error e;
    int rc = load_text(fx, text, &p, &e);
    char buf[2048];
    file_error_format(&e, buf, sizeof buf);
    CHECK_MSG(rc == -1, "%s: loaded without error", what);
    CHECK_MSG(memcmp(&p, &before, sizeof p) == 0, "%s: output changed on error", what);
    CHECK_MSG(strcmp(e.file, fx->bad_path) == 0, "%s: file '%s'", what, e.file);
    CHECK_MSG(strcmp(e.field, field ? field : "") == 0, "%s: field '%s', expected '%s' [%s]", what,
              e.field, field ? field : "", buf);
    CHECK_MSG(e.line == line, "%s: line %d, expected %d [%s]", what, e.line, line, buf);
    if (in_message)
        CHECK_MSG(strstr(e.message, in_message) != NULL, "%s: message lacks '%s' [%s]", what,
                  in_message, buf);
    if (allowed) {
        CHECK_MSG(strcmp(e.allowed, allowed) == 0, "%s: allowed '%s', expected '%s'", what,
                  e.allowed, allowed);
        CHECK_MSG(strstr(e.message, allowed) != NULL, "%s: message lacks the range '%s' [%s]", what,
                  allowed, buf);
    }
    char head[1200];
    snprintf(head, sizeof head, "%s:%d: ", fx->bad_path, line);
    if (line > 0) CHECK_MSG(strncmp(buf, head, strlen(head)) == 0, "%s: formatted '%s'", what, buf);
}

static void range_text(const heli_file_field *f, char *out, size_t size)
{
    snprintf(out, size, "%.10g to %.10g%s%s", f->min, f->max, f->unit[0] ? " " : "", f->unit);
}

static const char *key_of(const heli_file_field *f, char *k, size_t size)
{
    snprintf(k, size, "\"%s\":", f->name);
    return k;
}

FX_TEST(s58_file_equals_heli_params_s58)
{
    heli_params ref, got;
    heli_params_s58(&ref);
    memset(&got, 0xA5, sizeof got);
    file_error e;
    int rc = heli_file_load(fx->s58_path, &got, &e);
    char buf[2048];
    CHECK_MSG(rc == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK_STR(got.name, ref.name);
    for (size_t i = 0; i < N_INTS; i++)
        CHECK_MSG(member_int(&got, ints[i].offset) == member_int(&ref, ints[i].offset), "%s",
                  ints[i].name);
    /* The file holds decimal values in degrees and rpm; the conversion and the shortest
     * round-trip decimals of values like 0.305/8.534 agree to the last bit or two, so 1e-12
     * relative is far below any physical meaning and still catches a wrong digit. */
    for (size_t i = 0; i < N_DOUBLES; i++) {
        double a = member_value(&got, doubles[i].offset), b = member_value(&ref, doubles[i].offset);
        CHECK_MSG(a == b || fabs(a - b) <= 1e-12 * fabs(b), "%s = %.17g, heli_params_s58 %.17g",
                  doubles[i].name, a, b);
    }
    CHECK(heli_params_check(&got) == NULL);
}

FX_TEST(table_covers_every_member)
{
    /* heli_params = name, 96 doubles, two ints and two enums (each with its padding). If a
     * member is added to heli.h, this fails until the file format (and this list) carry it.
     * The enums are the gear's kind (which section the file has) and the look's style (its
     * string): no numeric field of the table. */
    const size_t covered =
        HELI_NAME_MAX + N_DOUBLES * sizeof(double) + (N_INTS + N_ENUMS) * sizeof(double);
    CHECK_MSG(sizeof(heli_params) == covered, "heli_params has %zu bytes; the file covers %zu",
              sizeof(heli_params), covered);
    CHECK(N_DOUBLES == 96);
    CHECK(heli_file_field_count() == N_DOUBLES + N_INTS);
    for (size_t i = 0; i < heli_file_field_count(); i++) {
        const heli_file_field *f = heli_file_field_at(i);
        CHECK(f->min < f->max);
        CHECK(f->to_si > 0.0);
        char full[160];
        snprintf(full, sizeof full, "%s.%s", f->section, f->name);
        CHECK_MSG(heli_file_field_find(full) == f, "%s", full);
        for (size_t j = 0; j < i; j++) {
            const heli_file_field *g = heli_file_field_at(j);
            CHECK_MSG(strcmp(f->name, g->name) != 0, "name %s twice", f->name);
            CHECK_MSG(f->offset != g->offset, "%s and %s set the same member", f->name, g->name);
        }
        bool listed = false;
        for (size_t k = 0; k < N_DOUBLES; k++)
            if (!f->integer && strcmp(doubles[k].name, f->param) == 0 &&
                doubles[k].offset == f->offset)
                listed = true;
        for (size_t k = 0; k < N_INTS; k++)
            if (f->integer && strcmp(ints[k].name, f->param) == 0 && ints[k].offset == f->offset)
                listed = true;
        if (f->optional)
            CHECK_MSG(f->default_value >= f->min && f->default_value <= f->max, "%s default",
                      f->name);
        CHECK_MSG(listed, "%s -> %s is not a member at its offset", f->name, f->param);
    }
    CHECK(heli_file_field_at(heli_file_field_count()) == NULL);
    CHECK(heli_file_field_find("rotor.no_such") == NULL);
    CHECK(heli_file_field_find("rotor_radius_m") == NULL);
}

/* Every field of the sections the file has carries a note (its basis), and nothing else. */
static void notes_cover_the_file(const char *text, const char *which)
{
    json_error_t je;
    json_t *root = json_loads(text, 0, &je);
    json_t *notes = json_object_get(root, "notes");
    CHECK(json_is_object(notes));
    size_t expected = 0;
    for (size_t i = 0; i < heli_file_field_count(); i++) {
        const heli_file_field *f = heli_file_field_at(i);
        if (!json_object_get(root, f->section)) continue;
        expected++;
        char key[160];
        snprintf(key, sizeof key, "%s.%s", f->section, f->name);
        const json_t *n = json_object_get(notes, key);
        CHECK_MSG(json_is_string(n) && json_string_length(n) > 10, "%s: no note for %s", which,
                  key);
    }
    if (json_object_get(root, "look")) {
        expected++;
        CHECK_MSG(json_is_string(json_object_get(notes, "look.style")), "%s: no look.style note",
                  which);
    }
    CHECK_MSG(json_object_size(notes) == expected, "%s: %zu notes for %zu fields", which,
              json_object_size(notes), expected);
    json_decref(root);
}

FX_TEST(s58_has_a_note_for_every_field)
{
    notes_cover_the_file(fx->s58_text, "s58.json");
}

FX_TEST(r22_has_a_note_for_every_field)
{
    /* And each says where its value comes from: one of the statuses of the source notes. */
    notes_cover_the_file(fx->r22_text, "r22.json");
    json_error_t je;
    json_t *root = json_loads(fx->r22_text, 0, &je);
    const char *key;
    json_t *v;
    static const char *const statuses[] = {"PRIMARY",      "SECONDARY", "SIM-FILE",
                                           "DERIVED",      "ESTIMATE",  "autorot choice",
                                           "the Lycoming", "the bubble"};
    json_object_foreach(json_object_get(root, "notes"), key, v)
    {
        bool sourced = false;
        for (size_t i = 0; i < sizeof statuses / sizeof statuses[0]; i++)
            sourced |= strstr(json_string_value(v), statuses[i]) == json_string_value(v);
        CHECK_MSG(sourced, "r22.json note %s does not start with its status", key);
    }
    json_decref(root);
}

FX_TEST(r22_loads_as_a_skid_trainer)
{
    /* The file's values reach the members, and the contacts follow from them: toes and heels
     * at the tube's centre line, each twice a skid end's spring, the guard as stiff as the
     * heels with its lowest point 0.25 m below the c.g. */
    const heli_params *p = &fx->r22;
    CHECK(heli_params_check(p) == NULL);
    CHECK(p->gear_kind == HELI_GEAR_SKIDS && p->look.style == HELI_LOOK_BUBBLE);
    CHECK(p->blade_count == 2 && p->hinge_offset_ratio == 0.0);
    CHECK(p->main_gear_x_m == 0.0 && p->tail_gear_x_m == 0.0); /* the wheels' block unused */
    heli_contact c[HELI_CONTACTS_MAX];
    CHECK(heli_gear_contacts(p, c) == 3);
    CHECK(c[HELI_CONTACT_MAIN].x_m == 1.415 && c[HELI_CONTACT_TAIL].x_m == -0.585);
    CHECK(c[HELI_CONTACT_MAIN].z_m == 0.983 && c[HELI_CONTACT_TAIL].radius_m == 0.025);
    CHECK(c[HELI_CONTACT_TAIL].stiffness_n_per_m == 220000.0);
    CHECK_NEAR(c[HELI_CONTACT_GUARD].z_m + c[HELI_CONTACT_GUARD].radius_m, 0.25, 1e-15);
    CHECK(heli_gear_friction_coeff(p) == 0.4);
    CHECK_STR(heli_contact_name(p, HELI_CONTACT_GUARD), "tail-rotor guard");
    /* The S-58's contacts are its wheels, exactly as the world always built them. */
    heli_params s;
    heli_params_s58(&s);
    CHECK(heli_gear_contacts(&s, c) == 2);
    CHECK(c[0].x_m == s.main_gear_x_m &&
          c[0].stiffness_n_per_m == 2.0 * s.main_gear_stiffness_n_per_m);
    CHECK(c[1].x_m == s.tail_gear_x_m && c[1].damping_n_s_per_m == s.tail_gear_damping_n_s_per_m);
    CHECK_STR(heli_contact_name(&s, HELI_CONTACT_TAIL), "tail wheel");
}

FX_TEST(every_field_sets_its_member)
{
    /* Change one field at a time to another in-range value: exactly that member changes. */
    for (size_t i = 0; i < heli_file_field_count(); i++) {
        const heli_file_field *f = heli_file_field_at(i);
        heli_params ref;
        base_params(fx, f, &ref);
        double v = f->integer ? 3.0 : f->min + 0.37 * (f->max - f->min);
        /* The S-58's gear carries up to 10931 kg at rest (its tail wheel sinks to its radius
         * beyond, heli_gear_limits_of), less than 37 % of the way to 50000 kg. */
        if (!strcmp(f->name, "mass_kg")) v = 7000.0;
        /* The R22's heels stay ahead of its guard (-4.555 m), its cabin ahead of its tail rotor
         * (-4.495 m: the cabin's back at 1.5 m less its length). */
        if (!strcmp(f->name, "skid_rear_x_m")) v = -1.0;
        if (!strcmp(f->name, "cabin_length_m")) v = 3.0;
        char value[64];
        snprintf(value, sizeof value, "%.17g", v);
        char *text = tk_set(base_text(fx, f), f->name, value);
        heli_params p;
        file_error e;
        char buf[2048];
        int rc = load_text(fx, text, &p, &e);
        CHECK_MSG(rc == 0, "%s = %s: %s", f->name, value, file_error_format(&e, buf, sizeof buf));
        if (rc == 0) {
            int changed = 0;
            for (size_t k = 0; k < N_DOUBLES; k++) {
                double a = member_value(&p, doubles[k].offset);
                double b = member_value(&ref, doubles[k].offset);
                if (a == b) continue;
                changed++;
                CHECK_MSG(strcmp(doubles[k].name, f->param) == 0, "%s changed %s", f->name,
                          doubles[k].name);
                CHECK_MSG(fabs(a - v * f->to_si) <= 1e-12 * fabs(v * f->to_si), "%s: %.17g",
                          f->name, a);
            }
            for (size_t k = 0; k < N_INTS; k++) {
                int a = member_int(&p, ints[k].offset), b = member_int(&ref, ints[k].offset);
                if (a == b) continue;
                changed++;
                CHECK_MSG(strcmp(ints[k].name, f->param) == 0 && a == 3, "%s changed %s to %d",
                          f->name, ints[k].name, a);
            }
            CHECK_MSG(changed == 1, "%s changed %d members", f->name, changed);
        }
        free(text);
    }
}

FX_TEST(every_field_out_of_range)
{
    for (size_t i = 0; i < heli_file_field_count(); i++) {
        const heli_file_field *f = heli_file_field_at(i);
        char allowed[128];
        range_text(f, allowed, sizeof allowed);
        double bad[2] = {f->integer ? f->min - 1 : f->min - 0.5 * fmax(1.0, fabs(f->min)),
                         f->integer ? f->max + 1 : f->max + 0.5 * fmax(1.0, fabs(f->max))};
        for (int side = 0; side < 2; side++) {
            char value[64], what[200], field[160], key[160];
            snprintf(value, sizeof value, "%.10g", bad[side]);
            snprintf(what, sizeof what, "%s = %s", f->name, value);
            snprintf(field, sizeof field, "%s.%s", f->section, f->name);
            char *text = tk_set(base_text(fx, f), f->name, value);
            expect_error(fx, what, text, field, tk_line_of(text, key_of(f, key, sizeof key)),
                         "must be", allowed);
            file_error e;
            heli_params p;
            load_text(fx, text, &p, &e);
            CHECK_MSG(strcmp(e.value, value) == 0, "%s: value '%s'", what, e.value);
            free(text);
        }
    }
}

FX_TEST(every_field_wrong_type_and_missing)
{
    for (size_t i = 0; i < heli_file_field_count(); i++) {
        const heli_file_field *f = heli_file_field_at(i);
        char allowed[128], field[160], what[200], section_key[64], key[160];
        range_text(f, allowed, sizeof allowed);
        snprintf(field, sizeof field, "%s.%s", f->section, f->name);
        snprintf(section_key, sizeof section_key, "\"%s\": {", f->section);

        snprintf(what, sizeof what, "%s as a string", f->name);
        char *text = tk_set(base_text(fx, f), f->name, "\"8.5\"");
        expect_error(fx, what, text, field, tk_line_of(text, key_of(f, key, sizeof key)),
                     "is a string", allowed);
        free(text);

        /* A missing field is reported on the line of its section; an optional one takes its
         * default (the S-58's, so the whole helicopter stays heli_params_s58). */
        snprintf(what, sizeof what, "%s missing", f->name);
        text = tk_drop(base_text(fx, f), f->name);
        if (f->optional) {
            heli_params p, ref;
            heli_params_s58(&ref);
            file_error e;
            char buf[2048];
            CHECK_MSG(load_text(fx, text, &p, &e) == 0, "%s: %s", what,
                      file_error_format(&e, buf, sizeof buf));
            CHECK_MSG(memcmp(&p, &ref, sizeof p) == 0, "%s: not the S-58's default", what);
        } else {
            expect_error(fx, what, text, field, tk_line_of(text, section_key), "missing", allowed);
        }
        free(text);
    }
}

FX_TEST(other_wrong_types)
{
    const char *values[] = {"null", "true", "[1]", "{}", "\"\""};
    const char *kinds[] = {"is null", "is true", "is an array", "is an object", "is a string"};
    for (size_t i = 0; i < sizeof values / sizeof values[0]; i++) {
        char *text = tk_set(fx->s58_text, "rotor_radius_m", values[i]);
        expect_error(fx, values[i], text, "rotor.rotor_radius_m",
                     tk_line_of(text, "\"rotor_radius_m\":"), kinds[i], "1 to 30 m");
        free(text);
    }
    char *text = tk_set(fx->s58_text, "blade_count", "4.5");
    expect_error(fx, "blade_count 4.5", text, "rotor.blade_count",
                 tk_line_of(text, "\"blade_count\":"), "whole number", "2 to 8");
    free(text);
    const char *b = strstr(fx->s58_text, "\"rotor\": {"), *e = strstr(fx->s58_text, "\"geometry\"");
    text = tk_splice(fx->s58_text, (size_t)(b - fx->s58_text), (size_t)(e - fx->s58_text),
                     "\"rotor\": [1, 2],\n  ");
    expect_error(fx, "rotor as an array", text, "rotor", tk_line_of(text, "\"rotor\":"),
                 "is an array", NULL);
    free(text);
    text = tk_set(fx->s58_text, "name", "42");
    expect_error(fx, "name as a number", text, "name", 4, "is a number", NULL);
    free(text);
}

FX_TEST(missing_section_and_name)
{
    char *text =
        tk_replace(fx->s58_text, "\"fuselage\": {\n    \"fuselage_drag_area_m2\": 3.7\n  },\n", "");
    expect_error(fx, "no fuselage", text, "fuselage", 1, "missing", NULL);
    free(text);
    text = tk_drop(fx->s58_text, "name");
    expect_error(fx, "no name", text, "name", 1, "missing", NULL);
    free(text);
    char longname[100];
    memset(longname, 'x', sizeof longname);
    longname[0] = '"';
    longname[98] = '"';
    longname[99] = '\0';
    text = tk_set(fx->s58_text, "name", longname);
    expect_error(fx, "long name", text, "name", 4, "bytes long", "a string of 1 to 63 bytes");
    free(text);
}

FX_TEST(optional_sections_take_the_s58_defaults)
{
    /* Without "warnings" and "sound" the file loads to heli_params_s58 exactly: the defaults
     * are the S-58's. A field of those sections out of range is still an error. */
    const char *w = strstr(fx->s58_text, "  \"warnings\": {");
    const char *n = strstr(fx->s58_text, "  \"notes\": {");
    CHECK(w && n && w < n);
    char *text =
        tk_splice(fx->s58_text, (size_t)(w - fx->s58_text), (size_t)(n - fx->s58_text), "");
    /* Their notes name fields that still exist in the format: they stay valid. */
    heli_params p, ref;
    heli_params_s58(&ref);
    file_error e;
    char buf[2048];
    CHECK_MSG(load_text(fx, text, &p, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK(memcmp(&p, &ref, sizeof p) == 0);
    free(text);
    text = tk_set(fx->s58_text, "low_rotor_horn_hz", "100");
    expect_error(fx, "horn below range", text, "warnings.low_rotor_horn_hz",
                 tk_line_of(text, "\"low_rotor_horn_hz\":"), "must be", "200 to 5000 Hz");
    free(text);
    text = tk_replace(fx->s58_text, "\"sound\": {", "\"sound\": {\n    \"engine_rpm\": 2800,");
    expect_error(fx, "unknown sound field", text, "sound.engine_rpm",
                 tk_line_of(text, "\"engine_rpm\""), "unknown field", NULL);
    free(text);
}

FX_TEST(unknown_fields)
{
    char *text = tk_replace(fx->s58_text, "\"rotor_radius_m\":", "\"rotor_raduis_m\":");
    expect_error(fx, "typo", text, "rotor.rotor_raduis_m", tk_line_of(text, "\"rotor_raduis_m\""),
                 "did you mean 'rotor_radius_m'", NULL);
    file_error e;
    heli_params p;
    load_text(fx, text, &p, &e);
    CHECK(strstr(e.allowed, "rotor_radius_m") != NULL);
    free(text);

    text = tk_replace(fx->s58_text, "  \"format_version\": 1,\n",
                      "  \"format_version\": 1,\n  \"colour\": \"red\",\n");
    expect_error(fx, "top level", text, "colour", 4, "unknown field", NULL);
    free(text);

    /* Two unknown fields: the first in the file is reported. */
    text =
        tk_replace(fx->s58_text, "\"touchdown_crash_factor\": 2.25,",
                   "\"touchdown_crash_factor\": 2.25,\n    \"zz_extra\": 1,\n    \"aa_extra\": 2,");
    expect_error(fx, "two unknown", text, "touchdown.zz_extra", tk_line_of(text, "\"zz_extra\""),
                 "unknown field", NULL);
    free(text);

    text =
        tk_replace(fx->s58_text, "\"notes\": {\n", "\"notes\": {\n    \"rotor.radius\": \"x\",\n");
    expect_error(fx, "note key", text, "notes.rotor.radius", tk_line_of(text, "\"rotor.radius\""),
                 "unknown field", NULL);
    free(text);
    text = tk_set(fx->s58_text, "rotor.blade_count", "4");
    expect_error(fx, "note type", text, "notes.rotor.blade_count",
                 tk_line_of(text, "\"rotor.blade_count\": 4"), "a number", "a non-empty string");
    free(text);
}

FX_TEST(duplicate_key)
{
    char *text = tk_replace(fx->s58_text, "\"blade_chord_m\": 0.381,",
                            "\"blade_chord_m\": 0.381,\n    \"rotor_radius_m\": 9,");
    char first[32];
    snprintf(first, sizeof first, "first given on line %d",
             tk_line_of(fx->s58_text, "\"rotor_radius_m\""));
    expect_error(fx, "duplicate", text, "rotor.rotor_radius_m",
                 tk_line_of(text, "\"rotor_radius_m\": 9"), first, NULL);
    free(text);
}

FX_TEST(malformed_json)
{
    /* A missing comma: jansson stops at the next key, on the next line. */
    char *text = tk_replace(fx->s58_text, "\"blade_count\": 4,", "\"blade_count\": 4");
    expect_error(fx, "missing comma", text, NULL, tk_line_of(text, "\"rotor_speed_rpm\""),
                 "invalid JSON", NULL);
    free(text);
    /* Non-finite numbers cannot be written in JSON: both are syntax errors on their line. */
    text = tk_set(fx->s58_text, "blade_chord_m", "1e999");
    expect_error(fx, "overflow", text, NULL, tk_line_of(text, "\"blade_chord_m\""), "invalid JSON",
                 NULL);
    free(text);
    text = tk_set(fx->s58_text, "blade_chord_m", "NaN");
    expect_error(fx, "NaN", text, NULL, tk_line_of(text, "\"blade_chord_m\""), "invalid JSON",
                 NULL);
    free(text);
    text = tk_set(fx->s58_text, "blade_chord_m", "Infinity");
    expect_error(fx, "Infinity", text, NULL, tk_line_of(text, "\"blade_chord_m\""), "invalid JSON",
                 NULL);
    free(text);
    /* Truncated: the error is at the end. */
    text = tk_strdup(fx->s58_text);
    size_t cut = (size_t)(strstr(text, "\"limits\"") - text);
    text[cut] = '\0';
    expect_error(fx, "truncated", text, NULL, tk_line_of(fx->s58_text, "\"limits\""),
                 "invalid JSON", NULL);
    free(text);
    expect_error(fx, "empty", "", NULL, 1, "invalid JSON", NULL);
    expect_error(fx, "array", "[1, 2]\n", NULL, 1, "one JSON object", NULL);
}

FX_TEST(format_and_version)
{
    char *text = tk_set(fx->s58_text, "format", "\"autorot-scenario\"");
    expect_error(fx, "format", text, "format", 2, "not an autorot-helicopter file",
                 "\"autorot-helicopter\"");
    free(text);
    text = tk_set(fx->s58_text, "format_version", "2");
    expect_error(fx, "version", text, "format_version", 3, "version 1", "1");
    free(text);
    text = tk_drop(fx->s58_text, "format");
    expect_error(fx, "no format", text, "format", 1, "missing", "\"autorot-helicopter\"");
    free(text);
    text = tk_drop(fx->s58_text, "format_version");
    expect_error(fx, "no version", text, "format_version", 1, "missing", "1");
    free(text);
}

FX_TEST(ordered_pairs)
{
    char *text = tk_set(fx->s58_text, "collective_max_deg", "1.5");
    expect_error(fx, "collective max below min", text, "limits.collective_max_deg",
                 tk_line_of(text, "\"collective_max_deg\""), "above limits.collective_min_deg",
                 "more than 2 and at most 30 deg");
    free(text);
    text = tk_set(fx->s58_text, "cyclic_max_deg", "0");
    char *t2 = tk_set(text, "cyclic_min_deg", "0");
    expect_error(fx, "cyclic equal", t2, "limits.cyclic_max_deg",
                 tk_line_of(t2, "\"cyclic_max_deg\""), NULL, "more than 0 and at most 30 deg");
    free(t2);
    free(text);
    text = tk_set(fx->s58_text, "tail_gear_x_m", "0");
    t2 = tk_set(text, "main_gear_x_m", "0");
    expect_error(fx, "tail gear at the main", t2, "landing_gear.tail_gear_x_m",
                 tk_line_of(t2, "\"tail_gear_x_m\""), "below landing_gear.main_gear_x_m",
                 "at least -30 and less than 0 m");
    free(t2);
    free(text);
    text = tk_set(fx->s58_text, "hinge_offset_ratio", "0.12");
    t2 = tk_set(text, "blade_cg_ratio", "0.11");
    expect_error(fx, "blade c.g. inside the hinge", t2, "rotor.blade_cg_ratio",
                 tk_line_of(t2, "\"blade_cg_ratio\""), NULL, "more than 0.12 and at most 0.9");
    free(t2);
    free(text);
    text = tk_set(fx->s58_text, "touchdown_pitch_max_deg", "0");
    t2 = tk_set(text, "touchdown_pitch_min_deg", "0");
    expect_error(fx, "touchdown pitch", t2, "touchdown.touchdown_pitch_max_deg",
                 tk_line_of(t2, "\"touchdown_pitch_max_deg\""), NULL,
                 "more than 0 and at most 45 deg");
    free(t2);
    free(text);
}

FX_TEST(landing_gear_at_rest)
{
    /* The c.g. between the axles, and each wheel sinking less than its radius under its static
     * share of the weight (heli_gear_limits_of). tail_gear_x_m 0 used to pass and ODE's LCP
     * solver failed in the roll-out 25.9 s into the default run, after a "safe" verdict. The
     * S-58's tail wheel (0.2 m, 81000 N/m) takes 16200 N: the tail share x_main / (x_main -
     * x_tail) of 57859 N must stay under 0.28, so x_tail < 1.3 (1 - 57859 / 16200) = -3.343 m. */
    const char *range = "at least -30 and less than -3.34303 m";
    char *text = tk_set(fx->s58_text, "tail_gear_x_m", "0");
    expect_error(fx, "tail wheel under the c.g.", text, "landing_gear.tail_gear_x_m",
                 tk_line_of(text, "\"tail_gear_x_m\""), "all the weight", range);
    free(text);
    text = tk_set(fx->s58_text, "tail_gear_x_m", "1");
    expect_error(fx, "tail wheel ahead of the c.g.", text, "landing_gear.tail_gear_x_m",
                 tk_line_of(text, "\"tail_gear_x_m\""), "must be", "-30 to 0 m");
    free(text);
    text = tk_set(fx->s58_text, "tail_gear_x_m", "-3.3");
    expect_error(fx, "tail wheel sinks", text, "landing_gear.tail_gear_x_m",
                 tk_line_of(text, "\"tail_gear_x_m\""), "sink 0.202 m", range);
    free(text);
    text = tk_set(fx->s58_text, "main_gear_x_m", "-0.5");
    expect_error(fx, "main wheels behind the c.g.", text, "landing_gear.main_gear_x_m",
                 tk_line_of(text, "\"main_gear_x_m\""), "must be", "0 to 5 m");
    free(text);
    text = tk_set(fx->s58_text, "main_gear_x_m", "0");
    expect_error(fx, "main wheels under the c.g.", text, "landing_gear.main_gear_x_m",
                 tk_line_of(text, "\"main_gear_x_m\""), "ahead of the c.g.",
                 "more than 0 and at most 5 m");
    free(text);
    /* Mains of 20000 N/m (16000 N for both at their 0.4 m) need the tail wheel within 0.5 m
     * of the c.g.; the tail wheel needs it 3.34 m aft: nowhere works. */
    text = tk_set(fx->s58_text, "main_gear_stiffness_n_per_m", "20000");
    expect_error(fx, "main wheels too soft", text, "landing_gear.tail_gear_x_m",
                 tk_line_of(text, "\"tail_gear_x_m\""), "no position that works",
                 "none for this mass and these struts");
    free(text);
    /* Mains of 60000 N/m (48000 N for both) carry the weight with the tail wheel more than
     * 1.3 x 0.8295 / 0.1705 = 6.33 m aft: -7.3 m puts 42.5 % on each, 0.41 m deep. */
    text = tk_set(fx->s58_text, "main_gear_stiffness_n_per_m", "60000");
    expect_error(fx, "main wheels sink", text, "landing_gear.tail_gear_x_m",
                 tk_line_of(text, "\"tail_gear_x_m\""), "each main wheel",
                 "more than -6.32909 and less than -3.34303 m");
    free(text);
    /* Just inside the limit it loads. */
    text = tk_set(fx->s58_text, "tail_gear_x_m", "-3.35");
    heli_params p;
    file_error e;
    tk_write(fx->bad_path, text);
    CHECK_MSG(heli_file_load(fx->bad_path, &p, &e) == 0, "%s", e.message);
    free(text);
}

/* The text of the object at "  \"<section>\": {" up to its closing "  },\n" (one level in). */
static char *section_text(const char *text, const char *section)
{
    char head[64];
    snprintf(head, sizeof head, "  \"%s\": {", section);
    const char *b = strstr(text, head);
    if (!b) tk_die("no section", section);
    const char *e = strstr(b, "\n  },\n");
    if (!e) tk_die("unterminated section", section);
    char *out = tk_strdup(b);
    out[e - b + strlen("\n  },\n")] = '\0';
    return out;
}

FX_TEST(gear_is_wheels_or_skids)
{
    /* Exactly one of the two gear sections: the R22's skids added to the S-58's wheels. */
    char *skids = section_text(fx->r22_text, "skids");
    const size_t n = strlen(skids) + 32;
    char *with = malloc(n);
    if (!with) tk_die("out of memory", NULL);
    snprintf(with, n, "%s  \"touchdown\": {", skids);
    char *t = tk_replace(fx->s58_text, "  \"touchdown\": {", with);
    expect_error(fx, "wheels and skids", t, "skids", tk_line_of(t, "\"skids\":"), "not both", NULL);
    free(t);
    free(with);
    free(skids);
    char *gear = section_text(fx->s58_text, "landing_gear");
    char *none = tk_replace(fx->s58_text, gear, "");
    expect_error(fx, "no gear", none, "landing_gear", 1, "landing gear is required",
                 "an object landing_gear (wheels) or skids");
    free(none);
    free(gear);
    /* A skid field in the wheels' section is an unknown field, and the reverse. */
    t = tk_replace(fx->s58_text, "\"wheel_friction_coeff\": 0.05", "\"skid_friction_coeff\": 0.05");
    expect_error(fx, "skid field among the wheels", t, "landing_gear.skid_friction_coeff",
                 tk_line_of(t, "\"skid_friction_coeff\""), "unknown field", NULL);
    free(t);
    /* Each skids field is required in its section (every_field_wrong_type_and_missing tries
     * them all): the heels' stiffness, for one. */
    t = tk_drop(fx->r22_text, "skid_stiffness_n_per_m");
    expect_error(fx, "no skid stiffness", t, "skids.skid_stiffness_n_per_m",
                 tk_line_of(t, "\"skids\": {"), "missing", "1000 to 100000000 N/m");
    free(t);
}

FX_TEST(skids_at_rest)
{
    /* The R22's heels carry 1.415 / 2.0 = 70.75 % of 6094 N, 4311 N on two ends of 110000 N/m:
     * 1.96 cm, under the tube's 2.5 cm. At 80000 N/m they sink 2.69 cm: the heels must then be
     * further aft, x_rear < 1.415 (1 - 6094 / 4000) = -0.7407 m (and the toes, 4000 N for the
     * pair too, keep them ahead of -0.6564 x 1.415 / 0.3436 = -2.703 m). */
    char *t = tk_set(fx->r22_text, "skid_stiffness_n_per_m", "80000");
    expect_error(fx, "soft heels", t, "skids.skid_rear_x_m", tk_line_of(t, "\"skid_rear_x_m\""),
                 "rear ends would carry 71 %", "more than -2.70315 and less than -0.7407 m");
    free(t);
    t = tk_set(fx->r22_text, "skid_front_x_m", "0");
    expect_error(fx, "toes under the c.g.", t, "skids.skid_front_x_m",
                 tk_line_of(t, "\"skid_front_x_m\""), "ahead of the c.g.",
                 "more than 0 and at most 5 m");
    free(t);
    t = tk_set(fx->r22_text, "skid_rear_x_m", "0");
    expect_error(fx, "heels under the c.g.", t, "skids.skid_rear_x_m",
                 tk_line_of(t, "\"skid_rear_x_m\""), "behind the c.g.",
                 "at least -10 and less than 0 m");
    free(t);
    /* The guard above the skids' bottoms (0.983 + 0.025 m below the c.g.) and behind the heels. */
    t = tk_set(fx->r22_text, "tail_guard_z_m", "1.01");
    expect_error(fx, "guard on the ground", t, "skids.tail_guard_z_m",
                 tk_line_of(t, "\"tail_guard_z_m\""), "above the skids' bottoms",
                 "at least -5 and less than 1.008 m");
    free(t);
    t = tk_set(fx->r22_text, "tail_guard_x_m", "-0.3");
    expect_error(fx, "guard ahead of the heels", t, "skids.tail_guard_x_m",
                 tk_line_of(t, "\"tail_guard_x_m\""), "below skids.skid_rear_x_m",
                 "at least -30 and less than -0.585 m");
    free(t);
    /* A scenario's heavier gross weight is checked the same way (scenario.c). */
}

FX_TEST(look_style)
{
    char *t = tk_set(fx->r22_text, "style", "\"cabin\"");
    expect_error(fx, "unknown style", t, "look.style", tk_line_of(t, "\"style\""), "must be",
                 "\"s58\" or \"bubble\"");
    free(t);
    /* The S-58's loft takes none of the bubble's lengths. */
    t = tk_set(fx->r22_text, "style", "\"s58\"");
    expect_error(fx, "lengths with s58", t, "look.cabin_front_x_m",
                 tk_line_of(t, "\"cabin_front_x_m\""), "bubble\" only", NULL);
    free(t);
    /* With only the style "s58", and without a look section, the R22 is drawn as the S-58. */
    char *look = section_text(fx->r22_text, "look");
    t = tk_replace(fx->r22_text, look, "  \"look\": {\n    \"style\": \"s58\"\n  },\n");
    heli_params p;
    file_error e;
    char buf[2048];
    CHECK_MSG(load_text(fx, t, &p, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK(p.look.style == HELI_LOOK_S58 && p.look.cabin_length_m == 0.0);
    free(t);
    t = tk_replace(fx->r22_text, look, "");
    CHECK_MSG(load_text(fx, t, &p, &e) == 0, "%s", file_error_format(&e, buf, sizeof buf));
    CHECK(p.look.style == HELI_LOOK_S58);
    free(t);
    free(look);
    /* The tail rotor behind the cabin. */
    t = tk_set(fx->r22_text, "tail_rotor_x_m", "-0.5");
    expect_error(fx, "tail rotor in the cabin", t, "look.tail_rotor_x_m",
                 tk_line_of(t, "\"tail_rotor_x_m\""), "behind the cabin's back",
                 "at least -30 and less than -0.7 m");
    free(t);
    t = tk_set(fx->r22_text, "style", "3");
    expect_error(fx, "style a number", t, "look.style", tk_line_of(t, "\"style\""), "a number",
                 NULL);
    free(t);
}

FX_TEST(missing_file_and_memory)
{
    heli_params p;
    file_error e;
    char *path = tk_path(fx->dir, "no-such.json");
    CHECK(heli_file_load(path, &p, &e) == -1);
    CHECK_STR(e.file, path);
    CHECK(strstr(e.message, "cannot open") != NULL);
    free(path);
    CHECK(heli_file_load(fx->dir, &p, &e) == -1); /* a directory */
    CHECK(heli_file_parse(fx->s58_text, strlen(fx->s58_text), "memory", &p, &e) == 0);
    CHECK(p.blade_count == 4);
    CHECK(heli_file_parse("{\n}", 3, "memory", &p, &e) == -1);
    CHECK_STR(e.file, "memory");
    CHECK_STR(e.field, "format");
}

FX_TEST(docs_list_every_field_and_range)
{
    char *path = tk_path(tk_source_dir(), "docs/formats.md");
    char *doc = tk_read(path, NULL);
    for (size_t i = 0; i < heli_file_field_count(); i++) {
        const heli_file_field *f = heli_file_field_at(i);
        char allowed[128], row[300];
        range_text(f, allowed, sizeof allowed);
        snprintf(row, sizeof row, "| `%s.%s` | %s", f->section, f->name, allowed);
        CHECK_MSG(strstr(doc, row) != NULL, "docs/formats.md lacks the row '%s'", row);
    }
    free(doc);
    free(path);
}

int main(void)
{
    fixture fx;
    fx.dir = tk_tmpdir();
    fx.bad_path = tk_path(fx.dir, "bad.json");
    fx.s58_path = tk_path(tk_source_dir(), "scenarios/helicopters/s58.json");
    fx.s58_text = tk_read(fx.s58_path, NULL);
    fx.r22_path = tk_path(tk_source_dir(), "scenarios/helicopters/r22.json");
    fx.r22_text = tk_read(fx.r22_path, NULL);
    file_error e;
    if (heli_file_load(fx.r22_path, &fx.r22, &e)) tk_die("cannot load", fx.r22_path);

    FX_RUN(s58_file_equals_heli_params_s58, &fx);
    FX_RUN(table_covers_every_member, &fx);
    FX_RUN(s58_has_a_note_for_every_field, &fx);
    FX_RUN(r22_has_a_note_for_every_field, &fx);
    FX_RUN(r22_loads_as_a_skid_trainer, &fx);
    FX_RUN(every_field_sets_its_member, &fx);
    FX_RUN(every_field_out_of_range, &fx);
    FX_RUN(every_field_wrong_type_and_missing, &fx);
    FX_RUN(other_wrong_types, &fx);
    FX_RUN(missing_section_and_name, &fx);
    FX_RUN(optional_sections_take_the_s58_defaults, &fx);
    FX_RUN(unknown_fields, &fx);
    FX_RUN(duplicate_key, &fx);
    FX_RUN(malformed_json, &fx);
    FX_RUN(format_and_version, &fx);
    FX_RUN(ordered_pairs, &fx);
    FX_RUN(landing_gear_at_rest, &fx);
    FX_RUN(gear_is_wheels_or_skids, &fx);
    FX_RUN(skids_at_rest, &fx);
    FX_RUN(look_style, &fx);
    FX_RUN(missing_file_and_memory, &fx);
    FX_RUN(docs_list_every_field_and_range, &fx);

    tk_rmtree(fx.dir);
    free(fx.dir);
    free(fx.bad_path);
    free(fx.s58_path);
    free(fx.s58_text);
    free(fx.r22_path);
    free(fx.r22_text);
    return TESTKIT_DONE();
}
