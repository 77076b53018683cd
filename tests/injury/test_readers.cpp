// Readers of the result folder (docs/output-format.md): round trip through the fixture writer, and
// bad input reported with file, line and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "injury/result_reader.hpp"
#include "result_fixture.hpp"

using namespace legsim::injury;

TEST(ResultReaders, Base64RoundTripAllPaddings) {
  for (const std::string& s :
       std::vector<std::string>{"", "a", "ab", "abc", "abcd", std::string("\0\xff\x10", 3)}) {
    bool ok = false;
    EXPECT_EQ(base64_decode(base64_encode(s), ok), s);
    EXPECT_TRUE(ok);
  }
  EXPECT_EQ(base64_encode("Man"), "TWFu");  // RFC 4648 example
  bool ok = true;
  base64_decode("TW*u", ok);
  EXPECT_FALSE(ok);
}

TEST(ResultReaders, VtuRoundTripThroughFixture) {
  const std::string dir = fixture::temp_dir("vtu_roundtrip");
  const std::string path = dir + "/a.vtu";
  fixture::write_vtu(
      path, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, {3}, {5},
      {{"node_id", "Int64", 1, {7, 8, 9}}},
      {{"region_id", "Int32", 1, {3}}, {"principal_stress", "Float64", 3, {3, 2, 1}}});
  const VtuState s = read_vtu(path);
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[1].x, 1.0);
  ASSERT_EQ(s.cells(), 1u);
  EXPECT_EQ(s.types[0], 5);
  EXPECT_EQ(s.cell_nodes(0), (std::vector<int64_t>{0, 1, 2}));
  EXPECT_EQ(s.point("node_id")->at(2), 9.0);
  EXPECT_EQ(s.cell("region_id")->at(0), 3.0);
  EXPECT_EQ(s.cell("principal_stress")->at(0, 2), 1.0);
}

TEST(ResultReaders, ChannelCsvParsesQuotedHeaderWithUnits) {
  const std::string dir = fixture::temp_dir("csv_ok");
  std::ofstream(dir + "/c.csv")
      << "\"time [s]\",\"tibia_Fz [N]\",\"ankle_dorsiflexion [rad]\"\n0,1,2\n0.001,3,4\n";
  const auto t = read_channel_csv(dir + "/c.csv");
  ASSERT_EQ(t.channels.size(), 2u);
  EXPECT_EQ(t.channels[0].name, "tibia_Fz");
  EXPECT_EQ(t.channels[0].unit, "N");
  EXPECT_EQ(t.find("ankle_dorsiflexion")->values[1], 4.0);
  EXPECT_EQ(t.time[1], 0.001);
}

// A filtered channel decaying to zero passes through subnormal doubles; the solver writes them
// (uva-5d at level 1 wrote -2.107087132e-308), and std::stod would reject them as out of range.
TEST(ResultReaders, ChannelCsvReadsSubnormalValuesAndRejectsOverflow) {
  const std::string dir = fixture::temp_dir("csv_subnormal");
  std::ofstream(dir + "/c.csv")
      << "\"time [s]\",\"a [N] CFC600\"\n0,-2.107087132e-308\n0.001,4.9e-324 \n";
  const auto t = read_channel_csv(dir + "/c.csv");
  ASSERT_EQ(t.channels[0].values.size(), 2u);
  EXPECT_EQ(t.channels[0].values[0], -2.107087132e-308);
  EXPECT_EQ(t.channels[0].values[1], std::numeric_limits<double>::denorm_min());
  std::ofstream(dir + "/big.csv") << "\"time [s]\",\"a [N]\"\n0,1e999\n";
  EXPECT_THROW(read_channel_csv(dir + "/big.csv"), legsim::InputError);
}

TEST(ResultReaders, ChannelCsvBadNumberNamesFileLineAndExpectation) {
  const std::string dir = fixture::temp_dir("csv_bad");
  std::ofstream(dir + "/channels.csv") << "\"time [s]\",\"a [N]\"\n0,1\n0.001,x1\n";
  try {
    read_channel_csv(dir + "/channels.csv");
    FAIL() << "expected InputError";
  } catch (const legsim::InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("channels.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/short.csv") << "\"time [s]\",\"a [N]\"\n0\n";
  EXPECT_THROW(read_channel_csv(dir + "/short.csv"), legsim::InputError);
}

TEST(ResultReaders, VtuWithAsciiArrayIsRejectedWithLine) {
  const std::string dir = fixture::temp_dir("vtu_bad");
  std::ofstream(dir + "/b.vtu")
      << "<VTKFile type=\"UnstructuredGrid\" header_type=\"UInt64\">\n<UnstructuredGrid><Piece>\n"
         "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 "
         "0</DataArray>\n";
  try {
    read_vtu(dir + "/b.vtu");
    FAIL() << "expected InputError";
  } catch (const legsim::InputError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_NE(std::string(e.what()).find("format=\"binary\""), std::string::npos) << e.what();
  }
}

TEST(ResultReaders, PvdResolvesFilesAndSortsByTime) {
  const std::string dir = fixture::temp_dir("pvd");
  std::ofstream(dir + "/r.pvd")
      << "<VTKFile type=\"Collection\"><Collection>\n"
         "<DataSet timestep=\"0.002\" file=\"b.vtu\"/>\n"
         "<DataSet timestep=\"0.001\" file=\"a.vtu\"/>\n</Collection></VTKFile>\n";
  const auto e = read_pvd(dir + "/r.pvd");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].time, 0.001);
  EXPECT_EQ(e[0].file, (std::filesystem::path(dir) / "a.vtu").string());
}
