// The optimised serial vector kernels (solver/serial_vector_ops.h) against the library's own serial kernels
// (N_V*_Serial, called directly) on the same random data, including the aliased calls IDAS makes (z = x,
// z = y, z = X[0]). Expected: equal to the last bit; the comparison allows 4 ulp of the operands' scale so a
// build with fused multiply-add (-march=native) still passes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "lib/error.h"
#include "solver/serial_vector_ops.h"

namespace edrive {
namespace {

constexpr sunindextype kN = 37;  // odd, so no kernel relies on a multiple of a vector width

class SerialVectorOps : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (auto* set : {&lib_, &ours_}) set->resize(6);
    for (int k = 0; k < 6; ++k) {
      lib_[k] = N_VNew_Serial(kN, ctx_);
      ours_[k] = N_VNew_Serial(kN, ctx_);
      use_optimised_serial_ops(ours_[k]);
      for (sunindextype i = 0; i < kN; ++i) {
        // Vector 3 is a mask/weight-like vector: entries 0, 1 and positive weights.
        const double x = k == 3 ? static_cast<double>((i * 7) % 3) : u(rng);
        NV_Ith_S(lib_[k], i) = x;
        NV_Ith_S(ours_[k], i) = x;
      }
    }
  }
  void TearDown() override {
    for (auto* set : {&lib_, &ours_})
      for (N_Vector v : *set) N_VDestroy(v);
    SUNContext_Free(&ctx_);
  }
  // Every entry of vector k agrees between the library's result and ours.
  void expect_same(int k, const char* what) const {
    for (sunindextype i = 0; i < kN; ++i) {
      const double a = NV_Ith_S(lib_[k], i), b = NV_Ith_S(ours_[k], i);
      EXPECT_NEAR(a, b, 4e-16 * (std::abs(a) + 10.0)) << what << ", entry " << i;
    }
  }
  static void expect_same_value(double a, double b, const char* what) {
    EXPECT_NEAR(a, b, 4e-16 * (std::abs(a) + 100.0)) << what;
  }

  SUNContext ctx_ = nullptr;
  std::vector<N_Vector> lib_, ours_;
};

TEST_F(SerialVectorOps, LinearSumInEveryCoefficientCaseAndAliasing) {
  // The library's kernel has special cases (a = b, a = -b, a or b = +-1, z aliasing x or y); each must agree.
  const double cases[][2] = {{1.0, 1.0}, {1.0, -1.0}, {-1.0, 1.0}, {0.7, 1.0}, {1.0, 0.7}, {-1.0, 0.3}, {0.3, -1.0},
                             {0.4, 0.4}, {0.4, -0.4}, {0.3, 2.5}, {0.0, 0.5}};
  for (const auto& c : cases) {
    N_VLinearSum_Serial(c[0], lib_[0], c[1], lib_[1], lib_[2]);
    N_VLinearSum(c[0], ours_[0], c[1], ours_[1], ours_[2]);
    expect_same(2, "z = a x + b y");
    N_VLinearSum_Serial(c[0], lib_[4], c[1], lib_[1], lib_[1]);  // z = y
    N_VLinearSum(c[0], ours_[4], c[1], ours_[1], ours_[1]);
    expect_same(1, "z = y");
    N_VLinearSum_Serial(c[0], lib_[0], c[1], lib_[5], lib_[0]);  // z = x
    N_VLinearSum(c[0], ours_[0], c[1], ours_[5], ours_[0]);
    expect_same(0, "z = x");
  }
}

TEST_F(SerialVectorOps, ElementwiseOperations) {
  N_VConst_Serial(2.5, lib_[2]);
  N_VConst(2.5, ours_[2]);
  expect_same(2, "const");
  N_VProd_Serial(lib_[0], lib_[1], lib_[2]);
  N_VProd(ours_[0], ours_[1], ours_[2]);
  expect_same(2, "prod");
  N_VDiv_Serial(lib_[0], lib_[1], lib_[2]);
  N_VDiv(ours_[0], ours_[1], ours_[2]);
  expect_same(2, "div");
  for (double c : {1.0, -1.0, 0.37}) {
    N_VScale_Serial(c, lib_[0], lib_[2]);
    N_VScale(c, ours_[0], ours_[2]);
    expect_same(2, "scale");
    N_VScale_Serial(c, lib_[4], lib_[4]);  // in place
    N_VScale(c, ours_[4], ours_[4]);
    expect_same(4, "scale in place");
  }
  N_VAbs_Serial(lib_[0], lib_[2]);
  N_VAbs(ours_[0], ours_[2]);
  expect_same(2, "abs");
  N_VInv_Serial(lib_[1], lib_[2]);
  N_VInv(ours_[1], ours_[2]);
  expect_same(2, "inv");
  N_VAddConst_Serial(lib_[0], -0.8, lib_[2]);
  N_VAddConst(ours_[0], -0.8, ours_[2]);
  expect_same(2, "addconst");
  N_VCompare_Serial(1.2, lib_[0], lib_[2]);
  N_VCompare(1.2, ours_[0], ours_[2]);
  expect_same(2, "compare");
}

