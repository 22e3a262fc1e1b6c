#include "protocol/output/snapshot_series.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>

#include "protocol/output/h5_file.hpp"
#include "h5_read.hpp"
#include "temp_dir.hpp"

namespace awj::protocol::output {
namespace {

using testing::count_of;
using testing::read_dataset;
using testing::read_text;
using testing::TempDir;

// Two hexahedra sharing a face: 12 points.
struct TwoHexes {
  std::vector<double> x, y, z;
  std::vector<int> cells;
  TwoHexes() {
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) {
          x.push_back(i);
          y.push_back(j);
          z.push_back(k + 0.5);
        }
    auto id = [](int i, int j, int k) { return i + 3 * j + 6 * k; };
    for (int c = 0; c < 2; ++c) {
      const int h[8] = {id(c, 0, 0),     id(c + 1, 0, 0), id(c + 1, 1, 0), id(c, 1, 0),
                        id(c, 0, 1),     id(c + 1, 0, 1), id(c + 1, 1, 1), id(c, 1, 1)};
      cells.insert(cells.end(), h, h + 8);
    }
  }
};

TEST(SnapshotSeries, SnapshotFilesReopenWithTheWrittenValues) {
  TempDir dir;
  TwoHexes mesh;
  SnapshotSeries series(dir.str(), "fem", Topology::Hexahedra);
  std::vector<double> displacement(12 * 3), stress(2 * 6);
  for (std::size_t i = 0; i < displacement.size(); ++i) displacement[i] = 0.25 * i;
  for (std::size_t i = 0; i < stress.size(); ++i) stress[i] = -1.0e6 * i;
  const std::vector<Field> fields = {{"displacement", displacement.data(), 12, 3, Field::Node},
                                     {"stress", stress.data(), 2, 6, Field::Cell}};
  series.write(1.5e-6, mesh.x.data(), mesh.y.data(), mesh.z.data(), 12, mesh.cells.data(), 2, fields);
  ASSERT_EQ(series.count(), 1u);

  const std::string file = dir.file("fem_000000.h5");
  const auto coords = read_dataset(file, "coordinates", false);
  ASSERT_EQ(coords.dims, (std::vector<hsize_t>{12, 3}));
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(coords.doubles[3 * i], mesh.x[i]);
    EXPECT_EQ(coords.doubles[3 * i + 1], mesh.y[i]);
    EXPECT_EQ(coords.doubles[3 * i + 2], mesh.z[i]);
  }
  const auto conn = read_dataset(file, "connectivity", true);
  ASSERT_EQ(conn.dims, (std::vector<hsize_t>{2, 8}));
  EXPECT_EQ(conn.ints, mesh.cells);
  const auto u = read_dataset(file, "displacement", false);
  ASSERT_EQ(u.dims, (std::vector<hsize_t>{12, 3}));
  EXPECT_EQ(u.doubles, displacement);
  const auto s = read_dataset(file, "stress", false);
  ASSERT_EQ(s.dims, (std::vector<hsize_t>{2, 6}));
  EXPECT_EQ(s.doubles, stress);
  EXPECT_EQ(testing::read_double_attribute(file, "time"), 1.5e-6);
}

