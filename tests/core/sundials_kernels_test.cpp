// The kernels CVODE runs on (core/solve/sundials_kernels.hpp) against the library's own serial
// vector and dense matrix functions: the same numbers, bit for bit, so a run's result does not
// depend on which of them computed it.
#include "core/solve/sundials_kernels.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace {

struct Context {
  SUNContext ctx = nullptr;
  Context() { SUNContext_Create(nullptr, &ctx); }
  ~Context() { SUNContext_Free(&ctx); }
};

struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;

// Values over many magnitudes and both signs, with exact zeros and repeats (x = y, x = −y make
// the sums whose sign of zero or rounding a wrong special case would change).
std::vector<double> values(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  std::vector<double> v(n);
  for (double& x : v) x = std::ldexp(mantissa(rng), exponent(rng));
  v[0] = 0.0;
  if (n > 3) v[3] = -v[2];
  return v;
}

void fill(N_Vector v, const std::vector<double>& x) {
  for (std::size_t i = 0; i < x.size(); ++i) NV_Ith_S(v, static_cast<sunindextype>(i)) = x[i];
}

std::vector<double> read(N_Vector v) {
  std::vector<double> x(static_cast<std::size_t>(NV_LENGTH_S(v)));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = NV_Ith_S(v, static_cast<sunindextype>(i));
  return x;
}

