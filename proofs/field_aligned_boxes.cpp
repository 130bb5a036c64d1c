// The feature-aligned smooth field ([RSL16], core/field/sh/aligned_field.h), the input of the
// thesis' evaluation (7.4, 7.6.1): written to the field file with matchings and read back, it
// is aligned exactly (below 1e-6 degrees) on every boundary and feature triangle, and on
// axis-aligned boxes (random grid boxes, HexMe s01c) it is constant: no singular edge.
#include <filesystem>
#include <sstream>

#include "core/field/edge_type.h"
#include "core/field/field_io.h"
#include "core/field/sh/aligned_field.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/generate/tet_grid.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/random.h"
#include "proofs/harness/claim.h"

namespace {

using namespace hexable;

struct ReadBack {
  int singular = 0;
  sh::AlignmentStats alignment;
};

// The field as a reader sees it: the file parsed again, frames from it, feature faces and
// alignment recomputed on the read mesh.
ReadBack read_back(const sh::AlignedField& a) {
  const std::string text = write_field_vtk(a.mesh, a.field);
  std::istringstream stream(text);
  const FieldFile in = field_from_vtk(io::read_vtk_legacy(stream, "aligned.vtk"), "aligned.vtk");
  const OctField f = in.field("aligned.vtk");
  ReadBack r;
  r.singular = static_cast<int>(sh::singular_edges(in.mesh, edge_types(in.mesh, f)).size());
  r.alignment = sh::face_alignment(in.mesh, in.frames, sh::feature_constraints(in.mesh));
  return r;
}

}  // namespace

HEXABLE_CLAIM(field_aligned_boxes,
              "The feature-aligned smooth field, read back from its file, has every boundary and feature "
              "triangle aligned to a frame axis within 1e-6 degrees, and is constant (no singular edge) on "
              "axis-aligned boxes: 8 random grid boxes, HexMe s01c, and aligned on 4 curved HexMe meshes and "
              "an industrial part (i10c)",
              "thesis 7.4, 7.6.1, 5.1.4 (alignment constraints)", true) {
  Rng rng(ctx.seed);
  int boxes = 0, meshes = 0, singular_meshes = 0;
  long triangles = 0;
  for (int i = 0; i < 8; ++i) {
    const int nx = 1 + rng.below(5), ny = 1 + rng.below(5), nz = 1 + rng.below(5);
    const double h = rng.uniform(0.1, 2);
    const std::string name = "grid " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
    const ReadBack r = read_back(sh::aligned_field(tet_grid(nx, ny, nz, h)));
    v.check(r.singular == 0, name + ": " + std::to_string(r.singular) + " singular edges");
    v.check(r.alignment.max_deg < 1e-6, name + ": alignment " + std::to_string(r.alignment.max_deg) + " degrees");
    triangles += r.alignment.count;
    ++boxes;
  }
  const std::string dir = ctx.data_dir + "/hexme/";
  for (const char* file : {"s01c_cube.vtk", "s02c_prism.vtk", "s04c_tetrahedron.vtk", "s10c_cyl_cutsphere.vtk",
                           "n14c_octahedron.vtk", "i10c_simp.vtk"}) {
    if (!std::filesystem::exists(dir + file)) {
      v.fail("missing " + dir + file + " (data/hexme/README.md)");
      continue;
    }
    const ReadBack r = read_back(sh::aligned_field(read_tet_mesh(dir + file).mesh));
    if (std::string(file) == "s01c_cube.vtk") {
      v.check(r.singular == 0, std::string(file) + ": " + std::to_string(r.singular) + " singular edges");
      ++boxes;
    }
    v.check(r.alignment.max_deg < 1e-6, std::string(file) + ": alignment " + std::to_string(r.alignment.max_deg) + " degrees");
    singular_meshes += r.singular > 0;
    triangles += r.alignment.count;
    ++meshes;
  }
  v.check(boxes >= 9 && meshes >= 6, "too few meshes checked");
  v.check(singular_meshes >= 2, "the curved meshes gave constant fields: the alignment check saw no singularity");
  v.note(std::to_string(boxes) + " boxes constant, " + std::to_string(meshes) + " HexMe meshes (" +
         std::to_string(singular_meshes) + " with singular edges), " + std::to_string(triangles) +
         " feature triangle sides aligned");
}
