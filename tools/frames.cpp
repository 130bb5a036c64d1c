// `hexable frames FIELD -o OUT [--json]`: the frames of a field file recomputed for its own
// matchings (thesis 5.1.4, core/field/frames/field_frames.h), written with the matchings
// unchanged; the report says whether the frames realize the matchings (docs/formats.md,
// "Frames report"). A file without a `matching` array gets matchings derived from its frames.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/field/field_io.h"
#include "core/field/frames/field_frames.h"
#include "core/field/frames/forced_disagreements.h"
#include "core/field/frames/frame_report_json.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/outputs.h"

namespace {

struct Options {
  std::string file, out;
  bool json = false;
};

void run(const Options& o) {
  using namespace hexable;
  cli::OutputPlan().input(o.file).output(o.out, "-o").check();
  const FieldFile in = cli::read_field_of(o.file, "frames");
  OctField f = in.field(o.file);
  const FrameAgreement before = frame_agreement(in.mesh, f);
  const auto t0 = std::chrono::steady_clock::now();
  FieldFrameInputs inputs;
  const FixedFrameStats stats = recompute_frames(in.mesh, f, {}, &inputs);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const FrameAgreement after = frame_agreement(in.mesh, f);
  if (!o.out.empty()) cli::write_output(o.out, write_field_vtk(in.mesh, f), {o.file});
  nlohmann::ordered_json j = cli::report_head("frames");
  j.update(nlohmann::ordered_json{{"file", o.file},
                                  {"tetrahedra", in.mesh.num_tets()},
                                  {"matchings", in.matching.empty() ? "frames" : "file"},
                                  {"disagreeing_faces_before", before.disagreeing_faces.size()},
                                  {"full_twist_regular_edges_before", before.full_twist_edges.size()},
                                  {"aligned_normal_tets", inputs.aligned_normal_tets},
                                  {"aligned_edge_tets", inputs.aligned_edge_tets},
                                  {"unaligned_faces", inputs.unaligned_faces},
                                  {"free_edges", inputs.free_edges},
                                  {"flipped_edges", inputs.flipped_edges},
                                  {"unpaired_vertices", inputs.unpaired_vertices.size()}});
  int between_aligned = 0;
  for (int h : after.disagreeing_faces)
    between_aligned += inputs.constraints.tets[h / 4].count > 0 && inputs.constraints.tets[in.mesh.opposite[h] / 4].count > 0;
  j["disagreeing_between_aligned"] = between_aligned;
  // Faces the local fix-up (step 7) left at a vertex whose windings no frames can meet
  // (winding_targets.h): there the double cover forces a disagreement or a full twist.
  int at_unpaired = 0;
  for (int h : after.disagreeing_faces) {
    bool at = false;
    for (int v : in.mesh.half_face_vertices(h))
      at = at || std::binary_search(inputs.unpaired_vertices.begin(), inputs.unpaired_vertices.end(), v);
    at_unpaired += at;
  }
  j["disagreeing_at_unpaired_vertices"] = at_unpaired;
  j["fixed_locally"] = stats.fixed_locally;
  j["frames"] = frame_report_json(after, stats, forced_disagreements(in.mesh, f.matching, inputs.constraints));
  j["seconds"] = seconds;
  j["warnings"] = in.warnings;
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  for (const auto& w : in.warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  std::printf("%s: %d tetrahedra, %d interior faces; frames for the %s matchings in %.2f s\n", o.file.c_str(),
              in.mesh.num_tets(), after.interior_faces, in.matching.empty() ? "derived" : "file's", seconds);
  std::printf("  disagreeing faces %zu (before %zu), full-twisted regular edges %zu (before %zu)\n",
              after.disagreeing_faces.size(), before.disagreeing_faces.size(), after.full_twist_edges.size(),
              before.full_twist_edges.size());
  std::printf("  energy %.6g (relaxed %.6g), max alignment error %.3g deg\n", stats.energy, stats.relaxed_energy,
              stats.max_alignment_deg);
}

}  // namespace

HEXABLE_COMMAND(frames, "Frames recomputed for a field's own matchings (thesis 5.1.4)") {
  auto o = std::make_shared<Options>();
  sub.add_option("FIELD", o->file, "Field file (legacy VTK with 'frame', and 'matching' when present)")->required();
  sub.add_option("-o,--output", o->out, "Write the field with the recomputed frames (the matchings unchanged)");
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.callback([o] { run(*o); });
}
