/* kernel.inc: the explicit right-hand side given the induced velocity (docs/model.md 4-11).
 *
 * Written once, compiled twice: kernel_real.c includes it with KR = double and
 * kernel_cplx.c with KR = double complex (complex-step derivatives for the optimizer). The
 * includer defines:
 *   KR              the number type
 *   KEVAL           the output struct (model_eval or model_eval_c)
 *   KENTRY          the entry point's name
 *   KSQRT KSIN KCOS KPOW(x, p) KATAN2(y, x)   functions on KR
 *   KRE(x)          the real part, used for every comparison (so branches follow the real
 *                   path, as complex step requires)
 * Equation numbers are the paper's; section numbers are docs/model.md's.
 */

static KR k_sq(KR x)
{
    return x * x;
}

static KR k_clamp(KR x, double lo, double hi)
{
    if (KRE(x) < lo) return lo;
    if (KRE(x) > hi) return hi;
    return x;
}

/* Smooth max and min (MODEL 6.2): within eps/2 of the exact ones, C-infinity. */
static KR k_smax(KR a, KR b, double eps)
{
    return 0.5 * (a + b + KSQRT(k_sq(a - b) + eps * eps));
}
static KR k_smin(KR a, KR b, double eps)
{
    return 0.5 * (a + b - KSQRT(k_sq(a - b) + eps * eps));
}

/* |x| following the real part's sign (exact for complex step away from 0). */
static KR k_abs(KR x)
{
    return KRE(x) < 0.0 ? -x : x;
}

/* The C1 power x^(c1) for x >= 0, with the two values the models use done without pow. */
static KR k_pow_c1(KR x, double c1)
{
    if (c1 == 0.5) return KSQRT(x);
    if (c1 == 1.0) return x;
    return KRE(x) > 0.0 ? KPOW(x, c1) : (KR)0.0;
}

/* Stalled band [x_a, x_b] of MODEL 6.2 for hub-plane inflow lambda and collective theta_0. */
static void k_stall_edges(const model *m, KR lambda, KR theta0, KR *xa, KR *xb)
{
    const heli_params *p = &m->p;
    if (m->opts.aero == MODEL_AERO_SIMPLE) {
        *xa = 0.0;
        *xb = 0.0;
        return;
    }
    const double tt = p->blade_twist_rad, B = p->tip_loss_factor;
    const KR D = p->stall_angle_rad - theta0 + 0.75 * tt;
    const KR disc = D * D + 4.0 * tt * lambda;
    KR sq;
    if (m->opts.smooth) {
        sq = KSQRT(k_smax(disc, 0.0, m->smooth_eps_delta));
    } else {
        if (KRE(disc) <= 0.0) {
            *xa = 0.0;
            *xb = 0.0;
            return;
        }
        sq = KSQRT(disc);
    }
    /* Each root has two algebraically equal forms; take the one with the larger denominator
     * so that neither cancels (r_out = (D - sq)/(2 tt) = -2 lambda/(D + sq), and r_in alike). */
    const KR den_out = D + sq, den_in = D - sq;
    const KR r_out =
        fabs(KRE(den_out)) > fabs(2.0 * tt) ? -2.0 * lambda / den_out : (D - sq) / (2.0 * tt);
    const KR r_in =
        fabs(KRE(den_in)) > fabs(2.0 * tt) ? -2.0 * lambda / den_in : (D + sq) / (2.0 * tt);
    if (m->opts.smooth) {
        const double ex = m->smooth_eps_x;
        *xa = m->opts.stall_literal ? (KR)0.0 : k_smin(k_smax(r_in, 0.0, ex), B, ex);
        *xb = k_smin(k_smax(r_out, 0.0, ex), B, ex);
    } else {
        *xa = m->opts.stall_literal ? (KR)0.0 : k_clamp(r_in, 0.0, B);
        *xb = k_clamp(r_out, 0.0, B);
    }
}

