-- A logbook of schema version 1, as autorot 0.1.0 wrote it (the migration test's fixture:
-- tests/logbook/test_logbook.c builds a file from it with the sqlite3 tool and opens it with the
-- current autorot, which migrates it). Frozen: never edit it to follow a newer schema.
CREATE TABLE trainees (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  created_utc TEXT NOT NULL,
  last_used_utc TEXT NOT NULL
);
CREATE TABLE flights (
  id INTEGER PRIMARY KEY,
  uid TEXT NOT NULL UNIQUE,
  state TEXT NOT NULL CHECK (state IN ('flying', 'done', 'interrupted')),
  started_utc TEXT NOT NULL,
  ended_utc TEXT,
  trainee_id INTEGER NOT NULL REFERENCES trainees(id),
  lesson TEXT,
  scenario TEXT NOT NULL,
  scenario_name TEXT,
  scenario_hash TEXT,
  helicopter TEXT,
  helicopter_hash TEXT,
  autorot_version TEXT,
  input_device TEXT,
  failure_mode TEXT,
  verdict TEXT,
  reason TEXT,
  touchdown_u_kt REAL,
  touchdown_w_fps REAL,
  touchdown_pitch_deg REAL,
  touchdown_rotor_rpm REAL,
  touchdown_ellipse REAL,
  e_star_first REAL,
  e_star_min REAL,
  optimal_touchdown_ellipse REAL,
  safe_landing_lost_s REAL,
  safe_landing_lost_height_ft REAL,
  safe_landing_lost_speed_kt REAL,
  flare_start_height_ft REAL,
  optimal_flare_start_height_ft REAL,
  flare_start_difference_ft REAL,
  grade TEXT,
  passed INTEGER,
  recording TEXT NOT NULL,
  recording_hash TEXT,
  recording_partial INTEGER,
  debrief TEXT,
  debrief_flare TEXT,
  summary_json TEXT
);
CREATE TABLE grades (
  flight_id INTEGER NOT NULL REFERENCES flights(id) ON DELETE CASCADE,
  ordinal INTEGER NOT NULL,
  standard TEXT NOT NULL,
  measure TEXT,
  measured REAL,
  tolerance TEXT,
  unit TEXT,
  met INTEGER NOT NULL,
  PRIMARY KEY (flight_id, ordinal)
);
CREATE INDEX flights_state ON flights(state);
PRAGMA application_id = 1098011724;
PRAGMA user_version = 1;
INSERT INTO trainees VALUES (1, 'alice', '2026-01-05T09:00:00Z', '2026-01-07T10:00:00Z');
INSERT INTO trainees VALUES (2, 'bob', '2026-01-05T09:30:00Z', '2026-01-05T09:30:00Z');
INSERT INTO flights (id, uid, state, started_utc, ended_utc, trainee_id, lesson, scenario,
  scenario_name, scenario_hash, helicopter, helicopter_hash, autorot_version, input_device,
  failure_mode, verdict, reason, touchdown_u_kt, touchdown_w_fps, touchdown_pitch_deg,
  touchdown_rotor_rpm, touchdown_ellipse, e_star_first, e_star_min, optimal_touchdown_ellipse,
  safe_landing_lost_s, flare_start_height_ft, optimal_flare_start_height_ft,
  flare_start_difference_ft, grade, passed, recording, recording_hash, recording_partial,
  summary_json) VALUES
 (1, 'v1-a', 'done', '2026-01-05T09:00:00Z', '2026-01-05T09:01:00Z', 1, NULL,
  '/x/scenarios/default.json', 'Level flight, 70 kt at 400 ft', '3f9f613c07c86233',
  '/x/scenarios/helicopters/s58.json', '6ef5a1274510d0be', '0.1.0', 'keyboard', 'scenario',
  'crash', 'nose-over', 72.9, 26.9, -5.3, 204.3, 19.09, 0.288, 0.288, NULL, 17.2, NULL, 47.0,
  NULL, NULL, NULL, 'recordings/7b6d32a4702e336b.csv', '7b6d32a4702e336b', 0,
  '{"verdict": "crash", "rotor_min_percent": 79.77, "touchdown_w_fps": 26.9}'),
 (2, 'v1-b', 'done', '2026-01-06T09:00:00Z', '2026-01-06T09:01:00Z', 1, 'straight-in',
  '/x/scenarios/default.json', 'Level flight, 70 kt at 400 ft', '3f9f613c07c86233', NULL, NULL,
  '0.1.0', 'joystick 0', 'scenario', 'safe', 'ok', 10.1, 3.2, 4.0, 210.0, 0.31, 0.29, 0.28, 0.29,
  NULL, 52.0, 47.0, 5.0, '3', 1, 'recordings/1111111111111111.csv', '1111111111111111', 0,
  '{"verdict": "safe", "rotor_min_percent": 91.5, "lesson": {"grade": 3, "passed": true}}'),
 (3, 'v1-c', 'interrupted', '2026-01-07T10:00:00Z', NULL, 1, 'straight-in',
  '/x/scenarios/default.json', NULL, NULL, NULL, NULL, '0.1.0', NULL, NULL, NULL, NULL, NULL, NULL,
  NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL,
  'recordings/2222222222222222.csv', '2222222222222222', 1, NULL);
INSERT INTO grades VALUES (2, 1, 'entry delay', 'entry_delay', 0.8, '1.5', 's', 1);
INSERT INTO grades VALUES (2, 2, 'airspeed in the glide', 'glide_airspeed', 61.0,
  '{"min_kt": 55, "max_kt": 65}', 'kt', 1);
INSERT INTO grades VALUES (2, 3, 'rotor rpm minimum', 'rotor_min', 91.5, '[90, 110]', '%', 1);
INSERT INTO grades VALUES (2, 4, 'touchdown rate of descent', NULL, 3.2, '{"max_fps": 5}', 'ft/s', 1);
