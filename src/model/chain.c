/*
 * chain.c - the planar chain's recursion (see chain.h for the equations,
 * frames and signs).
 */
#include "model/chain.h"
#include "numerics/trig.h"

#include <math.h>
#include <string.h>

/* The 2-D helpers: a rotation about Z (by the angle whose cosine is c and
 * sine s), a × b (its Z component), and a point's velocity and acceleration
 * from its frame's origin (ω × r terms). */
static void rotate(double c, double s, const double r[2], double out[2])
{
    out[0] = c * r[0] - s * r[1];
    out[1] = s * r[0] + c * r[1];
}

static double cross(const double a[2], const double b[2]) { return a[0] * b[1] - a[1] * b[0]; }

/* The acceleration of a point at r from a frame's origin: a_o + α × r - ω² r. */
static void point_acc(const double ao[2], double alpha, double omega, const double r[2],
                      double out[2])
{
    out[0] = ao[0] - alpha * r[1] - omega * omega * r[0];
    out[1] = ao[1] + alpha * r[0] - omega * omega * r[1];
}

static void point_vel(const double vo[2], double omega, const double r[2], double out[2])
{
    out[0] = vo[0] - omega * r[1];
    out[1] = vo[1] + omega * r[0];
}

/* The configuration: every body's angle, the offsets of its joint from its
 * parent's origin and of its CG from its own origin (ground axes), and the
 * positions. The only trigonometry of an evaluation: the angles first, then
 * their sines and cosines, each independent of the others (with fast,
 * hn_sincos, inline, so that they are computed side by side; else libm's),
 * then the offsets. */
static void place(const hn_model *m, const double t1q[3], const double *q, int fast,
                  hn_chain_point *p)
{
    const int n = m->nbody;
    double sn[HN_MAX_BODIES + 1], cs[HN_MAX_BODIES + 1];
    p->n = n;
    p->angle[0] = t1q[0];
    for (int k = 0; k < n; k++)
        p->angle[k + 1] = p->angle[k] + q[k];
    if (fast)
        for (int c = 0; c <= n; c++)
            hn_sincos(p->angle[c], &sn[c], &cs[c]);
    else
        for (int c = 0; c <= n; c++) {
            sn[c] = sin(p->angle[c]);
            cs[c] = cos(p->angle[c]);
        }
    p->origin[0][0] = p->cg[0][0] = t1q[1];
    p->origin[0][1] = p->cg[0][1] = t1q[2];
    p->joint_offset[0][0] = p->joint_offset[0][1] = 0.0;
    p->cg_offset[0][0] = p->cg_offset[0][1] = 0.0;
    for (int k = 0; k < n; k++) {
        const hn_body *b = &m->body[k];
        int c = k + 1;
        rotate(cs[k], sn[k], b->joint_in_parent_m, p->joint_offset[c]);
        rotate(cs[c], sn[c], b->com_m, p->cg_offset[c]);
        for (int i = 0; i < 2; i++) {
            p->origin[c][i] = p->origin[k][i] + p->joint_offset[c][i];
            p->cg[c][i] = p->origin[c][i] + p->cg_offset[c][i];
        }
    }
}

/* The rates and accelerations at a placed configuration, from T1's (v, a)
 * (angular first, then X, Y) and the joints' u and u̇. Of the bodies below
 * the head, with velocities 0 their origins' and CGs' velocities are left
 * unset (the loads read accelerations and angular rates only), and with
 * head_only their CGs' velocities and accelerations: every value computed
 * is the one the whole pass gives. */
static void move_parts(const hn_model *m, const double t1v[3], const double t1a[3], const double *u,
                       const double *udot, int velocities, int head_only, hn_chain_point *p)
{
    const int n = m->nbody;
    p->omega[0] = t1v[0];
    p->alpha[0] = t1a[0];
    for (int i = 0; i < 2; i++) {
        p->origin_v[0][i] = p->cg_v[0][i] = t1v[1 + i];
        p->origin_a[0][i] = p->cg_a[0][i] = t1a[1 + i];
    }
    for (int k = 0; k < n; k++) {
        int c = k + 1;
        if (velocities)
            point_vel(p->origin_v[k], p->omega[k], p->joint_offset[c], p->origin_v[c]);
        point_acc(p->origin_a[k], p->alpha[k], p->omega[k], p->joint_offset[c], p->origin_a[c]);
        p->omega[c] = p->omega[k] + u[k];
        p->alpha[c] = p->alpha[k] + udot[k];
        if (head_only && c < n)
            continue;
        if (velocities)
            point_vel(p->origin_v[c], p->omega[c], p->cg_offset[c], p->cg_v[c]);
        point_acc(p->origin_a[c], p->alpha[c], p->omega[c], p->cg_offset[c], p->cg_a[c]);
    }
}

