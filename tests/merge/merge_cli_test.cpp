// `hexable merge` end to end: --from-hex on a checked-in hex mesh, the libSCOF file it writes
// merged again, the field file read back by `hexable field`; --from-field on a repaired HexMe
// field with an interior arc, its graph JSON and libSCOF merged back and the result read back by
// `hexable check`; errors for bad inputs.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli_run.h"

namespace {

using hexable::test::CliRun;
CliRun run(const std::string& args) { return hexable::test::run_hexable(args); }
std::string temp(const std::string& name) { return (hexable::test::scratch_dir() / name).string(); }

TEST(MergeCli, From_hex_then_libscof_gives_the_same_verified_result) {
  const std::string mesh = std::string(HEXABLE_DATA_DIR) + "/meshes/valence5_edge.ovm";
  const std::string scof = temp("v5.ovm"), field = temp("v5_field.vtk");
  std::remove(scof.c_str());
  std::remove(field.c_str());
  const CliRun a = run("merge " + mesh + " --from-hex --json --write-libscof " + scof + " -o " + field);
  ASSERT_EQ(a.status, 0) << a.text();
  const auto ja = nlohmann::json::parse(a.out);
  for (const char* key : {"feasible", "graph_matches", "tetrahedra", "splits", "branches", "constraints_violated", "seconds"})
    EXPECT_TRUE(ja.contains(key)) << key;
  EXPECT_TRUE(ja["feasible"].get<bool>());
  EXPECT_TRUE(ja["graph_matches"].get<bool>());
  EXPECT_EQ(ja["constraints_violated"].get<int>(), 0);
  EXPECT_EQ(ja["splits"].get<int>(), 0);  // 24 tetrahedra per hexahedron meet the split conditions
  EXPECT_TRUE(ja["precheck"].empty()) << a.out;
  EXPECT_EQ(ja["eq_2_3"], "0");
  for (const char* phase : {"read", "precheck", "splits", "matchings", "frames", "graph"}) {
    ASSERT_TRUE(ja["seconds"].contains(phase)) << phase;
    EXPECT_GE(ja["seconds"][phase].get<double>(), 0) << phase;
  }
  const CliRun b = run("merge " + scof + " --json");
  ASSERT_EQ(b.status, 0) << b.text();
  const auto jb = nlohmann::json::parse(b.out);
  EXPECT_TRUE(jb["feasible"].get<bool>());
  EXPECT_TRUE(jb["graph_matches"].get<bool>());
  EXPECT_EQ(jb["tetrahedra"], ja["tetrahedra"]);
  EXPECT_EQ(jb["singular_edges"], ja["singular_edges"]);
  const CliRun f = run("field " + field + " --json");
  ASSERT_EQ(f.status, 0) << f.text();
  const auto jf = nlohmann::json::parse(f.out);
  EXPECT_EQ(jf["interior_singular_edges"]["-1/4"].get<int>(), 1) << f.text();
  EXPECT_EQ(jf["compound_edges"].get<int>(), 0);
}

// data/fields/s02c_prism_repaired.vtk: `hexable repair s02c_prism.vtk --aligned -o` (HexMe, thesis
// ch. 6): 416 tetrahedra, 2 interior and 39 boundary singular edges, 8 typed nodes.
TEST(MergeCli, From_field_graph_merges_back_by_both_formats_to_a_locally_meshable_field) {
  const std::string input = std::string(HEXABLE_DATA_DIR) + "/fields/s02c_prism_repaired.vtk";
  const std::string graph = temp("s02c.json"), scof = temp("s02c.ovm"), out = temp("s02c_merged.vtk");
  for (const std::string& f : {graph, scof, out, temp("s02c.vtk")}) std::remove(f.c_str());
  const CliRun a = run("merge " + input + " --from-field --json --write-graph " + graph + " --write-libscof " + scof);
  ASSERT_EQ(a.status, 0) << a.text();
  const auto ja = nlohmann::json::parse(a.out);
  EXPECT_TRUE(ja["feasible"].get<bool>()) << a.out;
  EXPECT_TRUE(ja["graph_matches"].get<bool>()) << a.out;
  EXPECT_TRUE(ja["same_class_as_source"].get<bool>()) << a.out;
  EXPECT_GE(ja["singular_edges"].get<int>(), 41);  // split singular edges count twice
  for (const std::string& file : {graph, scof}) {
    std::remove(out.c_str());
    const CliRun b = run("merge " + file + " --json -o " + out);
    ASSERT_EQ(b.status, 0) << b.text();
    const auto jb = nlohmann::json::parse(b.out);
    EXPECT_TRUE(jb["feasible"].get<bool>()) << file << ": " << b.out;
    EXPECT_TRUE(jb["graph_matches"].get<bool>()) << file << ": " << b.out;
    // The merged field, read back: the same singular edges, and every node typed.
    const CliRun c = run("check " + out + " --json");
    ASSERT_EQ(c.status, 0) << c.text();
    const auto jc = nlohmann::json::parse(c.out);
    EXPECT_TRUE(jc["locally_meshable"].get<bool>()) << file << ": " << c.out;
    const CliRun f = run("field " + out + " --json");
    ASSERT_EQ(f.status, 0) << f.text();
    const auto jf = nlohmann::json::parse(f.out);
    EXPECT_EQ(jf["interior_singular_edges"]["1/4"].get<int>(), 2) << file << ": " << f.out;
    EXPECT_EQ(jf["node_types"]["B003"].get<int>(), 2) << file << ": " << f.out;
  }
}

TEST(MergeCli, From_field_rejects_what_is_no_graph_to_merge) {
  // A uniform random field has compound edges: no index to prescribe, named.
  const std::string mesh = std::string(HEXABLE_DATA_DIR) + "/meshes/valence5_edge_tets.vtk";
  const std::string random = temp("random_field.vtk");
  std::remove(random.c_str());
  ASSERT_EQ(run("field " + mesh + " --random 3 --field-out " + random).status, 0);
  const CliRun a = run("merge " + random + " --from-field");
  EXPECT_NE(a.status, 0);
  EXPECT_NE(a.text().find("compound edge"), std::string::npos) << a.text();
  EXPECT_NE(a.text().find("random_field.vtk"), std::string::npos) << a.text();
  const CliRun b = run("merge " + mesh + " --from-field --from-hex");
  EXPECT_NE(b.status, 0);
  const CliRun c = run("merge " + std::string(HEXABLE_DATA_DIR) + "/libscof/kuhn_cube.ovm --write-graph " + temp("g.json"));
  EXPECT_NE(c.status, 0);
  EXPECT_NE(c.text().find("--from-field"), std::string::npos) << c.text();
  const CliRun d = run("merge " + std::string(HEXABLE_DATA_DIR) + "/libscof/kuhn_cube.ovm --hint-source");
  EXPECT_NE(d.status, 0);
  EXPECT_NE(d.text().find("--from-hex or --from-field"), std::string::npos) << d.text();
}

// --hint-source orders the search by the source's own matchings: the report says so, the frames'
// graph is the prescribed one, and the written field reads back without compound edges and
// locally meshable (`hexable check`).
TEST(MergeCli, Hint_source_merges_and_reports_the_hint) {
  const std::string input = std::string(HEXABLE_DATA_DIR) + "/fields/s02c_prism_repaired.vtk";
  const std::string out = temp("s02c_hinted.vtk");
  std::remove(out.c_str());
  const CliRun a = run("merge " + input + " --from-field --hint-source --json -o " + out);
  ASSERT_EQ(a.status, 0) << a.text();
  const auto ja = nlohmann::json::parse(a.out);
  EXPECT_EQ(ja["hint"], "source");
  EXPECT_TRUE(ja["feasible"].get<bool>());
  EXPECT_EQ(ja["backtracks"].get<int>(), 0);
  EXPECT_TRUE(ja["graph_matches"].get<bool>()) << a.out;
  EXPECT_TRUE(ja["same_class_as_source"].get<bool>()) << a.out;
  const CliRun f = run("field " + out + " --json");
  ASSERT_EQ(f.status, 0) << f.text();
  EXPECT_EQ(nlohmann::json::parse(f.out)["compound_edges"].get<int>(), 0) << f.out;
  const CliRun c = run("check " + out + " --json");  // the written field, read back
  ASSERT_EQ(c.status, 0) << c.text();
  EXPECT_TRUE(nlohmann::json::parse(c.out)["locally_meshable"].get<bool>()) << c.out;
  const CliRun plain = run("merge " + input + " --from-field --json --no-geometric-order");
  ASSERT_EQ(plain.status, 0) << plain.text();
  const auto jp = nlohmann::json::parse(plain.out);
  EXPECT_EQ(jp["hint"], "none");
  // Probes are counted (merging.md, "Cost per branch").
  EXPECT_GE(jp["probes"].get<long>(), 0) << plain.out;
  EXPECT_GE(jp["probes_reused"].get<long>(), 0) << plain.out;
}

// `merge s06b --from-field --json` with `options` (the repaired HexMe field with an interior arc):
// the report, checked to be a feasible merge whose matchings violate nothing.
nlohmann::json merge_s06b(const std::string& options) {
  const CliRun r = run("merge " + std::string(HEXABLE_DATA_DIR) + "/fields/s06b_dodecahedron_repaired.vtk --from-field --json" +
                       options);
  EXPECT_EQ(r.status, 0) << r.text();
  if (r.status != 0) return {};
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["feasible"].get<bool>()) << r.out;
  EXPECT_EQ(j["constraints_violated"].get<int>(), 0) << r.out;
  return j;
}

