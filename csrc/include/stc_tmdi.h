/*
 * stc_tmdi: OpenFAST-compatible Structural Control (StC) with the tuned mass damper inerter (TMDI).
 *
 * The C ABI.  Plain structs (generated from the registry into stc_types.h, beside this header),
 * double precision, row-major matrices.  Every function returns a status whose values are OpenFAST's
 * ErrID one to one: STC_OK 0 (ErrID_None), STC_INFO 1 (ErrID_Info), STC_WARNING 2 (ErrID_Warn),
 * STC_SEVERE 3 (ErrID_Severe: nothing computed), STC_FATAL 4 (ErrID_Fatal: inconsistent structures),
 * so a Fortran caller passes it to SetErrStat unchanged; and writes a NUL-terminated message
 * ("" on success) into `msg`.  Caller-owned buffers and their lengths (stc_types.h, from the registry):
 *   msg     STC_MSG_LEN bytes (1024), the terminator included, every function that takes one;
 *   field   STC_FIELD_LEN bytes (64), the deck field name of StC_ValidateInputFile.
 * A NULL msg (or field) is allowed: the text is then dropped.  The one exception to the status
 * rule is StC_Version (see there).
 * Nothing here allocates, prints, aborts or keeps global state: one instance is its parameter
 * struct plus caller-owned state arrays, so any number may run in any number of threads.
 *
 * Arrays "per mesh point" hold p->NumMeshPts entries.  Entry points follow OpenFAST's framework
 * routines (StC_Init, StC_UpdateStates, StC_CalcOutput, StC_CalcContStateDeriv, StC_End).
 *
 * Compatibility: STC_VERSION_MAJOR, _MINOR, _PATCH (stc_types.h) and StC_CheckABI, which a caller
 * runs once before StC_Init with the sizes of the structs it was compiled with (the Python binding
 * at import, the Fortran shim's stcc_Init every time).
 *
 * Everything between the STC_API markers is also the cffi cdef (stc_tmdi/_build_core.py reads it,
 * with the integer constants and structs of stc_types.h), so it must stay plain declarations.
 * The library's internals live in csrc/src and are not part of this interface.
 */
#ifndef STC_TMDI_H
#define STC_TMDI_H

#include <stddef.h>

#include "stc_types.h"

/* "major.minor.patch" of the registry's STC_VERSION_MAJOR, _MINOR, _PATCH (StC_Version). */
#define STC_STRINGIFY_(x) #x
#define STC_STRINGIFY(x) STC_STRINGIFY_(x)
#define STC_VERSION_STRING \
    STC_STRINGIFY(STC_VERSION_MAJOR) "." STC_STRINGIFY(STC_VERSION_MINOR) "." STC_STRINGIFY(STC_VERSION_PATCH)

/* Marks the exported API; the library is built with -fvisibility=hidden so nothing else is exported. */
#ifndef STC_API
#if defined(_WIN32)
#define STC_API __declspec(dllexport)
#elif defined(__GNUC__)
#define STC_API __attribute__((visibility("default")))
#else
#define STC_API
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* STC_API_BEGIN */

/* Checks a deck's data against every rule of OpenFAST's StC_ValidatePrimaryData (current codes) plus
 * inertance >= 0 and finiteness.  On error `field` receives the offending deck field name (a buffer of
 * STC_FIELD_LEN bytes; "" when no single field is to blame) and `msg` the rule.  Warnings (STC_WARNING) are
 * joined into `msg`, one per line, with `field` naming the first. */
STC_API int StC_ValidateInputFile(const StC_InputFile *inp, int num_mesh_pts, char *field, char *msg);

/* Validates the deck, sets the parameters, the initial continuous states (x: per mesh point) and
 * the other states (per mesh point), and reports node positions (node T exists when an inertance
 * is non-zero on an enabled axis).  p keeps pointers to inp->F_TBL and init->PrescribedForces:
 * those arrays must outlive p. */
STC_API int StC_Init(const StC_InputFile *inp, const StC_InitInputType *init, StC_ParameterType *p,
             StC_ContinuousStateType *x, StC_OtherStateType *other, StC_InitOutputType *initout,
             char *msg);

/* dx/dt of Eqs. 19-22 at time t (u, x, m, dxdt: per mesh point). */
STC_API int StC_CalcContStateDeriv(double t, const StC_InputType *u, const StC_ParameterType *p,
                           const StC_ContinuousStateType *x, StC_MiscVarType *m,
                           StC_ContinuousStateType *dxdt, char *msg);

/* Loads at P (Eq. 23) and T (Eq. 24), global and local, inerter force, measured motion. */
STC_API int StC_CalcOutput(double t, const StC_InputType *u, const StC_ParameterType *p,
                   const StC_ContinuousStateType *x, StC_MiscVarType *m, StC_OutputType *y,
                   char *msg);

