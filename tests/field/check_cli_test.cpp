// A repaired field survives its file: `hexable repair -o` writes frames and
// matchings, `hexable check` on that file reports the repair's `after` counts, and `hexable
// field` shows the repaired field (its matchings, not ones re-derived from the frames). The
// reports are compared as written to disk.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/field/field_io.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "tests/support/cli_run.h"
#include "tests/support/hexme_data.h"

using namespace hexable;

namespace {

std::string temp(const std::string& name) { return (hexable::test::scratch_dir() / name).string(); }

nlohmann::json json_file(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// `hexable ARGS --json`, its standard output saved to `out` and the report read back from there.
nlohmann::json run_to_file(const std::string& args, const std::string& out) {
  const auto r = hexable::test::run_hexable(args + " --json");
  EXPECT_EQ(r.status, 0) << args << "\n" << r.text();
  std::ofstream(out) << r.out;
  return json_file(out);
}

std::string grid_file() {
  const HexMesh h = jittered_grid(2, 2, 2, 0.2, 5);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const std::string path = temp("grid.vtk");
  std::ofstream(path) << write_field_vtk(s.mesh, field_from_frames(s.mesh, s.frames));
  return path;
}

// A copy of a field file without its `matching` array: frames only, as other tools write.
void strip_matchings(const std::string& from, const std::string& to) {
  io::VtkLegacy vtk = io::read_vtk_legacy(from);
  std::erase_if(vtk.cell_data, [](const io::VtkArray& a) { return a.name == "matching"; });
  std::ofstream(to) << io::write_vtk_legacy(vtk);
}

}  // namespace

// Seeds and options that leave defects (no step 0, one round) and ones that repair fully, with
// and without recomputed frames: `check` must agree with `after` in every case, and the cases
// must include a non-zero `after` and files whose frames miss some matchings.
TEST(CheckCli, CheckOfTheRepairedFileIsTheRepairsAfter) {
  const std::string in = grid_file();
  int nonzero = 0, runs = 0, disagreeing = 0;
  for (const std::string flags : {"--random 3", "--random 4 --no-tighten --rounds 1", "--random 5 --keep-frames",
                                  "--random 6 --no-tighten --rounds 1 --keep-frames"}) {
    SCOPED_TRACE(flags);
    const std::string out = temp("repaired.vtk");
    std::remove(out.c_str());
    const auto repair = run_to_file("repair " + in + " --quiet " + flags + " -o " + out, temp("repair.json"));
    const auto check = run_to_file("check " + out, temp("check.json"));
    EXPECT_EQ(check["format"], "hexable-check");
    EXPECT_EQ(check["matchings"], "file");
    EXPECT_EQ(check["tetrahedra"], repair["tetrahedra_after"]);
    EXPECT_EQ(check["counts"], repair["after"]);
    // What is left by category (defect_categories.h), read back from the file: the categories
    // partition the non-meshable vertices.
    EXPECT_EQ(check["categories"], repair["after_categories"]);
    int parts = 0;
    for (const auto& [k, n] : check["categories"].items())
      if (k != "unmatched_arc_end" && k != "unmatched_boundary_arc" && k != "constrained_polar") parts += n.get<int>();
    EXPECT_EQ(parts, check["counts"]["non_meshable_vertices"].get<int>());
    EXPECT_EQ(check["frame_disagreements"], repair["frames_after"]["disagreeing_written"]);
    EXPECT_EQ(check["locally_meshable"], repair["after"]["non_meshable_vertices"] == 0 &&
                                             repair["after"]["non_meshable_edges"] == 0 &&
                                             repair["after"]["feature_polar_sectors"] == 0);
    nonzero += repair["after"]["non_meshable_vertices"].get<int>() > 0;
    disagreeing += check["frame_disagreements"].get<int>() > 0;
    ++runs;
  }
  EXPECT_EQ(runs, 4);
  EXPECT_GE(nonzero, 1);
  EXPECT_GE(disagreeing, 1);
}

TEST(CheckCli, FieldShowsTheRepairedField) {
  const std::string in = grid_file(), out = temp("repaired.vtk"), copy = temp("copy.vtk");
  std::remove(out.c_str());
  std::remove(copy.c_str());
  const auto repair = run_to_file("repair " + in + " --quiet --random 4 --no-tighten --rounds 1 --keep-frames -o " + out,
                                  temp("repair.json"));
  ASSERT_GT(repair["frames_after"]["disagreeing_written"].get<int>(), 0);  // the frames alone would mislead
  const auto field = run_to_file("field " + out + " --field-out " + copy, temp("field.json"));
  EXPECT_EQ(field["matchings"], "file");
  EXPECT_EQ(field["frame_disagreements"], repair["frames_after"]["disagreeing_written"]);
  EXPECT_EQ(field["nodes"]["zipper"], repair["after"]["zipper_nodes"]);
  const FieldFile a = read_field(out), b = read_field(copy);
  EXPECT_EQ(b.matching, a.matching);  // passed through, not re-derived
  EXPECT_EQ(b.frames, a.frames);
  // The same frames without the matchings: another field, whose graph is not the repaired one.
  const std::string bare = temp("bare.vtk");
  strip_matchings(out, bare);
  const auto derived = run_to_file("field " + bare, temp("derived.json"));
  EXPECT_EQ(derived["matchings"], "frames");
  const auto graph = [](const nlohmann::json& j) {
    return nlohmann::json::array({j["interior_singular_edges"], j["boundary_singular_edges"], j["compound_edges"], j["nodes"]});
  };
  EXPECT_NE(graph(derived), graph(field));
}

TEST(CheckCli, FramesOnlyFilesAndBadFilesAreReported) {
  const std::string in = grid_file(), bare = temp("bare.vtk");
  strip_matchings(in, bare);
  const auto check = run_to_file("check " + bare, temp("check.json"));
  EXPECT_EQ(check["matchings"], "frames");
  EXPECT_EQ(check["locally_meshable"], true);  // the hex-induced field of a grid
  const auto random = run_to_file("repair " + bare + " --quiet --random 2 --rounds 1 --no-tighten", temp("r.json"));
  EXPECT_EQ(random["matchings"], "frames");
  const auto missing = hexable::test::run_hexable("check " + temp("does_not_exist.vtk"));
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.text().find("does_not_exist.vtk"), std::string::npos) << missing.text();
}

