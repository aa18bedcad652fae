// FP32 precision of the spring strain (springStrain.H). A 0.1 m plate at
// 0.1 m from the origin, dp = 0.2 mm, stretched uniformly to 5e-4 strain
// (1e-7 m per spring): from displacements, float gives the strain within 1%;
// the naive float |x_i - x_j| from positions is much worse (documented
// comparison: the position rounding, ~1e-8 m, is ~10% of the stretch).
#include "fracture/springStrain.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace sph;

TEST(SpringStrainPrecision, FloatFromDisplacementsWithinOnePercentNaivePositionsMuchWorse)
{
    const double dp = 2e-4, strain = 5e-4, offset = 0.1, length = 0.1;
    const Vec3T<double> dir(0.6, 0.0, 0.8);  // spring direction, unit
    double worstDisp = 0, worstNaive = 0;
    for (int s = 0; s < 500; ++s)  // springs spread over the plate
    {
        const double a = offset + length * s / 500.0;
        const Vec3T<double> base(a, offset + 0.37 * length * s / 500.0, a);
        // reference positions as the solver holds them: float
        const Vec3T<float> Xi(float(base.x), float(base.y), float(base.z));
        const Vec3T<float> Xj(float(base.x + dp * dir.x), float(base.y + dp * dir.y), float(base.z + dp * dir.z));
        // uniform stretch u = strain (X - X0), X0 the plate corner
        auto disp = [&](const Vec3T<float>& X) {
            return Vec3T<double>(strain * (X.x - offset), strain * (X.y - offset), strain * (X.z - offset));
        };
        const Vec3T<double> ui = disp(Xi), uj = disp(Xj);
        const Vec3T<float> uif(float(ui.x), float(ui.y), float(ui.z)), ujf(float(uj.x), float(uj.y), float(uj.z));

        const Vec3T<double> X0(double(Xi.x) - Xj.x, double(Xi.y) - Xj.y, double(Xi.z) - Xj.z);
        const Vec3T<double> x0 = X0 + (ui - uj);
        const double r0 = norm(X0), exact = (norm(x0) - r0) / r0;  // = strain up to rounding of X
        ASSERT_NEAR(exact, strain, 1e-9);

        const float r0f = norm(Xi - Xj);
        const float fromDisp = springStrain(Xi - Xj, uif - ujf, r0f);
        const Vec3T<float> xi = Xi + uif, xj = Xj + ujf;  // float positions
        const float naive = (norm(xi - xj) - r0f) / r0f;
        worstDisp = std::max(worstDisp, std::fabs(fromDisp - exact) / exact);
        worstNaive = std::max(worstNaive, std::fabs(naive - exact) / exact);
    }
    std::printf("relative strain error in float: from displacements %.2e, naive from positions %.2e\n", worstDisp,
                worstNaive);
    EXPECT_LT(worstDisp, 0.01);
    EXPECT_GT(worstNaive, 10 * worstDisp);
    EXPECT_GT(worstNaive, 0.01);
}

TEST(SpringStrainPrecision, BothDirectionsOfASpringGetTheSameStrain)
{
    const Vec3 Xij(real(1.3e-4), real(-0.7e-4), real(1.1e-4)), uij(real(2e-8), real(-3e-8), real(5e-9));
    const real r0 = norm(Xij);
    EXPECT_EQ(springStrain(Xij, uij, r0), springStrain(Xij * real(-1), uij * real(-1), r0));
    EXPECT_EQ(springStrain(Xij, Vec3(), r0), real(0));
}
