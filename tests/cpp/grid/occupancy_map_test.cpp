#include "actmap/errors.hpp"
#include "actmap/grid/occupancy_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

using actmap::grid::OccupancyMap;

TEST(OccupancyMap, WorldToPixelFollowsThePinnedRule) {
    // 3 rows x 4 cols at 0.5 m/px, lower-left corner at (-1, 2).
    OccupancyMap map(3, 4, std::vector<std::uint8_t>(12, 0), 0.5, -1.0, 2.0);
    // The lower-left pixel is (row 2, col 0); its centre is (-0.75, 2.25).
    EXPECT_EQ(map.world_to_pixel(-0.75, 2.25), std::make_pair(2LL, 0LL));
    EXPECT_EQ(map.pixel_to_world(2, 0), std::make_pair(-0.75, 2.25));
    // Top-right pixel (0, 3): x in [0.5, 1.0), y in [3.0, 3.5).
    EXPECT_EQ(map.world_to_pixel(0.99, 3.49), std::make_pair(0LL, 3LL));
    EXPECT_EQ(map.world_to_pixel(0.5, 3.0), std::make_pair(0LL, 3LL));
    // Outside the map the rule still applies (row -1 is above the image).
    EXPECT_EQ(map.world_to_pixel(-1.01, 3.5), std::make_pair(-1LL, -1LL));
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) {
            const auto [x, y] = map.pixel_to_world(r, c);
            EXPECT_EQ(map.world_to_pixel(x, y), (std::pair<long long, long long>(r, c)));
        }
    }
}

TEST(OccupancyMap, NormalisesFlagsAndRejectsBadShapes) {
    OccupancyMap map(1, 3, {0, 7, 1});
    EXPECT_EQ(map.occupied(), (std::vector<std::uint8_t>{0, 1, 1}));
    EXPECT_TRUE(map.is_occupied(0, 1));
    EXPECT_THROW(OccupancyMap(0, 3, {}), actmap::MapError);
    EXPECT_THROW(OccupancyMap(2, 2, {0, 0, 0}), actmap::MapError);
    EXPECT_THROW(OccupancyMap(1, 1, {0}, 0.0), actmap::MapError);
    EXPECT_THROW(OccupancyMap(1, 1, {0}, -1.0), actmap::MapError);
}

TEST(OccupancyMap, YawRotatesAboutTheLowerLeftCorner) {
    // 2 rows x 3 cols at 1 m/px, corner at (10, 20), rotated a quarter turn: the image's
    // columns run along +y, its rows up along -x.
    const double quarter = std::acos(-1.0) / 2;
    OccupancyMap map(2, 3, std::vector<std::uint8_t>(6, 0), 1.0, 10.0, 20.0, "array", quarter);
    EXPECT_DOUBLE_EQ(map.yaw(), quarter);
    // Pixel (row 1, col 2): local (2.5, 0.5) -> world (10 - 0.5, 20 + 2.5).
    const auto [x, y] = map.pixel_to_world(1, 2);
    EXPECT_NEAR(x, 9.5, 1e-12);
    EXPECT_NEAR(y, 22.5, 1e-12);
    EXPECT_EQ(map.world_to_pixel(9.5, 22.5), std::make_pair(1LL, 2LL));
    EXPECT_EQ(map.world_to_pixel(10.5, 20.5), std::make_pair(2LL, 0LL)); // below the map
    EXPECT_THROW(OccupancyMap(1, 1, {0}, 1.0, 0.0, 0.0, "array", std::nan("")), actmap::MapError);
}
