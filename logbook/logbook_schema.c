/* logbook_schema.c: the logbook's tables, version 1, and the migration of every later version
 * (docs/logbook.md has them column by column). A new file is made as version 1 and migrated,
 * so that new and migrated files run the same statements. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <jansson.h>

#include "logbook/logbook_internal.h"

/* Version 1: the flight as the window knows it. */
const char lb_schema_v1_sql[] =
    "CREATE TABLE trainees (\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  name TEXT NOT NULL UNIQUE,\n"
    "  created_utc TEXT NOT NULL,\n"
    "  last_used_utc TEXT NOT NULL\n"
    ");\n"
    "CREATE TABLE flights (\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  uid TEXT NOT NULL UNIQUE,\n"
    "  state TEXT NOT NULL CHECK (state IN ('flying', 'done', 'interrupted')),\n"
    "  started_utc TEXT NOT NULL,\n"
    "  ended_utc TEXT,\n"
    "  trainee_id INTEGER NOT NULL REFERENCES trainees(id),\n"
    "  lesson TEXT,\n"
    "  scenario TEXT NOT NULL,\n"
    "  scenario_name TEXT,\n"
    "  scenario_hash TEXT,\n"
    "  helicopter TEXT,\n"
    "  helicopter_hash TEXT,\n"
    "  autorot_version TEXT,\n"
    "  input_device TEXT,\n"
    "  failure_mode TEXT,\n"
    "  verdict TEXT,\n"
    "  reason TEXT,\n"
    "  touchdown_u_kt REAL,\n"
    "  touchdown_w_fps REAL,\n"
    "  touchdown_pitch_deg REAL,\n"
    "  touchdown_rotor_rpm REAL,\n"
    "  touchdown_ellipse REAL,\n"
    "  e_star_first REAL,\n"
    "  e_star_min REAL,\n"
    "  optimal_touchdown_ellipse REAL,\n"
    "  safe_landing_lost_s REAL,\n"
    "  safe_landing_lost_height_ft REAL,\n"
    "  safe_landing_lost_speed_kt REAL,\n"
    "  flare_start_height_ft REAL,\n"
    "  optimal_flare_start_height_ft REAL,\n"
    "  flare_start_difference_ft REAL,\n"
    "  grade TEXT,\n"
    "  passed INTEGER,\n"
    "  recording TEXT NOT NULL,\n"
    "  recording_hash TEXT,\n"
    "  recording_partial INTEGER,\n"
    "  debrief TEXT,\n"
    "  debrief_flare TEXT,\n"
    "  summary_json TEXT\n"
    ");\n"
    "CREATE TABLE grades (\n"
    "  flight_id INTEGER NOT NULL REFERENCES flights(id) ON DELETE CASCADE,\n"
    "  ordinal INTEGER NOT NULL,\n"
    "  standard TEXT NOT NULL,\n"
    "  measure TEXT,\n"
    "  measured REAL,\n"
    "  tolerance TEXT,\n"
    "  unit TEXT,\n"
    "  met INTEGER NOT NULL,\n"
    "  PRIMARY KEY (flight_id, ordinal)\n"
    ");\n"
    "CREATE INDEX flights_state ON flights(state);\n";

/* Version 2: progress. The key measures as columns (the rotor minimum from the summary, the
 * entry delay from the summary or its standard), each standard's band and key measure, the
 * grade as a number where it is one, the indexes list and progress read by, and the summaries
 * (about 4 KB each) in a table of their own, so that a flight's row is small and list and
 * progress read ten rows a page instead of one. */