/* Blade-element coefficients (Eqs. 9a-9c) in the plane of (mu, lambda). */
typedef struct k_coeffs {
    KR m1, m2, m3, m4; /* x_b^n - x_a^n */
    KR c_t, c_h, c_q;
} k_coeffs;

static void k_moments(const model *m, KR xa, KR xb, k_coeffs *k)
{
    const KR a2 = xa * xa, b2 = xb * xb;
    k->m1 = xb - xa;
    k->m2 = b2 - a2;
    k->m3 = b2 * xb - a2 * xa;
    k->m4 = b2 * b2 - a2 * a2;
    (void)m;
}

static KR k_thrust_coeff(const model *m, const k_coeffs *k, KR mu, KR lambda, KR th0, KR ths)
{
    const heli_params *p = &m->p;
    const double B = p->tip_loss_factor, kk = p->stall_lift_factor;
    const double sa2 = 0.5 * m->d.solidity * p->lift_slope_per_rad;
    const KR L2 = B * B - kk * k->m2, L3 = B * B * B - kk * k->m3;
    KR ct = sa2 * (L3 * th0 / 3.0 - L2 * lambda / 2.0 + L2 * mu * ths / 2.0);
    if (m->opts.second_order) {
        const KR L1 = B - kk * k->m1, L4 = B * B * B * B - kk * k->m4;
        ct += sa2 * L1 * mu * mu * th0 / 2.0;
        ct += sa2 * p->blade_twist_rad * (L4 - L3) / 4.0;
    }
    return ct;
}

static void k_hq_coeffs(const model *m, k_coeffs *k, KR mu, KR lambda, KR th0, KR ths, KR bc,
                        KR qbar)
{
    const heli_params *p = &m->p;
    const double B = p->tip_loss_factor, kk = p->stall_lift_factor, sig = m->d.solidity;
    const double sa2 = 0.5 * sig * p->lift_slope_per_rad;
    const double cd0 = p->profile_drag_coeff, cds = p->stall_drag_coeff;
    const KR L1 = B - kk * k->m1, L2 = B * B - kk * k->m2, L3 = B * B * B - kk * k->m3;
    const KR L4 = B * B * B * B - kk * k->m4;
    const KR wh = m->opts.ch_profile_literal ? k->m4 : k->m2; /* [D] x_s^2 weight */
    k->c_h = sig / 4.0 * ((1.0 - wh) * cd0 + wh * cds) * mu +
             sa2 * ((L2 * ths / 4.0 + L1 * mu * th0 / 2.0) * lambda +
                    (-L3 * th0 / 3.0 + 3.0 * L2 * lambda / 4.0 - L2 * mu * ths / 4.0 +
                     L2 * mu * bc / 4.0) *
                        bc);
    k->c_q = sig / 8.0 * ((1.0 - k->m4) * cd0 + k->m4 * cds) +
             sa2 * ((L3 * th0 / 3.0 - L2 * lambda / 2.0 + L2 * mu * ths / 4.0) * lambda +
                    (-L4 * ths / 8.0 - L2 * mu * lambda / 2.0 - L4 * bc / 8.0) * bc);
    if (m->opts.second_order) {
        k->c_q += sig / 8.0 * mu * mu * ((1.0 - k->m2) * cd0 + k->m2 * cds) +
                  sa2 * (-3.0 / 16.0 * L2 * mu * mu * bc * bc + L2 * mu * mu * ths * bc / 16.0 -
                         L4 * qbar * qbar / 8.0);
    }
}

/* Quasi-steady longitudinal flapping (Eq. 14 as repaired in MODEL 7.2). */
static KR k_flapping(const model *m, KR kbeta, KR mu, KR lambda, KR th0, KR ths, KR qbar)
{
    const heli_derived *d = &m->d;
    const KR den = kbeta * kbeta + d->k_gamma * d->k_gamma;
    KR qterm = 2.0 + kbeta;
    if (m->opts.flap_q_derived) qterm = 2.0 + 2.0 * d->k_beta_offset + kbeta * d->k1 / d->k_gamma;
    return d->k_gamma / den *
           (-d->k1 * ths - 2.0 * d->k2 * mu * th0 + d->k3 * mu * lambda + qterm * qbar);
}

