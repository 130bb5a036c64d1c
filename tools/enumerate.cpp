// `hexable enumerate`: regenerates the tables of hex-mesh vertex types (thesis 2.1.3) as
// DIR/interior.json and DIR/boundary.json, optionally with one SVG drawing per type.
#include <filesystem>
#include <iostream>

#include "core/util/error.h"
#include "enumerate/svg_drawing.h"
#include "enumerate/vertex_types.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/outputs.h"
#include "tools/table_bounds.h"

HEXABLE_COMMAND(enumerate, "Enumerate the interior and boundary vertex types; write the JSON tables") {
  struct Options {
    std::string out, svg;
    hexable::cli::TableBoundOptions bounds;
  };
  auto opt = std::make_shared<Options>();
  hexable::cli::add_output_option(sub, opt->out, "Write interior.json and boundary.json into this folder (created)")->required();
  sub.add_option("--svg", opt->svg, "Also draw every type as DIR/<id>.svg, with the gallery DIR/README.md");
  hexable::cli::add_table_bound_options(sub, opt->bounds, "");
  sub.callback([opt] {
    namespace en = hexable::enumerate;
    hexable::cli::OutputPlan().folder(opt->out, "--out").folder(opt->svg, "--svg").check();
    const en::EnumerationBounds bounds = opt->bounds.bounds();
    const auto interior = en::interior_types(bounds);
    const auto boundary = en::boundary_types(bounds);
    std::filesystem::create_directories(opt->out);
    hexable::cli::write_output(opt->out + "/interior.json", hexable::vertex_type_list_json(interior));
    hexable::cli::write_output(opt->out + "/boundary.json", hexable::vertex_type_list_json(boundary));
    if (!opt->svg.empty()) {
      std::filesystem::create_directories(opt->svg);
      for (const auto* list : {&interior, &boundary})
        for (const auto& e : list->types)
          hexable::cli::write_output(opt->svg + "/" + e.id + ".svg", en::vertex_type_svg(e, list->kind), {}, false);
      hexable::cli::write_output(opt->svg + "/README.md", en::vertex_type_gallery(interior, boundary), {}, false);
      std::cerr << "hexable: wrote " << interior.types.size() + boundary.types.size() << " drawings and README.md into "
                << opt->svg << "\n";
    }
    std::cout << "interior types: " << interior.types.size() << " (mirror images identified: "
              << en::mirror_identified_count(interior) << ")\n"
              << "boundary types: " << boundary.types.size() << " (mirror images identified: "
              << en::mirror_identified_count(boundary) << ")\n";
  });
}