// The stars of singular vertices (merging.md): the report counts the faces at singular vertices
// left open when the search starts, fewer with the stars joined first (the default) than with
// --no-star-zippering, on a repaired HexMe field; both merge with checked matchings.
TEST(MergeCli, Star_zippering_is_reported_and_can_be_turned_off) {
  // The search over faces (the one over patches would solve it without probing).
  const nlohmann::json ja = merge_s06b(" --no-patch-search"), jb = merge_s06b(" --no-star-zippering --no-patch-search");
  ASSERT_FALSE(ja.is_null() || jb.is_null());
  EXPECT_LT(ja["open_at_singular_vertices"].get<long>(), jb["open_at_singular_vertices"].get<long>()) << ja << jb;
  // s06b branches, so FindBestPatch probed (merging.md, "Cost per branch").
  EXPECT_GT(ja["branches"].get<long>(), 0) << ja;
  EXPECT_GT(ja["probes"].get<long>(), 0) << ja;
  // Feasible: nothing to confirm without nogoods (merging.md, "Nogoods").
  EXPECT_FALSE(ja["confirmed_without_nogoods"].get<bool>()) << ja;
}

// The search over patches (merging.md, "Patches") solves s06b from its field and says so; the
// field it writes, read back by `check` and `field`, is locally meshable with the source's node
// types. With --no-patch-search it does not run and the search over faces merges it.
TEST(MergeCli, Patch_search_is_reported_and_can_be_turned_off) {
  const std::string out = temp("s06b_patches.vtk");
  std::remove(out.c_str());
  const nlohmann::json ja = merge_s06b(" -o " + out), jb = merge_s06b(" --no-patch-search");
  ASSERT_FALSE(ja.is_null() || jb.is_null());
  const auto& pa = ja["patch_search"];
  EXPECT_EQ(pa["status"], "feasible") << ja;
  EXPECT_TRUE(pa["solved"].get<bool>()) << ja;
  EXPECT_GT(pa["branches"].get<long>(), 0) << ja;  // s06b branches: the search over patches did
  EXPECT_LT(pa["patches"].get<long>(), pa["faces"].get<long>()) << ja;
  EXPECT_EQ(ja["branches"].get<long>(), pa["branches"].get<long>()) << ja;  // no face search after it
  EXPECT_EQ(ja["probes"].get<long>(), 0) << ja;
  // The frames, aligned to the interior arcs (5.1.4), disagree with the matchings where two
  // neighbouring tetrahedra are aligned to arcs meeting at a sharp angle: those faces are forced
  // (forced_disagreements.h: no aligned frames realize them), and every forced face is among the
  // disagreeing ones (31 of 41 when measured). The solver leaves forced faces out of its matching
  // penalty; with them in it, 16 faces were unexplained instead of 10.
  const auto& fr = ja["frames"]["report"];
  EXPECT_GE(fr["forced_disagreements"].get<int>(), 20) << fr;
  EXPECT_LE(fr["unexplained_disagreements"].get<int>(), 12) << fr;
  EXPECT_EQ(fr["forced_disagreements"].get<int>() + fr["unexplained_disagreements"].get<int>(),
            fr["disagreeing_faces"].get<int>())
      << fr;
  const CliRun check = run("check " + out + " --json"), field = run("field " + out + " --json");
  const CliRun source = run("field " + std::string(HEXABLE_DATA_DIR) + "/fields/s06b_dodecahedron_repaired.vtk --json");
  ASSERT_EQ(check.status, 0) << check.text();
  ASSERT_EQ(field.status, 0) << field.text();
  ASSERT_EQ(source.status, 0) << source.text();
  EXPECT_TRUE(nlohmann::json::parse(check.out)["locally_meshable"].get<bool>()) << check.out;
  // The frames written are the ones reported: check of the file finds the same disagreeing faces.
  EXPECT_EQ(nlohmann::json::parse(check.out)["frame_disagreements"], fr["disagreeing_faces"]) << check.out;
  const auto types = nlohmann::json::parse(field.out)["node_types"];
  EXPECT_FALSE(types.empty()) << field.out;
  EXPECT_EQ(types, nlohmann::json::parse(source.out)["node_types"]) << field.out;
  EXPECT_EQ(jb["patch_search"]["status"], "not_run") << jb;
  EXPECT_FALSE(jb["patch_search"]["solved"].get<bool>()) << jb;
  EXPECT_GT(jb["probes"].get<long>(), 0) << jb;
}

