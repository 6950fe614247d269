// ct_mat3.h: 3x3 row-major matrices, the small kernel the motion-capture modules share.
#ifndef CT_MAT3_H
#define CT_MAT3_H

// out = a b for 3x3 row-major matrices (out may alias a or b).
void ctu_mat3_mul(double out[9], const double a[9], const double b[9]);

#endif