static void move(const hn_model *m, const double t1v[3], const double t1a[3], const double *u,
                 const double *udot, hn_chain_point *p)
{
    move_parts(m, t1v, t1a, u, udot, 1, 0, p);
}

/* The backward pass from the head down to body `lowest` (0: T1): the
 * parent's force and moment on every moving body; T1's entry is what the
 * ground's prescribed motion must supply to T1's nominal body on top of the
 * neck's load. ext (NULL: none): an external force at the head's CG and
 * moment on the head, which the parent need not supply. */
static void loads_from(const hn_model *m, const double g[2], const double *ext, int lowest,
                       hn_chain_point *p)
{
    const int n = m->nbody;
    double f_up[2] = {0, 0}, n_up = 0.0;
    for (int c = n; c >= lowest; c--) {
        double mass = c > 0 ? m->body[c - 1].mass_kg : HN_T1_NOMINAL_MASS_KG;
        double inertia = c > 0 ? m->body[c - 1].pitch_inertia_kgm2 : HN_T1_NOMINAL_INERTIA_KGM2;
        double ma[2] = {mass * (p->cg_a[c][0] - g[0]), mass * (p->cg_a[c][1] - g[1])};
        double own = inertia * p->alpha[c];
        if (ext && c == n) {
            ma[0] -= ext[0];
            ma[1] -= ext[1];
            own -= ext[2];
        }
        double moment = own + cross(p->cg_offset[c], ma) + n_up;
        if (c < n) /* the child's joint sits at its joint offset from this origin */
            moment += cross(p->joint_offset[c + 1], f_up);
        for (int i = 0; i < 2; i++)
            f_up[i] = p->force[c][i] = ma[i] + f_up[i];
        p->moment[c] = n_up = moment;
    }
}

static void loads(const hn_model *m, const double g[2], const double *ext, hn_chain_point *p)
{
    loads_from(m, g, ext, 0, p);
}

/* The mass matrix at a placed configuration, by composite bodies: a unit
 * rate of joint j (the lower joint of body J = j + 1) turns every body
 * c >= J about o_J, so with d_c = cg_c − o_J
 *     M_ij = Σ_{c>=J} I_c + m_c (cg_c − o_{i+1})·(cg_c − o_J)        (i <= j)
 *          = A_J + (o_J − o_{i+1})·B_J,
 *     A_J = Σ_{c>=J} I_c + m_c |d_c|²,   B_J = Σ_{c>=J} m_c d_c:
 * O(n²), every difference taken near the bodies (no cancellation of
 * positions far from the origin). */
static void mass_matrix(const hn_model *m, const hn_chain_point *p, double *M)
{
    const int n = m->nbody;
    for (int j = n - 1; j >= 0; j--) {
        const int J = j + 1;
        double A = 0.0, B[2] = {0.0, 0.0};
        for (int c = J; c <= n; c++) {
            const hn_body *b = &m->body[c - 1];
            double d[2] = {p->cg[c][0] - p->origin[J][0], p->cg[c][1] - p->origin[J][1]};
            A += b->pitch_inertia_kgm2 + b->mass_kg * (d[0] * d[0] + d[1] * d[1]);
            B[0] += b->mass_kg * d[0];
            B[1] += b->mass_kg * d[1];
        }
        for (int i = 0; i <= j; i++) {
            double r[2] = {p->origin[J][0] - p->origin[i + 1][0],
                           p->origin[J][1] - p->origin[i + 1][1]};
            M[i * n + j] = M[j * n + i] = A + r[0] * B[0] + r[1] * B[1];
        }
    }
}

void hn_chain_mass_matrix(const hn_model *m, const double *q, double *M)
{
    /* The inertia does not depend on T1's pose: T1 at the origin. */
    static const double t1q[3] = {0, 0, 0};
    hn_chain_point p;
    place(m, t1q, q, 0, &p);
    mass_matrix(m, &p, M);
}

int hn_chain_forward(const hn_model *m, const hn_chain_t1 *t1, const double g[2], const double *q,
                     const double *u, const double *tau, hn_chain_head_load_fn head_load,
                     void *head_load_data, double *udot, double *M, hn_chain_point *p)
{
    const int n = m->nbody;
    double Mbuf[HN_MAX_BODIES * HN_MAX_BODIES], rhs[HN_MAX_BODIES], zero[HN_MAX_BODIES] = {0};
    double *mass = M ? M : Mbuf;
    hn_chain_point bias;
    place(m, t1->q, q, 0, &bias);
    mass_matrix(m, &bias, mass);
    /* the velocities only for the head's load (its CG's) and the point's */
    move_parts(m, t1->v, t1->a, u, zero, head_load || p, 0, &bias);
    double ext[3] = {0, 0, 0};
    if (head_load)
        head_load(&bias, ext, head_load_data);
    const double *e = head_load ? ext : NULL;
    loads(m, g, e, &bias);
    for (int i = 0; i < n; i++)
        rhs[i] = tau[i] - bias.moment[i + 1];
    if (!hn_spd_solve(n, mass, rhs, udot))
        return -1;
    if (p) {
        *p = bias;
        move(m, t1->v, t1->a, u, udot, p);
        loads(m, g, e, p);
    }
    return 0;
}

