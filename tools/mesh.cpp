// `hexable mesh DOMAIN`: a tet mesh of a simple domain (ball, torus) with CGAL's mesher, written
// as HexMe-style legacy VTK (tets and boundary triangles with CellEntityIds; docs/formats.md).
#include <iostream>

#include "core/cgal/domain_mesh.h"
#include "core/io/vtk_legacy.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/outputs.h"

HEXABLE_COMMAND(mesh, "Tet-mesh a simple domain (ball, torus) for stress tests; HexMe-style VTK") {
  struct Options {
    std::string domain, out;
    hexable::DomainMeshOptions mesh;
  };
  auto opt = std::make_shared<Options>();
  sub.add_option("domain", opt->domain, "ball (radius 1) or torus (radii 1 and 0.4)")->required();
  sub.add_option("--cell-size", opt->mesh.cell_size, "Target edge length")->capture_default_str();
  sub.add_option("--seed", opt->mesh.seed, "Seed of the mesher's random choices")
      ->capture_default_str()
      ->check(hexable::cli::seed_check());
  sub.add_option("--max-tets", opt->mesh.max_tets,
                 "Refuse cell sizes whose estimated tetrahedron count is above this")->capture_default_str();
  hexable::cli::add_output_option(sub, opt->out, "Output .vtk file ('-' for stdout)")->required();
  sub.callback([opt] {
    hexable::cli::OutputPlan().output(opt->out, "-o").check();
    const auto domain = hexable::parse_simple_domain(opt->domain);
    const double estimate = hexable::estimated_tet_count(domain, opt->mesh.cell_size);
    if (estimate > 1e6 && estimate <= opt->mesh.max_tets)
      std::cerr << "hexable mesh: cell size " << opt->mesh.cell_size << " gives about " << estimate
                << " tets; this can take minutes\n";
    std::cerr << "hexable mesh: " << hexable::domain_name(domain) << ", cell size "
              << opt->mesh.cell_size << ", seed " << opt->mesh.seed << "\n";
    const auto soup = hexable::mesh_simple_domain(domain, opt->mesh);
    hexable::io::VtkLegacy vtk;
    vtk.title = std::string("hexable mesh ") + hexable::domain_name(domain) + " cell-size " +
                std::to_string(opt->mesh.cell_size) + " seed " + std::to_string(opt->mesh.seed);
    vtk.points = soup.points;
    hexable::io::VtkArray ids{"CellEntityIds", 1, {}};
    // HexMe convention (thesis 6.2): surface triangles tagged by CAD surface, tets by volume.
    for (const auto& f : soup.boundary_triangles) {
      vtk.add_cell(5, f);
      ids.values.push_back(1);
    }
    for (const auto& t : soup.tets) {
      vtk.add_cell(10, t);
      ids.values.push_back(1);
    }
    vtk.cell_data.push_back(std::move(ids));
    hexable::cli::write_output(opt->out, hexable::io::write_vtk_legacy(vtk));
    std::cerr << "hexable mesh: " << soup.points.size() << " vertices, " << soup.tets.size()
              << " tetrahedra, " << soup.boundary_triangles.size() << " boundary triangles\n";
  });
}
