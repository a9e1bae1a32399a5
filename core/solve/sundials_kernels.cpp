#include "core/solve/sundials_kernels.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>

// Compiled with -ffp-contract=off (core/CMakeLists.txt): a·x + b·y stays two products and a
// sum, as in the library, on a machine with fused multiply-add too.
//
// The vectors of an element-wise operation are either the same vector or apart (SUNDIALS never
// passes overlapping parts of one array), and each element is read before it is written in
// the same iteration, so the loops carry no dependence: SMARM_INDEPENDENT (GCC's ivdep) lets
// the compiler vectorise them without testing for overlap at every call.
#if defined(__GNUC__) && !defined(__clang__)
#define SMARM_INDEPENDENT _Pragma("GCC ivdep")
#else
#define SMARM_INDEPENDENT
#endif

namespace smarm {
namespace {

double* data(N_Vector v) { return NV_DATA_S(v); }
sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

// z = a·x + b·y. SUNDIALS' serial vector takes nine cases; where a or b is ±1 each of them
// gives what a·x + b·y gives (a product by ±1 is exact and addition commutes), but where a = b
// or a = −b (and neither is ±1) it computes a·(x + y) or a·(x − y), which rounds differently,
// so those two are kept.
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  const bool unit = a == 1.0 || a == -1.0 || b == 1.0 || b == -1.0;
  if (!unit && a == b) {
    SMARM_INDEPENDENT
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (!unit && a == -b) {
    SMARM_INDEPENDENT
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    SMARM_INDEPENDENT
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

void constant(double c, N_Vector z) {
  const sunindextype n = length(z);
  double* zd = data(z);
  SMARM_INDEPENDENT
  for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  SMARM_INDEPENDENT
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  SMARM_INDEPENDENT
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

// z = c·x: the library copies for c = 1 and negates for c = −1, the same numbers.
void scale(double c, N_Vector x, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  SMARM_INDEPENDENT
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  SMARM_INDEPENDENT
  for (sunindextype i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  SMARM_INDEPENDENT
  for (sunindextype i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, double b, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  SMARM_INDEPENDENT
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

// Σ (x_i w_i)², summed from the first element to the last.
double weighted_square_sum(N_Vector x, N_Vector w) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  const double* wd = data(w);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

double weighted_rms_norm(N_Vector x, N_Vector w) {
  const double mean = weighted_square_sum(x, w) / static_cast<double>(length(x));
  return mean <= 0.0 ? 0.0 : std::sqrt(mean);
}

double max_norm(N_Vector x) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double largest = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    if (std::fabs(xd[i]) > largest) largest = std::fabs(xd[i]);
  }
  return largest;
}

double minimum(N_Vector x) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double least = xd[0];
  for (sunindextype i = 1; i < n; ++i) {
    if (xd[i] < least) least = xd[i];
  }
  return least;
}

// z = c_0 X_0, then z += c_i X_i for i = 1, 2, …: what SUNDIALS does without a fused
// operation (a scaling, then linear sums into z), in one pass over each vector.
int linear_combination(int count, double* c, N_Vector* xs, N_Vector z) {
  const sunindextype n = length(z);
  double* zd = data(z);
  const double* x0 = data(xs[0]);
  SMARM_INDEPENDENT
  for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  for (int i = 1; i < count; ++i) {
    const double* xi = data(xs[i]);
    const double ci = c[i];
    SMARM_INDEPENDENT
    for (sunindextype j = 0; j < n; ++j) zd[j] = ci * xi[j] + zd[j];
  }
  return 0;
}

// Z_i = a_i x + Y_i: SUNDIALS' linear sums one by one, without a fused operation.
int scale_add_multi(int count, double* a, N_Vector x, N_Vector* ys, N_Vector* zs) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  for (int i = 0; i < count; ++i) {
    const double* yd = data(ys[i]);
    double* zd = data(zs[i]);
    const double ai = a[i];
    SMARM_INDEPENDENT
    for (sunindextype j = 0; j < n; ++j) zd[j] = ai * xd[j] + yd[j];
  }
  return 0;
}

// Column-major with a leading dimension of the rows (SUNDIALS' dense storage).
int matrix_copy(SUNMatrix from, SUNMatrix to) {
  if (SM_ROWS_D(from) != SM_ROWS_D(to) || SM_COLUMNS_D(from) != SM_COLUMNS_D(to)) return 1;
  const sunindextype n = SM_LDATA_D(from);
  const double* fd = SM_DATA_D(from);
  double* td = SM_DATA_D(to);
  SMARM_INDEPENDENT
  for (sunindextype i = 0; i < n; ++i) td[i] = fd[i];
  return 0;
}

// A = I + c·A: each element scaled, then one added on the diagonal.
int matrix_scale_add_identity(double c, SUNMatrix a) {
  const sunindextype rows = SM_ROWS_D(a);
  const sunindextype columns = SM_COLUMNS_D(a);
  for (sunindextype j = 0; j < columns; ++j) {
    double* column = SM_COLUMN_D(a, j);
    for (sunindextype i = 0; i < rows; ++i) column[i] *= c;
    if (j < rows) column[j] += 1.0;
  }
  return 0;
}

SUNMatrix matrix_clone(SUNMatrix a) {
  SUNMatrix b = SUNDenseMatrix(SM_ROWS_D(a), SM_COLUMNS_D(a), a->sunctx);
  if (b) use_compiled_kernels(b);
  return b;
}

}  // namespace

void use_compiled_kernels(N_Vector serial) {
  N_Vector_Ops ops = serial->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwrmsnorm = weighted_rms_norm;
  ops->nvmaxnorm = max_norm;
  ops->nvmin = minimum;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
}

void use_compiled_kernels(SUNMatrix dense) {
  SUNMatrix_Ops ops = dense->ops;
  ops->copy = matrix_copy;
  ops->scaleaddi = matrix_scale_add_identity;
  ops->clone = matrix_clone;
}

}  // namespace smarm