TEST(SnapshotSeries, XdmfListsEverySnapshotWithTimesAndRelativePaths) {
  TempDir dir;
  SnapshotSeries series(dir.str(), "sph", Topology::Points);
  std::vector<double> x = {0, 1, 2}, y = {0, 0, 1}, z = {3, 2, 1};
  std::vector<double> rho = {1000, 1001, 1002}, v(9, 2.0);
  const std::vector<Field> fields = {{"density", rho.data(), 3, 1, Field::Node},
                                     {"velocity", v.data(), 3, 3, Field::Node}};
  const double times[3] = {0.0, 0.1, 2.5e-7};
  for (double t : times) series.write(t, x.data(), y.data(), z.data(), 3, nullptr, 0, fields);
  ASSERT_EQ(series.count(), 3u);
  EXPECT_EQ(series.xdmf_path(), dir.file("sph.xdmf"));

  const std::string xml = read_text(series.xdmf_path());
  EXPECT_NE(xml.find("<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">"),
            std::string::npos);
  EXPECT_NE(xml.find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(count_of(xml, "GridType=\"Uniform\""), 3u);
  EXPECT_NE(xml.find("<Time Value=\"0\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<Time Value=\"0.1\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<Time Value=\"2.5e-07\"/>"), std::string::npos);
  for (const char* name : {"sph_000000.h5", "sph_000001.h5", "sph_000002.h5"}) {
    const std::string n(name);
    EXPECT_NE(xml.find(">" + n + ":/coordinates</DataItem>"), std::string::npos) << n;
    EXPECT_NE(xml.find(">" + n + ":/connectivity</DataItem>"), std::string::npos) << n;
    EXPECT_NE(xml.find(">" + n + ":/density</DataItem>"), std::string::npos) << n;
    EXPECT_NE(xml.find(">" + n + ":/velocity</DataItem>"), std::string::npos) << n;
  }
  // Relative names only: nothing of the directory leaks into the index.
  EXPECT_EQ(xml.find(dir.str()), std::string::npos);
  EXPECT_EQ(count_of(xml, "TopologyType=\"Polyvertex\" NumberOfElements=\"3\""), 3u);
  EXPECT_EQ(count_of(xml, "<Geometry GeometryType=\"XYZ\">"), 3u);
  EXPECT_EQ(count_of(xml, "Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\""), 3u);
  EXPECT_EQ(count_of(xml, "Name=\"density\" AttributeType=\"Scalar\" Center=\"Node\""), 3u);
  EXPECT_EQ(count_of(xml, "Dimensions=\"3 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\""),
            6u);
  EXPECT_EQ(count_of(xml, "Dimensions=\"3 1\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\""), 3u);
  // Every element opened is closed.
  EXPECT_EQ(count_of(xml, "<Grid "), count_of(xml, "</Grid>"));
  EXPECT_EQ(count_of(xml, "<DataItem "), count_of(xml, "</DataItem>"));
  EXPECT_EQ(count_of(xml, "<Attribute "), count_of(xml, "</Attribute>"));
  EXPECT_NE(xml.find("</Xdmf>"), std::string::npos);
}

TEST(SnapshotSeries, HexahedraXdmfNamesTensor6AndCellCenters) {
  TempDir dir;
  TwoHexes mesh;
  SnapshotSeries series(dir.str(), "fem", Topology::Hexahedra);
  std::vector<double> stress(2 * 6, 1.0);
  series.write(0.0, mesh.x.data(), mesh.y.data(), mesh.z.data(), 12, mesh.cells.data(), 2,
               {{"stress", stress.data(), 2, 6, Field::Cell}});
  const std::string xml = read_text(series.xdmf_path());
  EXPECT_NE(xml.find("TopologyType=\"Hexahedron\" NumberOfElements=\"2\" NodesPerElement=\"8\""),
            std::string::npos);
  EXPECT_NE(xml.find("Dimensions=\"2 8\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">"
                     "fem_000000.h5:/connectivity"),
            std::string::npos);
  EXPECT_NE(xml.find("Name=\"stress\" AttributeType=\"Tensor6\" Center=\"Cell\""), std::string::npos);
}

TEST(SnapshotSeries, PointSeriesWithZeroPointsIsValid) {
  TempDir dir;
  SnapshotSeries series(dir.str(), "sph", Topology::Points);
  const std::vector<Field> fields = {{"density", nullptr, 0, 1, Field::Node},
                                     {"velocity", nullptr, 0, 3, Field::Node}};
  series.write(0.0, nullptr, nullptr, nullptr, 0, nullptr, 0, fields);
  series.write(1.0, nullptr, nullptr, nullptr, 0, nullptr, 0, fields);
  ASSERT_EQ(series.count(), 2u);
  const std::string file = dir.file("sph_000001.h5");
  EXPECT_EQ(read_dataset(file, "coordinates", false).dims, (std::vector<hsize_t>{0, 3}));
  EXPECT_EQ(read_dataset(file, "connectivity", true).dims, (std::vector<hsize_t>{0, 1}));
  EXPECT_EQ(read_dataset(file, "velocity", false).dims, (std::vector<hsize_t>{0, 3}));
  EXPECT_EQ(testing::read_double_attribute(file, "time"), 1.0);
  const std::string xml = read_text(series.xdmf_path());
  EXPECT_EQ(count_of(xml, "NumberOfElements=\"0\""), 2u);
  EXPECT_EQ(count_of(xml, "Dimensions=\"0 3\""), 4u);
  EXPECT_NE(xml.find("</Xdmf>"), std::string::npos);
}

TEST(SnapshotSeries, RejectsInconsistentInputWithoutWriting) {
  TempDir dir;
  SnapshotSeries series(dir.str(), "sph", Topology::Points);
  std::vector<double> x = {0, 1}, rho = {1};
  EXPECT_THROW(series.write(0.0, x.data(), x.data(), x.data(), 2, nullptr, 0,
                            {{"density", rho.data(), 1, 1, Field::Node}}),
               std::invalid_argument);
  EXPECT_THROW(series.write(0.0, x.data(), x.data(), x.data(), 2, nullptr, 0,
                            {{"bad", x.data(), 2, 2, Field::Node}}),
               std::invalid_argument);
  EXPECT_EQ(series.count(), 0u);
  EXPECT_TRUE(dir.names().empty());
}

TEST(H5File, ErrorsNameTheFileAndDataset) {
  TempDir dir;
  try {
    H5File missing(dir.file("no_such_dir/x.h5"));
    FAIL() << "created a file in a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_dir/x.h5"), std::string::npos) << e.what();
  }
  H5File file(dir.file("x.h5"));
  const double v[1] = {1.0};
  file.write("a", std::span<const double>(v));
  try {
    file.write("a", std::span<const double>(v));  // duplicate name
    FAIL() << "wrote a dataset twice";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'a'"), std::string::npos) << what;
    EXPECT_NE(what.find("x.h5"), std::string::npos) << what;
  }
  file.close();
}

}  // namespace
}  // namespace awj::protocol::output
