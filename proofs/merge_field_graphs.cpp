// Graphs extracted from fields merge back (issue 16; thesis 5.1): the inputs of [LZC+18] are
// singularity graphs of fields on tet meshes that are not splits of hexahedra. Here: Delaunay
// meshes of random boxes (jittered lattices, core/merge/field_graph_input.h) with the identity
// field, which is locally meshable (checked: core/operations/meshability.h) and whose graph is the
// box's twelve convex edges (index 1/4) and eight corners. The graph is written as graph JSON
// (nodes typed from the tables) and, from the problem read back, as libSCOF; each file is read
// back and merged, and the field written by `merge -o` is read back and its graph (the frames read
// back, with the solver's matchings, which that format does not carry) compared with the field's,
// edge by edge; the solved problem's indices are compared with the source field's. Only boundary graphs are
// exercised: fields with interior arcs (random fields repaired to local meshability) need boundary
// node types from the field, which this claim does not derive yet.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/cgal/delaunay.h"
#include "core/field/singularity_graph.h"
#include "core/merge/field_graph_input.h"
#include "core/merge/graph_json.h"
#include "core/merge/libscof.h"
#include "core/merge/merge_pipeline.h"
#include "core/field/field_io.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/operations/meshability.h"
#include "core/util/error.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw Error(path.string() + ": cannot write");
}

}  // namespace

HEXABLE_CLAIM(merge_field_graphs,
              "The singularity graph of a locally meshable field on a tet mesh that is not a hex split (identity "
              "field on Delaunay meshes of random boxes), written as graph JSON and as libSCOF and read back, "
              "merges to a field with the same graph, edge by edge",
              "thesis 5.1.1-5.1.4, issue 16", true) {
  const VertexTypeTable table = VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  const SignatureTable signatures = load_interior_signatures(ctx.data_dir + "/vertex_types/interior.json");
  Rng rng(ctx.seed);
  constexpr int kCases = 6;
  // Every case must be merged from both files: the floor is all of them.
  constexpr int kMinMerged = 2 * kCases;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("hexable_merge_field_graphs_" + std::to_string(ctx.seed));
  std::filesystem::create_directories(dir);
  int merged = 0;
  long compared_edges = 0;
  for (int s = 0; s < kCases; ++s) {
    const std::uint64_t seed = rng.fork();
    Rng r(seed);
    const std::array<double, 3> size = {r.uniform(0.5, 2), r.uniform(0.5, 2), r.uniform(0.5, 2)};
    const int n = 100 + static_cast<int>(r.below(500));
    const std::vector<Vec3> points = box_points(r, size, n);
    const TetMesh m = build_tet_mesh(points, delaunay_tetrahedra(points));
    const std::string name = "case " + std::to_string(s) + " (seed " + std::to_string(seed) + ", box " +
                             std::to_string(size[0]).substr(0, 4) + "x" + std::to_string(size[1]).substr(0, 4) + "x" +
                             std::to_string(size[2]).substr(0, 4) + ", " + std::to_string(m.num_tets()) + " tets)";
    const OctField field = field_from_frames(m, std::vector<Quat>(m.num_tets(), Quat{1, 0, 0, 0}));
    const Meshability meshable = check_meshability(m, field, signatures);
    if (!v.check(meshable.counts.non_meshable_edges == 0 && meshable.counts.non_meshable_vertices == 0,
                 name + ": the identity field is not locally meshable"))
      continue;
    const std::vector<int> index4 = field_edge_indices(m, field);
    std::vector<GraphNode> nodes;
    try {
      nodes = type_graph_nodes(m, index4, table);
    } catch (const Error& e) {
      v.fail(name + ": " + e.what());
      continue;
    }
    MergeProblem graph;
    graph.mesh = m;
    graph.index4 = index4;
    const std::string stem = "case" + std::to_string(s);
    write_text(dir / (stem + ".vtk"), write_tet_mesh_vtk(m));
    write_text(dir / (stem + ".json"), write_graph_json(graph, nodes, stem + ".vtk"));
    struct Input {
      std::string file;
      MergeProblem problem;
    };
    std::vector<Input> inputs;
    try {
      inputs.push_back({stem + ".json", read_graph_json((dir / (stem + ".json")).string(), table).problem});
      write_text(dir / (stem + ".ovm"), write_libscof(inputs[0].problem));
      inputs.push_back({stem + ".ovm", read_libscof((dir / (stem + ".ovm")).string())});
    } catch (const Error& e) {
      v.fail(name + ": " + e.what());
      continue;
    }
    for (const Input& in : inputs) {
      const auto t0 = std::chrono::steady_clock::now();
      const MergeRun run = run_merge(in.problem, {}, FrameMethod::eigen, &table);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string what = name + ", " + in.file;
      if (!v.check(run.feasible(), what + ": " + (run.precheck_failed ? "precheck failed" : merge_status_name(run.matchings.status))))
        continue;
      GraphCheck back;
      try {
        back = verify_written_field(run.problem, write_field_vtk(run.problem.mesh, run.field), what + " field.vtk");
      } catch (const Error& e) {
        v.fail(what + ": " + e.what());
        continue;
      }
      // The prescribed graph of the run is the field's: every source edge still in the mesh
      // solved keeps the field's index (split edges give their index to both halves).
      int differs = 0;
      for (int e = 0; e < m.num_edges(); ++e) {
        const int x = find_edge(run.problem.mesh, m.edges[e][0], m.edges[e][1]);
        if (x < 0) continue;
        ++compared_edges;
        differs += run.problem.index4[x] != index4[e];
      }
      v.check(differs == 0, what + ": " + std::to_string(differs) + " edges lost the field's index");
      if (!v.check(back.matches, what + ": the merged field read back differs in " + std::to_string(back.num_mismatches) +
                                     " edges, first " + first_mismatch(run.problem, back)))
        continue;
      ++merged;
      char line[160];
      std::snprintf(line, sizeof line, ": %d singular edges, %zu nodes, %d splits, %ld branches, %.3f s", back.singular_edges,
                    nodes.size(), run.splits, run.matchings.branches, secs);
      v.note(what + line);
    }
  }
  std::filesystem::remove_all(dir);
  v.check(merged >= kMinMerged, std::to_string(merged) + " inputs merged back exactly, fewer than " + std::to_string(kMinMerged));
  v.note(std::to_string(merged) + " inputs merged back exactly; " + std::to_string(compared_edges) +
         " source edges compared with the solved problem's indices");
}
