// The field format with matchings (docs/formats.md, "The field format"): writing and reading a
// field gives the same frames to the last bit and the same matchings, for random fields and for
// repaired ones (whose matchings the frames do not derive); frames-only files keep working;
// malformed `matching` arrays are errors naming the file, cell and half-face; `.qtn` frames.
#include "core/field/field_io.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <sstream>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/correction_driver.h"
#include "tests/support/error_of.h"

using namespace hexable;
using hexable::testing::error_of;

namespace {

FieldFile from_text(const std::string& text, const std::string& name = "f.vtk") {
  std::istringstream in(text);
  return field_from_vtk(io::read_vtk_legacy(in, name), name);
}

HexSplit grid(std::uint64_t seed) {
  const HexMesh h = jittered_grid(2, 2, 1, 0.2, seed);
  return split_hexes(h.points, h.hexes);
}

void expect_same_field(const TetMesh& m, const OctField& f, const FieldFile& back) {
  ASSERT_EQ(back.mesh.tets, m.tets);
  ASSERT_EQ(back.mesh.points, m.points);
  EXPECT_EQ(back.frames, f.frames);  // 17 significant digits: every double comes back exactly
  EXPECT_EQ(back.matching, f.matching);
}

// Two tetrahedra sharing face (0 1 2) and a feature triangle; the `matching` text is given.
// Cell 1 is t0 (vertices 0 1 2 3), cell 2 is t1 (0 2 1 4): the shared face is opposite local
// vertex 3 in both, so half-faces 3 and 7; all others are on the boundary.
std::string two_tets(const std::string& matching, const std::string& frame = "") {
  const std::string frames = frame.empty() ? "1 0 0 0\n1 0 0 0\n1 0 0 0\n" : frame;
  return "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 double\n"
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\nCELLS 3 14\n3 0 1 3\n4 0 1 2 3\n4 0 2 1 4\n"
         "CELL_TYPES 3\n5\n10\n10\nCELL_DATA 3\nSCALARS frame double 4\nLOOKUP_TABLE default\n" +
         frames + matching;
}
std::string matching_array(const std::string& values, int components = 4) {
  return "SCALARS matching double " + std::to_string(components) + "\nLOOKUP_TABLE default\n" + values;
}
std::string id(Oct g) { return std::to_string(g.id()); }

}  // namespace

RC_GTEST_PROP(FieldIo, Writing_and_reading_keeps_frames_and_matchings, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1u << 30);
  const HexSplit s = grid(seed);
  const OctField f = *rc::gen::element(0, 1) == 0 ? field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), seed))
                                                  : field_from_frames(s.mesh, smooth_random_frames(s.mesh, seed));
  const FieldFile back = from_text(write_field_vtk(s.mesh, f));
  RC_ASSERT(back.mesh.tets == s.mesh.tets);
  RC_ASSERT(back.frames == f.frames);
  RC_ASSERT(back.matching == f.matching);
  RC_ASSERT(back.frame_disagreements == 0);
}

// Repaired fields carry matchings their frames do not derive: the file must keep them as they
// are. Over seeds, at least some repairs must leave such faces (else nothing is tested).
TEST(FieldIo, RepairedFieldsRoundTripExactly) {
  const HexSplit s = grid(3);
  const SignatureTable table = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");
  int disagreeing = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    TetMesh m = s.mesh;
    OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
    CorrectionOptions opt;
    opt.max_rounds = 2;
    correct_field(m, f, table, opt);
    const FieldFile back = from_text(write_field_vtk(m, f));
    expect_same_field(m, f, back);
    EXPECT_EQ(back.frame_disagreements, frame_disagreements(m, f));
    disagreeing += back.frame_disagreements > 0;
  }
  EXPECT_GE(disagreeing, 2);
}

TEST(FieldIo, FramesOnlyFilesDeriveTheirMatchings) {
  const FieldFile f = from_text(two_tets(""));
  EXPECT_TRUE(f.matching.empty());
  const OctField field = f.field("f.vtk");
  EXPECT_EQ(field.matching, field_from_frames(f.mesh, f.frames).matching);
  const std::string none = error_of([] {
    FieldFile g = from_text(
        "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n"
        "0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n");
    g.field("f.vtk");
  });
  EXPECT_EQ(none, "f.vtk: no 'frame' cell array");
}

TEST(FieldIo, MatchingsAreMappedToHalfFacesAndCheckedAgainstFrames) {
  // Shared face: cell 1's value 3 and cell 2's value 3; a quarter turn about z one way, back
  // the other. Frames are all identity, so that one face disagrees (a warning, not an error).
  const Oct r = Oct::rot(2, 1);
  const std::string text =
      two_tets(matching_array("0 0 0 0\n0 0 0 " + id(r) + "\n0 0 0 " + id(r.inverse()) + "\n"));
  const FieldFile f = from_text(text);
  ASSERT_EQ(f.matching.size(), 8u);
  EXPECT_EQ(f.matching[3], r);
  EXPECT_EQ(f.matching[7], r.inverse());
  EXPECT_EQ(f.frame_disagreements, 1);
  ASSERT_FALSE(f.warnings.empty());
  EXPECT_NE(f.warnings.back().find("on 1 interior faces (first: f3)"), std::string::npos) << f.warnings.back();
  validate(f.mesh, f.field("f.vtk"));
}

