// `hexable check FIELD --one-ring` (docs/formats.md, "check"): the one-ring seamless-map test
// of thesis 7.6.1 from the command line. A hex-induced field is meshable by construction, so
// every vertex passes; a uniform random field has compound edges, whose vertices fail by name;
// without --one-ring the report is the one of before. Reports are read back from their files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/field/field_io.h"
#include "core/field/random_field.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/hex_to_tet.h"
#include "tests/support/cli_run.h"

using namespace hexable;

namespace {

// A field file of the 24-tetrahedra split of an edge fan of `valence` hexahedra: the
// hex-induced frames (random = false) or uniform random ones of the same mesh.
std::string fan_field(int valence, bool random) {
  const HexMesh h = hex_edge_fan(valence);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const std::vector<Quat> frames = random ? uniform_random_frames(s.mesh.num_tets(), 11) : s.frames;
  const std::string path = (test::scratch_dir() / (random ? "random.vtk" : "fan.vtk")).string();
  std::ofstream(path) << write_field_vtk(s.mesh, field_from_frames(s.mesh, frames));
  return path;
}

// `hexable check ARGS --json`, the report written to a file and read back from it.
nlohmann::json check_json(const std::string& args) {
  const auto r = test::run_hexable("check " + args + " --json");
  EXPECT_EQ(r.status, 0) << args << "\n" << r.text();
  const std::string out = (test::scratch_dir() / "report.json").string();
  std::ofstream(out) << r.out;
  std::ifstream in(out);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(OneRingCli, EveryVertexOfAHexInducedFieldPasses) {
  for (int valence : {3, 5}) {
    const std::string file = fan_field(valence, false);
    const nlohmann::json j = check_json(file + " --one-ring --vertices all");
    const nlohmann::json& o = j["one_ring"];
    SCOPED_TRACE("valence " + std::to_string(valence));
    EXPECT_EQ(o["vertices"], "all");
    // Every vertex of the split is in a tetrahedron: all are tested.
    EXPECT_EQ(o["tested"], j["vertices"]);
    EXPECT_EQ(o["passed"], o["tested"]);
    EXPECT_EQ(o["failed"], 0);
    EXPECT_TRUE(o["failures"].empty());
    EXPECT_TRUE(o["one_ring_only"].empty());  // the 3- and 5-fans are within the tables' bounds
    EXPECT_LE(o["exact"].get<int>(), o["passed"].get<int>());
    // The singular vertices of the fan's axis are solved, not passed by the exact shortcut.
    EXPECT_LT(o["exact"].get<int>(), o["passed"].get<int>());
  }
}

TEST(OneRingCli, VerticesOfCompoundEdgesFailByName) {
  const std::string file = fan_field(4, true);
  const nlohmann::json j = check_json(file + " --one-ring");
  ASSERT_GT(j["counts"]["compound_edges"].get<int>(), 0);  // what makes the case hard
  const nlohmann::json& o = j["one_ring"];
  EXPECT_EQ(o["vertices"], "singular");
  EXPECT_EQ(o["passed"].get<int>() + o["failed"].get<int>(), o["tested"].get<int>());
  ASSERT_GT(o["failed"].get<int>(), 0);
  ASSERT_EQ(o["failures"].size(), o["failed"].get<std::size_t>());
  int compound = 0, table_meshable = 0;
  for (const auto& f : o["failures"]) {
    EXPECT_TRUE(f.contains("vertex") && f.contains("reason") && f.contains("class")) << f.dump();
    compound += f["failure"] == "compound_edge";
    table_meshable += f["table_meshable"].get<bool>();
    if (f["failure"] == "compound_edge") {
      EXPECT_FALSE(f["table_meshable"].get<bool>()) << f.dump();
    }
  }
  EXPECT_GT(compound, 0);
  // The failures the tables accept are the `table_only` vertices.
  EXPECT_EQ(table_meshable, o["verdicts"]["table_only"].get<int>());
}

TEST(OneRingCli, WithoutTheOptionTheReportIsUnchangedAndBadSelectionsAreUsageErrors) {
  const std::string file = fan_field(5, false);
  nlohmann::json with = check_json(file + " --one-ring");
  const nlohmann::json without = check_json(file);
  EXPECT_FALSE(without.contains("one_ring"));
  with.erase("one_ring");
  EXPECT_EQ(with, without);
  const auto bad = test::run_hexable("check " + file + " --one-ring --vertices some");
  EXPECT_EQ(bad.status, 2) << bad.text();
}

// OpenMP over vertices, each result a function of its star alone: the report (but its wall time)
// is the same with 1 and 2 threads, on a field with passing and failing vertices.
TEST(OneRingCli, TheReportIsTheSameForOneAndTwoThreads) {
  const char* before = std::getenv("OMP_NUM_THREADS");
  const std::string saved = before ? before : "";
  for (bool random : {false, true}) {
    const std::string file = fan_field(5, random);
    nlohmann::json report[2];
    for (int threads : {1, 2}) {
      setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
      report[threads - 1] = check_json(file + " --one-ring --vertices all");
      report[threads - 1]["one_ring"].erase("seconds");
    }
    EXPECT_GT(report[0]["one_ring"]["tested"].get<int>(), 50);
    EXPECT_EQ(report[0], report[1]) << (random ? "random field" : "hex-induced field");
    if (random) EXPECT_GT(report[0]["one_ring"]["failed"].get<int>(), 0);
  }
  if (before) setenv("OMP_NUM_THREADS", saved.c_str(), 1);
  else unsetenv("OMP_NUM_THREADS");
}

// `--interior-valences 3,4,5,6` (docs/meshability.md, "Tables with other bounds"): the two
// boundary ends of the valence-6 edge of a fan, which the standard tables cannot type (no
// boundary type there has an interior edge of index -1/2), are typed by the larger table only,
// and the one-ring test passes them: they are vertices of a hex mesh. Bad bounds are usage
// errors; without the options the report has no `node_tables`.
TEST(OneRingCli, ALargerTableTypesTheEndsOfAValence6EdgeAndTheOneRingTestPassesThem) {
  const std::string file = fan_field(6, false);
  const nlohmann::json j = check_json(file + " --one-ring --interior-valences 3,4,5,6");
  ASSERT_TRUE(j.contains("node_tables")) << j.dump();
  const nlohmann::json& t = j["node_tables"];
  EXPECT_EQ(t["bounds"]["interior_valences"], nlohmann::json::array({3, 4, 5, 6}));
  EXPECT_EQ(t["bounds"]["max_hexahedra"], 8);
  EXPECT_EQ(t["types"]["boundary"], 255);  // docs/vertex_types.md, "Wider bounds"
  EXPECT_EQ(t["counts"]["wider_only"], 2);
  EXPECT_EQ(t["counts"]["none"], 0);
  int nodes = 0;
  for (const auto& [k, v] : t["counts"].items()) nodes += v.get<int>();
  ASSERT_EQ(t["nodes"].size(), static_cast<std::size_t>(nodes));
  for (const auto& n : t["nodes"]) {
    EXPECT_TRUE(n["one_ring"].get<bool>()) << n.dump();  // every node of a fan is singular: tested
    if (n["class"] != "wider_only") continue;
    EXPECT_TRUE(n["boundary"].get<bool>());
    EXPECT_TRUE(n["type"].is_null());
    EXPECT_TRUE(n["wider_type"].is_string());
    EXPECT_EQ(n["miss"]["reason"], "beyond_bounds") << n.dump();  // why the standard table misses it
    EXPECT_FALSE(n.contains("wider_miss")) << n.dump();
  }
  EXPECT_TRUE(t["none_by_miss"].empty());
  EXPECT_EQ(t["one_ring"]["wider_only"]["passed"], 2);
  // The check says that the tables reject two vertices the one-ring map accepts, and why.
  const nlohmann::json& only = j["one_ring"]["one_ring_only"];
  ASSERT_EQ(only.size(), 2u) << only.dump();
  EXPECT_EQ(j["one_ring"]["verdicts"]["one_ring_only"], 2);
  for (const auto& x : only) {
    EXPECT_EQ(x["class"], "unmatched");
    EXPECT_EQ(x["miss"]["reason"], "beyond_bounds");
    EXPECT_EQ(x["miss"]["hexahedra"], 6);
    EXPECT_NEAR(x["map_boundary_turn"].get<double>(), 6, 1e-6);  // the wheel of 6 hexahedra the map induces
    EXPECT_NE(x["miss"]["detail"].get<std::string>().find("interior edge of valence 6"), std::string::npos) << x.dump();
  }
  EXPECT_EQ(t["one_ring"]["wider_only"]["failed"], 0);
  // The standard verdict is unchanged by the option: the two ends stay non-meshable there.
  EXPECT_GE(j["counts"]["non_meshable_vertices"].get<int>(), 2);
  const nlohmann::json plain = check_json(file);
  EXPECT_FALSE(plain.contains("node_tables"));
  EXPECT_EQ(plain["counts"], j["counts"]);
  for (const char* bad : {"--max-hexahedra 13", "--max-hexahedra x", "--interior-valences 2,3", "--boundary-valences 3,a"}) {
    const auto r = test::run_hexable("check " + file + " " + bad);
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.text();
  }
}
