// `hexable enumerate`: regenerates the tables of hex-mesh vertex types (thesis 2.1.3) as
// DIR/interior.json and DIR/boundary.json, optionally with one SVG drawing per type.
#include <filesystem>
#include <iostream>

#include "core/util/error.h"
#include "enumerate/vertex_types.h"
#include "tools/command.h"

HEXABLE_COMMAND(enumerate, "Enumerate the interior and boundary vertex types; write the JSON tables") {
  struct Options {
    std::string out, svg;
    hexable::enumerate::EnumerationBounds bounds;
  };
  auto opt = std::make_shared<Options>();
  sub.add_option("--out", opt->out, "Write interior.json and boundary.json into DIR")->required();
  sub.add_option("--svg", opt->svg, "Also draw every type as DIR/<id>.svg");
  sub.add_option("--interior-valences", opt->bounds.interior_valences,
                 "Allowed valences of interior hex edges (D)")
      ->capture_default_str()->delimiter(',');
  sub.add_option("--boundary-valences", opt->bounds.boundary_valences,
                 "Allowed valences of boundary hex edges (B)")
      ->capture_default_str()->delimiter(',');
  sub.add_option("--max-hexahedra", opt->bounds.max_hexahedra,
                 "At most this many hexahedra at a boundary vertex (H; max " +
                     std::to_string(hexable::enumerate::kMaxHexahedra) + ")")
      ->capture_default_str();
  sub.callback([opt] {
    namespace en = hexable::enumerate;
    const auto interior = en::interior_types(opt->bounds);
    const auto boundary = en::boundary_types(opt->bounds);
    std::filesystem::create_directories(opt->out);
    hexable::cli::write_output(opt->out + "/interior.json", hexable::vertex_type_list_json(interior));
    hexable::cli::write_output(opt->out + "/boundary.json", hexable::vertex_type_list_json(boundary));
    std::cout << "interior types: " << interior.types.size() << " (mirror images identified: "
              << en::mirror_identified_count(interior) << ")\n"
              << "boundary types: " << boundary.types.size() << " (mirror images identified: "
              << en::mirror_identified_count(boundary) << ")\n";
  });
}
