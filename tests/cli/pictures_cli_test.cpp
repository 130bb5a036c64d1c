// What a researcher opens in ParaView (docs/visualizing.md): one graph layout for hex meshes and
// fields (the hex mesh's graph and its hex-induced field's graph have the same cells), field
// files with the frame axes and `id`, and hexmesh's per-cell scaled Jacobian; each read back
// from the written file.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/io/vtk_legacy.h"
#include "tests/cli/cli_inputs.h"

namespace {

using hexable::test::CliRun;
using hexable::test::run_hexable;
using namespace hexable::test;

hexable::io::VtkLegacy run_and_read(const std::string& args, const std::string& file) {
  const CliRun r = run_hexable(args);
  EXPECT_EQ(r.status, 0) << r.text();
  return hexable::io::read_vtk_legacy(file);
}

// Per graph cell: its type, sorted vertices and the layout's arrays but `id`.
std::multiset<std::vector<double>> graph_cells(const hexable::io::VtkLegacy& g) {
  std::multiset<std::vector<double>> out;
  for (int c = 0; c < g.num_cells(); ++c) {
    std::vector<double> key = {double(g.cell_types[c])};
    std::set<int> ids(g.cell(c).begin(), g.cell(c).end());
    key.insert(key.end(), ids.begin(), ids.end());
    for (const char* name : {"index", "compound", "boundary", "node_class", "valence"}) {
      const auto* a = g.find_cell_data(name);
      EXPECT_NE(a, nullptr) << name;
      if (a) key.push_back(a->values[c]);
    }
    out.insert(key);
  }
  return out;
}

}  // namespace

TEST(PicturesCli, One_graph_layout_for_a_hex_mesh_and_its_hex_induced_field) {
  const std::string hex = kData + "/meshes/valence5_edge.ovm";
  const hexable::io::VtkLegacy hg = run_and_read("hexmesh " + hex + " --graph-out " + work("hex.vtk"), work("hex.vtk"));
  ASSERT_EQ(run_hexable("hex2tet " + hex + " -o " + work("tets.vtk")).status, 0);
  const hexable::io::VtkLegacy fg =
      run_and_read("field " + work("tets.vtk") + " --graph-out " + work("field.vtk"), work("field.vtk"));
  std::map<int, int> types;
  for (int t : hg.cell_types) ++types[t];
  EXPECT_EQ(types.size(), 2u);  // poly-lines and vertices only
  EXPECT_GE(types[4], 2);
  EXPECT_GE(types[1], 2);
  EXPECT_TRUE(hg.point_data.empty());
  // hex2tet keeps the hex vertices first, with their ids: the same cells, arrays and points.
  EXPECT_EQ(graph_cells(hg), graph_cells(fg));
  for (int c = 0; c < hg.num_cells(); ++c)
    if (hg.cell_types[c] == 1) {
      EXPECT_EQ(hg.find_cell_data("id")->values[c], hg.cell(c)[0]);
      EXPECT_GE(hg.find_cell_data("hex_valence")->values[c], 1);
    }
  // The check's picture extends the same layout.
  const hexable::io::VtkLegacy cg =
      run_and_read("check " + work("tets.vtk") + " --graph-out " + work("check.vtk"), work("check.vtk"));
  ASSERT_NE(cg.find_cell_data("part"), nullptr);
  for (const char* name : {"index", "compound", "boundary", "node_class", "node_type", "valence", "hex_valence", "id"})
    EXPECT_NE(cg.find_cell_data(name), nullptr) << name;
}

TEST(PicturesCli, Field_files_carry_the_frame_axes_and_ids) {
  const hexable::io::VtkLegacy f = run_and_read("smooth " + kTets + " --quiet -o " + work("f.vtk"), work("f.vtk"));
  const auto* frame = f.find_cell_data("frame");
  const auto* id = f.find_cell_data("id");
  ASSERT_NE(frame, nullptr);
  ASSERT_NE(id, nullptr);
  const hexable::io::VtkArray* axes[3] = {f.find_cell_data("axis_u"), f.find_cell_data("axis_v"), f.find_cell_data("axis_w")};
  int tets = 0;
  for (int c = 0; c < f.num_cells(); ++c) {
    if (f.cell_types[c] != 10) continue;
    EXPECT_EQ(id->values[c], tets++);
    const double* q = &frame->values[4 * c];
    // Rotating the chart axis e_a by q gives axis a.
    for (int a = 0; a < 3; ++a) {
      ASSERT_NE(axes[a], nullptr);
      double v[3] = {0, 0, 0};
      v[a] = 1;
      const double w = q[0], x = q[1], y = q[2], z = q[3];
      const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                              {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                              {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(axes[a]->values[3 * c + k], r[k][0] * v[0] + r[k][1] * v[1] + r[k][2] * v[2], 1e-12);
    }
  }
  EXPECT_GT(tets, 100);
}

TEST(PicturesCli, Hexmesh_writes_the_scaled_jacobian_per_cell) {
  ASSERT_EQ(run_hexable("hexgen --kind grid --size 2 --seed 1 -o " + work("grid.vtk")).status, 0);
  const hexable::io::VtkLegacy g =
      run_and_read("hexmesh " + work("grid.vtk") + " --cells-out " + work("q.vtk"), work("q.vtk"));
  const auto* q = g.find_cell_data("scaled_jacobian");
  ASSERT_NE(q, nullptr);
  ASSERT_EQ(q->values.size(), 8u);
  for (double x : q->values) EXPECT_NEAR(x, 1, 1e-12);
  // A jittered pillowed grid: below 1 somewhere, the JSON's min is the file's.
  ASSERT_EQ(run_hexable("hexgen --kind pillow --size 3 --seed 2 --jitter 0.3 -o " + work("p.vtk")).status, 0);
  const hexable::io::VtkLegacy p = run_and_read("hexmesh " + work("p.vtk") + " --cells-out " + work("pq.vtk"), work("pq.vtk"));
  const CliRun j = run_hexable("hexmesh " + work("p.vtk") + " --json");
  ASSERT_EQ(j.status, 0) << j.text();
  const auto report = nlohmann::json::parse(j.out);
  double lo = 2;
  for (double x : p.find_cell_data("scaled_jacobian")->values) lo = std::min(lo, x);
  EXPECT_LT(lo, 0.99);
  EXPECT_EQ(report["scaled_jacobian"]["min"].get<double>(), lo);
  EXPECT_EQ(p.find_cell_data("id")->values.back(), p.num_cells() - 1);
}