void hn_chain_head_reaction(const hn_model *m, const hn_chain_t1 *t1, const double g[2],
                            const double *q, const double *u, const double *udot,
                            hn_chain_head_load_fn head_load, void *head_load_data, int fast_trig,
                            hn_chain_point *p)
{
    place(m, t1->q, q, fast_trig, p);
    move_parts(m, t1->v, t1->a, u, udot, 1, 1, p); /* the head's CG alone of the CGs */
    double ext[3] = {0, 0, 0};
    if (head_load) /* a function of positions and velocities, as in hn_chain_forward */
        head_load(p, ext, head_load_data);
    loads_from(m, g, head_load ? ext : NULL, m->nbody, p);
}

void hn_chain_station_acc(const hn_chain_point *p, int c, const double r[2], double out[2])
{
    double rg[2];
    rotate(cos(p->angle[c]), sin(p->angle[c]), r, rg);
    point_acc(p->origin_a[c], p->alpha[c], p->omega[c], rg, out);
}

double hn_chain_energy(const hn_model *m, const double g[2], const hn_chain_point *p)
{
    double e = 0.0;
    for (int c = 0; c <= p->n; c++) {
        double mass = c > 0 ? m->body[c - 1].mass_kg : HN_T1_NOMINAL_MASS_KG;
        double inertia = c > 0 ? m->body[c - 1].pitch_inertia_kgm2 : HN_T1_NOMINAL_INERTIA_KGM2;
        const double *v = p->cg_v[c];
        e += 0.5 * mass * (v[0] * v[0] + v[1] * v[1]) + 0.5 * inertia * p->omega[c] * p->omega[c];
        e -= mass * (g[0] * p->cg[c][0] + g[1] * p->cg[c][1]);
    }
    return e;
}

/* The lower-triangular Cholesky factor L of A (L Lᵀ = A) and the
 * reciprocals of its diagonal, r[j] = 1 / L_jj: one division a column, and
 * the factor's columns and both substitutions multiply by them (docs/speed.md,
 * the sixth round). False if A is not positive definite. */
static int cholesky(int n, const double *A, double *L, double *r)
{
    for (int j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (int k = 0; k < j; k++)
            d -= L[j * n + k] * L[j * n + k];
        if (!(d > 0.0))
            return 0;
        L[j * n + j] = sqrt(d);
        r[j] = 1.0 / L[j * n + j];
        for (int i = j + 1; i < n; i++) {
            double v = A[i * n + j];
            for (int k = 0; k < j; k++)
                v -= L[i * n + k] * L[j * n + k];
            L[i * n + j] = v * r[j];
        }
    }
    return 1;
}

/* x = (L Lᵀ)⁻¹ b, r the reciprocals of L's diagonal */
static void cholesky_solve(int n, const double *L, const double *r, const double *b, double *x)
{
    double z[HN_MAX_BODIES];
    for (int i = 0; i < n; i++) {
        double v = b[i];
        for (int k = 0; k < i; k++)
            v -= L[i * n + k] * z[k];
        z[i] = v * r[i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double v = z[i];
        for (int k = i + 1; k < n; k++)
            v -= L[k * n + i] * x[k];
        x[i] = v * r[i];
    }
}

int hn_spd_solve(int n, const double *A, const double *b, double *x)
{
    double L[HN_MAX_BODIES * HN_MAX_BODIES]; /* its lower triangle alone is written and read */
    double r[HN_MAX_BODIES];
    if (!cholesky(n, A, L, r))
        return 0;
    cholesky_solve(n, L, r, b, x);
    return 1;
}

int hn_spd_inverse(int n, const double *A, double *inv)
{
    double L[HN_MAX_BODIES * HN_MAX_BODIES] = {0}, e[HN_MAX_BODIES] = {0}, col[HN_MAX_BODIES];
    double r[HN_MAX_BODIES];
    if (!cholesky(n, A, L, r))
        return 0;
    for (int c = 0; c < n; c++) {
        e[c] = 1.0;
        cholesky_solve(n, L, r, e, col);
        for (int i = 0; i < n; i++)
            inv[i * n + c] = col[i];
        e[c] = 0.0;
    }
    return 1;
}
