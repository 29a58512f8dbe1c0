#include "solver/serial_vector_ops.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nvector/nvector_serial.h>

#include "lib/error.h"

namespace edrive {

namespace {

// Raw access: every vector in a call has the same length (SUNDIALS' contract for these operations).
inline double* data(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

// z = a x + b y. The cases a == b and a == -b are computed as a (x + y) and a (x - y), as the library's
// kernel does, so the rounding is the same; every other case of the library's kernel equals a x + b y exactly.
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const sunindextype n = length(x);
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

void constant(realtype c, N_Vector z) { std::fill(data(z), data(z) + length(z), c); }

void product(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void divide(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(realtype c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, realtype b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] + b;
}

realtype dot_product(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

realtype max_norm(N_Vector x) {
  const double* xd = data(x);
  double m = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) m = std::max(m, std::abs(xd[i]));
  return m;
}

// sum (x_i w_i)^2, in index order (the library's order).
realtype weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

// The same over the entries with id_i > 0.
realtype weighted_square_sum_masked(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = data(x), *wd = data(w), *idd = data(id);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    if (idd[i] > 0.0) {
      const double p = xd[i] * wd[i];
      sum += p * p;
    }
  }
  return sum;
}

realtype wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(length(x))); }

// Divided by the full length n, not by the number of selected entries (SUNDIALS' definition).
realtype wrms_norm_masked(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_masked(x, w, id) / static_cast<double>(length(x)));
}

realtype minimum(N_Vector x) {
  const double* xd = data(x);
  const sunindextype n = length(x);
  double m = xd[0];
  for (sunindextype i = 1; i < n; ++i) m = std::min(m, xd[i]);
  return m;
}

realtype weighted_l2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }

realtype l1_norm(N_Vector x) {
  const double* xd = data(x);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) sum += std::abs(xd[i]);
  return sum;
}

// z_i = 1 where |x_i| >= c, else 0.
void compare(realtype c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}

// Fused operations. z_i = sum_j c_j X_j,i accumulated in j order per entry: the same sum, in the same order,
// as the library's scale-then-linear-sum sequence.
int linear_combination(int nv, realtype* c, N_Vector* X, N_Vector z) {
  double* zd = data(z);
  const sunindextype n = length(z);
  for (sunindextype i = 0; i < n; ++i) {
    double acc = c[0] * data(X[0])[i];
    for (int j = 1; j < nv; ++j) acc += c[j] * data(X[j])[i];
    zd[i] = acc;
  }
  return 0;
}

// Z_j = a_j x + Y_j.
int scale_add_multi(int nv, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = data(x);
  const sunindextype n = length(x);
  for (int j = 0; j < nv; ++j) {
    const double* yd = data(Y[j]);
    double* zd = data(Z[j]);
    for (sunindextype i = 0; i < n; ++i) zd[i] = a[j] * xd[i] + yd[i];
  }
  return 0;
}

int dot_product_multi(int nv, N_Vector x, N_Vector* Y, realtype* dots) {
  for (int j = 0; j < nv; ++j) dots[j] = dot_product(x, Y[j]);
  return 0;
}

int linear_sum_array(int nv, realtype a, N_Vector* X, realtype b, N_Vector* Y, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) linear_sum(a, X[j], b, Y[j], Z[j]);
  return 0;
}

int scale_array(int nv, realtype* c, N_Vector* X, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) scale(c[j], X[j], Z[j]);
  return 0;
}

int constant_array(int nv, realtype c, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) constant(c, Z[j]);
  return 0;
}

int wrms_norm_array(int nv, N_Vector* X, N_Vector* W, realtype* norms) {
  for (int j = 0; j < nv; ++j) norms[j] = wrms_norm(X[j], W[j]);
  return 0;
}

int wrms_norm_masked_array(int nv, N_Vector* X, N_Vector* W, N_Vector id, realtype* norms) {
  for (int j = 0; j < nv; ++j) norms[j] = wrms_norm_masked(X[j], W[j], id);
  return 0;
}

}  // namespace

void use_optimised_serial_ops(N_Vector v) {
  if (v == nullptr || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
    throw SolverError("use_optimised_serial_ops: the vector is not a SUNDIALS serial vector");
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot_product;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_masked;
  ops->nvmin = minimum;
  ops->nvwl2norm = weighted_l2_norm;
  ops->nvl1norm = l1_norm;
  ops->nvcompare = compare;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvdotprodmulti = dot_product_multi;
  ops->nvlinearsumvectorarray = linear_sum_array;
  ops->nvscalevectorarray = scale_array;
  ops->nvconstvectorarray = constant_array;
  ops->nvwrmsnormvectorarray = wrms_norm_array;
  ops->nvwrmsnormmaskvectorarray = wrms_norm_masked_array;
  // Serial: the local reductions are the global ones.
  ops->nvdotprodlocal = dot_product;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = minimum;
  ops->nvl1normlocal = l1_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwsqrsummasklocal = weighted_square_sum_masked;
}

}  // namespace edrive