// --renumber solves the input under another numbering: the source hint is carried over (the
// result is in the source's class), and the written field, read back, has the source's singular
// edges and node types and is locally meshable, though its tetrahedra are numbered otherwise.
TEST(MergeCli, Renumbered_merge_keeps_the_graph_of_the_source) {
  const std::string input = std::string(HEXABLE_DATA_DIR) + "/fields/s02c_prism_repaired.vtk";
  const std::string out = temp("s02c_renumbered.vtk");
  std::remove(out.c_str());
  const CliRun a = run("merge " + input + " --from-field --hint-source --renumber 7 --json -o " + out);
  ASSERT_EQ(a.status, 0) << a.text();
  const auto ja = nlohmann::json::parse(a.out);
  EXPECT_EQ(ja["renumber_seed"].get<int>(), 7);
  EXPECT_TRUE(ja["feasible"].get<bool>()) << a.out;
  EXPECT_EQ(ja["constraints_violated"].get<int>(), 0) << a.out;
  EXPECT_TRUE(ja["same_class_as_source"].get<bool>()) << a.out;
  const CliRun fs = run("field " + input + " --json"), fo = run("field " + out + " --json");
  ASSERT_EQ(fs.status, 0) << fs.text();
  ASSERT_EQ(fo.status, 0) << fo.text();
  const auto js = nlohmann::json::parse(fs.out), jo = nlohmann::json::parse(fo.out);
  EXPECT_EQ(jo["interior_singular_edges"], js["interior_singular_edges"]) << fo.out;
  EXPECT_EQ(jo["node_types"], js["node_types"]) << fo.out;
  EXPECT_EQ(jo["compound_edges"].get<int>(), 0) << fo.out;
  const CliRun c = run("check " + out + " --json");
  ASSERT_EQ(c.status, 0) << c.text();
  EXPECT_TRUE(nlohmann::json::parse(c.out)["locally_meshable"].get<bool>()) << c.out;
  const std::string source_mesh = hexable::test::slurp(input), merged_mesh = hexable::test::slurp(out);
  const auto cells = [](const std::string& t) { return t.substr(t.find("CELLS"), 2000); };
  ASSERT_NE(merged_mesh.find("CELLS"), std::string::npos) << out;
  EXPECT_NE(cells(merged_mesh), cells(source_mesh)) << "the written tetrahedra are renumbered";
}

TEST(MergeCli, Bad_inputs_are_errors) {
  const CliRun a = run("merge " + std::string(HEXABLE_DATA_DIR) + "/meshes/single_cube.mesh");
  EXPECT_NE(a.status, 0);
  EXPECT_NE(a.text().find("--from-hex"), std::string::npos) << a.text();
  const CliRun b = run("merge " + temp("missing.ovm"));
  EXPECT_NE(b.status, 0);
  EXPECT_NE(b.text().find("missing.ovm"), std::string::npos) << b.text();
  const CliRun r = run("merge " + std::string(HEXABLE_DATA_DIR) + "/libscof/kuhn_cube.ovm --renumber 0");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.text().find("--renumber"), std::string::npos) << r.text();
  for (const char* limit : {"-5", "0"}) {
    const CliRun c = run("merge " + std::string(HEXABLE_DATA_DIR) + "/libscof/kuhn_cube.ovm --max-branches " + limit);
    EXPECT_NE(c.status, 0) << limit;
    EXPECT_NE(c.text().find("--max-branches"), std::string::npos) << c.text();
  }
}

}  // namespace
