// `hexable hexmesh FILE`: the topology of a hex mesh (thesis 2.1): sizes, edge valences, the
// singularity graph, vertex types, eq. 2.3 and eq. 2.4, as a summary or as JSON.
#include <algorithm>
#include <iostream>
#include <memory>

#include "core/io/vtk_legacy.h"
#include "core/mesh/hex_analysis.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/mesh/hex_quality.h"
#include "core/mesh/hex_report.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/outputs.h"

HEXABLE_COMMAND(hexmesh, "Analyse a hex mesh (.mesh, .vtk, .ovm): singularity graph, vertex types, eq. 2.3/2.4") {
  struct Options {
    std::string file, graph_out, cells_out, vertex_types = HEXABLE_DATA_DIR "/vertex_types";
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  sub.add_option("FILE", opt->file, "Hex mesh: MEDIT .mesh, legacy VTK .vtk, VTK XML .vtu or OpenVolumeMesh .ovm")->required();
  sub.add_flag("--json", opt->json, "Print the report as JSON");
  sub.add_option("--graph-out", opt->graph_out, "Write the singularity graph as legacy VTK lines to this file");
  sub.add_option("--cells-out", opt->cells_out,
                 "Write the hexahedra as legacy VTK with cell data scaled_jacobian (HexaLab's) and id");
  hexable::cli::add_vertex_types_option(sub, opt->vertex_types);
  sub.callback([opt] {
    hexable::cli::OutputPlan().input(opt->file).output(opt->graph_out, "--graph-out").output(opt->cells_out, "--cells-out").check();
    const auto table = hexable::VertexTypeTable::load(hexable::cli::vertex_types_folder(opt->vertex_types));
    const auto input = hexable::cli::read_hex_mesh_of(opt->file, "hexmesh");
    for (const auto& w : input.warnings) std::cerr << "hexable: warning: " << w << "\n";
    const auto analysis = hexable::analyze_hex_mesh(input.mesh, &table);
    if (!opt->graph_out.empty())
      hexable::cli::write_output(opt->graph_out,
                                 hexable::io::write_vtk_legacy(hexable::singularity_graph_vtk(input.mesh, analysis.topo, analysis.graph, &analysis.vertex_type)),
                                 {opt->file});
    if (!opt->cells_out.empty())
      hexable::cli::write_output(opt->cells_out, hexable::io::write_vtk_legacy(hexable::hex_quality_vtk(input.mesh)),
                                 {opt->file});
    const std::vector<double> quality = hexable::scaled_jacobians(input.mesh);
    double sum = 0;
    int negative = 0;
    for (double q : quality) sum += q, negative += q <= 0;
    if (opt->json)
    {
      nlohmann::ordered_json j = hexable::cli::report_head("hexmesh");
      j["file"] = opt->file;
      j.update(nlohmann::ordered_json(hexable::hex_report_json(analysis)));
      j["scaled_jacobian"] = {{"min", *std::min_element(quality.begin(), quality.end())},
                              {"mean", sum / static_cast<double>(quality.size())},
                              {"non_positive", negative}};
      std::cout << j.dump(1) << "\n";
    }
    else
      std::cout << hexable::hex_report_text(analysis) << "scaled Jacobian (HexaLab): min "
                << *std::min_element(quality.begin(), quality.end()) << ", mean " << sum / static_cast<double>(quality.size())
                << ", " << negative << " hexahedra at most 0\n";
  });
}