TEST(FieldIo, ReorderedTetrahedraKeepTheirHalfFaces) {
  // Cell 1 listed with negative orientation (0 1 2 4): the reader swaps its vertices 2 and 3, so
  // the file's value 3 (opposite vertex 4) belongs to half-face 4 + 2 in memory.
  const Oct r = Oct::rot(0, 1);
  const std::string text =
      "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 double\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\nCELLS 2 10\n4 0 1 2 3\n4 0 1 2 4\nCELL_TYPES 2\n10\n10\nCELL_DATA 2\n"
      "SCALARS frame double 4\nLOOKUP_TABLE default\n1 0 0 0\n1 0 0 0\n" +
      matching_array("0 0 0 " + id(r) + "\n0 0 0 " + id(r.inverse()) + "\n");
  const FieldFile f = from_text(text);
  ASSERT_EQ(f.mesh.tets[1], (std::array<int, 4>{0, 1, 4, 2}));  // swapped on reading
  EXPECT_EQ(f.matching[3], r);
  EXPECT_EQ(f.matching[4 + 2], r.inverse());  // the face (0 1 2) is now opposite local vertex 2
  validate(f.mesh, f.field("f.vtk"));
}

TEST(FieldIo, MalformedMatchingsNameFileCellAndHalfFace) {
  auto err = [](const std::string& matching) { return error_of([&] { from_text(two_tets(matching)); }); };
  EXPECT_EQ(err(matching_array("0 0 0 0\n0 0 0 24\n0 0 0 0\n")),
            "f.vtk:13: cell 1 (t0), half-face f3 (matching[3]): matching 24 is not a group id (an integer 0..23)");
  EXPECT_NE(err(matching_array("0 0 0 0\n0 -1 0 0\n0 0 0 0\n")).find("half-face f1 (matching[1]): matching -1"),
            std::string::npos);
  EXPECT_NE(err(matching_array("0 0 0 0\n0 0 0 0\n0 0 0 1.5\n")).find("cell 2 (t1), half-face f7"), std::string::npos);
  EXPECT_NE(err(matching_array("0 0 0 0\nnan 0 0 0\n0 0 0 0\n")).find("f.vtk:13: cell 1 (t0), half-face f0"),
            std::string::npos);
  const Oct r = Oct::rot(2, 1);
  EXPECT_EQ(err(matching_array("0 0 0 0\n" + id(r) + " 0 0 0\n0 0 0 0\n")),
            "f.vtk:13: cell 1 (t0), half-face f0 (matching[0]): boundary half-face with matching " + id(r) +
                " (a boundary half-face carries the identity, 0)");
  EXPECT_EQ(err(matching_array("0 0 0 0\n0 0 0 " + id(r) + "\n0 0 0 " + id(r) + "\n")),
            "f.vtk:13: cell 1 (t0), half-face f3 (matching[3]) and f.vtk:14: cell 2 (t1), half-face f7 (matching[3]): "
            "matchings " + id(r) + " and " + id(r) + " are not inverse (R_ji != R_ij^-1)");
  EXPECT_EQ(err(matching_array("0 0 0\n0 0 0\n0 0 0\n", 3)),
            "f.vtk: cell array 'matching' has 3 components (expected 4: one group id per half-face)");
  const std::string no_frame = error_of([] {
    from_text(
        "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n"
        "0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\nCELL_DATA 1\nSCALARS matching double 4\n"
        "LOOKUP_TABLE default\n0 0 0 0\n");
  });
  EXPECT_EQ(no_frame, "f.vtk: cell array 'matching' without 'frame'");
}

TEST(FieldIo, FrameAsFieldDataAndNonTetCellsIgnored) {
  const FieldFile f = from_text(two_tets("", "9 9 9 9\n0 0 0 2\n1 0 0 0\n"));
  ASSERT_EQ(f.frames.size(), 2u);
  EXPECT_EQ(f.frames[0], (Quat{0, 0, 0, 1}));  // normalised, the triangle's 9 9 9 9 ignored
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("normalised"), std::string::npos);
  const FieldFile g = from_text(
      "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n"
      "0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\nCELL_DATA 1\nFIELD FieldData 1\nframe 4 1 double\n0 0 0 2\n");
  EXPECT_EQ(g.frames, (std::vector<Quat>{{0, 0, 0, 1}}));
}

TEST(FieldIo, BadFramesNameTheCell) {
  auto err = [](const std::string& frames) { return error_of([&] { from_text(two_tets("", frames)); }); };
  EXPECT_EQ(err("1 0 0 0\nnan 0 0 0\n1 0 0 0\n"), "f.vtk: cell 1 (t0): frame quaternion is zero or not finite");
  EXPECT_EQ(err("1 0 0 0\n1 0 0 0\n0 0 0 0\n"), "f.vtk: cell 2 (t1): frame quaternion is zero or not finite");
  const std::string three = error_of([] {
    from_text(
        "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n"
        "0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\nCELL_DATA 1\nSCALARS frame double 3\nLOOKUP_TABLE default\n"
        "1 0 0\n");
  });
  EXPECT_EQ(three, "f.vtk: cell array 'frame' has 3 components (expected 4: w x y z)");
}

TEST(FieldIo, QtnRoundTripAndErrorsNameFileAndLine) {
  const auto frames = uniform_random_frames(7, 11);
  std::istringstream in(write_qtn(frames));
  EXPECT_EQ(read_qtn(in, "f.qtn", 7), frames);
  std::istringstream bad("1 0 0 0\n1 0 x 0\n");
  EXPECT_NE(error_of([&] { read_qtn(bad, "f.qtn", 2); }).find("f.qtn:2"), std::string::npos);
  std::istringstream few("1 0 0 0\n");
  EXPECT_THROW(read_qtn(few, "f.qtn", 2), Error);
  std::istringstream many("1 0 0 0\n1 0 0 0\n");
  EXPECT_THROW(read_qtn(many, "f.qtn", 1), Error);
}
