// `hexable hexgen`: write one of the seeded random hex meshes the properties and claims use
// (docs/hexmesh.md), to look at it or feed it to `hexable hexmesh`.
#include <cmath>
#include <iostream>
#include <memory>

#include "core/cgal/random_hex_mesh.h"
#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/outputs.h"

HEXABLE_COMMAND(hexgen, "Write a seeded random hex mesh (grid, pillowed grid, tet split, random mix)") {
  struct Options {
    std::string kind = "random", out;
    std::uint64_t seed = 1;
    int size = 8;
    double twist = 0, jitter = 0;
  };
  auto opt = std::make_shared<Options>();
  sub.add_option("--kind", opt->kind, "One of grid, pillow (a pillowed grid), tet-split, random (the test mix)")
      ->capture_default_str()
      ->check(hexable::cli::choice_check({"grid", "pillow", "tet-split", "random"}));
  sub.add_option("--seed", opt->seed, "Seed (printed)")->capture_default_str()->check(hexable::cli::seed_check());
  sub.add_option("--size", opt->size, "Grid cells per axis (grid, pillow) or Delaunay points (tet-split)")
      ->capture_default_str();
  sub.add_option("--twist", opt->twist, "Then twist about the vertical axis by this angle (radians) over the height");
  sub.add_option("--jitter", opt->jitter, "Then move each vertex by up to this fraction of its shortest edge");
  hexable::cli::add_output_option(sub, opt->out, "Output file: .vtk, .mesh or .ovm")->required();
  sub.callback([opt] {
    hexable::cli::OutputPlan().output(opt->out, "-o").check();
    if (opt->size < 1 || opt->size > 200) throw hexable::Error("--size must be within 1..200");
    if (!std::isfinite(opt->twist)) throw hexable::Error("--twist must be a finite angle");
    if (!(opt->jitter >= 0 && opt->jitter < 0.5)) throw hexable::Error("--jitter must be within [0, 0.5)");
    hexable::Rng rng(opt->seed);
    hexable::RandomHexMesh r;
    if (opt->kind == "grid") {
      r = {hexable::structured_grid(opt->size, opt->size, opt->size), "grid"};
    } else if (opt->kind == "pillow") {
      const auto grid = hexable::structured_grid(opt->size, opt->size, opt->size);
      r = {hexable::random_pillow(grid, rng, opt->size * opt->size), "pillowed grid"};
    } else if (opt->kind == "tet-split") {
      if (opt->size < 4) throw hexable::Error("--size must be at least 4 points for tet-split");
      r = {hexable::random_tet_split(rng, opt->size), "tet split"};
    } else {  // random (--kind is checked while parsing)
      r = hexable::random_hex_mesh(rng);
    }
    if (opt->twist != 0) {
      r.mesh = hexable::twisted(std::move(r.mesh), opt->twist);
      r.recipe += ", twisted by " + std::to_string(opt->twist) + " rad";
    }
    if (opt->jitter > 0) {
      r.mesh = hexable::jittered(std::move(r.mesh), rng, opt->jitter);
      r.recipe += ", jittered by " + std::to_string(opt->jitter);
    }
    hexable::validate(r.mesh);
    hexable::cli::write_output(opt->out, hexable::hex_mesh_file_text(r.mesh, opt->out));
    std::cerr << "hexable hexgen: seed " << opt->seed << ", " << r.recipe << ", " << r.mesh.hexes.size()
              << " hexahedra -> " << opt->out << "\n";
  });
}
