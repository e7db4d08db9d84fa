/* heli.h: the helicopter's parameters and the constants derived from them.
 *
 * Everything is SI with angles in radians (file formats convert at the edge). The symbols are
 * those of the paper (Okuno et al. 1991) and of docs/model.md, named beside each field. A
 * heli_params is plain data owned by whoever holds it (a scenario, a test); nothing here allocates.
 * heli_derived holds the constants of docs/model.md Section 16.1 that depend on the parameters and
 * the air density, so that the right-hand side never recomputes them.
 */
#ifndef AUTOROT_HELI_H
#define AUTOROT_HELI_H

#include <stdbool.h>

#define HELI_NAME_MAX 64

/* Standard gravity (docs/model.md: g = 9.80665 m/s^2). */
#define HELI_G_MPS2 9.80665

/* What the helicopter sounds like (audio/ synthesises it; docs/audio.md has the formulas).
 * Levels are the peak amplitude of each sound at its reference condition, in dB relative to
 * full scale (0 dBFS = 1.0 in the synthesis's float output); the synthesis converts them. */
typedef struct heli_sound {
    double tail_rotor_gear_ratio;  /* tail rotor turns per main rotor turn */
    double engine_gear_ratio;      /* engine crankshaft turns per main rotor turn (powered) */
    double engine_firings_per_rev; /* cylinder firings per crankshaft turn (4-stroke: n/2) */
    double horn_hz;                /* the low-rotor horn's fundamental */
    double horn_level_dbfs;
    double rotor_level_dbfs;      /* blade passage at Omega_0 and T = W */
    double blade_slap_level_dbfs; /* slap at T = W, wake in the disc, forward flight */
    double tail_rotor_level_dbfs; /* at Omega_0, full engine torque */
    double engine_level_dbfs;     /* at full torque */
    double wind_level_dbfs;       /* at 100 kt */
    double touchdown_level_dbfs;  /* at a sink rate of touchdown_w_max_mps */
    double crash_level_dbfs;
    int tail_rotor_blade_count;
} heli_sound;

/* The landing gear: the S-58's wheels (the landing_gear members of heli_params) or skids
 * (heli_skids). */
typedef enum heli_gear_kind { HELI_GEAR_WHEELS = 0, HELI_GEAR_SKIDS } heli_gear_kind;

/* Two skid tubes along the fuselage (body axes from the c.g., x forward, z down). On flat ground
 * a straight tube touches at one of its ends, so each end is one contact (both skids' ends as
 * one, as the Plane2D joint keeps them level): the toes at front_x_m, the heels at rear_x_m.
 * Behind them the tail-rotor guard (the stinger under the tail rotor): on the ground it is a
 * crash (sim/world/touchdown.h). */
typedef struct heli_skids {
    double front_x_m;         /* front end of the tubes' straight part ahead of the c.g. (+) */
    double rear_x_m;          /* rear end (negative: aft) */
    double z_m;               /* the tubes' centre line below the c.g. */
    double track_m;           /* lateral distance between the skids (drawing only) */
    double tube_radius_m;     /* the skid bottoms lie z_m + tube_radius_m below the c.g. */
    double stiffness_n_per_m; /* per skid end (four of them) */
    double damping_n_s_per_m; /* per skid end */
    double friction_coeff;    /* sliding: skid shoe on the ground */
    double guard_x_m;         /* the tail-rotor guard's lowest point ahead of the c.g. (< 0) */
    double guard_z_m;         /* and below the c.g. (negative: above it) */
} heli_skids;

/* How the helicopter is drawn (render/heli_mesh.c). HELI_LOOK_S58: the paper's helicopter, a
 * loft of the S-58's profile scaled with the rotor radius (heli_look's lengths unused, zero).
 * HELI_LOOK_BUBBLE: a light trainer's bubble cabin, a round tail boom to the tail rotor on its
 * left, from the lengths below; with two blades and no hinge offset the hub is drawn as a
 * teetering hub. The blade and tail-rotor blade counts are the rotor's and the sound's. */