// `check --graph-out`: the file holds the check's graph and verdicts (docs/formats.md, "Check
// graph"), counted against the check's own report, the field's report and the mesh read back.
TEST(CheckCli, GraphOutHoldsTheGraphTheNonMeshableEdgesFeaturesAndBoundary) {
  const std::string field = temp("prism_random.vtk");
  const auto made = hexable::test::run_hexable("field " + hexable::test::hexme_mesh("s02c_prism.vtk") +
                                               " --random 3 --field-out " + field);
  ASSERT_EQ(made.status, 0) << made.text();
  const nlohmann::json report = run_to_file("field " + field, temp("prism_field.json"));
  const nlohmann::json check = run_to_file("check " + field + " --graph-out " + temp("prism_graph.vtk"),
                                           temp("prism_check.json"));
  const io::VtkLegacy g = io::read_vtk_legacy(temp("prism_graph.vtk"));
  const auto* part = g.find_cell_data("part");
  const auto* defect = g.find_cell_data("defect");
  const auto* cls = g.find_cell_data("node_class");
  ASSERT_TRUE(part && defect && cls);
  constexpr int kCellType[5] = {4, 1, 3, 3, 5};  // poly-line, vertex, line, line, triangle
  int count[5] = {}, invalid = 0, defects = 0;
  for (int c = 0; c < g.num_cells(); ++c) {
    const int p = static_cast<int>(part->values[c]);
    ASSERT_TRUE(p >= 0 && p < 5) << "cell " << c;
    ++count[p];
    invalid += p == 1 && cls->values[c] != 0;
    defects += p == 2 && defect->values[c] > 0;
    EXPECT_EQ(g.cell_types[c], kCellType[p]) << "cell " << c;
  }
  const FieldFile in = read_field(field);
  int tagged = 0, boundary = 0;
  for (const int t : in.mesh.tags.edge) tagged += t >= 0;
  for (const int o : in.mesh.opposite) boundary += o < 0;
  EXPECT_EQ(count[0], report["arcs"].get<int>());
  EXPECT_EQ(count[1], report["nodes"]["valid"].get<int>() + report["nodes"]["zipper"].get<int>() +
                          report["nodes"]["invalid"].get<int>());
  EXPECT_EQ(invalid, report["nodes"]["zipper"].get<int>() + report["nodes"]["invalid"].get<int>());
  EXPECT_EQ(count[2], check["counts"]["non_meshable_edges"].get<int>());
  EXPECT_EQ(defects, count[2]);
  EXPECT_GT(count[2], 0);  // a uniform random field: many non-meshable edges
  EXPECT_EQ(count[3], tagged);
  EXPECT_GT(tagged, 0);
  EXPECT_EQ(count[4], boundary);
  const auto self = hexable::test::run_hexable("check " + field + " --graph-out " + field);
  EXPECT_NE(self.status, 0);  // the input is never overwritten
}
