#include "core/repair/io/meshability_json.h"

namespace hexable {

nlohmann::ordered_json meshability_counts_json(const MeshabilityCounts& c) {
  return {{"non_meshable_edges", c.non_meshable_edges},
          {"non_meshable_vertices", c.non_meshable_vertices},
          {"zipper_nodes", c.zipper_nodes},
          {"compound_edges", c.compound_edges},
          {"polar_wedges", c.polar_wedges},
          {"feature_polar_sectors", c.feature_polar_sectors}};
}

std::string meshability_counts_line(const MeshabilityCounts& c) {
  return std::to_string(c.non_meshable_edges) + " non-meshable edges, " + std::to_string(c.non_meshable_vertices) +
         " non-meshable vertices, " + std::to_string(c.zipper_nodes) + " zipper nodes, " +
         std::to_string(c.compound_edges) + " compound edges";
}

bool locally_meshable(const MeshabilityCounts& c) { return c == MeshabilityCounts{}; }

}  // namespace hexable