typedef enum heli_look_style { HELI_LOOK_S58 = 0, HELI_LOOK_BUBBLE } heli_look_style;
typedef struct heli_look {
    heli_look_style style;
    double cabin_front_x_m;     /* the bubble's nose ahead of the c.g. */
    double cabin_length_m;      /* nose to the cabin's back (the engine bay behind it) */
    double cabin_width_m;       /* widest */
    double cabin_height_m;      /* floor to roof */
    double cabin_floor_z_m;     /* the cabin's bottom below the c.g. */
    double tail_boom_radius_m;  /* where it leaves the cabin; half that at the tail rotor */
    double tail_rotor_x_m;      /* tail rotor hub ahead of the c.g. (negative: aft) */
    double tail_rotor_z_m;      /* and below the c.g. (negative: above it) */
    double tail_rotor_radius_m; /* the tail rotor */
} heli_look;

typedef struct heli_params {
    char name[HELI_NAME_MAX];

    /* Mass and inertia. */
    double mass_kg;             /* m = W/g; the scenario's gross weight replaces it */
    double pitch_inertia_kg_m2; /* I_BY, about the c.g. */

    /* Main rotor (Table 1 and docs/model.md 2.2). */
    double rotor_radius_m;          /* R */
    double blade_chord_m;           /* c */
    int blade_count;                /* b */
    double rotor_speed_rad_s;       /* Omega_0, nominal (governed) */
    double rotor_inertia_kg_m2;     /* I_R, polar, whole rotor and drivetrain */
    double lift_slope_per_rad;      /* a */
    double tip_loss_factor;         /* B: lift over 0..B, drag over 0..1 */
    double blade_twist_rad;         /* theta_t, tip minus root over the full radius */
    double profile_drag_coeff;      /* C_d0 */
    double stall_drag_coeff;        /* C_d,stall */
    double stall_angle_rad;         /* alpha_stall of the blade section */
    double stall_lift_factor;       /* k = 1 - C_l,stall/C_l,max */
    double hinge_offset_ratio;      /* x_beta = e/R */
    double blade_mass_kg;           /* m_beta, outboard of the hinge */
    double blade_cg_ratio;          /* xbar_beta, blade c.g. radius over R from the shaft */
    double flap_inertia_kg_m2;      /* I_beta, about the hinge */
    double flap_spring_n_m_per_rad; /* k_beta */

    /* Geometry (body axes). */
    double hub_aft_of_cg_m; /* l_R: hub behind the c.g. */
    double hub_above_cg_m;  /* h_R: hub above the c.g. */
    double shaft_tilt_rad;  /* i_s: positive forward */

    /* Horizontal stabilizer and fuselage (Eqs. 3-4). */
    double stab_area_m2;            /* S_H */
    double stab_lift_slope_per_rad; /* a_H */
    double stab_stall_rad;          /* alpha_stall,H (symmetric) */
    double stab_incidence_rad;      /* i_H */
    double stab_aft_of_cg_m;        /* l_H */
    double fuselage_drag_area_m2;   /* f = S_F C_DF */

    /* Rigging and the optimizer's path constraints (Eq. 22). */
    double collective_min_rad, collective_max_rad;       /* theta_0 at 0.75R */
    double cyclic_min_rad, cyclic_max_rad;               /* theta_s, nose-up + */
    double blade_aoa_max_rad;                            /* alpha_max at 0.75R (22c) */
    double load_factor_max;                              /* n_max (22d) */
    double pitch_min_rad, pitch_max_rad;                 /* Theta range (22e) */
    double rotor_speed_min_ratio, rotor_speed_max_ratio; /* Omega/Omega_0 range (22f) */
    /* Not in the paper: how fast the pilot moves each control (0: unlimited). The ghost's
     * optimum respects them (ocp_def.control_rate_max_rad_s); the H-V diagram by default not. */
    double collective_rate_max_rad_s, cyclic_rate_max_rad_s;

    /* Engine and drivetrain. */
    double engine_power_max_w; /* power available at the main rotor shaft */
    double engine_spooldown_s; /* time constant of the torque decay; 0: instantaneous */
    double governor_kp_n_m_s;  /* PI governor, torque per rad/s of droop */
    double governor_ki_n_m;    /* PI governor, torque per rad of integrated droop */

    /* The throttle and the power recovery (sim/model/drivetrain.h): a simulated failure closes
     * the throttle to idle, and the engine can come back. */
    double engine_spoolup_s;  /* time constant of the engine's power rising as the throttle
                                 opens (from idle to full) */
    double engine_idle_ratio; /* the idling engine's speed at the rotor over Omega_0 (the
                                 engine needle with the throttle closed) */

    /* Landing gear (body axes from the c.g., x forward, z down), contact springs. */
    double main_gear_x_m;     /* main wheel axle ahead of the c.g. (+) */
    double main_gear_z_m;     /* main wheel axle below the c.g. (+) */
    double main_gear_track_m; /* lateral distance between the main wheels */
    double main_wheel_radius_m;
    double main_gear_stiffness_n_per_m; /* per wheel */
    double main_gear_damping_n_s_per_m; /* per wheel */
    double tail_gear_x_m;               /* tail wheel axle ahead of the c.g. (negative: aft) */
    double tail_gear_z_m;               /* tail wheel axle below the c.g. */
    double tail_wheel_radius_m;
    double tail_gear_stiffness_n_per_m;
    double tail_gear_damping_n_s_per_m;
    double wheel_friction_coeff; /* tyre on ground, longitudinal (rolling, brakes off) */

    /* Touchdown limits (the scenario may override them). */
    double touchdown_u_max_mps;       /* u_s: 30 mph for the S-58 */
    double touchdown_w_max_mps;       /* w_s: 8 ft/s for the S-58 */
    double touchdown_crash_factor;    /* E above this (with E of Eq. 18) is a crash, not hard */
    double touchdown_pitch_min_rad;   /* nose-down limit (nose-over) */
    double touchdown_pitch_max_rad;   /* nose-up limit (tail strike) */
    double touchdown_rotor_min_ratio; /* Omega/Omega_0 below which the rotor cannot cushion */

    /* Low-rotor-RPM warning (sim/model/low_rotor.h), one for the horn and the HUD: on below
     * low_rotor_warning_ratio of Omega_0, off again at or above that plus the hysteresis. */
    double low_rotor_warning_ratio;
    double low_rotor_hysteresis_ratio;

    heli_sound sound;

    /* ---- Skids and look (the light trainer; docs/formats.md "skids" and "look"). ---- */
    heli_gear_kind gear_kind; /* which of the gear blocks above or below holds the gear */
    heli_skids skids;         /* gear_kind HELI_GEAR_SKIDS only; zero for wheels */
    heli_look look;
} heli_params;

