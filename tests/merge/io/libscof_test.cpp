#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include <fstream>
#include <sstream>

#include "core/io/ovm.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/problem/graph_precheck.h"
#include "core/merge/io/libscof.h"
#include "core/merge/merge_pipeline.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/topology/vertex_type_table.h"
#include "core/util/error.h"

namespace hexable {
namespace {

HexMergeInput fan_input(int valence, int layers) {
  const HexMesh c = hex_edge_fan(valence, layers);
  return merge_problem_from_hex({c.points, c.hexes});
}

// The matchings of `a`'s half-faces moved onto `b`'s (same tetrahedra, any local vertex order).
std::vector<Oct> moved(const TetMesh& a, const TetMesh& b, const std::vector<Oct>& m) {
  std::map<std::pair<int, std::array<int, 3>>, int> in_b;
  for (int h = 0; h < b.num_half_faces(); ++h) {
    auto v = b.half_face_vertices(h);
    std::sort(v.begin(), v.end());
    in_b[{h / 4, v}] = h;
  }
  std::vector<Oct> out(b.num_half_faces());
  for (int h = 0; h < a.num_half_faces(); ++h) {
    auto v = a.half_face_vertices(h);
    std::sort(v.begin(), v.end());
    out[in_b.at({h / 4, v})] = m[h];
  }
  return out;
}

TEST(Libscof, Round_trip_keeps_the_constraints_and_the_result) {
  for (int valence : {3, 5}) {
    const HexMergeInput in = fan_input(valence, 2);
    const std::string text = write_libscof(in.problem);
    const MergeProblem back = read_libscof_text(text, "fan.ovm");
    ASSERT_EQ(back.mesh.num_tets(), in.problem.mesh.num_tets());
    EXPECT_EQ(back.nodes.size(), in.problem.nodes.size());
    for (int e = 0; e < back.mesh.num_edges(); ++e)
      EXPECT_EQ(back.index4[e], in.problem.index4[find_edge(in.problem.mesh, back.mesh.edges[e][0], back.mesh.edges[e][1])]);
    const auto viol = check_matchings(back, moved(in.problem.mesh, back.mesh, in.reference));
    EXPECT_TRUE(viol.empty()) << viol.size() << " violations, first " << first_violation(back, viol);
    auto kinds = [](const MergeProblem& p) {
      std::multiset<std::pair<int, int>> k;
      for (const NodeConstraint& c : p.nodes) k.insert({static_cast<int>(c.kind), c.centre});
      return k;
    };
    EXPECT_EQ(kinds(back), kinds(in.problem));
    const MergeRun a = run_merge(in.problem), b = run_merge(back);
    ASSERT_EQ(b.matchings.status, MergeStatus::feasible);
    EXPECT_TRUE(a.graph.matches && b.graph.matches);
    EXPECT_EQ(a.matchings.branches, b.matchings.branches);
  }
}

// data/libscof/kuhn_cube.ovm: made by make_kuhn_cube.py beside it, in the published convention
// (OpenVolumeMesh cell order, edge_valance = valence - regular valence), not by our writer.
std::string kuhn_text() {
  std::ifstream f(HEXABLE_DATA_DIR "/libscof/kuhn_cube.ovm");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const VertexTypeTable& table() {
  static const VertexTypeTable t = VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}

// The lines of `text` from the one after `header` up to the next property block.
std::pair<std::size_t, std::size_t> block(const std::string& text, const std::string& header) {
  const std::size_t a = text.find(header);
  EXPECT_NE(a, std::string::npos) << header;
  const std::size_t from = text.find('\n', a) + 1, to = text.find("Prop", from);
  return {from, to == std::string::npos ? text.size() : text.rfind('\n', to) + 1};
}

// Applies f to every value line in [from, to).
std::string map_lines(std::string text, std::pair<std::size_t, std::size_t> range,
                      const std::function<std::string(const std::string&, int)>& f) {
  std::istringstream in(text.substr(range.first, range.second - range.first));
  std::string line, out;
  for (int k = 0; std::getline(in, line); ++k) out += f(line, k) + "\n";
  return text.replace(range.first, range.second - range.first, out);
}

// The message of the error reading `text` raises ("" and a test failure if it reads).
std::string read_error(const std::string& text, const std::string& name) {
  try {
    read_libscof_text(text, name);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << name << ": read without error";
  return "";
}

TEST(Libscof, Published_convention_cube_reads_and_merges) {
  const MergeProblem p = read_libscof_text(kuhn_text(), "kuhn_cube.ovm");
  ASSERT_EQ(p.mesh.num_tets(), 6);
  int convex = 0;
  for (int e = 0; e < p.mesh.num_edges(); ++e) convex += p.index4[e] == 1;
  EXPECT_EQ(convex, 12);  // edge_valance -1: boundary valence 1, index +1/4
  EXPECT_EQ(p.nodes.size(), 24u);
  EXPECT_TRUE(precheck_graph(p, table()).ok());
  const MergeRun r = run_merge(p, {}, FrameMethod::eigen, &table());
  ASSERT_TRUE(r.feasible()) << merge_status_name(r.matchings.status) << " " << first_violation(r.problem, r.matchings.unmet);
  EXPECT_TRUE(r.graph.matches) << first_mismatch(r.problem, r.graph);
  // Written back: the same values in the same convention, and every cell ordered OVM's way
  // (first half-face's cycle, then the fourth vertex) positively oriented.
  const std::string text = write_libscof(p);
  const MergeProblem back = read_libscof_text(text, "back.ovm");
  EXPECT_EQ(back.index4, p.index4);
  EXPECT_EQ(back.nodes.size(), p.nodes.size());
  const auto valance = block(text, "edge_valance");
  int minus_one = 0;
  map_lines(text, valance, [&](const std::string& v, int) { minus_one += v == "-1"; return v; });
  EXPECT_EQ(minus_one, 12);
  std::istringstream in(text);
  const io::Ovm ovm = io::read_ovm(in, "back.ovm");
  for (int c = 0; c < ovm.polyhedra.size(); ++c) {
    const auto f0 = ovm.halfface_vertices(ovm.polyhedra[c][0]);
    int d = -1;
    for (int v : p.mesh.tets[c]) d = std::count(f0.begin(), f0.end(), v) ? d : v;
    EXPECT_GT(tet_signed_volume(p.mesh.points[f0[0]], p.mesh.points[f0[1]], p.mesh.points[f0[2]], p.mesh.points[d]), 0)
        << "polyhedron " << c;
  }
}

// The other reading of edge_valance (+1 = index +1/4) fails the tables where the cube can't
// tell (its inside-out reading is a cube cavity, also feasible): at the outer corners of a
// pillowed cell, three valence-5 edges and one valence-3 edge (signature (1, 3, 3)) would read as
// three +1/4 and one -1/4, signature (3, 1, 1), no vertex type. The tables decide the convention.
TEST(Libscof, Edge_valance_convention_is_the_one_the_tables_admit) {
  const MergeProblem hex = merge_problem_from_hex(pillow(structured_grid(4, 4, 4), {21})).problem;
  const std::string text = write_libscof(hex);
  const std::string flipped = map_lines(text, block(text, "edge_valance"), [](const std::string& v, int) {
    return v == "-1" ? std::string("1") : v == "1" ? std::string("-1") : v;
  });
  EXPECT_TRUE(precheck_graph(read_libscof_text(text, "pillow.ovm"), table()).ok());
  const PrecheckResult bad = precheck_graph(read_libscof_text(flipped, "flipped.ovm"), table());
  EXPECT_TRUE(std::any_of(bad.failures.begin(), bad.failures.end(), [](const PrecheckIssue& i) { return i.check == "node type"; }))
      << bad.failures.size() << " failures";
}

TEST(Libscof, Mirrored_cells_read_and_a_cell_against_its_neighbours_is_named) {
  const std::string text = kuhn_text();
  const auto poly = block(text, "Polyhedra");
  auto flip_cell = [](const std::string& line) {
    std::istringstream in(line);
    std::string out;
    int n = 0, x = 0;
    in >> n;
    out = std::to_string(n);
    while (in >> x) out += " " + std::to_string(x ^ 1);
    return out;
  };
  // Polyhedra block: the count line, then one line per cell.
  const std::size_t first_cell = text.find('\n', poly.first) + 1;
  const std::size_t cells_end = text.find("EProp", first_cell);
  const std::string mirrored = map_lines(text, {first_cell, cells_end}, [&](const std::string& l, int) { return flip_cell(l); });
  const MergeProblem m = read_libscof_text(mirrored, "mirrored.ovm");
  EXPECT_EQ(m.index4, read_libscof_text(text, "kuhn_cube.ovm").index4);
  const std::string one = map_lines(text, {first_cell, cells_end}, [&](const std::string& l, int k) { return k == 2 ? flip_cell(l) : l; });
  const std::string w = read_error(one, "one.ovm");
  EXPECT_NE(w.find("polyhedron"), std::string::npos) << w;
}

// Cells of zero volume vote for neither handedness: the Kuhn cube with three corners moved onto
// one point has four flat cells and two clear ones, listed negative, so the file reads mirrored,
// and what is written from it reads back with the same vertex order (fuzzing found the read-back
// mirrored again: the flat cells outvoted the clear ones; data/fuzz/libscof/regress-4271aa8abfd0).
TEST(Libscof, Flat_cells_do_not_decide_the_handedness_and_a_written_file_reads_back_the_same) {
  std::string text = kuhn_text();
  const std::string head = "Vertices\n8\n";
  const std::size_t from = text.find(head) + head.size(), to = text.find("Edges");
  text.replace(from, to - from, "0 0 0\n1 1 0\n0 1 0\n1 0 1\n0 0 1\n1 0 1\n0 1 1\n1 0 1\n");
  const MergeProblem p = read_libscof_text(text, "collapsed.ovm");
  int flat = 0, positive = 0;
  for (const auto& t : p.mesh.tets) {
    const double v = tet_signed_volume(p.mesh.points[t[0]], p.mesh.points[t[1]], p.mesh.points[t[2]], p.mesh.points[t[3]]);
    flat += v == 0, positive += v > 0;
  }
  EXPECT_EQ(flat, 4);
  EXPECT_EQ(positive, 2);
  const MergeProblem q = read_libscof_text(write_libscof(p), "written.ovm");
  EXPECT_EQ(q.mesh.tets, p.mesh.tets);
  EXPECT_EQ(q.index4, p.index4);
}

// A path may list the half-face of the tetrahedron it leaves (OVM's walk) or of the one it
// enters; a path that is neither names the entry and the step.
TEST(Libscof, Dual_paths_read_from_either_side_and_bad_steps_are_named) {
  const HexMergeInput in = fan_input(3, 2);
  const std::string text = write_libscof(in.problem);
  const auto paths = block(text, "tangent_continuity_dual_paths");
  int entries = 0;
  // Line 0 is the count; then per path its length and that many half-faces.
  int left = 0;
  const std::string entering = map_lines(text, paths, [&](const std::string& v, int k) {
    if (k == 0) return v;
    if (left == 0) {
      left = std::stoi(v);
      ++entries;
      return v;
    }
    --left;
    return std::to_string(std::stoi(v) ^ 1);
  });
  ASSERT_GT(entries, 0);
  const MergeProblem a = read_libscof_text(text, "fan.ovm"), b = read_libscof_text(entering, "entering.ovm");
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    ASSERT_EQ(a.nodes[i].elements.size(), b.nodes[i].elements.size());
    for (std::size_t k = 0; k < a.nodes[i].elements.size(); ++k) {
      EXPECT_EQ(a.nodes[i].elements[k].path, b.nodes[i].elements[k].path);
      EXPECT_EQ(a.nodes[i].elements[k].tet, b.nodes[i].elements[k].tet);
    }
  }
  EXPECT_TRUE(check_matchings(b, moved(in.problem.mesh, b.mesh, in.reference)).empty());
  // A step through a face the current tetrahedron does not have.
  const std::string bad = map_lines(text, paths, [&](const std::string& v, int k) { return k == 2 ? std::string("0") : v; });
  const std::string w = read_error(bad, "bad.ovm");
  EXPECT_NE(w.find("entry 0"), std::string::npos) << w;
  EXPECT_NE(w.find("step 1"), std::string::npos) << w;
}

TEST(Libscof, Trailing_junk_is_rejected_with_the_line) {
  const std::string text = kuhn_text();
  const std::string junk = map_lines(text, block(text, "edge_valance"), [](const std::string& v, int k) {
    return k == 3 ? v + "junk" : v;
  });
  const std::string w = read_error(junk, "junk.ovm");
  EXPECT_NE(w.find("junk.ovm:"), std::string::npos) << w;
  EXPECT_NE(w.find("junk' is not an integer"), std::string::npos) << w;
  const std::string angle = map_lines(text, block(text, "sector_angles"), [](const std::string& v, int k) {
    return k == 1 ? std::string("90.5x") : v;
  });
  EXPECT_NE(read_error(angle, "angle.ovm").find("90.5x"), std::string::npos);
}

TEST(Libscof, Bad_values_are_located) {
  const std::string text = write_libscof(fan_input(4, 1).problem);
  std::string bad = text;
  const auto at = bad.find("EProp int \"edge_valance\"\n");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at + 25, 1, "7");
  EXPECT_THROW(read_libscof_text(bad, "bad.ovm"), Error);
  std::string missing = text.substr(0, text.find("EProp"));
  EXPECT_NE(read_error(missing, "missing.ovm").find("edge_valance"), std::string::npos);
}

}  // namespace
}  // namespace hexable
