#include <gtest/gtest.h>
#include "core/parameters.hpp"
TEST(Parameters, DefaultsAreValid) { EXPECT_TRUE(smarm::validate(smarm::PlantParameters{}).empty()); }
