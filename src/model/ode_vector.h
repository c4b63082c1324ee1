/*
 * ode_vector.h - CVODE's vector arithmetic compiled with the project
 * (internal to src/model/; docs/model.md §13.7).
 *
 * Debian's SUNDIALS 6.4 libraries are built without optimisation (their
 * functions keep every local on the stack), and a 250 ms case spends about
 * a quarter of its time in the serial vector's loops over 16 or 21
 * numbers. hn_vector_ops_use() replaces the arithmetic operations of a
 * serial vector (SUNDIALS' N_Vector ops table, which its clones copy) with
 * this file's, which compute every element by the same expression in the
 * same order as the serial vector's (docs/model.md §13.7 lists them): the
 * same bits, at the project's optimisation. The fused and vector-array
 * operations are replaced only where the vector has them, so CVODE takes
 * the same path either way. The vector's storage, clones and the rest of
 * its table stay SUNDIALS' own.
 */
#ifndef HN_ODE_VECTOR_H
#define HN_ODE_VECTOR_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

/* A serial vector's numbers (every vector of src/model/'s CVODE is one):
 * the macro, not SUNDIALS' generic N_VGetArrayPointer, which Debian
 * builds unoptimised. */
static inline double *hn_nv_data(N_Vector v) { return NV_DATA_S(v); }

/* Replace v's arithmetic (v a serial vector; its later clones inherit it). */
void hn_vector_ops_use(N_Vector v);
/* The same for a dense matrix (SUNDenseMatrix): zero, copy, c A + I,
 * c A + B, each element by SUNDIALS' expression, and a clone that keeps
 * them (CVODE's saved Jacobian is one). */
void hn_dense_ops_use(SUNMatrix A);

#endif