/* Advances x from t to t + dt: step n of OpenFAST's UpdateStates(t, n, ...).  The step counter
 * n is checked against the last call's, which `other` records: the same n again is a correction of
 * that step (x must be the state at t again, as OpenFAST's glue code restores it; the derivative
 * history's newest slot is rewritten, not pushed), n + 1 is the next step, any other n is an error
 * (STC_SEVERE, naming both).  The first call after StC_Init (other zeroed: n_hist 0) may take any n.
 * `other` also keeps the ABM4 derivative history (RK4 fills it too, so a run may switch methods);
 * it may be NULL for RK4, and n is then not checked.  On any error x and other are unchanged.
 * u holds n_levels input levels of
 * p->NumMeshPts entries each (u[k * NumMeshPts + i] is mesh point i at time u_times[k]); inputs
 * inside the step are interpolated through the levels: interp_order 1 (linear, 2 levels) or
 * 2 (quadratic, 3 levels), like OpenFAST's InterpOrder.  method: STC_METHOD_RK4 or STC_METHOD_ABM4
 * (Adams-Bashforth predictor, Adams-Moulton corrector, RK4 for the first three steps).  m is a work
 * array: a passive DOF-mode-1 deck (no control, no spring table) steps on coefficient blocks per
 * input time and leaves it as it was, any other fills it as StC_CalcContStateDeriv does. */
STC_API int StC_UpdateStates(double t, int n, double dt, const StC_InputType *u, const double *u_times,
                     int n_levels, int interp_order, int method, const StC_ParameterType *p,
                     StC_ContinuousStateType *x, StC_OtherStateType *other, StC_MiscVarType *m,
                     char *msg);

/* *n_keep: the number of output records StC_Simulate writes for n_times samples (samples_per_step
 * per step) keeping every `every`-th step.  STC_SEVERE (and *n_keep 0) when the arguments do not fit. */
STC_API int StC_NumKept(int n_times, int samples_per_step, int every, int *n_keep, char *msg);

/* Runs a whole prescribed input history from x0 (per mesh point; NULL for the deck's initial
 * states).  Samples are at u->t0 + k u->dt.  samples_per_step 1: a step per sample interval,
 * inputs inside a step interpolated (interp_order 1: levels k, k+1; 2: k-1, k, k+1, or k, k+1,
 * k+2 on the first step).  samples_per_step 2: a step per two sample intervals, each step through
 * samples 2k, 2k+1, 2k+2 quadratically, so every RK4 stage time is a sample (interp_order is 2).
 * Keeps steps 0, every, 2 every, ...: t_out[n_keep], x_out[n_keep][NumMeshPts],
 * y_out[n_keep][NumMeshPts]; x_last[NumMeshPts] receives the state at the last sample, kept or
 * not, to continue from (any of the four may be NULL).  other holds the step counter and the ABM4
 * history per mesh point and is used as given: zero it for a fresh start (steps n = 0, 1, ...), keep
 * it to continue a run in chunks (x0 = the last state; steps continue from the last n).  m is a per-mesh-point work array.  Memory grows with n_keep only.  On error the records
 * before the failing step are valid. */
STC_API int StC_Simulate(const StC_ParameterType *p, const StC_InputSeriesType *u,
                 const StC_ContinuousStateType *x0, int method, int interp_order,
                 int samples_per_step, int every, double *t_out, StC_ContinuousStateType *x_out,
                 StC_OutputType *y_out, StC_ContinuousStateType *x_last, StC_OtherStateType *other,
                 StC_MiscVarType *m, char *msg);

/* Runs n_dev devices (p[n_dev], each set by StC_Init, all of the same NumMeshPts) through one
 * prescribed input history, each as StC_Simulate from a fresh start (step counter 0, no ABM4
 * history), from x0[n_dev * NumMeshPts] (NULL: each deck's initial states).  Records device by
 * device: x_out[n_dev][n_keep][NumMeshPts], y_out likewise, x_last[n_dev][NumMeshPts]; t_out[n_keep]
 * is shared (n_keep from StC_NumKept; any of the four may be NULL).  When every device is passive
 * DOF mode 1 (no control, no spring table) of one mesh point with the same gravity and nodes and
 * the method is RK4, the devices run in blocks laid out axis by axis over devices (structure of
 * arrays), so one loop over devices, which the compiler vectorises, takes every RK4 stage; any
 * other batch runs device by device.  The states equal StC_Simulate's to rounding.  n_threads > 1
 * shares the blocks (or devices) out among that many POSIX threads (at most 32); 0 or 1 runs in
 * the caller's thread.  On error the status and message of the first failing device, "device d: "
 * (1-based) before StC_Simulate's message; the records of the devices before it are complete. */
STC_API int StC_SimulateBatch(int n_dev, const StC_ParameterType *p, const StC_InputSeriesType *u,
                              const StC_ContinuousStateType *x0, int method, int interp_order,
                              int samples_per_step, int every, int n_threads, double *t_out,
                              StC_ContinuousStateType *x_out, StC_OutputType *y_out,
                              StC_ContinuousStateType *x_last, char *msg);