/* The induced-flow residual R_v of MODEL 5.7 in the plane (mu_t, nu_t) for thrust c_t.
 * Negative thrust mirrors (v, nu) (MODEL 5.5). Also returns vbar, s^2 and the hatted ratios. */
static KR k_inflow_residual(const model *m, KR v, KR mu_t, KR nu_t, KR c_t, KR *vbar_out,
                            KR *s2_out, KR *muh_out, KR *nuh_out)
{
    const double sgn = KRE(c_t) < 0.0 ? -1.0 : 1.0;
    const KR ct = sgn * c_t, vv = sgn * v, nn = sgn * nu_t;
    const KR vbar = KSQRT(0.5 * ct);
    *vbar_out = vbar;
    const double eps = m->hover_eps;
    const KR e2 = eps * eps * vbar * vbar;
    const KR s2 = (nn * nn + e2) / (mu_t * mu_t + nn * nn + e2);
    *s2_out = s2;
    *muh_out = KRE(vbar) > 0.0 ? mu_t / vbar : (KR)0.0;
    *nuh_out = KRE(vbar) > 0.0 ? nn / vbar : (KR)0.0;
    KR r = vv * vv * (mu_t * mu_t + k_sq(vv - nn)) - ct * ct / 4.0;
    if (m->opts.aero == MODEL_AERO_MODIFIED) {
        KR wc = 1.0;
        if (!m->opts.climb_blend_off && KRE(vbar) > 0.0) {
            const KR t = (nn / vbar + m->climb_delta) / m->climb_delta;
            if (KRE(t) <= 0.0)
                wc = 0.0;
            else if (KRE(t) < 1.0)
                wc = t * t * (3.0 - 2.0 * t);
        }
        const double c1 = m->c1, c2 = m->c2;
        const KR vp = KRE(vv) > 0.0 ? vv : (KR)0.0; /* C1 = 1/2 needs v >= 0 */
        const KR v2 = vp * vp, v3 = v2 * vp, v4 = v2 * v2;
        KR delta;
        if (c1 == 0.5) {
            const KR rv = KSQRT(vp * vbar); /* v^(1/2) vbar^(1/2) */
            delta = 2.0 * nn * (v3 - v2 * rv) + s2 * (v3 * vbar - (1.0 - c2) * v4);
        } else {
            delta = 2.0 * nn * (v3 - v2 * k_pow_c1(vp, c1) * k_pow_c1(vbar, 1.0 - c1)) +
                    s2 * (v2 * k_pow_c1(vp, 2.0 * c1) * k_pow_c1(vbar, 2.0 - 2.0 * c1) -
                          (1.0 - c2) * v4);
        }
        r += wc * delta;
    }
    const double l4 = m->lambda_ref * m->lambda_ref * m->lambda_ref * m->lambda_ref;
    return r / l4;
}

/* The part of an evaluation that does not depend on v. The airframe's terms are the state's
 * alone: computed here, before the rotor's solve, the processor works them out alongside the
 * solve's long chain of dependent operations instead of after it (the same operations on the
 * same values, so the same bits). */
typedef struct k_pre {
    KR omega_r, qbar, kbeta, th0, ths_in;
    KR mu_h, nu_h;
    bool rigid;
    KR gamma, fuselage_drag, stab_aoa, stab_lift; /* the KEVAL fields of the same names */
    KR cth, sth;       /* rigid: cos and sin of the pitch; point mass: of the control plane */
    KR sg, cg, cos_pg; /* rigid: sin and cos of gamma (stab_lift_in_forces), cos(pitch - gamma) */
    double cs, ss;     /* cos and sin of the shaft tilt */
} k_pre;

