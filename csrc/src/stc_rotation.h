/* Rotation-vector (logarithmic map) interpolation of direction cosine matrices (stc_rotation.c). */
#ifndef STC_ROTATION_H
#define STC_ROTATION_H

void stc_dcm_logmap(const double R[3][3], double lambda[3]);
void stc_dcm_expmap(const double lambda[3], double R[3][3]);

#endif
