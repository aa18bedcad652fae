// (1 + x)^a - 1 by the binomial series of sphCore/powerIncrement.H against
// long-double pow, for the exponents of the Tait law's inverse (1/7) and a
// few others, inside the series' range and beyond it (where pow is used).
#include "sphCore/powerIncrement.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

using namespace sph;

namespace
{
long double exactIncrement(long double x, long double a)
{
    return std::expm1(a * std::log1p(x));
}

template <class T>
double worstRelativeError(T a, double xmin, double xmax)
{
    const PowerIncrementT<T> f(a);
    double worst = 0;
    for (int k = 0; k <= 2000; ++k)
    {
        const T x = T(xmin + (xmax - xmin) * k / 2000.0);
        if (x == T(0)) continue;
        const long double exact = exactIncrement(x, a);
        worst = std::max(worst, double(std::fabs((f(x) - exact) / exact)));
    }
    return worst;
}
}

// Inside |x| <= 1/16 the series is exact to the working precision (a few
// ulps of the result); a missing or wrong coefficient shows at 1e-4 or more.
TEST(PowerIncrement, SeriesMatchesPowToRoundOffForSmallArguments)
{
    for (double a : {1.0 / 7.0, 0.5, 1.0 / 3.0, 0.9})
    {
        EXPECT_LT(worstRelativeError<float>(float(a), -1.0 / 16, 1.0 / 16), 4e-7) << "a = " << a;
        EXPECT_LT(worstRelativeError<double>(a, -1.0 / 16, 1.0 / 16), 4e-15) << "a = " << a;
    }
}

// Where 1 + x rounds away most of x (|x| ~ 1e-6 in single precision), the
// series keeps the digits that pow(1 + x, a) - 1 loses.
TEST(PowerIncrement, KeepsTheDigitsThatPowLosesNearZero)
{
    const float a = 1.0f / 7.0f, x = 3e-6f;
    const long double exact = exactIncrement(x, a);
    const double series = std::fabs((PowerIncrementT<float>(a)(x) - exact) / exact);
    const double viaPow = std::fabs((std::pow(1.0f + x, a) - 1.0f - exact) / exact);
    EXPECT_LT(series, 2e-7);
    EXPECT_GT(viaPow, 1e-3);
}

// Beyond the series' range the value is pow's, on both sides.
TEST(PowerIncrement, LargeArgumentsFallBackToPow)
{
    EXPECT_LT(worstRelativeError<float>(1.0f / 7.0f, -0.9, -0.07), 1e-5);
    EXPECT_LT(worstRelativeError<float>(1.0f / 7.0f, 0.07, 50.0), 1e-5);
    EXPECT_LT(worstRelativeError<double>(1.0 / 7.0, 0.07, 50.0), 1e-13);
    const PowerIncrementT<double> f(1.0 / 7.0);
    EXPECT_DOUBLE_EQ(f(3.0), std::pow(4.0, 1.0 / 7.0) - 1.0);
}