/* Constants that follow from the parameters and the air density (docs/model.md 16.1). */
typedef struct heli_derived {
    double rho_kg_m3;     /* air density they were computed for */
    double disk_area_m2;  /* S = pi R^2 */
    double solidity;      /* sigma = b c/(pi R) */
    double lock_number;   /* gamma_L = rho a c R^4 / I_beta */
    double mass_ratio;    /* upsilon-bar = b m_beta/(rho S R) */
    double k_gamma;       /* aerodynamic flap damping (Eq. 15, second "K_beta") */
    double k1, k2, k3;    /* Eq. 15 */
    double k_beta_offset; /* hinge-offset part of K_beta (spring excluded) */
    double weight_n;      /* m g */
} heli_derived;

/* Fills p with the S-58-class example of docs/model.md (Table 1 and Section 2.2 estimates). */
void heli_params_s58(heli_params *p);

/* Fills s with the S-58's sound (also the helicopter file's defaults for a file without them). */
void heli_sound_s58(heli_sound *s);

/* Computes the derived constants for the air density rho_kg_m3. */
void heli_derive(const heli_params *p, double rho_kg_m3, heli_derived *d);

/* The rigging: the pilot's lever and stick positions and the blade angles they command,
 * linearly over the rigging ranges (docs/formats.md, "Input mapping"). Collective lever 0 full down
 * (collective_min_rad) to 1 full up; cyclic stick -1 full forward (cyclic_min_rad) to +1 full
 * aft. Positions outside those ranges map outside the rigging (callers clamp). */