TEST_F(SerialVectorOps, NormsAndReductions) {
  expect_same_value(N_VDotProd_Serial(lib_[0], lib_[1]), N_VDotProd(ours_[0], ours_[1]), "dotprod");
  expect_same_value(N_VMaxNorm_Serial(lib_[0]), N_VMaxNorm(ours_[0]), "maxnorm");
  expect_same_value(N_VWrmsNorm_Serial(lib_[0], lib_[1]), N_VWrmsNorm(ours_[0], ours_[1]), "wrmsnorm");
  // Mask: vector 3 holds 0, 1 and 2 (id > 0 selects).
  expect_same_value(N_VWrmsNormMask_Serial(lib_[0], lib_[1], lib_[3]), N_VWrmsNormMask(ours_[0], ours_[1], ours_[3]), "wrmsnormmask");
  expect_same_value(N_VMin_Serial(lib_[0]), N_VMin(ours_[0]), "min");
  expect_same_value(N_VWL2Norm_Serial(lib_[0], lib_[1]), N_VWL2Norm(ours_[0], ours_[1]), "wl2norm");
  expect_same_value(N_VL1Norm_Serial(lib_[0]), N_VL1Norm(ours_[0]), "l1norm");
  expect_same_value(N_VWSqrSumLocal_Serial(lib_[0], lib_[1]), N_VWSqrSumLocal(ours_[0], ours_[1]), "wsqrsumlocal");
  expect_same_value(N_VWSqrSumMaskLocal_Serial(lib_[0], lib_[1], lib_[3]), N_VWSqrSumMaskLocal(ours_[0], ours_[1], ours_[3]),
                    "wsqrsummasklocal");
  // A hand value: x = (3, 4) with unit weights has the WRMS norm sqrt((9 + 16) / 2) = 3.5355339.
  N_Vector x = N_VNew_Serial(2, ctx_), w = N_VNew_Serial(2, ctx_);
  use_optimised_serial_ops(x);
  NV_Ith_S(x, 0) = 3.0;
  NV_Ith_S(x, 1) = 4.0;
  N_VConst_Serial(1.0, w);
  EXPECT_NEAR(N_VWrmsNorm(x, w), 3.5355339059, 1e-9);
  N_VDestroy(x);
  N_VDestroy(w);
}

TEST_F(SerialVectorOps, FusedAndArrayOperations) {
  // The library's vectors run its unfused fallbacks (scale, then linear sums); ours the fused kernels.
  double c[3] = {0.3, -1.0, 2.0};
  N_Vector XL[3] = {lib_[0], lib_[1], lib_[4]}, XO[3] = {ours_[0], ours_[1], ours_[4]};
  N_VLinearCombination(3, c, XL, lib_[2]);
  N_VLinearCombination(3, c, XO, ours_[2]);
  expect_same(2, "linear combination");
  N_VLinearCombination(3, c, XL, lib_[0]);  // z = X[0], as IDAS does when predicting
  N_VLinearCombination(3, c, XO, ours_[0]);
  expect_same(0, "linear combination, z = X[0]");

  N_Vector YL[2] = {lib_[1], lib_[4]}, YO[2] = {ours_[1], ours_[4]}, ZL[2] = {lib_[2], lib_[5]}, ZO[2] = {ours_[2], ours_[5]};
  N_VScaleAddMulti(2, c, lib_[0], YL, ZL);
  N_VScaleAddMulti(2, c, ours_[0], YO, ZO);
  expect_same(2, "scale-add-multi 0");
  expect_same(5, "scale-add-multi 1");
  double dl[2], dO[2];
  N_VDotProdMulti(2, lib_[0], YL, dl);
  N_VDotProdMulti(2, ours_[0], YO, dO);
  expect_same_value(dl[0], dO[0], "dotprodmulti 0");
  expect_same_value(dl[1], dO[1], "dotprodmulti 1");
  N_VLinearSumVectorArray(2, 0.5, YL, -2.0, ZL, ZL);
  N_VLinearSumVectorArray(2, 0.5, YO, -2.0, ZO, ZO);
  expect_same(2, "linear sum array 0");
  expect_same(5, "linear sum array 1");
  N_VScaleVectorArray(2, c, YL, ZL);
  N_VScaleVectorArray(2, c, YO, ZO);
  expect_same(2, "scale array 0");
  expect_same(5, "scale array 1");
  N_VConstVectorArray(2, -4.0, ZL);
  N_VConstVectorArray(2, -4.0, ZO);
  expect_same(5, "const array");
  N_Vector WL[2] = {lib_[3], lib_[1]}, WO[2] = {ours_[3], ours_[1]};
  N_VWrmsNormVectorArray(2, YL, WL, dl);
  N_VWrmsNormVectorArray(2, YO, WO, dO);
  expect_same_value(dl[0], dO[0], "wrms array 0");
  expect_same_value(dl[1], dO[1], "wrms array 1");
  N_VWrmsNormMaskVectorArray(2, YL, WL, lib_[3], dl);
  N_VWrmsNormMaskVectorArray(2, YO, WO, ours_[3], dO);
  expect_same_value(dl[0], dO[0], "wrms mask array 0");
  expect_same_value(dl[1], dO[1], "wrms mask array 1");
}

TEST_F(SerialVectorOps, ClonesKeepTheKernelsAndOtherVectorsAreRefused) {
  N_Vector clone = N_VClone(ours_[0]);
  EXPECT_EQ(clone->ops->nvlinearsum, ours_[0]->ops->nvlinearsum);
  EXPECT_NE(clone->ops->nvlinearsum, lib_[0]->ops->nvlinearsum);
  N_VDestroy(clone);
  EXPECT_THROW(use_optimised_serial_ops(nullptr), SolverError);
}

}  // namespace
}  // namespace edrive