/* Airframe (Eqs. 3-4, MODEL 9): the flight path, the fuselage drag and the stabilizer. */
static void k_airframe(const model *m, const KR *x, const KR *c, k_pre *pre)
{
    const heli_params *p = &m->p;
    const KR u = x[MODEL_U], w = x[MODEL_W], pitch = x[MODEL_PITCH], q = x[MODEL_Q];
    const double rho = m->d.rho_kg_m3;
    const KR vel2 = u * u + w * w;
    pre->gamma = (KRE(u) == 0.0 && KRE(w) == 0.0) ? (KR)0.0 : KATAN2(-w, u);
    const KR uabs = m->opts.smooth ? KSQRT(u * u + 0.01) : k_abs(u);
    pre->fuselage_drag = 0.5 * rho * p->fuselage_drag_area_m2 * u * uabs;
    if (pre->rigid) {
        const KR wq = w + p->stab_aft_of_cg_m * q;
        const KR flow = (KRE(u) == 0.0 && KRE(wq) == 0.0) ? (KR)0.0 : KATAN2(wq, u);
        pre->stab_aoa = pitch + p->stab_incidence_rad + flow;
        const double L = p->stab_stall_rad;
        KR sat;
        if (m->opts.smooth) {
            const double e = 0.01;
            sat = 0.5 *
                  (KSQRT(k_sq(pre->stab_aoa + L) + e * e) - KSQRT(k_sq(pre->stab_aoa - L) + e * e));
        } else {
            sat = k_clamp(pre->stab_aoa, -L, L);
        }
        pre->stab_lift = 0.5 * rho * vel2 * p->stab_area_m2 * p->stab_lift_slope_per_rad * sat;
        pre->cs = cos(p->shaft_tilt_rad);
        pre->ss = sin(p->shaft_tilt_rad);
        pre->cth = KCOS(pitch);
        pre->sth = KSIN(pitch);
        pre->sg = m->opts.stab_lift_in_forces ? KSIN(pre->gamma) : (KR)0.0;
        pre->cg = m->opts.stab_lift_in_forces ? KCOS(pre->gamma) : (KR)0.0;
        pre->cos_pg = KCOS(pitch - pre->gamma);
    } else {
        pre->stab_aoa = 0.0;
        pre->stab_lift = 0.0;
        pre->sg = pre->cg = pre->cos_pg = 0.0;
        pre->cs = pre->ss = 0.0;
        const KR phi = c[MODEL_CYCLIC];
        pre->cth = KCOS(phi);
        pre->sth = KSIN(phi);
    }
}

static void k_prepare(const model *m, const KR *x, const KR *c, k_pre *pre)
{
    const heli_params *p = &m->p;
    const KR u = x[MODEL_U], w = x[MODEL_W], pitch = x[MODEL_PITCH], q = x[MODEL_Q];
    const KR omega = x[MODEL_OMEGA];
    pre->rigid = m->opts.dyn == MODEL_DYN_RIGID;
    pre->th0 = c[MODEL_COLLECTIVE];
    pre->ths_in = c[MODEL_CYCLIC];
    pre->omega_r = omega * p->rotor_radius_m;
    pre->qbar = pre->rigid ? q / omega : (KR)0.0;
    pre->kbeta =
        p->flap_spring_n_m_per_rad / (p->flap_inertia_kg_m2 * omega * omega) + m->d.k_beta_offset;
    /* Hub velocity (Eq. 12, the paper's small-angle lumping) and the hub plane (MODEL 4);
     * for the point mass the control plane phi is the TPP and there is no hub offset. */
    const KR uh = pre->rigid ? u - p->hub_above_cg_m * q : u;
    const KR wh = pre->rigid ? w + p->hub_aft_of_cg_m * q : w;
    const KR phi_h = pre->rigid ? pitch - p->shaft_tilt_rad : c[MODEL_CYCLIC];
    const KR cph = KCOS(phi_h), sph = KSIN(phi_h);
    pre->mu_h = (uh * cph - wh * sph) / pre->omega_r;
    pre->nu_h = (uh * sph + wh * cph) / pre->omega_r;
    k_airframe(m, x, c, pre);
}

/* The rotor given v: flapping, TPP, stall, C_T and the induced-flow residual. Leaves the
 * blade-element plane quantities in *mu_bem, *lam_bem and the moments in *k. */