static const char v2_sql[] =
    "ALTER TABLE flights ADD COLUMN rotor_min_percent REAL;\n"
    "ALTER TABLE flights ADD COLUMN entry_delay_s REAL;\n"
    "ALTER TABLE flights ADD COLUMN grade_value REAL;\n"
    "ALTER TABLE grades ADD COLUMN low REAL;\n"
    "ALTER TABLE grades ADD COLUMN high REAL;\n"
    "ALTER TABLE grades ADD COLUMN key_measure INTEGER;\n"
    "UPDATE flights SET rotor_min_percent = json_extract(summary_json, '$.rotor_min_percent')\n"
    "  WHERE json_valid(summary_json);\n"
    "UPDATE flights SET grade_value = CAST(grade AS REAL)\n"
    "  WHERE CAST(CAST(grade AS INTEGER) AS TEXT) = grade\n"
    "     OR CAST(CAST(grade AS REAL) AS TEXT) = grade;\n"
    "CREATE INDEX flights_started ON flights(started_utc);\n"
    "CREATE INDEX flights_trainee_started ON flights(trainee_id, started_utc);\n"
    "CREATE INDEX flights_recording_hash ON flights(recording_hash);\n"
    "CREATE INDEX grades_key_measure ON grades(key_measure, flight_id);\n"
    "CREATE TABLE summaries (\n"
    "  flight_id INTEGER PRIMARY KEY REFERENCES flights(id) ON DELETE CASCADE,\n"
    "  json TEXT NOT NULL\n"
    ");\n"
    "INSERT INTO summaries (flight_id, json)\n"
    "  SELECT id, summary_json FROM flights WHERE summary_json IS NOT NULL;\n"
    "ALTER TABLE flights DROP COLUMN summary_json;\n";

/* The rest of version 2 in C: each standard's band (its tolerance, JSON) and key measure, and
 * the flights' entry delay from their entry-delay standard. */
static int v2_grades(logbook *lb, logbook_error *err)
{
    sqlite3_stmt *sel = NULL, *upd = NULL;
    int rc = sqlite3_prepare_v2(lb->db,
                                "SELECT rowid, standard, measure, tolerance, measured, flight_id "
                                "FROM grades",
                                -1, &sel, NULL);
    if (rc == SQLITE_OK)
        rc = sqlite3_prepare_v2(lb->db,
                                "UPDATE grades SET low = ?1, high = ?2, key_measure = ?3 "
                                "WHERE rowid = ?4",
                                -1, &upd, NULL);
    if (rc != SQLITE_OK) {
        sqlite3_finalize(sel);
        return lb_fail_db(lb, err, "migrating the grades to version 2");
    }
    while ((rc = sqlite3_step(sel)) == SQLITE_ROW) {
        char standard[LOGBOOK_TEXT_MAX], measure[LOGBOOK_TEXT_MAX], tol[LOGBOOK_TEXT_MAX];
        lb_col_text(sel, 1, standard, sizeof standard);
        lb_col_text(sel, 2, measure, sizeof measure);
        lb_col_text(sel, 3, tol, sizeof tol);
        double lo = NAN, hi = NAN;
        lb_tolerance_band(tol, &lo, &hi);
        const int key = logbook_measure_of(measure, standard);
        sqlite3_reset(upd);
        lb_bind_real(upd, 1, lo);
        lb_bind_real(upd, 2, hi);
        if (key >= 0)
            sqlite3_bind_int(upd, 3, key);
        else
            sqlite3_bind_null(upd, 3);
        sqlite3_bind_int64(upd, 4, sqlite3_column_int64(sel, 0));
        if (sqlite3_step(upd) != SQLITE_DONE) break;
    }
    const bool ok = rc == SQLITE_DONE;
    sqlite3_finalize(sel);
    sqlite3_finalize(upd);
    if (!ok) return lb_fail_db(lb, err, "migrating the grades to version 2");
    char sql[256];
    lb_snprintf(sql, sizeof sql,
                "UPDATE flights SET entry_delay_s = (SELECT measured FROM grades g WHERE "
                "g.flight_id = flights.id AND g.key_measure = %d ORDER BY ordinal LIMIT 1) "
                "WHERE entry_delay_s IS NULL",
                (int)LOGBOOK_ENTRY_DELAY);
    return lb_exec(lb, sql, err);
}

