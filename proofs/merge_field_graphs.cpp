// Graphs extracted from fields merge back (thesis 5.1): the inputs of [LZC+18] are
// singularity graphs of fields on tet meshes that are not splits of hexahedra. Two sources of
// locally meshable fields (checked on the field file read back, core/repair/check/meshability.h):
//  - the identity field on Delaunay meshes of random boxes (core/merge/inputs/field_graph_input.h):
//    boundary arcs only, the box's twelve edges and eight corners;
//  - small HexMe meshes (thesis ch. 6) with the smooth feature-aligned field (7.4, 7.6.1)
//    repaired by `repair --method full` (7.4.1): interior arcs, interior and boundary nodes.
// Each field's graph goes two ways, each through its file and read back:
//  - libSCOF, with the node constraints read off the field's matchings (core/merge/inputs/from_field.h);
//  - graph JSON, node types only, whose constraints the reader derives from the types and the
//    geometry at the node (typed_nodes.h); where that derivation fails it is counted, a finding.
// The merged field is written to a file and read back; checked: feasible, the file's matchings satisfy the
// solved problem's constraints (eqs. 5.6-5.9: every edge has its prescribed index by holonomy),
// the source field's indices survive the splits. Geometry, with floors (docs/merging.md): the
// frames' graph (edge types with the frames of 5.14 read back: valence 8 and boundary valences
// are read from angles) and the local meshability of the merged field (boundary node types read
// from sector angles).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/cgal/delaunay.h"
#include "core/field/field_io.h"
#include "core/field/sh/aligned_field.h"
#include "core/merge/inputs/field_graph_input.h"
#include "core/merge/inputs/from_field.h"
#include "core/merge/io/graph_json.h"
#include "core/merge/io/libscof.h"
#include "core/merge/merge_pipeline.h"
#include "core/mesh/tet_edit.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/repair/correction_driver.h"
#include "core/repair/check/meshability.h"
#include "core/util/error.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw Error(path.string() + ": cannot write");
}

struct Source {
  std::string name;
  TetMesh mesh;
  OctField field;
  bool hexme = false;
};

struct MergeTally {
  int sources = 0, meshable = 0, hexme_meshable = 0;
  int merged = 0, frames_match = 0, box_frames_match = 0, hexme_merged = 0, meshable_after = 0;
  int json_underived = 0, by_patches = 0, after_patches = 0;
  long compared_edges = 0, interior_singular = 0;
};

// Merges one problem read back from its file, writes the field to `out` and checks the file read back.
void merge_back(const std::string& what, const std::filesystem::path& out, const MergeProblem& problem,
                const std::vector<int>& source_index4,
                const TetMesh& source_mesh, const VertexTypeTable& table, const SignatureTable& signatures,
                const Source& src, MergeTally& tally, hexable::proofs::Verdict& v) {
  const auto t0 = std::chrono::steady_clock::now();
  const MergeRun run = run_merge(problem, {}, FrameMethod::eigen, &table);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!v.check(run.feasible(), what + ": " + (run.precheck_failed ? "precheck failed" : merge_status_name(run.matchings.status))))
    return;
  GraphCheck back;
  std::vector<Violation> unmet;
  bool meshable = false;
  try {
    write_text(out, write_field_vtk(run.problem.mesh, run.field));
    const FieldFile file = read_field(out.string());
    back = verify_read_field(run.problem, file, out.string());
    unmet = check_matchings(run.problem, file.matching);
    const MeshabilityCounts c = check_meshability(file.mesh, file.field(what), signatures).counts;
    meshable = c.non_meshable_edges == 0 && c.non_meshable_vertices == 0;
  } catch (const Error& e) {
    v.fail(what + ": " + e.what());
    return;
  }
  int differs = 0;
  for (int e = 0; e < source_mesh.num_edges(); ++e) {
    const int x = find_edge(run.problem.mesh, source_mesh.edges[e][0], source_mesh.edges[e][1]);
    if (x < 0) continue;
    ++tally.compared_edges;
    differs += run.problem.index4[x] != source_index4[e];
  }
  v.check(differs == 0, what + ": " + std::to_string(differs) + " edges lost the field's index");
  if (!v.check(unmet.empty(), what + ": the merged field read back violates " + std::to_string(unmet.size()) +
                                  " constraints, first " + first_violation(run.problem, unmet)))
    return;
  ++tally.merged;
  tally.hexme_merged += src.hexme;
  tally.frames_match += back.matches;
  tally.box_frames_match += back.matches && meshable && !src.hexme;
  tally.meshable_after += meshable;
  tally.by_patches += run.matchings.patch.solved;
  tally.after_patches += run.matchings.patch.ran && !run.matchings.patch.solved;
  char line[260];
  std::snprintf(line, sizeof line,
                ": %d singular edges, %zu constraints, %d splits, %ld branches%s, %.3f s, frames' graph %s, %slocally meshable",
                back.singular_edges, run.problem.nodes.size(), run.splits, run.matchings.branches,
                run.matchings.patch.solved ? " (over patches)" : "", secs,
                back.matches ? "matches" : ("differs at " + std::to_string(back.num_mismatches) + " edges").c_str(),
                meshable ? "" : "not ");
  v.note(what + line);
}

}  // namespace