static void k_rotor(const model *m, const k_pre *pre, KR v, KEVAL *o, k_coeffs *k, KR *mu_bem,
                    KR *lam_bem)
{
    const heli_derived *d = &m->d;
    const KR th0 = pre->th0;
    o->mu_h = pre->mu_h;
    o->nu_h = pre->nu_h;
    o->v = v;
    o->lambda_h = v - pre->nu_h;

    KR bc, ths;
    if (pre->rigid) {
        ths = pre->ths_in;
        if (!m->opts.lambda_literal) {
            /* [D/C] hub plane for the blade element and the flapping. */
            *mu_bem = o->mu_h;
            *lam_bem = o->lambda_h;
            bc = k_flapping(m, pre->kbeta, *mu_bem, *lam_bem, th0, ths, pre->qbar);
        } else {
            /* Paper-literal: TPP quantities everywhere, a fixed point on beta_c. */
            bc = k_flapping(m, pre->kbeta, o->mu_h, o->lambda_h, th0, ths, pre->qbar);
            for (int it = 0; it < 8; it++) {
                const KR cb = KCOS(bc), sb = KSIN(bc);
                const KR mut = o->mu_h * cb + o->nu_h * sb, nut = o->nu_h * cb - o->mu_h * sb;
                bc = k_flapping(m, pre->kbeta, mut, v - nut, th0, ths, pre->qbar);
            }
            const KR cb = KCOS(bc), sb = KSIN(bc);
            *mu_bem = o->mu_h * cb + o->nu_h * sb;
            *lam_bem = v - (o->nu_h * cb - o->mu_h * sb);
        }
    } else {
        /* Point mass: zero flapping relative to the control plane, and the feathering that
         * keeps it so (MODEL 11). */
        bc = 0.0;
        *mu_bem = o->mu_h;
        *lam_bem = o->lambda_h;
        ths = (-2.0 * d->k2 * *mu_bem * th0 + d->k3 * *mu_bem * *lam_bem) / d->k1;
    }
    o->beta_c = bc;
    o->theta_s_eff = ths;

    /* Tip-path plane: rotate the hub-plane components by beta_c (phi_T = phi_H - beta_c). */
    const KR cb = KCOS(bc), sb = KSIN(bc);
    o->mu_t = o->mu_h * cb + o->nu_h * sb;
    o->nu_t = o->nu_h * cb - o->mu_h * sb;
    o->lambda_t = v - o->nu_t;

    k_stall_edges(m, *lam_bem, th0, &o->x_a, &o->x_b);
    k_moments(m, o->x_a, o->x_b, k);
    o->c_t = k_thrust_coeff(m, k, *mu_bem, *lam_bem, th0, ths);
    o->residual = k_inflow_residual(m, v, o->mu_t, o->nu_t, o->c_t, &o->vbar, &o->sin2_alpha_r,
                                    &o->mu_hat, &o->nu_hat);
    o->chi = KRE(o->vbar) > 0.0 ? v / o->vbar : (KR)0.0;
}

#ifdef KRESID
/* The residual alone, for the induced-velocity solver. */
static KR KRESID(const model *m, const k_pre *pre, KR v, KEVAL *o)
{
    k_coeffs k;
    KR mu_bem, lam_bem;
    k_rotor(m, pre, v, o, &k, &mu_bem, &lam_bem);
    return o->residual;
}
#endif

