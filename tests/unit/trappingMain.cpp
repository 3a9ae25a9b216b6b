// GoogleTest's main with floating-point traps on: a division by zero, an invalid operation or an overflow stops the test with SIGFPE.
#include <gtest/gtest.h>

#include <cfenv>

int main(int argc, char** argv)
{
    // as OpenFOAM's FOAM_SIGFPE does for the case tests: what Release would carry on with
    // silently (a NaN, an inf) stops the unit test where it is made
    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
