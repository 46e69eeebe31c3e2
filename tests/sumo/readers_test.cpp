#include "sumo/readers.h"

#include <gtest/gtest.h>


#include "core/error.h"
#include "sumo/placement.h"
#include "test_paths.h"

namespace parkrl {
namespace {

using test::message_of;

const char* kNet = R"(<net version="1.9">
  <edge id=":j_0" function="internal"><lane id=":j_0_0" index="0" length="1" shape="0,0 1,0"/></edge>
  <edge id="e" from="a" to="b">
    <lane id="e_0" index="0" speed="5" length="60.00" width="3.20" shape="0.00,-1.60 60.00,-1.60"/>
  </edge>
</net>
)";

TEST(NetReader, SkipsInternalEdges) {
  const auto lanes = read_net_lanes(kNet, "t.net.xml");
  ASSERT_EQ(lanes.size(), 1u);
  EXPECT_EQ(lanes[0].id, "e_0");
  EXPECT_DOUBLE_EQ(lanes[0].width_m, 3.2);
  EXPECT_DOUBLE_EQ(lanes[0].length_m, 60.0);
}

TEST(NetReader, DefaultWidthIsSumos) {
  const auto lanes = read_net_lanes(R"(<net><edge id="e"><lane id="e_0" shape="0,0 5,0"/></edge></net>)", "n");
  EXPECT_DOUBLE_EQ(lanes[0].width_m, 3.2);
  EXPECT_DOUBLE_EQ(lanes[0].length_m, 5.0);
}

TEST(NetReader, MalformedXmlNamesTheLine) {
  EXPECT_EQ(message_of([] { read_net_lanes("<net>\n<edge id=\"e\">\n<lane id=\"x\" shape=\"0,0 1,0\"\n</net>", "bad.net.xml"); }),
            "bad.net.xml:4: malformed XML: Error parsing start element tag");
}

LotSpec lot_from(const std::string& add) {
  return build_lot("t", read_net_lanes(kNet, "t.net.xml"), read_additional(add, "t.add.xml"), "t.add.xml");
}

TEST(AdditionalReader, RoadsideParallelMatchesSumoPlacement) {
  // Measured with libsumo 1.15: fronts at x = 16, 22, ..., 40, y = -4.8.
  const LotSpec lot = lot_from(R"(<additional>
  <parkingArea id="pa" lane="e_0" startPos="10" endPos="40" roadsideCapacity="5"/>
</additional>)");
  ASSERT_EQ(lot.slots.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(lot.slots[i].sumo_front_m().x(), 16.0 + 6.0 * i, 1e-9);
    EXPECT_NEAR(lot.slots[i].sumo_front_m().y(), -4.8, 1e-9);
    EXPECT_NEAR(lot.slots[i].box.centre_m.x(), 13.0 + 6.0 * i, 1e-9);
    EXPECT_NEAR(lot.slots[i].box.heading_rad, 0.0, 1e-12);
  }
  EXPECT_EQ(lot.slots[2].id, "pa/2");
}

TEST(AdditionalReader, SpacesInheritAndName) {
  const LotSpec lot = lot_from(R"(<additional>
  <parkingArea id="pa" lane="e_0" roadsideCapacity="0" width="2.4" length="5" angle="90">
    <space x="30" y="10" name="a"/>
    <param key="k" value="v"/>
  </parkingArea>
</additional>)");
  ASSERT_EQ(lot.slots.size(), 1u);
  EXPECT_EQ(lot.slots[0].id, "pa/a");
  EXPECT_DOUBLE_EQ(lot.slots[0].box.width_m, 2.4);
  // angle 90: SUMO parks the car heading east (+X) with its front at (30, 10).
  EXPECT_NEAR(lot.slots[0].box.heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(lot.slots[0].box.centre_m.x(), 27.5, 1e-12);
  EXPECT_EQ(lot.areas[0].params.at("k"), "v");
}

TEST(AdditionalReader, SpaceRoundTripThroughSumoConvention) {
  const OrientedBox b{{3.0, -2.0}, 0.7, 5.0, 2.5};
  const SumoSpace s = footprint_to_space(b);
  const OrientedBox back = space_footprint(s.xy_m, s.angle_deg, 2.5, 5.0);
  EXPECT_LT((back.centre_m - b.centre_m).norm(), 1e-12);
  EXPECT_NEAR(back.heading_rad, b.heading_rad, 1e-12);
}

TEST(AdditionalReader, UnknownLaneIsLocatedError) {
  EXPECT_EQ(message_of([] {
              lot_from("<additional>\n  <parkingArea id=\"pa\" lane=\"nope_0\" roadsideCapacity=\"2\"/>\n</additional>");
            }),
            "t.add.xml:2: <parkingArea>: parkingArea 'pa' is on unknown lane 'nope_0'");
}

TEST(AdditionalReader, ZeroCapacityIsError) {
  EXPECT_EQ(message_of([] { lot_from("<additional>\n\n  <parkingArea id=\"pa\" lane=\"e_0\"/>\n</additional>"); }),
            "t.add.xml:3: <parkingArea>: parkingArea 'pa' has capacity 0 (roadsideCapacity 0 and no <space>)");
}

TEST(AdditionalReader, BadNumberAndUnknownAttribute) {
  EXPECT_EQ(message_of([] { lot_from("<additional><parkingArea id=\"pa\" lane=\"e_0\" roadsideCapacity=\"two\"/></additional>"); }),
            "t.add.xml:1: <parkingArea>: attribute 'roadsideCapacity' must be an integer, found 'two'");
  EXPECT_EQ(message_of([] { lot_from("<additional><parkingArea id=\"pa\" lane=\"e_0\" colour=\"red\"/></additional>"); }),
            "t.add.xml:1: <parkingArea>: unknown attribute 'colour'");
}

TEST(AdditionalReader, MilestoneRadiusIsANumberInRange) {
  const std::string area = "  <parkingArea id=\"pa\" lane=\"e_0\" roadsideCapacity=\"2\"/>\n";
  auto poi = [&](const std::string& radius) {
    return "<additional>\n" + area + "  <poi id=\"m\" type=\"parkrl.milestone\" x=\"1\" y=\"2\">\n" +
           "    <param key=\"radius_m\" value=\"" + radius + "\"/>\n  </poi>\n</additional>";
  };
  EXPECT_EQ(message_of([&] { lot_from(poi("wide")); }),
            "t.add.xml:4: <param>: attribute 'value' must be a number, found 'wide'");
  EXPECT_EQ(message_of([&] { lot_from(poi("-1")); }), "t.add.xml:4: <param>: param 'radius_m' must be in (0, 50] m, found '-1'");
  EXPECT_EQ(message_of([&] { lot_from(poi("2.5")); }), "no error");
}

TEST(AdditionalReader, AreaPastLaneEndNeedsFriendlyPos) {
  EXPECT_NE(message_of([] { lot_from(R"(<additional><parkingArea id="pa" lane="e_0" startPos="50" endPos="70" roadsideCapacity="2"/></additional>)"); })
                .find("t.add.xml:1: <parkingArea>: parkingArea 'pa' spans 50"),
            std::string::npos);
  const LotSpec lot = lot_from(R"(<additional><parkingArea id="pa" lane="e_0" startPos="50" endPos="70" friendlyPos="true" roadsideCapacity="2"/></additional>)");
  EXPECT_DOUBLE_EQ(lot.areas[0].end_pos_m, 60.0);
}

TEST(AdditionalReader, WallsFromRectanglePolys) {
  const LotSpec lot = lot_from(R"(<additional>
  <parkingArea id="pa" lane="e_0" roadsideCapacity="1"/>
  <poly id="w" type="parkrl.wall" shape="0,5 10,5 10,6 0,6"/>
  <poly id="deco" type="tree" shape="0,0 1,1 2,0"/>
</additional>)");
  ASSERT_EQ(lot.walls.size(), 1u);
  EXPECT_NEAR(lot.walls[0].box.length_m, 10.0, 1e-12);
  EXPECT_NEAR(lot.walls[0].box.width_m, 1.0, 1e-12);
  EXPECT_TRUE(lot.walls[0].box.centre_m.isApprox(Vec2(5.0, 5.5)));
  EXPECT_EQ(message_of([] { lot_from("<additional><parkingArea id=\"pa\" lane=\"e_0\" roadsideCapacity=\"1\"/>\n"
                                     "<poly id=\"bad\" type=\"parkrl.pillar\" shape=\"0,0 1,0 2,1 0,1\"/></additional>"); }),
            "t.add.xml:2: <poly>: poly 'bad' of type parkrl.pillar must be a rectangle, its corners are not");
}

// Every count and size from a file has a bound, checked before work.
TEST(AdditionalReader, BoundsAreCheckedBeforeWork) {
  for (const char* capacity : {"100000", "2147483647", "99999999999"}) {
    EXPECT_EQ(message_of([&] {
                lot_from(std::string("<additional><parkingArea id=\"pa\" lane=\"e_0\" roadsideCapacity=\"") + capacity +
                         "\"/></additional>");
              }),
              std::string("t.add.xml:1: <parkingArea>: attribute 'roadsideCapacity' is ") + capacity +
                  ", beyond the bound of 10000 (docs/input_limits.md)");
  }
  EXPECT_EQ(message_of([] {
              lot_from("<additional><parkingArea id=\"pa\" lane=\"e_0\">\n<space x=\"1e300\" y=\"0\"/></parkingArea></additional>");
            }),
            "t.add.xml:2: <space>: attribute 'x' is 1e300, beyond the bound of 100000 (docs/input_limits.md)");
  EXPECT_EQ(message_of([] {
              lot_from("<additional><parkingArea id=\"pa\" lane=\"e_0\">\n<space x=\"1\" y=\"0\" length=\"1e9\"/></parkingArea></additional>");
            }),
            "t.add.xml:2: <space>: attribute 'length' is 1e9, beyond the bound of 100000 (docs/input_limits.md)");
  EXPECT_EQ(message_of([] {
              lot_from("<additional><parkingArea id=\"pa\" lane=\"e_0\">\n<space x=\"1\" y=\"0\" length=\"90\"/></parkingArea></additional>");
            }),
            "t.add.xml:2: <space>: space width and length must be in (0, 50] m (docs/input_limits.md)");
  // A space 90 km away passes the coordinate bound but not the lot's extent.
  EXPECT_EQ(message_of([] {
              lot_from("<additional><parkingArea id=\"pa\" lane=\"e_0\"><space x=\"90000\" y=\"0\"/></parkingArea></additional>");
            }),
            "t.add.xml: the lot spans 90003 x 12 m (lanes, slots and polys), beyond the bound of 500 m a side "
            "(docs/input_limits.md)");
}

TEST(AdditionalReader, TooManySpacesStopAtTheFirstOneBeyond) {
  std::string add = "<additional><parkingArea id=\"pa\" lane=\"e_0\" roadsideCapacity=\"9999\">\n";
  add += "<space x=\"1\" y=\"0\"/>\n<space x=\"2\" y=\"0\"/>\n</parkingArea></additional>";
  EXPECT_EQ(message_of([&] { lot_from(add); }),
            "t.add.xml:3: <space>: parkingArea 'pa' has more than 10000 slots (docs/input_limits.md)");
}

TEST(AdditionalReader, NonUtf8IdIsLocatedError) {
  EXPECT_EQ(message_of([] { lot_from("<additional>\n<parkingArea id=\"p\xff\" lane=\"e_0\" roadsideCapacity=\"1\"/></additional>"); }),
            "t.add.xml:2: <parkingArea>: attribute 'id' is not valid UTF-8 text");
  // Valid multi-byte text passes.
  EXPECT_EQ(lot_from("<additional><parkingArea id=\"Stra\xc3\x9f" "e\" lane=\"e_0\" roadsideCapacity=\"1\"/></additional>")
                .areas[0].id,
            "Stra\xc3\x9f" "e");
}

TEST(AdditionalReader, DuplicateAreaIdNamesBothLines) {
  EXPECT_EQ(message_of([] {
              lot_from("<additional>\n<parkingArea id=\"pa\" lane=\"e_0\" roadsideCapacity=\"1\"/>\n"
                       "<parkingArea id=\"pa\" lane=\"e_0\" roadsideCapacity=\"1\"/></additional>");
            }),
            "t.add.xml:3: <parkingArea>: parkingArea id 'pa' given twice, first on line 2");
}

TEST(NetReader, DuplicateIdsAndBoundsAreLocated) {
  EXPECT_EQ(message_of([] {
              read_net_lanes("<net>\n<edge id=\"e\"><lane id=\"e_0\" shape=\"0,0 5,0\"/></edge>\n"
                             "<edge id=\"e\"><lane id=\"e_1\" shape=\"0,0 5,0\"/></edge></net>", "n.net.xml");
            }),
            "n.net.xml:3: <edge>: edge id 'e' given twice, first on line 2");
  EXPECT_EQ(message_of([] {
              read_net_lanes("<net><edge id=\"e\"><lane id=\"e_0\" width=\"1e300\" shape=\"0,0 5,0\"/></edge></net>", "n.net.xml");
            }),
            "n.net.xml:1: <lane>: attribute 'width' is 1e300, beyond the bound of 100000 (docs/input_limits.md)");
  EXPECT_EQ(message_of([] {
              read_net_lanes("<net><edge id=\"e\"><lane id=\"e_0\" shape=\"0,0 1e300,0\"/></edge></net>", "n.net.xml");
            }),
            "n.net.xml:1: <lane>: attribute 'shape' has the point '1e300,0' beyond the bound of 100000 m (docs/input_limits.md)");
}

// Many spaces load whole; their time (linear in the count since slot ids are
// hashed) is measured by tests/bench/sumo_bench.cpp, not asserted here.
TEST(AdditionalReader, TwentyThousandSpacesLoad) {
  std::string add = "<additional>\n";
  for (int a = 0; a < 2; ++a) {
    add += "<parkingArea id=\"pa" + std::to_string(a) + "\" lane=\"e_0\">\n";
    for (int i = 0; i < 10000; ++i) {
      add += "<space x=\"" + std::to_string(0.01 * i) + "\" y=\"" + std::to_string(-5 - 3 * a) + "\"/>\n";
    }
    add += "</parkingArea>\n";
  }
  add += "</additional>\n";
  const LotSpec lot = lot_from(add);
  ASSERT_EQ(lot.slots.size(), 20000u);
  EXPECT_NE(lot.slots.front().id, lot.slots.back().id);
}

TEST(LotLoader, MissingFolderAndFile) {
  EXPECT_EQ(message_of([] { load_lot_dir("/nonexistent/lot"); }), "/nonexistent/lot: lot folder not found");
  EXPECT_EQ(message_of([] { load_lot("/nonexistent/x.net.xml", "/nonexistent/x.add.xml"); }),
            "/nonexistent/x.net.xml: cannot open file: No such file or directory");
}

}  // namespace
}  // namespace parkrl