/* Everything else given the rotor: H, Q, hub moment, loads, airframe, right-hand side. */
static void k_finish(const model *m, const KR *x, const k_pre *pre, KR qe, KEVAL *o, k_coeffs *k,
                     KR mu_bem, KR lam_bem)
{
    const heli_params *p = &m->p;
    const heli_derived *d = &m->d;
    const KR q = x[MODEL_Q];
    const KR th0 = pre->th0, bc = o->beta_c, ths = o->theta_s_eff, qbar = pre->qbar;
    const double R = p->rotor_radius_m, rho = d->rho_kg_m3;
    const bool rigid = pre->rigid;

    k_hq_coeffs(m, k, mu_bem, lam_bem, th0, ths, bc, qbar);
    o->c_h = k->c_h;
    o->c_q = k->c_q;
    /* Hub moment (Eq. 9d). */
    if (rigid) {
        const double B = p->tip_loss_factor, kk = p->stall_lift_factor, xb = p->hinge_offset_ratio;
        const double sa2 = 0.5 * d->solidity * p->lift_slope_per_rad;
        const double xoff =
            m->opts.hub_offset_consistent ? xb * (p->blade_cg_ratio - xb) : xb * p->blade_cg_ratio;
        const KR omega = x[MODEL_OMEGA];
        const KR kf = p->flap_spring_n_m_per_rad / (p->blade_mass_kg * R * R * omega * omega);
        KR cmy = -0.5 * xoff * d->mass_ratio * bc - 0.5 * d->mass_ratio * kf * bc;
        if (!m->opts.cm_q_term_off) cmy += -xb * sa2 * (B * B * B - kk * k->m3) * qbar / 6.0;
        o->c_my = cmy;
    } else {
        o->c_my = 0.0;
    }

    /* Dimensional rotor loads at the actual rotor speed. */
    const KR q_dyn = rho * d->disk_area_m2 * pre->omega_r * pre->omega_r;
    o->thrust_n = o->c_t * q_dyn;
    o->hforce_n = o->c_h * q_dyn;
    o->torque_n_m = o->c_q * q_dyn * R;
    o->hub_moment_n_m = o->c_my * q_dyn * R;

    o->alpha_e_rad = th0 - 4.0 / 3.0 * lam_bem;

    /* Airframe (k_airframe, computed before the solve). */
    o->gamma_rad = pre->gamma;
    o->fuselage_drag_n = pre->fuselage_drag;
    o->stab_aoa_rad = pre->stab_aoa;
    o->stab_lift_n = pre->stab_lift;

    const double g = HELI_G_MPS2, mass = p->mass_kg;
    const KR cth = pre->cth, sth = pre->sth;
    if (rigid) {
        /* Rotor forces in body axes (Eq. 2) and the equations of motion (1b-1f). */
        const double cs = pre->cs, ss = pre->ss;
        o->t_b_n = o->thrust_n * cs + o->hforce_n * ss;
        o->h_b_n = -o->thrust_n * ss + o->hforce_n * cs;
        o->du = -(o->t_b_n * sth + o->h_b_n * cth + o->fuselage_drag_n) / mass;
        o->dw = -(o->t_b_n * cth - o->h_b_n * sth) / mass + g;
        if (m->opts.stab_lift_in_forces) {
            o->du += -o->stab_lift_n * pre->sg / mass;
            o->dw += -o->stab_lift_n * pre->cg / mass;
        }
        o->dpitch = q;
        o->dq = (o->hub_moment_n_m - o->t_b_n * p->hub_aft_of_cg_m + o->h_b_n * p->hub_above_cg_m -
                 o->stab_lift_n * pre->cos_pg * p->stab_aft_of_cg_m) /
                p->pitch_inertia_kg_m2;
    } else {
        o->t_b_n = o->thrust_n;
        o->h_b_n = o->hforce_n;
        /* cth, sth: of the control plane phi */
        o->du = -(o->thrust_n * sth + o->hforce_n * cth + o->fuselage_drag_n) / mass;
        o->dw = -(o->thrust_n * cth - o->hforce_n * sth) / mass + g;
        o->dpitch = 0.0;
        o->dq = 0.0;
    }
    o->domega = (qe - o->torque_n_m) / p->rotor_inertia_kg_m2;
}

void KENTRY(const model *m, const KR *x, const KR *c, KR v, KR qe, KEVAL *o)
{
    k_pre pre;
    k_coeffs k;
    KR mu_bem, lam_bem;
    k_prepare(m, x, c, &pre);
    k_rotor(m, &pre, v, o, &k, &mu_bem, &lam_bem);
    k_finish(m, x, &pre, qe, o, &k, mu_bem, lam_bem);
}