// Bit for bit, so that −0 against +0 and a last-place rounding both fail.
::testing::AssertionResult same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "lengths differ";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) {
      return ::testing::AssertionFailure()
             << "element " << i << ": " << a[i] << " (library) against " << b[i] << " (kernels)";
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_bits(double a, double b) {
  return same_bits(std::vector<double>{a}, std::vector<double>{b});
}

class SundialsKernels : public ::testing::TestWithParam<int> {
 protected:
  Context context;
  std::mt19937_64 rng{20261217};
  int n() const { return GetParam(); }
  // A vector with the library's operations, and one with the kernels.
  Vector library() { return Vector(N_VNew_Serial(n(), context.ctx)); }
  Vector kernels() {
    Vector v(N_VNew_Serial(n(), context.ctx));
    smarm::use_compiled_kernels(v.get());
    return v;
  }
};

const double kCoefficients[] = {1.0, -1.0, 0.5, -0.5, 2.0, 1.0 / 3.0, -7.25e-4, 0.0};

TEST_P(SundialsKernels, LinearSumsAgreeInEveryCaseAndAliasing) {
  const std::vector<double> x = values(rng, n());
  std::vector<double> y = values(rng, n());
  if (y.size() > 2) {  // x + y, x − y of equal and opposite elements
    y[1] = x[1];
    y[2] = -x[2];
  }
  for (double a : kCoefficients) {
    for (double b : kCoefficients) {
      for (int alias = 0; alias < 3; ++alias) {  // z apart, z = x, z = y
        Vector lx = library(), ly = library(), lz = library();
        Vector kx = kernels(), ky = kernels(), kz = kernels();
        fill(lx.get(), x), fill(ly.get(), y), fill(kx.get(), x), fill(ky.get(), y);
        N_Vector lout = alias == 1 ? lx.get() : alias == 2 ? ly.get() : lz.get();
        N_Vector kout = alias == 1 ? kx.get() : alias == 2 ? ky.get() : kz.get();
        N_VLinearSum(a, lx.get(), b, ly.get(), lout);
        N_VLinearSum(a, kx.get(), b, ky.get(), kout);
        EXPECT_TRUE(same_bits(read(lout), read(kout)))
            << "a = " << a << ", b = " << b << ", alias " << alias;
      }
    }
  }
}

TEST_P(SundialsKernels, ElementwiseOperationsAndNormsAgree) {
  const std::vector<double> x = values(rng, n());
  std::vector<double> y = values(rng, n());
  y[0] = 3.0;  // no division by zero
  Vector lx = library(), ly = library(), lz = library();
  Vector kx = kernels(), ky = kernels(), kz = kernels();
  auto reset = [&] { fill(lx.get(), x), fill(ly.get(), y), fill(kx.get(), x), fill(ky.get(), y); };
  reset();
  for (double c : kCoefficients) {
    N_VScale(c, lx.get(), lz.get());
    N_VScale(c, kx.get(), kz.get());
    EXPECT_TRUE(same_bits(read(lz.get()), read(kz.get()))) << "scale by " << c;
    N_VScale(c, lx.get(), lx.get());
    N_VScale(c, kx.get(), kx.get());
    EXPECT_TRUE(same_bits(read(lx.get()), read(kx.get()))) << "scale in place by " << c;
    reset();
    N_VAddConst(lx.get(), c, lz.get());
    N_VAddConst(kx.get(), c, kz.get());
    EXPECT_TRUE(same_bits(read(lz.get()), read(kz.get()))) << "add " << c;
    N_VConst(c, lz.get());
    N_VConst(c, kz.get());
    EXPECT_TRUE(same_bits(read(lz.get()), read(kz.get()))) << "constant " << c;
  }
  N_VProd(lx.get(), ly.get(), lz.get());
  N_VProd(kx.get(), ky.get(), kz.get());
  EXPECT_TRUE(same_bits(read(lz.get()), read(kz.get()))) << "product";
  N_VDiv(lx.get(), ly.get(), lz.get());
  N_VDiv(kx.get(), ky.get(), kz.get());
  EXPECT_TRUE(same_bits(read(lz.get()), read(kz.get()))) << "quotient";
  N_VAbs(lx.get(), lz.get());
  N_VAbs(kx.get(), kz.get());
  EXPECT_TRUE(same_bits(read(lz.get()), read(kz.get()))) << "absolute value";
  N_VInv(ly.get(), lz.get());
  N_VInv(ky.get(), kz.get());
  EXPECT_TRUE(same_bits(read(lz.get()), read(kz.get()))) << "inverse";
  EXPECT_TRUE(same_bits(N_VWrmsNorm(lx.get(), ly.get()), N_VWrmsNorm(kx.get(), ky.get())));
  EXPECT_TRUE(same_bits(N_VWSqrSumLocal(lx.get(), ly.get()), N_VWSqrSumLocal(kx.get(), ky.get())));
  EXPECT_TRUE(same_bits(N_VMaxNorm(lx.get()), N_VMaxNorm(kx.get())));
  EXPECT_TRUE(same_bits(N_VMin(lx.get()), N_VMin(kx.get())));
  N_VConst(0.0, lz.get());
  N_VConst(0.0, kz.get());
  EXPECT_TRUE(same_bits(N_VWrmsNorm(lz.get(), ly.get()), N_VWrmsNorm(kz.get(), ky.get())));
}

// The library's vector has no fused operations, so N_VLinearCombination and N_VScaleAddMulti
// are its scalings and linear sums one after another: what the kernels must do in one pass.
TEST_P(SundialsKernels, LinearCombinationsAgreeWithTheLinearSumsTheyReplace) {
  constexpr int kCount = 6;
  std::vector<std::vector<double>> xs;
  for (int i = 0; i < kCount; ++i) xs.push_back(values(rng, n()));
  const std::vector<double> c = {1.0, -0.5, 1.0 / 3.0, -1.0, 2.5e-3, 0.75};
  for (int first_is_z = 0; first_is_z < 2; ++first_is_z) {
    for (double c0 : {1.0, 0.2}) {
      std::vector<Vector> lv, kv;
      for (int i = 0; i < kCount; ++i) {
        lv.push_back(library()), kv.push_back(kernels());
        fill(lv.back().get(), xs[static_cast<std::size_t>(i)]);
        fill(kv.back().get(), xs[static_cast<std::size_t>(i)]);
      }
      Vector lz = library(), kz = kernels();
      std::vector<N_Vector> lx, kx;
      for (int i = 0; i < kCount; ++i) lx.push_back(lv[static_cast<std::size_t>(i)].get());
      for (int i = 0; i < kCount; ++i) kx.push_back(kv[static_cast<std::size_t>(i)].get());
      std::vector<double> coefficients = c;
      coefficients[0] = c0;
      N_Vector lout = first_is_z ? lx[0] : lz.get();
      N_Vector kout = first_is_z ? kx[0] : kz.get();
      N_VLinearCombination(kCount, coefficients.data(), lx.data(), lout);
      N_VLinearCombination(kCount, coefficients.data(), kx.data(), kout);
      EXPECT_TRUE(same_bits(read(lout), read(kout)))
          << "linear combination, first vector is z: " << first_is_z << ", c0 = " << c0;
    }
  }
  for (int in_place = 0; in_place < 2; ++in_place) {
    std::vector<Vector> ly, ky, lz, kz;
    for (int i = 1; i < kCount; ++i) {
      ly.push_back(library()), ky.push_back(kernels()), lz.push_back(library());
      kz.push_back(kernels());
      fill(ly.back().get(), xs[static_cast<std::size_t>(i)]);
      fill(ky.back().get(), xs[static_cast<std::size_t>(i)]);
    }
    Vector lx = library(), kx = kernels();
    fill(lx.get(), xs[0]), fill(kx.get(), xs[0]);
    auto raw = [](std::vector<Vector>& v) {
      std::vector<N_Vector> r;
      for (Vector& e : v) r.push_back(e.get());
      return r;
    };
    std::vector<N_Vector> lyr = raw(ly), kyr = raw(ky), lzr = raw(lz), kzr = raw(kz);
    std::vector<double> a(c.begin() + 1, c.end());
    N_VScaleAddMulti(kCount - 1, a.data(), lx.get(), lyr.data(),
                     in_place ? lyr.data() : lzr.data());
    N_VScaleAddMulti(kCount - 1, a.data(), kx.get(), kyr.data(),
                     in_place ? kyr.data() : kzr.data());
    for (int i = 0; i < kCount - 1; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      EXPECT_TRUE(same_bits(read(in_place ? lyr[k] : lzr[k]), read(in_place ? kyr[k] : kzr[k])))
          << "scale-add " << i << ", in place: " << in_place;
    }
  }
}

TEST_P(SundialsKernels, ClonesKeepTheKernels) {
  Vector k = kernels();
  Vector clone(N_VClone(k.get()));
  EXPECT_EQ(clone->ops->nvlinearsum, k->ops->nvlinearsum);
  EXPECT_NE(clone->ops->nvlinearsum, library()->ops->nvlinearsum);
}

TEST_P(SundialsKernels, DenseMatrixCopyAndShiftedScaleAgree) {
  struct MatrixDeleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
  };
  using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
  Matrix lib(SUNDenseMatrix(n(), n(), context.ctx));
  Matrix ker(SUNDenseMatrix(n(), n(), context.ctx));
  smarm::use_compiled_kernels(ker.get());
  const std::vector<double> entries = values(rng, static_cast<std::size_t>(n() * n()));
  auto load = [&](SUNMatrix m) {
    for (std::size_t i = 0; i < entries.size(); ++i) SUNDenseMatrix_Data(m)[i] = entries[i];
  };
  auto contents = [&](SUNMatrix m) {
    const double* d = SUNDenseMatrix_Data(m);
    return std::vector<double>(d, d + entries.size());
  };
  for (double c : {-0.0123, 1.0, -1.0, 0.0}) {
    load(lib.get()), load(ker.get());
    SUNMatScaleAddI(c, lib.get());
    SUNMatScaleAddI(c, ker.get());
    EXPECT_TRUE(same_bits(contents(lib.get()), contents(ker.get()))) << "I + " << c << " A";
  }
  // The clone (CVODE's saved Jacobian) copies with the kernels, to and from the original.
  Matrix lib_copy(SUNMatClone(lib.get()));
  Matrix ker_copy(SUNMatClone(ker.get()));
  EXPECT_EQ(ker_copy->ops->copy, ker->ops->copy);
  load(lib.get()), load(ker.get());
  SUNMatCopy(lib.get(), lib_copy.get());
  SUNMatCopy(ker.get(), ker_copy.get());
  EXPECT_TRUE(same_bits(contents(lib_copy.get()), contents(ker_copy.get())));
  Matrix wrong(SUNDenseMatrix(n(), n() + 1, context.ctx));
  EXPECT_NE(SUNMatCopy(ker.get(), wrong.get()), 0) << "a copy between different shapes";
}

// The model's state (8), one number, and a length no loop unrolls evenly.
INSTANTIATE_TEST_SUITE_P(Lengths, SundialsKernels, ::testing::Values(8, 1, 13),
                         ::testing::PrintToStringParamName());

}  // namespace
