// step_report.c: the step benchmark's report: the table of times, the ratio and info lines,
// the CSV (step_bench.h, docs/benchmark.md).
#include "step_bench.h"

// ---------------------------------------------------------------- report
static double ratio(int num, int den) {
  return step_cases[den].med > 0.0 ? step_cases[num].med / step_cases[den].med : 0.0;
}

static void print_ratio(const char* name, double r, const char* def, double target) {
  if (target > 0.0)
    printf("ratio %-28s = %8.2f   %s; target >= %g: %s\n", name, r, def, target,
           r >= target ? "met" : "NOT met");
  else
    printf("ratio %-28s = %8.3f   %s\n", name, r, def);
}

void step_print_table(int nbatch) {
  int i;
  printf("\ntimes per call, ns of thread CPU time over %d batches (median, min, max) and the "
         "median wall time\n", nbatch);
  printf("%-16s %9s %9s %9s %9s %9s  %s\n", "case", "median", "min", "max", "wall", "calls",
         "what");
  for (i = 0; i < C_COUNT; i++) {
    const bench_case* c = &step_cases[i];
    printf("%-16s %9.1f %9.1f %9.1f %9.1f %9ld  %s\n", c->name, c->med, c->min, c->max,
           c->wall_med, c->iters, c->what);
  }
}

void step_print_ratios(void) {
  const bench_case* g = step_cases;
  // the ratios of the issue
  printf("\n");
#ifdef CT_HAVE_KDL
  print_ratio("scalar_vs_kdl", ratio(C_KDL_SCALAR, C_SCALAR_FULL), "kdl_scalar / scalar_full",
              10.0);
  print_ratio("six_row_vs_kdl[default]", ratio(C_KDL_SIX, C_SIX_FULL_D),
              "kdl_six / six_full_default", 3.0);
  print_ratio("six_row_vs_kdl[jacobi]", ratio(C_KDL_SIX, C_SIX_FULL_J),
              "kdl_six / six_full_jacobi", 3.0);
  print_ratio("six_row_vs_kdl[lapack]", ratio(C_KDL_SIX, C_SIX_FULL_L),
              "kdl_six / six_full_lapack", 3.0);
#else
  printf("ratio scalar_vs_kdl and six_row_vs_kdl: n/a (built without KDL)\n");
#endif
#ifdef CT_HAVE_KDL
  // the step as the walking loop runs it: the forward kinematics of the state is shared with
  // the point selection, the verification and the validation, so a step costs one
  // mj_jacSite on the forwarded data plus the solve (sum of the two medians)
  {
    double js = g[C_JACSITE].med;
    printf("ratio scalar_step_vs_kdl[state forwarded] = %6.2f   kdl_scalar / (mj_jacSite + "
           "scalar_step); target >= 10: %s\n",
           g[C_KDL_SCALAR].med / (js + g[C_SCALAR_STEP].med),
           g[C_KDL_SCALAR].med / (js + g[C_SCALAR_STEP].med) >= 10 ? "met" : "NOT met");
    printf("ratio six_row_vs_kdl[state forwarded] = %6.2f   kdl_six / (mj_jacSite + "
           "six_step_default); target >= 3: %s\n",
           g[C_KDL_SIX].med / (js + g[C_SIX_STEP_D].med),
           g[C_KDL_SIX].med / (js + g[C_SIX_STEP_D].med) >= 3 ? "met" : "NOT met");
  }
#endif
  print_ratio("scalar_vs_kinematics", ratio(C_SCALAR_STEP, C_KIN_JAC),
              "scalar_step / kin_jac (step cost in Jacobians)", 0.0);
  print_ratio("six_row_vs_kinematics[default]", ratio(C_SIX_STEP_D, C_KIN_JAC),
              "six_step_default / kin_jac", 0.0);
  print_ratio("six_row_vs_kinematics[jacobi]", ratio(C_SIX_STEP_J, C_KIN_JAC),
              "six_step_jacobi / kin_jac", 0.0);
  print_ratio("six_row_vs_kinematics[lapack]", ratio(C_SIX_STEP_L, C_KIN_JAC),
              "six_step_lapack / kin_jac", 0.0);
#ifdef CT_HAVE_KDL
  print_ratio("kdl_vs_kinematics", ratio(C_KDL_SIX, C_KIN_JAC), "kdl_six / kin_jac", 0.0);
  // solver against solver: KDL's CartToJnt minus its Jacobian, against our steps given J
  {
    double solve = g[C_KDL_SIX].med - g[C_KDL_JAC].med;
    printf("info  kdl solve part (kdl_six - kdl_jac) = %.1f ns: %.1f x scalar_step, "
           "%.2f x six_step_jacobi, %.2f x six_step_lapack\n",
           solve, solve / g[C_SCALAR_STEP].med, solve / g[C_SIX_STEP_J].med,
           solve / g[C_SIX_STEP_L].med);
    // the literal reading: our step given J against KDL's whole call (which includes its J)
    printf("info  step given J vs KDL's whole CartToJnt (not like for like): kdl_scalar / "
           "scalar_step = %.1f, kdl_six / six_step_jacobi = %.2f, / six_step_lapack = %.2f\n",
           ratio(C_KDL_SCALAR, C_SCALAR_STEP), ratio(C_KDL_SIX, C_SIX_STEP_J),
           ratio(C_KDL_SIX, C_SIX_STEP_L));
    // a correction cycle needs the tip position (for dx) too: ours has it from mj_kinematics
    printf("info  with KDL's forward kinematics for dx: (kdl_fk + kdl_scalar) / scalar_full = "
           "%.2f, (kdl_fk + kdl_six) / six_full_jacobi = %.2f, / six_full_lapack = %.2f\n",
           (g[C_KDL_FK].med + g[C_KDL_SCALAR].med) / g[C_SCALAR_FULL].med,
           (g[C_KDL_FK].med + g[C_KDL_SIX].med) / g[C_SIX_FULL_J].med,
           (g[C_KDL_FK].med + g[C_KDL_SIX].med) / g[C_SIX_FULL_L].med);
  }
#endif
  printf("info  dgesvd share of six_step_lapack = %.0f%%\n",
         100.0 * g[C_DGESVD].med / g[C_SIX_STEP_L].med);
}

int step_write_csv(const char* path, int nbatch) {
  FILE* fp = fopen(path, "w");
  int i;
  if (!fp) return 1;
  fprintf(fp, "case,median_cpu_ns,min_cpu_ns,max_cpu_ns,median_wall_ns,calls_per_batch,batches\n");
  for (i = 0; i < C_COUNT; i++) {
    const bench_case* c = &step_cases[i];
    fprintf(fp, "%s,%.2f,%.2f,%.2f,%.2f,%ld,%d\n", c->name, c->med, c->min, c->max, c->wall_med,
            c->iters, nbatch);
  }
  return fclose(fp) != 0;
}