HEXABLE_CLAIM(merge_field_graphs,
              "The singularity graph of a locally meshable field on a tet mesh that is not a hex split (identity fields "
              "on Delaunay boxes; aligned fields on HexMe meshes repaired to local meshability), written as libSCOF "
              "with the field's node constraints and as graph JSON with node types and read back, merges to a field "
              "whose matchings read back from its file have the same graph",
              "thesis 5.1.1-5.1.4, 7.4.1", true) {
  const VertexTypeTable table = VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  const SignatureTable signatures = load_signature_tables(ctx.data_dir + "/vertex_types/interior.json");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("hexable_merge_field_graphs_" + std::to_string(ctx.seed) + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);

  std::vector<Source> sources;
  Rng rng(ctx.seed);
  constexpr int kBoxes = 6;
  for (int s = 0; s < kBoxes; ++s) {
    const std::uint64_t seed = rng.fork();
    Rng r(seed);
    const std::array<double, 3> size = {r.uniform(0.5, 2), r.uniform(0.5, 2), r.uniform(0.5, 2)};
    const std::vector<Vec3> points = box_points(r, size, 100 + static_cast<int>(r.below(500)));
    Source src;
    src.mesh = build_tet_mesh(points, delaunay_tetrahedra(points));
    src.field = field_from_frames(src.mesh, std::vector<Quat>(src.mesh.num_tets(), Quat{1, 0, 0, 0}));
    src.name = "box " + std::to_string(s) + " (seed " + std::to_string(seed) + ", " + std::to_string(src.mesh.num_tets()) + " tets)";
    sources.push_back(std::move(src));
  }
  const std::string hexme = ctx.data_dir + "/hexme/";
  const char* kHexMe[] = {"s01c_cube", "s02c_prism", "s04c_tetrahedron", "s06c_dodecahedron", "s06u_dodecahedron",
                          "s06b_dodecahedron", "n11c_limit_cycle", "s03c_pentagon", "s02u_prism", "n12c_limit_cycle_genus0"};
  for (const char* name : kHexMe) {
    if (!std::filesystem::exists(hexme + name + ".vtk")) {
      v.fail("missing " + hexme + name + ".vtk (data/hexme/README.md)");
      continue;
    }
    sh::AlignedField a = sh::aligned_field(read_tet_mesh(hexme + name + ".vtk").mesh);
    correct_field(a.mesh, a.field, signatures, method_options(RepairMethod::full));
    compact_unused_vertices(a.mesh);
    sources.push_back({std::string(name) + " (" + std::to_string(a.mesh.num_tets()) + " tets)", std::move(a.mesh),
                       std::move(a.field), true});
  }

  MergeTally tally;
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const Source& src = sources[s];
    ++tally.sources;
    const std::string stem = "field" + std::to_string(s);
    // The source field as a user has it: its file, read back (matchings authoritative).
    write_text(dir / (stem + ".vtk"), write_field_vtk(src.mesh, src.field));
    const FieldFile file = read_field((dir / (stem + ".vtk")).string());
    const OctField field = file.field(stem + ".vtk");
    const Meshability meshable = check_meshability(file.mesh, field, signatures);
    if (meshable.counts.non_meshable_edges != 0 || meshable.counts.non_meshable_vertices != 0) {
      v.check(src.hexme, src.name + ": the identity field is not locally meshable");
      v.note(src.name + ": not locally meshable after the repair, left out");
      continue;
    }
    ++tally.meshable;
    tally.hexme_meshable += src.hexme;
    std::vector<int> index4;
    try {
      index4 = field_edge_indices(file.mesh, field);
      for (int e = 0; e < file.mesh.num_edges(); ++e) tally.interior_singular += index4[e] != 0 && !file.mesh.edge_boundary[e];
      const FieldMergeInput in = merge_problem_from_field(file.mesh, field, src.name);
      write_text(dir / (stem + ".ovm"), write_libscof(in.problem));
      merge_back(src.name + ", libSCOF", dir / (stem + ".ovm.merged.vtk"), read_libscof((dir / (stem + ".ovm")).string()),
                 index4, file.mesh, table, signatures, src, tally, v);
    } catch (const Error& e) {
      v.fail(src.name + ", libSCOF: " + e.what());
      continue;
    }
    GraphInput g;
    try {
      const FieldGraphInput in = field_graph_input(file.mesh, field, signatures, src.name);
      MergeProblem graph;
      graph.mesh = file.mesh;
      graph.index4 = in.index4;
      write_text(dir / (stem + ".graph.vtk"), write_tet_mesh_vtk(file.mesh));
      write_text(dir / (stem + ".json"), write_graph_json(graph, in.nodes, stem + ".graph.vtk"));
      g = read_graph_json((dir / (stem + ".json")).string(), table);
    } catch (const Error& e) {
      // Types alone leave the corners to the geometry at the node (typed_nodes.h).
      v.check(src.hexme, src.name + ", graph JSON: " + e.what());
      ++tally.json_underived;
      v.note(src.name + ", graph JSON: not derivable from the types: " + e.what());
      continue;
    }
    merge_back(src.name + ", graph JSON", dir / (stem + ".json.merged.vtk"), g.problem, index4, file.mesh, table,
               signatures, src, tally, v);
  }
  std::filesystem::remove_all(dir);
  v.floor(tally.meshable, kBoxes + 6, "locally meshable fields (all boxes, 6 of the HexMe meshes)");
  v.floor(tally.interior_singular, 1, "interior singular edges in those fields");
  const int inputs = 2 * tally.meshable - tally.json_underived;
  v.check(tally.merged == inputs, std::to_string(inputs - tally.merged) + " of " + std::to_string(inputs) +
                                      " inputs did not merge back exactly");
  v.check(tally.box_frames_match == 2 * kBoxes, "the frames' graph differs on " +
                                                    std::to_string(2 * kBoxes - tally.box_frames_match) + " box inputs");
  v.floor(tally.frames_match, 2 * kBoxes + 14, "merged fields whose frames' graph is the prescribed one");
  v.floor(tally.meshable_after, 2 * kBoxes + 14, "merged fields read back that are locally meshable");
  v.floor(tally.by_patches, 6, "inputs solved by the search over patches (merging.md, \"Patches\")");
  v.note(std::to_string(tally.merged) + " of " + std::to_string(inputs) + " inputs merged back exactly (" +
         std::to_string(tally.hexme_merged) + " from HexMe); " + std::to_string(tally.frames_match) +
         " with the frames' graph too; " + std::to_string(tally.meshable_after) + " locally meshable; " + std::to_string(tally.json_underived) +
         " graph JSON files not derivable from types; " + std::to_string(tally.by_patches) +
         " solved by the search over patches (merging.md, \"Patches\"), " + std::to_string(tally.after_patches) +
         " by the search over faces after it, the others by the phases alone; " + std::to_string(tally.compared_edges) +
         " source edges compared with the solved problems' indices");
}
