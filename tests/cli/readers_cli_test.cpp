// The readers every command shares, from the command line: degenerate tetrahedra read with one
// warning and carried through field, smooth, check (one-ring included), repair and merge without
// NaN; gmsh .msh and VTK XML .vtu read by each command as their legacy VTK twin; --qtn-out of
// smooth, repair and merge read back (docs/formats.md).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/vtk_legacy.h"
#include "tests/cli/cli_inputs.h"

namespace {

using hexable::test::CliRun;
using hexable::test::run_hexable;
using namespace hexable::test;

const std::string kDegenerate = kData + "/degenerate/slivers";
const std::string kGmsh = kData + "/gmsh/";

nlohmann::json json_of(const std::string& args) {
  SCOPED_TRACE(args);
  const CliRun r = run_hexable(args);
  EXPECT_EQ(r.status, 0) << r.text();
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json{};
}

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(ReadersCli, Degenerate_tetrahedra_are_read_warned_once_and_carried_through_every_stage) {
  const std::string warning = "2 tetrahedra of zero or negative volume kept, oriented by their faces (first: t0 (volume 0)";
  for (const char* ext : {".vtk", ".ovm"}) {
    const std::string in = kDegenerate + ext;
    const CliRun f = run_hexable("field " + in + " --random 1");
    ASSERT_EQ(f.status, 0) << f.text();
    EXPECT_EQ(count(f.err, warning), 1) << f.err;
    const std::string aligned = work(std::string("aligned") + ext + ".vtk");
    const nlohmann::json s = json_of("smooth " + in + " --quiet --json -o " + aligned);
    EXPECT_EQ(s["tetrahedra"], 10);
    const nlohmann::json c = json_of("check " + aligned + " --json --one-ring");
    EXPECT_EQ(c["frame_disagreements"], 0);
    int degenerate = 0;
    for (const auto& x : c["one_ring"]["failures"]) degenerate += x["failure"] == "degenerate_tet";
    EXPECT_GE(degenerate, 1) << c.dump();
    const nlohmann::json r = json_of("repair " + aligned + " --quiet --json --rounds 1 -o " + work("r.vtk"));
    EXPECT_EQ(r["after"], json_of("check " + work("r.vtk") + " --json")["counts"]);
  }
  const nlohmann::json m = json_of("merge " + kDegenerate + ".ovm --json");
  EXPECT_EQ(m["feasible"], true);
  const CliRun bad = run_hexable("field " + kDegenerate + "_inconsistent.ovm --random 1");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("polyhedron 4: half-face 29 is oriented against half-face 26"), std::string::npos) << bad.err;
}

TEST(ReadersCli, Msh_and_vtu_read_by_every_command_as_their_legacy_twin) {
  const nlohmann::json twin = json_of("smooth " + kGmsh + "box.vtk --quiet --json");
  for (const char* name : {"box41.msh", "box22.msh", "box_ascii.vtu", "box_base64.vtu"}) {
    SCOPED_TRACE(name);
    const nlohmann::json s = json_of("smooth " + kGmsh + name + " --quiet --json");
    EXPECT_EQ(s["tetrahedra"], 100);
    EXPECT_EQ(s["features"], twin["features"]);
    EXPECT_EQ(s["constrained_vertices"], twin["constrained_vertices"]);
    EXPECT_EQ(json_of("field " + kGmsh + name + " --random 2 --json")["edges"],
              json_of("field " + kGmsh + "box.vtk --random 2 --json")["edges"]);
    // One recomputation of the frames: the repairs from recomputed frames that follow it read the
    // signs of arcs that are not flow aligned, and the ascii .vtu's 12-digit coordinates already
    // move those (docs/fields.md, "What the check reads from the frames").
    EXPECT_EQ(json_of("repair " + kGmsh + name + " --random 2 --quiet --json --rounds 1 --frame-rounds 1")["after"],
              json_of("repair " + kGmsh + "box.vtk --random 2 --quiet --json --rounds 1 --frame-rounds 1")["after"]);
  }
  // A field in .vtu (meshio's base64): check reads its matchings.
  const nlohmann::json c = json_of("check " + kGmsh + "box_field.vtu --json");
  EXPECT_EQ(c["matchings"], "file");
  EXPECT_EQ(c["tetrahedra"], 218);
  const CliRun bad = run_hexable("field " + kGmsh + "box.msh2 --random 1");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("expected .vtk, .vtu, .mesh, .msh or .ovm"), std::string::npos) << bad.err;
}

// The frames of the field file, as the .qtn written beside it must hold them (17 digits both).
std::vector<double> frames_of(const std::string& vtk_path) {
  const hexable::io::VtkLegacy v = hexable::io::read_vtk_legacy(vtk_path);
  const hexable::io::VtkArray* a = v.find_cell_data("frame");
  std::vector<double> out;
  for (int c = 0; a && c < v.num_cells(); ++c)
    if (v.cell_types[c] == 10) out.insert(out.end(), a->values.begin() + 4 * c, a->values.begin() + 4 * c + 4);
  return out;
}

std::vector<double> qtn_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> out;
  for (double x; in >> x;) out.push_back(x);
  return out;
}

TEST(ReadersCli, Qtn_out_holds_the_written_frames_and_reads_back) {
  const std::vector<std::string> runs = {
      "smooth " + kGmsh + "box.vtk --quiet", "repair " + kGmsh + "box.vtk --random 3 --quiet --rounds 1",
      "merge " + kData + "/meshes/valence5_edge.ovm --from-hex"};
  int k = 0;
  for (const std::string& run : runs) {
    SCOPED_TRACE(run);
    const std::string field = work("f" + std::to_string(k) + ".vtk"), qtn = work("f" + std::to_string(k++) + ".qtn");
    const CliRun r = run_hexable(run + " -o " + field + " --qtn-out " + qtn);
    ASSERT_EQ(r.status, 0) << r.text();
    EXPECT_NE(r.err.find("hexable: wrote " + qtn), std::string::npos) << r.err;
    const std::vector<double> frames = frames_of(field);
    ASSERT_FALSE(frames.empty());
    EXPECT_EQ(qtn_of(qtn), frames);
    // Read back by `field --qtn`: the frames' own matchings, as from the file's frames alone.
    const nlohmann::json a = json_of("field " + field + " --qtn " + qtn + " --json");
    EXPECT_EQ(a["frames"], "qtn");
    EXPECT_EQ(a["tetrahedra"].get<std::size_t>() * 4, frames.size());
  }
  // An existing input is never an output.
  const CliRun same = run_hexable("smooth " + kGmsh + "box.vtk --qtn-out " + kGmsh + "box.vtk");
  EXPECT_EQ(same.status, 1);
}
