/* Logarithmic and exponential maps of direction cosine matrices, for interpolating orientations
 * between input time levels the way OpenFAST's mesh interpolation does (rotation vectors, not
 * matrix entries, so an interpolated orientation stays a rotation). */
#include "stc_internal.h"
#include "stc_rotation.h"

void stc_rotation_logmap(const double R[3][3], double lambda[3])
{
    if (stc_rotation_logmap_small(R, lambda)) return;
    const double tr = R[0][0] + R[1][1] + R[2][2];
    const double v[3] = {R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]};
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

void stc_rotation_expmap(const double lambda[3], double R[3][3])
{
    const double x = lambda[0], y = lambda[1], z = lambda[2];
    double s, c;
    stc_exp_factors(x * x + y * y + z * z, &s, &c);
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
