/* Logarithmic and exponential maps of direction cosine matrices, for interpolating orientations
 * between input time levels the way OpenFAST's mesh interpolation does (rotation vectors, not
 * matrix entries, so an interpolated orientation stays a rotation). */
#include "stc_internal.h"
#include "stc_rotation.h"

void stc_dcm_logmap(const double R[3][3], double lambda[3])
{
    const double tr = R[0][0] + R[1][1] + R[2][2];
    const double v[3] = {R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]};
    /* A small rotation (the change of orientation over a time step): with s = sin(theta) =
     * |v| / 2 and cos(theta) > 0, theta / (2 sin theta) = asin(s) / (2 s) = (1 + s^2/6 + 3 s^4/40
     * + 5 s^6/112 + ...) / 2, whose next term (35/1152 s^8) is below 1e-17 for s^2 < 1e-4
     * (theta < 0.01): no atan2, sqrt or sin on the path every interpolated input takes. */
    const double s2 = 0.25 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (s2 < 1e-4 && tr > 1.0) {
        const double f = 0.5 + s2 * (1.0 / 12.0 + s2 * (3.0 / 80.0 + s2 * (5.0 / 224.0)));
        for (int i = 0; i < 3; ++i) lambda[i] = f * v[i];
        return;
    }
    /* atan2 of sin and cos keeps the angle accurate near a half turn, where acos of the trace
     * loses it (eps / sin theta) */
    const double theta = atan2(0.5 * sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 0.5 * (tr - 1.0));
    if (theta < 1e-6) {  /* theta / (2 sin theta) = 1/2 + theta^2/12 + ... */
        const double f = 0.5 + theta * theta / 12.0;
        for (int i = 0; i < 3; ++i) lambda[i] = f * v[i];
        return;
    }
    if (M_PI - theta > 1e-6) {
        const double f = theta / (2.0 * sin(theta));
        for (int i = 0; i < 3; ++i) lambda[i] = f * v[i];
        return;
    }
    /* Near a half turn: R ~ 2 a a^T - I, take the axis from the largest diagonal term. */
    int k = 0;
    for (int i = 1; i < 3; ++i) if (R[i][i] > R[k][k]) k = i;
    double a[3];
    const double akk = sqrt(fmax(0.5 * (R[k][k] + 1.0), 0.0));
    for (int i = 0; i < 3; ++i) a[i] = i == k ? akk : (R[i][k] + R[k][i]) / (4.0 * akk);
    const double n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double s = (a[0] * v[0] + a[1] * v[1] + a[2] * v[2]) < 0.0 ? -1.0 : 1.0;
    for (int i = 0; i < 3; ++i) lambda[i] = s * theta * a[i] / n;
}

void stc_dcm_expmap(const double lambda[3], double R[3][3])
{
    const double t2 = lambda[0] * lambda[0] + lambda[1] * lambda[1] + lambda[2] * lambda[2];
    double s, c;  /* sin(theta)/theta and (1 - cos(theta))/theta^2 */
    if (t2 < 1e-4) {  /* theta < 0.01: their series, the first term left out below 1e-20 */
        s = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0)));
        c = 0.5 * (1.0 - t2 / 12.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0 * (1.0 - t2 / 90.0))));
    } else {
        const double theta = sqrt(t2);
        s = sin(theta) / theta;
        c = (1.0 - cos(theta)) / t2;
    }
    const double x = lambda[0], y = lambda[1], z = lambda[2];
    /* Rodrigues: R = I + s K + c K^2, K = skew(lambda) */
    R[0][0] = 1.0 - c * (y * y + z * z);
    R[0][1] = -s * z + c * x * y;
    R[0][2] = s * y + c * x * z;
    R[1][0] = s * z + c * x * y;
    R[1][1] = 1.0 - c * (x * x + z * z);
    R[1][2] = -s * x + c * y * z;
    R[2][0] = -s * y + c * x * z;
    R[2][1] = s * x + c * y * z;
    R[2][2] = 1.0 - c * (x * x + y * y);
}
