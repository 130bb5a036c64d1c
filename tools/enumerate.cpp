// `hexable enumerate`: regenerates the tables of hex-mesh vertex types (thesis 2.1.3) as
// DIR/interior.json and DIR/boundary.json, optionally with one SVG drawing per type.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/util/error.h"
#include "enumerate/svg_drawing.h"
#include "enumerate/vertex_types.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/outputs.h"

namespace {

// "3,4,5" -> {3, 4, 5}; "" -> {} (checked_bounds then reports the empty set).
std::vector<int> parse_valences(const std::string& text, const std::string& what) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    item = item.substr(b, e - b + 1);
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size()) throw hexable::Error(what + " valences: '" + item + "' is not an integer");
    out.push_back(v);
  }
  return out;
}

}  // namespace

HEXABLE_COMMAND(enumerate, "Enumerate the interior and boundary vertex types; write the JSON tables") {
  struct Options {
    std::string out, svg, interior = "3,4,5", boundary = "1,2,3,4";
    hexable::enumerate::EnumerationBounds bounds;
  };
  auto opt = std::make_shared<Options>();
  hexable::cli::add_output_option(sub, opt->out, "Write interior.json and boundary.json into this folder (created)")->required();
  sub.add_option("--svg", opt->svg, "Also draw every type as DIR/<id>.svg, with the gallery DIR/README.md");
  sub.add_option("--interior-valences", opt->interior, "Allowed valences of interior hex edges (D), comma-separated")
      ->capture_default_str();
  sub.add_option("--boundary-valences", opt->boundary, "Allowed valences of boundary hex edges (B), comma-separated")
      ->capture_default_str();
  sub.add_option("--max-hexahedra", opt->bounds.max_hexahedra,
                 "At most this many hexahedra at a boundary vertex (H; max " +
                     std::to_string(hexable::enumerate::kMaxHexahedra) + ")")
      ->capture_default_str();
  sub.callback([opt] {
    namespace en = hexable::enumerate;
    hexable::cli::OutputPlan().folder(opt->out, "--out").folder(opt->svg, "--svg").check();
    opt->bounds.interior_valences = parse_valences(opt->interior, "interior");
    opt->bounds.boundary_valences = parse_valences(opt->boundary, "boundary");
    const auto interior = en::interior_types(opt->bounds);
    const auto boundary = en::boundary_types(opt->bounds);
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
