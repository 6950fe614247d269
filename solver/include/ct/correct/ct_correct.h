// ct_correct.h: one Coach-Trainee correction step of one chain (paper section 4, and steps 2
// to 4 of section 5): evaluate each constraint row on the COACH (the state the caller passes:
// the new time, or the step's start under ct_walk's goal_time reading) and on the TRAINEE (at
// its previous corrected configuration), the transition values F, the nominal task dx, then
// the general solution on the chain's dofs.
//
// The caller owns the full-body velocity qvel (nv): on entry it holds the secondary task dz
// for every dof; the dofs outside the chain keep it (they follow the coach), the chain's dofs
// are overwritten by the solution. The motion of the dofs outside the chain (a root that
// follows the coach, say) is accounted for in the main task:
//   J_chain dtheta = dx - J_rest dz_rest.
// Integrating qvel once (ct_qpos_integrate) applies every chain of a step together.
#ifndef CT_CORRECT_H
#define CT_CORRECT_H

#include "ct/kin/ct_constraint.h"
#include "ct/math/ct_solve.h"

#define CT_CORRECT_MAX_ROWS 16   // a leg: floor, 2 plant rows, 3 rows of the sole's other end,
                                 // 7 joint limits

// ---------------------------------------------------------------- definition
typedef struct ct_correct_def_ {
  ctu_pinv_def pinv;   // damping of the pseudo-inverse
} ct_correct_def;

// Default definition.
ct_correct_def ct_default_correct_def(void);

// ---------------------------------------------------------------- workspace
typedef struct ct_correct_ws_ {
  int nv;
  ctu_solve_ws solve;   // sized CT_CORRECT_MAX_ROWS x CT_CHAIN_MAX_DOF
  mjtNum* scratch;     // (3*nv)
  mjtNum* jfull;       // (CT_CORRECT_MAX_ROWS * nv) full Jacobian rows
  double* J;           // (CT_CORRECT_MAX_ROWS * CT_CHAIN_MAX_DOF) chain Jacobian
  double* dz;          // (CT_CHAIN_MAX_DOF) chain part of dz
  double* dth;         // (CT_CHAIN_MAX_DOF)
} ct_correct_ws;

// Allocate a workspace for a model with nv dofs.
ct_status ct_correct_ws_init(ct_correct_ws* ws, int nv);

// Free a workspace (safe on a zeroed or already freed workspace).
void ct_correct_ws_free(ct_correct_ws* ws);

// ---------------------------------------------------------------- diagnostics (data)
typedef struct ct_correct_diag_ {
  int nrows;
  double xc[CT_CORRECT_MAX_ROWS];            // coach value of each row
  double xt[CT_CORRECT_MAX_ROWS];            // trainee value before the step
  ctu_transition tr[CT_CORRECT_MAX_ROWS];     // every transition variable of each row, as
                                             // computed (tr[i].f before any f_override)
  double f[CT_CORRECT_MAX_ROWS];             // f actually used (override applied, in [0,1])
  double dx_eff[CT_CORRECT_MAX_ROWS];        // nominal task after root-motion compensation,
                                             // tr[i].dx - J_rest dz_rest (units of the row)
  ctu_pinv_diag pinv;                        // rank and damping of the main-task Jacobian
} ct_correct_diag;

// ---------------------------------------------------------------- the step
// coach: the state that sets the goals (the new time, or the step's start: the caller's
// reading), trainee: previous corrected state, both after ct_kin_forward.
// f_override (nrows) may be NULL; an entry >= 0 replaces the computed f of its row (used by
// switching automata such as the walking one; values above 1 count as 1). diag may be NULL.
//
// Per row i: xc = measure(coach) (value only), xt = measure(trainee) with its full Jacobian
// row over the nv dofs, tr = ct_con_eval(xc, xt), then
//   dx_eff = tr.dx - sum over dofs v outside the chain of J[i][v] qvel[v]
//   f      = f_override[i] if given (>= 0), else tr.f
// and the chain's qvel = ctu_solve(J restricted to the chain, dx_eff, f, qvel on the chain).
// Details decided here:
// - "outside the chain" is every other dof, whatever qvel holds for it when called: if a
//   chain's rows depend on the dofs of another chain corrected before it in the same step,
//   its compensation uses that chain's corrected values (order the calls accordingly).
// - the measure's Jacobian row is that of the trainee (the state the step starts from).
// - nrows = 0 leaves qvel untouched (the chain keeps dz) and returns CT_OK.
// - errors: CT_ERR_ARG (NULL pointer, nrows < 0), CT_ERR_SIZE (nrows > CT_CORRECT_MAX_ROWS,
//   chain->ndof > CT_CHAIN_MAX_DOF, m->nv != ws->nv); CT_ERR_NUMERIC when a measure or the
//   solution is not finite, in which case the chain keeps dz. qvel is untouched on
//   CT_ERR_ARG / CT_ERR_SIZE.
// - no allocation: the workspace and fixed-size arrays of CT_CORRECT_MAX_ROWS.
ct_status ct_correct_chain(ct_correct_ws* ws, const ct_correct_def* def, const mjModel* m,
                           const mjData* coach, const mjData* trainee, const ct_chain* chain,
                           const ct_con* rows, int nrows, const double* f_override,
                           mjtNum* qvel, ct_correct_diag* diag);

// The same with two priority levels (ctu_solve_priority): the last nsec of the nrows rows are
// the secondary level, solved in the null space of the others (0 <= nsec <= nrows; nsec = 0
// is ct_correct_chain). The walking case study puts the driving point's horizontal follow
// rows there (ct_walk.h, CT_CONTACT_XY_FOLLOW): the floor row first, then as little
// horizontal motion as the chain allows. diag->pinv is the primary level's.
ct_status ct_correct_chain_priority(ct_correct_ws* ws, const ct_correct_def* def,
                                    const mjModel* m, const mjData* coach, const mjData* trainee,
                                    const ct_chain* chain, const ct_con* rows, int nrows, int nsec,
                                    const double* f_override, mjtNum* qvel,
                                    ct_correct_diag* diag);

#endif
