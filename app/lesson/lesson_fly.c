/* lesson_fly.c: a lesson's flight flown headless and graded (see lesson_fly.h). */
#include "app/lesson/lesson_fly.h"

#include <stdio.h>
#include <string.h>

#include "app/lesson/lesson_grade.h"
#include "app/lesson/lesson_open.h"
#include "app/run/run_io.h"

int lesson_fly(const lesson *L, const scenario *sc, const model *m, app_pilot *ap,
               const app_optimal *opt, recording_writer *rec, lesson_flight *out, file_error *ferr,
               char *msg, size_t msg_size)
{
    memset(out, 0, sizeof *out);
    file_error_clear(ferr);
    pilot_recovery_def rd;
    if (lesson_recovery_def(L, &rd) && app_pilot_wrap_recovery(ap, &rd, m, msg, msg_size)) return 1;
    pilot recorder;
    if (rec && pilot_recorder_create(&recorder, &ap->pl, rec, &sc->heli, msg, msg_size)) return 1;
    const int rc = app_run_kept_quiet(sc, &m->opts, ap, rec ? &recorder : NULL, &out->kept,
                                      &out->status, &out->summary, ferr, msg, msg_size);
    if (rec) pilot_destroy(&recorder);
    if (rc) return rc;
    const bool usable = opt && opt->usable;
    const lesson_optimum lo = {.traj = usable ? &opt->so.landing.traj : NULL,
                               .height_at_failure_m = usable ? opt->so.height_at_failure_m : 0.0};
    out->grade = lesson_grade(L, &sc->heli, out->kept.rows, out->kept.n, &out->summary, out->status,
                              usable ? &lo : NULL, msg, msg_size);
    return out->grade ? 0 : 1;
}

void lesson_flight_free(lesson_flight *f)
{
    telemetry_rows_free(&f->kept);
    json_decref(f->grade);
    memset(f, 0, sizeof *f);
}

int lesson_grade_recording(const lesson *L, const scenario *sc, model_aero aero, const char *path,
                           const app_optimal *opt, json_t **grade, file_error *ferr, char *msg,
                           size_t msg_size)
{
    *grade = NULL;
    file_error_clear(ferr);
    app_pilot ap;
    memset(&ap, 0, sizeof ap);
    ap.kind = SCENARIO_PILOT_RECORDED;
    snprintf(ap.recording_expanded, sizeof ap.recording_expanded, "%s", path);
    ap.recording_path = ap.recording_expanded;
    model m;
    const model_opts mo = {.aero = aero};
    model_init(&m, &sc->heli, sc->air_density_kg_m3, &mo);
    int rc = app_pilot_create(&ap, sc, &m, NULL, ferr, msg, msg_size);
    if (rc == 0 && app_pilot_check_failure(&ap, sc, ferr)) rc = 2;
    lesson_flight fl;
    memset(&fl, 0, sizeof fl);
    if (rc == 0) rc = lesson_fly(L, sc, &m, &ap, opt, NULL, &fl, ferr, msg, msg_size);
    if (rc == 0) {
        *grade = fl.grade;
        fl.grade = NULL;
    }
    lesson_flight_free(&fl);
    app_pilot_free(&ap);
    return rc;
}
