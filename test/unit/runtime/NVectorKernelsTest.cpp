//===- NVectorKernelsTest.cpp - The compiled kernels against SUNDIALS' ----===//

#include "NVectorKernels.h"

#include <sundials/sundials_context.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

/// Two families of serial vectors on the same data: SUNDIALS' kernels and
/// the compiled ones.
struct Vectors {
  SUNContext Ctx = nullptr;
  static constexpr int N = 1001;
  N_Vector Stock[4], Ours[4];

  Vectors() {
    SUNContext_Create(nullptr, &Ctx);
    N_Vector Template = N_VNew_Serial(N, Ctx);
    N_Vector Compiled = N_VNew_Serial(N, Ctx);
    oce::detail::useCompiledKernels(Compiled);
    for (int K = 0; K < 4; ++K) {
      Stock[K] = N_VClone(Template);
      Ours[K] = N_VClone(Compiled); // clones inherit the kernels
      for (int I = 0; I < N; ++I)
        NV_Ith_S(Stock[K], I) = NV_Ith_S(Ours[K], I) =
            std::sin(1.3 * I + 0.7 * K) + (I % 7 == 0 ? 0.0 : 0.1 * K);
    }
    N_VDestroy(Template);
    N_VDestroy(Compiled);
  }
  ~Vectors() {
    for (int K = 0; K < 4; ++K) {
      N_VDestroy(Stock[K]);
      N_VDestroy(Ours[K]);
    }
    SUNContext_Free(&Ctx);
  }
  double maxDifference(int K) const {
    double D = 0;
    for (int I = 0; I < N; ++I)
      D = std::max(D, std::fabs(NV_Ith_S(Stock[K], I) - NV_Ith_S(Ours[K], I)));
    return D;
  }
};

TEST(NVectorKernels, ElementwiseOperationsMatchSundials) {
  Vectors V;
  ASSERT_NE(V.Ours[0]->ops->nvlinearsum, V.Stock[0]->ops->nvlinearsum);
  auto Same = [&V](const char *What) {
    EXPECT_LE(V.maxDifference(3), 1e-15) << What;
  };
  for (auto [A, B] : {std::pair{1.0, 1.0},
                      {1.0, -1.0},
                      {-1.0, 1.0},
                      {2.5, 2.5},
                      {0.3, -1.7}}) {
    for (auto *S : {V.Stock, V.Ours})
      N_VLinearSum(A, S[0], B, S[1], S[3]);
    Same("linear sum");
  }
  for (auto *S : {V.Stock, V.Ours})
    N_VProd(S[0], S[1], S[3]);
  Same("prod");
  for (auto *S : {V.Stock, V.Ours})
    N_VDiv(S[0], S[2], S[3]);
  Same("div");
  for (auto *S : {V.Stock, V.Ours})
    N_VScale(-0.37, S[1], S[3]);
  Same("scale");
  for (auto *S : {V.Stock, V.Ours})
    N_VAbs(S[1], S[3]);
  Same("abs");
  for (auto *S : {V.Stock, V.Ours})
    N_VInv(S[2], S[3]);
  Same("inv");
  for (auto *S : {V.Stock, V.Ours})
    N_VAddConst(S[1], 4.25, S[3]);
  Same("add const");
  for (auto *S : {V.Stock, V.Ours})
    N_VCompare(0.5, S[1], S[3]);
  Same("compare");
  for (auto *S : {V.Stock, V.Ours})
    N_VConst(1.5, S[3]);
  Same("const");
  // InvTest: S[0] has zeros (every 7th element), S[2] none.
  for (auto *S : {V.Stock, V.Ours})
    N_VConst(9.0, S[3]);
  EXPECT_EQ(N_VInvTest(V.Stock[0], V.Stock[3]),
            N_VInvTest(V.Ours[0], V.Ours[3]));
  Same("inv test (zeros)");
  EXPECT_EQ(N_VInvTest(V.Stock[2], V.Stock[3]),
            N_VInvTest(V.Ours[2], V.Ours[3]));
  Same("inv test");
}

TEST(NVectorKernels, ReductionsMatchSundials) {
  Vectors V;
  auto Near = [](double A, double B) {
    return std::fabs(A - B) <= 1e-13 * std::max(1.0, std::fabs(A));
  };
  EXPECT_PRED2(Near, N_VDotProd(V.Stock[0], V.Stock[1]),
               N_VDotProd(V.Ours[0], V.Ours[1]));
  EXPECT_PRED2(Near, N_VMaxNorm(V.Stock[1]), N_VMaxNorm(V.Ours[1]));
  EXPECT_PRED2(Near, N_VWrmsNorm(V.Stock[0], V.Stock[1]),
               N_VWrmsNorm(V.Ours[0], V.Ours[1]));
  EXPECT_PRED2(Near, N_VWrmsNormMask(V.Stock[0], V.Stock[1], V.Stock[2]),
               N_VWrmsNormMask(V.Ours[0], V.Ours[1], V.Ours[2]));
  EXPECT_PRED2(Near, N_VMin(V.Stock[1]), N_VMin(V.Ours[1]));
  EXPECT_PRED2(Near, N_VWL2Norm(V.Stock[0], V.Stock[1]),
               N_VWL2Norm(V.Ours[0], V.Ours[1]));
  EXPECT_PRED2(Near, N_VL1Norm(V.Stock[1]), N_VL1Norm(V.Ours[1]));
}

TEST(NVectorKernels, FusedOperationsMatchTheirDefinitions) {
  // SUNDIALS' serial vector leaves these off by default; the generic layer
  // then loops over the single operations, which is the reference here.
  Vectors V;
  ASSERT_NE(V.Ours[0]->ops->nvlinearcombination, nullptr);
  for (int NV : {1, 2, 3, 4}) {
    double C[4] = {0.5, -1.25, 2.0, 0.75};
    // z = sum c_k x_k, z aliasing x_0 as the integrators use it.
    for (auto *S : {V.Stock, V.Ours}) {
      N_VScale(1.0, S[0], S[3]);
      N_Vector X[4] = {S[3], S[1], S[2], S[0]};
      ASSERT_EQ(N_VLinearCombination(NV, C, X, S[3]), 0);
    }
    EXPECT_LE(V.maxDifference(3), 1e-14) << NV << " terms";
  }
  double A[2] = {0.3, -2.0};
  for (auto *S : {V.Stock, V.Ours}) {
    N_VScale(1.0, S[1], S[3]);
    N_Vector Y[2] = {S[3], S[2]}, Z[2] = {S[3], S[2]};
    ASSERT_EQ(N_VScaleAddMulti(2, A, S[0], Y, Z), 0);
  }
  EXPECT_LE(V.maxDifference(3), 1e-14);
  EXPECT_LE(V.maxDifference(2), 1e-14);
  double DStock[2], DOurs[2];
  N_Vector YS[2] = {V.Stock[1], V.Stock[2]}, YO[2] = {V.Ours[1], V.Ours[2]};
  N_VDotProdMulti(2, V.Stock[0], YS, DStock);
  N_VDotProdMulti(2, V.Ours[0], YO, DOurs);
  for (int K = 0; K < 2; ++K)
    EXPECT_NEAR(DStock[K], DOurs[K], 1e-12 * std::fabs(DStock[K]));
}

} // namespace
