// `hexable group`: the 24 elements of the chiral octahedral group as a table or JSON.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/group/octahedral.h"
#include "tools/command.h"
#include "tools/conventions.h"

namespace {

nlohmann::ordered_json group_json() {
  using hexable::Oct;
  nlohmann::ordered_json elements = nlohmann::ordered_json::array(), mult = nlohmann::ordered_json::array();
  for (int i = 0; i < Oct::order; ++i) {
    const Oct g = Oct::from_id(i);
    elements.push_back({{"id", i},
                        {"matrix", g.matrix()},
                        {"quaternion", g.quaternion()},
                        {"class", hexable::class_name(g.cls())},
                        {"admissible", g.admissible()},
                        {"axis", g.axis()},
                        {"angle_deg", g.angle_deg()}});
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int j = 0; j < Oct::order; ++j) row.push_back((g * Oct::from_id(j)).id());
    mult.push_back(row);
  }
  nlohmann::ordered_json j = hexable::cli::report_head("group");
  j["elements"] = elements;
  j["multiplication"] = mult;
  return j;
}

void print_table() {
  using hexable::Oct;
  std::printf("%3s  %-26s %-30s %-10s %-10s %s\n", "id", "matrix (rows)", "quaternion [w,x,y,z]",
              "class", "axis", "angle");
  for (int i = 0; i < Oct::order; ++i) {
    const Oct g = Oct::from_id(i);
    const auto& m = g.matrix();
    const auto& q = g.quaternion();
    char mat[64], quat[64], axis[32];
    std::snprintf(mat, sizeof mat, "%2d%2d%2d|%2d%2d%2d|%2d%2d%2d", m[0][0], m[0][1], m[0][2],
                  m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
    std::snprintf(quat, sizeof quat, "[%6.3f %6.3f %6.3f %6.3f]", q[0], q[1], q[2], q[3]);
    std::snprintf(axis, sizeof axis, "(%d,%d,%d)", g.axis()[0], g.axis()[1], g.axis()[2]);
    std::string kind = g.admissible() ? "admissible" : "compound";
    if (g.admissible() && !g.is_identity())
      kind += " " + std::string("xyz").substr(g.frame_axis(), 1) + " " +
              std::to_string(g.quarter_turns()) + "q";
    std::printf("%3d  %-26s %-30s %-10s %-10s %3d  %s\n", i, mat, quat,
                hexable::class_name(g.cls()), axis, g.angle_deg(), kind.c_str());
  }
}

}  // namespace

HEXABLE_COMMAND(group, "Print the chiral octahedral group: matrices, quaternions, classes, table") {
  auto json = std::make_shared<bool>(false);
  sub.add_flag("--json", *json, "Print JSON: {elements: [...], multiplication: 24x24 ids}");
  sub.callback([json] {
    if (*json)
      std::cout << group_json().dump() << "\n";
    else
      print_table();
  });
}
