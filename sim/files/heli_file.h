/* heli_file.h: the helicopter file (docs/formats.md), loaded into heli_params and validated.
 *
 * The file groups heli_params into sections ("mass", "rotor", ...) and names every field with
 * its unit: angles in degrees ("blade_twist_deg"), rotor speed in rpm ("rotor_speed_rpm"),
 * everything else SI as in the struct ("rotor_radius_m"). heli_params stays SI with radians.
 * Every field of the model's sections is required; the "warnings" and "sound" sections and each
 * of their fields may be left out, and then take the documented default (the S-58's, heli.h's
 * heli_sound_s58). The gear is either "landing_gear" (wheels) or "skids", exactly one of them;
 * "look" may be left out (the S-58's loft), and its "style" string says whether its lengths
 * are required ("bubble") or refused ("s58"). Unknown fields are errors, and each value must lie
 * in its documented range;
 * the table below is the one source of those ranges and defaults (the tests and docs follow it).
 * Errors fill a file_error (file, line, field, value, range) and return -1; nothing prints.
 * The table is constant data; the functions are thread-safe.
 */
#ifndef AUTOROT_HELI_FILE_H
#define AUTOROT_HELI_FILE_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/files/file_error.h"
#include "sim/model/heli.h"

#define HELI_FILE_FORMAT  "autorot-helicopter"
#define HELI_FILE_VERSION 1

/* One numeric field of the file and the heli_params member it sets. */
typedef struct heli_file_field {
    const char *section; /* "rotor" */
    const char *name;    /* key in the section, with the file's unit: "blade_twist_deg" */
    const char *param;   /* the heli_params member: "blade_twist_rad" */
    size_t offset;       /* offsetof(heli_params, member) */
    bool integer;        /* the member is an int (blade_count); otherwise a double */
    double to_si;     /* member = file value * to_si (1, UNITS_RAD_PER_DEG, UNITS_RADPS_PER_RPM) */
    double min, max;  /* allowed range in the file's unit, inclusive */
    const char *unit; /* the file's unit as messages print it ("m", "deg", "kg m^2"; "" if none) */
    bool optional;    /* may be left out; then the member is default_value * to_si */
    double default_value; /* in the file's unit */
} heli_file_field;

/* Loads and validates a helicopter file. Returns 0 (out filled), or -1 with err filled and out
 * untouched. */
int heli_file_load(const char *path, heli_params *out, file_error *err);

/* The same for len bytes of JSON already in memory; file names them in messages. */
int heli_file_parse(const char *text, size_t len, const char *file, heli_params *out,
                    file_error *err);

/* The field table, in file order. */
size_t heli_file_field_count(void);
const heli_file_field *heli_file_field_at(size_t i);

/* Finds a field by "section.name"; NULL if there is none. */
const heli_file_field *heli_file_field_find(const char *section_dot_name);

#endif