double heli_collective_position(const heli_params *p, double collective_rad);
double heli_cyclic_position(const heli_params *p, double cyclic_rad);
double heli_collective_rad(const heli_params *p, double lever_position);
double heli_cyclic_rad(const heli_params *p, double stick_position);

/* The landing gear at rest, what the ODE world's contacts can carry (sim/world/world.h): the
 * c.g. must lie between the axles (main ahead, tail behind), and each wheel's contact sphere,
 * whose depth in the ground is the strut's compression, must sink less than its radius under
 * its static share of the weight: the tail wheel carries W x_main / (x_main - x_tail), each of
 * the two mains half of W (-x_tail) / (x_main - x_tail). Past the radius the axle would be
 * underground; with the c.g. at the tail wheel (tail_gear_x_m 0) it carries all the weight,
 * sinks 0.71 m on the S-58's 0.2 m tyre, and the helicopter teeters on it (ODE's LCP solver
 * then failed in the roll-out). The S-58's tail wheel carries 15 % and sinks 0.11 m. Skids
 * the same with their contacts (heli_gear_contacts): the toes for the mains, the heels (both
 * skids' rear ends, skids.rear_x_m) for the tail wheel. */
typedef struct heli_gear_limits {
    double tail_x_min_m, tail_x_max_m; /* tail_gear_x_m (skids.rear_x_m) strictly between
                                          (-HUGE_VAL: none) */
    double weight_max_n;               /* the largest weight the gear carries so (HUGE_VAL) */
} heli_gear_limits;

/* The limits for p's gear at p->mass_kg (weight_max_n for its geometry, any mass); the
 * tail limits need main_gear_x_m (skids.front_x_m) > 0 (else both are 0: no tail position
 * works). */
void heli_gear_limits_of(const heli_params *p, heli_gear_limits *out);

/* ---- Ground contacts, whatever the gear (the ODE world's spheres, the optimizer's clearance
 * rows, the pilots' clearances). ---- */

/* One contact sphere in body axes from the c.g. (x forward, z down); a pair of wheels or skid
 * ends that the Plane2D joint keeps level is one sphere with their summed stiffness and
 * damping. */
typedef struct heli_contact {
    double x_m, z_m;          /* the sphere's centre: the axle, or the tube's centre line */
    double radius_m;          /* its bottom lies z_m + radius_m below the c.g. at zero pitch */
    double stiffness_n_per_m; /* the spring of the pair it stands for */
    double damping_n_s_per_m;
} heli_contact;

enum {
    HELI_CONTACT_MAIN = 0,  /* the main wheels, or the skids' toes */
    HELI_CONTACT_TAIL = 1,  /* the tail wheel, or the skids' heels */
    HELI_CONTACT_GUARD = 2, /* the tail-rotor guard (skids only): on the ground it is a crash */
    HELI_CONTACTS_MAX = 3
};

/* Fills c with the gear's contacts in the order above and returns their count: 2 for wheels
 * (the mains as one sphere of twice a wheel's spring, the tail wheel), 3 for skids (toes and
 * heels each twice a skid end's spring; the guard as stiff as the heels, with the tube's
 * radius). */
int heli_gear_contacts(const heli_params *p, heli_contact c[HELI_CONTACTS_MAX]);

/* The friction coefficient of the gear on the ground: rolling wheels, or sliding skids. */
double heli_gear_friction_coeff(const heli_params *p);

/* What each contact is called in messages ("main wheel", "tail wheel", "skid toes", "skid
 * heels", "tail-rotor guard"). */
const char *heli_contact_name(const heli_params *p, int i);

/* Returns the name of the first parameter outside its physical range, or NULL if all are
 * acceptable. Used as a last guard by every entry point (files validate with ranges first). */
const char *heli_params_check(const heli_params *p);

#endif