static int user_version(logbook *lb, int *v, logbook_error *err)
{
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db, "PRAGMA user_version", -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the schema version");
    const int rc = sqlite3_step(st);
    *v = rc == SQLITE_ROW ? sqlite3_column_int(st, 0) : -1;
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW) return lb_fail_db(lb, err, "reading the schema version");
    return 0;
}

/* One step: from version v to v + 1 (v 0: a new file). */
static int step(logbook *lb, int v, logbook_error *err)
{
    char sql[128];
    switch (v) {
    case 0:
        if (lb_exec(lb, lb_schema_v1_sql, err)) return -1;
        lb_snprintf(sql, sizeof sql, "PRAGMA application_id = %d", LOGBOOK_APPLICATION_ID);
        if (lb_exec(lb, sql, err)) return -1;
        break;
    case 1:
        if (lb_exec(lb, v2_sql, err) || v2_grades(lb, err)) return -1;
        break;
    default:
        return lb_fail(err, LOGBOOK_REFUSED, "%s: no migration from schema version %d", lb->path,
                       v);
    }
    lb_snprintf(sql, sizeof sql, "PRAGMA user_version = %d", v + 1);
    return lb_exec(lb, sql, err);
}

int lb_schema_upgrade(logbook *lb, int from_version, logbook_error *err)
{
    int v = from_version;
    while (v < LOGBOOK_SCHEMA_VERSION) {
        if (lb_begin(lb, err)) return -1;
        int now;
        if (user_version(lb, &now, err)) {
            lb_rollback(lb);
            return -1;
        }
        if (now > v) { /* another process migrated it meanwhile */
            lb_rollback(lb);
            v = now;
            continue;
        }
        if (step(lb, v, err) || lb_commit(lb, err)) {
            lb_rollback(lb);
            char m[sizeof err->message];
            lb_snprintf(m, sizeof m, "%s", err->message);
            return lb_fail(err, err->status,
                           "%s: migrating the logbook from schema version %d to "
                           "%d failed (the file is as it was): %s",
                           lb->path, v, v + 1, m);
        }
        v++;
    }
    return 0;
}

int lb_tolerance_band(const char *tolerance_json, double *low, double *high)
{
    *low = *high = NAN;
    if (!tolerance_json || !tolerance_json[0]) return -1;
    json_error_t je;
    json_t *t = json_loads(tolerance_json, JSON_DECODE_ANY, &je);
    if (!t) return -1;
    if (json_is_number(t)) {
        *high = json_number_value(t);
    } else if (json_is_array(t) && json_array_size(t) == 2) {
        const json_t *a = json_array_get(t, 0), *b = json_array_get(t, 1);
        if (json_is_number(a)) *low = json_number_value(a);
        if (json_is_number(b)) *high = json_number_value(b);
    } else if (json_is_object(t)) {
        /* min / max, low / high, lower / upper (a unit suffix allowed: min_kt); or a target
         * with plus_minus. */
        const char *key;
        json_t *v;
        double target = NAN, pm = NAN;
        json_object_foreach(t, key, v)
        {
            if (!json_is_number(v)) continue;
            const double x = json_number_value(v);
            if (!strncmp(key, "min", 3) || !strncmp(key, "low", 3))
                *low = x;
            else if (!strncmp(key, "max", 3) || !strncmp(key, "high", 4) ||
                     !strncmp(key, "upper", 5))
                *high = x;
            else if (!strncmp(key, "target", 6) || !strncmp(key, "value", 5))
                target = x;
            else if (!strncmp(key, "plus_minus", 10) || !strncmp(key, "plus_or_minus", 13))
                pm = fabs(x);
        }
        if (isfinite(target) && isfinite(pm) && isnan(*low) && isnan(*high)) {
            *low = target - pm;
            *high = target + pm;
        }
    }
    json_decref(t);
    if (!isfinite(*low)) *low = NAN;
    if (!isfinite(*high)) *high = NAN;
    return isnan(*low) && isnan(*high) ? -1 : 0;
}