/* Fills one time level of per-mesh-point inputs (out[num_mesh_pts]) from sample k of a series. */
STC_API int StC_SeriesSample(const StC_InputSeriesType *u, int num_mesh_pts, int k, StC_InputType *out,
                             char *msg);

/* Releases nothing (the module owns no memory) and marks p unusable. */
STC_API int StC_End(StC_ParameterType *p, char *msg);

/* STC_OK when a caller compiled against version_major.version_minor with the struct sizes
 * sizes[n_types] (`size_t sizes[STC_N_TYPES] = STC_ABI_SIZES;`, the order of stc_types.h) can use
 * this library; else STC_FATAL and a message naming the version or the first struct that differs.
 * While the major version is 0 every minor version is its own ABI. */
STC_API int StC_CheckABI(int version_major, int version_minor, int n_types, const size_t *sizes,
                         char *msg);

/* Analytic Jacobians per mesh point (OpenFAST's StC_JacobianPInput and StC_JacobianPContState),
 * for DOF mode 1 (TMD and TMDI) and the omni modes 2 and 3; every other mode returns STC_SEVERE with
 * a message naming it.  Tables are row-major, rows the outputs, columns the inputs (or states):
 *   dYdu + i*STC_JAC_NY*STC_JAC_NU  d y / d u        dXdu + i*6*STC_JAC_NU  d(dx/dt) / d u
 *   dYdx + i*STC_JAC_NY*6           d y / d x        dXdx + i*36            d(dx/dt) / d x
 * for mesh point i; any table may be NULL.  m is the per-mesh-point work array (filled as by
 * StC_CalcOutput).  Names: StC_JacobianName; first column (row) of each field: STC_JAC_U_<NODE>_<FIELD>,
 * STC_JAC_U_<FIELD>, STC_JAC_Y_<FIELD> of stc_types.h (0-based), all generated from the registry.
 *
 * Columns u (STC_JAC_NU = 51): the StC_InputType fields in registry order, three columns each, axes
 * X Y Z: P TranslationDisp, P Orientation, P TranslationVel, P RotationVel, P TranslationAcc,
 * P RotationAcc, the same six of node T, CmdStiff, CmdDamp, CmdBrake, CmdForce, CmdMoment (names
 * "P TranslationAcc X", "CmdForce Z").  Global inputs, as in StC_InputType.  An orientation column k
 * is a small rotation dtheta_k about local axis k: R -> (I - [dtheta]x) R, dtheta in the local frame
 * (at R = I this is OpenFAST's PerturbOrientationMatrix with small angles to first order; a host
 * with a rotation dtheta_G in global components uses dtheta = R dtheta_G).  T's orientation, and T's
 * motion other than its acceleration, do not enter (T's acceleration is taken in P's frame).
 * Rows y (STC_JAC_NY = 24): ForceP, MomentP, ForceT, MomentT (global), InerterForce, InerterRelAcc,
 * MeasDisp, MeasVel (local), three each ("ForceP X", "InerterForce Y").  States x (STC_JAC_NX = 6):
 * "StC_x 1" ... "StC_x 6" = x, xd, y, yd, z, zd.
 *
 * Where the equations switch (stop springs at a stop or at zero velocity, spring-table rows,
 * semi-active ground-hook and brake switches, omni table force at q = 0) they are not
 * differentiable; the tables are those of the branch in use: exact away from the switching
 * surfaces, one-sided on them.  Semi-active gains are piecewise constant, so P's displacement and
 * velocity columns are zero.  Active control (StC_CMODE 3, 5): the commands are the inputs.
 * A time, parameter, input the mode reads or state that is not finite is STC_SEVERE naming it
 * before anything is computed, as in StC_CalcContStateDeriv and StC_CalcOutput. */
STC_API int StC_JacobianPInput(double t, const StC_InputType *u, const StC_ParameterType *p,
                               const StC_ContinuousStateType *x, StC_MiscVarType *m,
                               double *dYdu, double *dXdu, char *msg);
STC_API int StC_JacobianPContState(double t, const StC_InputType *u, const StC_ParameterType *p,
                                   const StC_ContinuousStateType *x, StC_MiscVarType *m,
                                   double *dYdx, double *dXdx, char *msg);

/* Name of row/column k of a table: STC_JAC_TABLE_U, _Y or _X; STC_SEVERE for a table or k out of
 * range (*name NULL).  The names are static strings. */
STC_API int StC_JacobianName(int table, int k, const char **name, char *msg);

/* Library version, "major.minor.patch" (STC_VERSION_STRING).  A string getter, not a status: it
 * cannot fail and returns a literal of static storage (no state); compatibility is StC_CheckABI's. */
STC_API const char *StC_Version(void);

/* STC_API_END */

#ifdef __cplusplus
}
#endif

#endif /* STC_TMDI_H */
