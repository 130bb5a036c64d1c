// `hexable hex2tet HEX -o TETS.vtk`: the hex-mesh-induced octahedral field (thesis 4.3) as a
// field file: 24 tetrahedra per hexahedron through face and cell centres (hex edges are not
// subdivided), with the exact matchings of the hex mesh (charts from its combinatorics, thesis
// 4.3) and frames aligned with the hex edges and quads (docs/fields.md, "Hex-induced fields").
// With --perturb the frames get small seeded random rotations and the matchings written are the
// ones closest() derives from them (a hex-induced field with noise, for repair experiments).
#include <cstdio>
#include <memory>

#include "core/field/field_io.h"
#include "core/field/random_field.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/outputs.h"

namespace {
struct Options {
  std::string hex, out, qtn;
  double perturb = 0;
  std::uint64_t seed = 1;
};
}  // namespace

HEXABLE_COMMAND(hex2tet, "Split a hex mesh into tets carrying the hex-induced frame field") {
  auto o = std::make_shared<Options>();
  sub.add_option("HEX", o->hex, "Hex mesh (.vtk, .mesh, .ovm)")->required();
  hexable::cli::add_output_option(sub, o->out, "Output field file (legacy VTK with 'frame' and 'matching' arrays)")->required();
  sub.add_option("--qtn", o->qtn, "Also write the frames as .qtn (w x y z per tetrahedron)");
  sub.add_option("--perturb", o->perturb, "Rotate each frame by a random angle up to this (radians)");
  sub.add_option("--seed", o->seed, "Seed of the perturbation")->check(hexable::cli::seed_check());
  sub.callback([o] {
    using namespace hexable;
    if (!(o->perturb >= 0)) throw Error("--perturb must be a non-negative angle");
    cli::OutputPlan().input(o->hex).output(o->out, "-o").output(o->qtn, "--qtn").check();
    const HexMeshInput in = cli::read_hex_mesh_of(o->hex, "hex2tet");
    for (const auto& w : in.warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
    HexSplit s = split_hexes(in.mesh.points, in.mesh.hexes);
    if (o->perturb > 0) s.frames = perturbed_frames(s.frames, o->perturb, o->seed);
    const OctField f = o->perturb > 0 ? field_from_frames(s.mesh, s.frames) : OctField{s.frames, s.matching};
    cli::write_output(o->out, write_field_vtk(s.mesh, f), {o->hex});
    if (!o->qtn.empty()) cli::write_output(o->qtn, write_qtn(s.frames), {o->hex, o->out});
    std::printf("%s: %zu %s -> %d tetrahedra, %d vertices", o->hex.c_str(), in.mesh.hexes.size(),
                in.mesh.hexes.size() == 1 ? "hexahedron" : "hexahedra",
                s.mesh.num_tets(), s.mesh.num_vertices());
    if (o->perturb > 0) std::printf(", frames perturbed by up to %g rad (seed %llu)", o->perturb,
                                    static_cast<unsigned long long>(o->seed));
    std::printf("\n");
  });
}
