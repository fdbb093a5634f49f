#include "actmap/errors.hpp"
#include "actmap/version.hpp"

#include <gtest/gtest.h>

#include <algorithm>

TEST(Version, IsSemantic) {
    const std::string v = actmap::version();
    EXPECT_EQ(std::count(v.begin(), v.end(), '.'), 2) << v;
}

TEST(Errors, InputErrorsAreInvalidArgument) {
    try {
        throw actmap::MapError("map.png: missing");
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "map.png: missing");
    }
}
