// Hostile input to the grid part: YAML syntax the flat ROS reader does not take, oversized files,
// world points without a pixel. Each must be a MapError naming the file (and line and key).
#include "actmap/errors.hpp"
#include "actmap/grid/map_loader.hpp"
#include "actmap/grid/occupancy_map.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <sys/stat.h>

using actmap::MapError;
using actmap::grid::load_occupancy_map;
using actmap::grid::OccupancyMap;

namespace {

class HostileYaml : public TempDir {
  protected:
    // The MapError message of loading `text` as a ROS yaml file (fails when none is thrown).
    std::string error_of(const std::string& name, const std::string& text) {
        try {
            load_occupancy_map(write(name, text));
        } catch (const MapError& e) {
            return e.what();
        }
        ADD_FAILURE() << name << ": no MapError thrown";
        return "";
    }
};

void expect_mentions(const std::string& message, std::initializer_list<std::string> parts) {
    for (const auto& part : parts) {
        EXPECT_NE(message.find(part), std::string::npos)
            << "'" << message << "' does not mention '" << part << "'";
    }
}

} // namespace

TEST_F(HostileYaml, UnclosedFlowCollectionIsASyntaxErrorWithItsLine) {
    // Was reported as "missing required key 'resolution'". yaml-cpp (as map_server) reports an
    // unclosed collection where it runs out of input: the line after it.
    expect_mentions(error_of("a.yaml", "image: [unclosed\n"), {"a.yaml:2", "not valid YAML"});
    expect_mentions(error_of("b.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0\n"),
                    {"b.yaml:4", "not valid YAML"});
    expect_mentions(error_of("c.yaml", "image: m.pgm\norigin: {x: 0]\n"),
                    {"c.yaml:2", "not valid YAML"});
}

TEST_F(HostileYaml, YamlThatIsNotAMapFileIsNamedAsSuch) {
    expect_mentions(error_of("a.yaml", "image: *img\n"), {"a.yaml:1", "anchor"});
    expect_mentions(error_of("c.yaml", "image: |\nresolution: 1\norigin: [0, 0, 0]\n"),
                    {"c.yaml:1", "image", "empty image path"});
    expect_mentions(error_of("e.yaml", "image: [a.pgm]\n"), {"e.yaml:1", "image", "single value"});
    // Deep nesting is refused by the parser's depth guard, never a stack overflow.
    expect_mentions(error_of("f.yaml", "image: m.pgm\nresolution: 1\norigin: " +
                                           std::string(100000, '[') + std::string(100000, ']')),
                    {"f.yaml", "not valid YAML"});
}

TEST_F(HostileYaml, OversizedYamlIsRefusedUnread) {
    const std::string big = "# " + std::string((1u << 20) + 10, 'x') + "\n";
    expect_mentions(error_of("big.yaml", big), {"big.yaml", "1 MiB"});
}

TEST_F(HostileYaml, BinaryGarbageIsAMapError) {
    std::string junk;
    for (int i = 0; i < 4096; ++i) {
        junk.push_back(static_cast<char>((i * 7919) % 256));
    }
    expect_mentions(error_of("junk.yaml", junk), {"junk.yaml"});
}

TEST(OccupancyMapWorldToPixel, NonFiniteOrHugePointsAreMapErrors) {
    const OccupancyMap map(3, 4, std::vector<std::uint8_t>(12, 0), 0.5, 0.0, 0.0, "m.png");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const auto& [x, y] : {std::pair{nan, 1.0}, std::pair{1.0, nan}, std::pair{inf, 1.0},
                               std::pair{1.0, -inf}, std::pair{1e300, 1.0}, std::pair{1.0, 1e19}}) {
        try {
            (void)map.world_to_pixel(x, y);
            ADD_FAILURE() << "no MapError for (" << x << ", " << y << ")";
        } catch (const MapError& e) {
            expect_mentions(e.what(), {"m.png", "no pixel"});
        }
    }
    // Far but representable points still follow the pinned rule.
    EXPECT_EQ(map.world_to_pixel(1e12, 0.25), std::make_pair(2LL, 2000000000000LL));
}

TEST_F(HostileYaml, MovingAiHeaderClaimingMoreCellsThanTheFileHoldsIsRefusedUnallocated) {
    const auto message = [&](const std::string& name, const std::string& text) -> std::string {
        try {
            actmap::grid::load_moving_ai_map(write(name, text));
        } catch (const MapError& e) {
            return e.what();
        }
        ADD_FAILURE() << name << ": no MapError thrown";
        return "";
    };
    expect_mentions(message("a.map", "type octile\nheight 1000000\nwidth 1000000\nmap\n..\n"),
                    {"a.map:4", "1000000 x 1000000", "2^31"});
    expect_mentions(message("b.map", "type octile\nheight 40000\nwidth 40000\nmap\n....\n"),
                    {"b.map:4", "40000 x 40000", "bytes"});
}

TEST_F(HostileYaml, ContentEchoedInMessagesIsValidUtf8AndShort) {
    // Invalid UTF-8 and control bytes come back as \xNN; the message stays short.
    const std::string junk = "\xfc\xe0ot (ROS \x01 .map" + std::string(100000, 'z');
    const std::string m1 = error_of("a.yaml", "resolution: " + junk + "\n");
    expect_mentions(m1, {"a.yaml:1", "\\xfc\\xe0ot", "\\x01", "bytes)"});
    EXPECT_LT(m1.size(), 400u);
    const std::string m2 = error_of("b.yaml", "image: \xff.pgm\nresolution: 1\norigin: [0,0,0]\n");
    expect_mentions(m2, {"b.yaml:1", "not UTF-8", "\\xff"});
    // Valid UTF-8 is kept as it is.
    expect_mentions(error_of("c.yaml", "mode: gr\xc3\xbcn\n"), {"c.yaml:1", "gr\xc3\xbcn"});
    try {
        actmap::grid::load_moving_ai_map(write("d.map", "type \xe9octile\n"));
        ADD_FAILURE() << "no MapError";
    } catch (const MapError& e) {
        expect_mentions(e.what(), {"d.map:1", "type \\xe9octile"});
    }
}

TEST_F(HostileYaml, AnImageTooLargeIsRefusedByItsHeaderBeforeDecoding) {
    // A PGM header declaring 20000 x 20000 px over a few bytes: 400 Mpx would be allocated.
    const std::string pgm =
        write("huge.pgm", "P5\n# made by hand\n20000 20000\n255\n" + std::string(16, '\0'));
    try {
        load_occupancy_map(pgm);
        ADD_FAILURE() << "no MapError";
    } catch (const MapError& e) {
        expect_mentions(e.what(), {"huge.pgm", "20000 x 20000 px", "25000000 pixels"});
    }
    actmap::grid::LoadOptions small;
    small.max_pixels = 10;
    const std::string tiny = write("tiny.pgm", "P5 4 4 255 " + std::string(16, '\xff'));
    EXPECT_THROW(load_occupancy_map(tiny, small), MapError);
    small.max_pixels = 0; // no limit
    EXPECT_EQ(load_occupancy_map(tiny, small).rows(), 4);
}

TEST_F(HostileYaml, AFifoMapIsRefusedBeforeItIsOpened) {
    for (const char* name : {"fifo.png", "fifo.yaml", "fifo.map"}) {
        const auto path = (dir_ / name).string();
        ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
        try {
            load_occupancy_map(path);
            ADD_FAILURE() << name << ": no MapError";
        } catch (const MapError& e) {
            expect_mentions(e.what(), {name, "not a regular file"});
        }
    }
}
