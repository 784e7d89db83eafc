/* Must not compile with the DM642 kernels' flags (-mgeneral-regs-only): the
 * dm642_float_use_fails_build test expects this build to fail. */
int uses_float(int a) { return (int)(a * 0.5); }
