// docs/group.md documents the numbering; this test keeps the page and the library in step.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/group/octahedral.h"

TEST(GroupDocs, TableMatchesLibrary) {
  std::ifstream in(std::string(HEXABLE_DATA_DIR) + "/../docs/group.md");
  ASSERT_TRUE(in) << "docs/group.md not found";
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.rfind("| ", 0) != 0 || !std::isdigit(static_cast<unsigned char>(line[2]))) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, '|')) cells.push_back(cell);
    ASSERT_GE(cells.size(), 8u) << line;
    const hexable::Oct g = hexable::Oct::from_id(std::stoi(cells[1]));
    std::string matrix;
    for (const auto& row : g.matrix())
      for (int v : row) matrix += std::to_string(v) + " ";
    std::string documented;
    for (char c : cells[2])
      if (c != '`' && c != ';') documented += c;
    std::stringstream ds(documented);
    std::string tok, flat;
    while (ds >> tok) flat += tok + " ";
    EXPECT_EQ(flat, matrix) << "matrix of " << g.name();
    EXPECT_NE(cells[4].find(hexable::class_name(g.cls())), std::string::npos) << g.name();
    const auto& a = g.axis();
    const std::string axis =
        "(" + std::to_string(a[0]) + "," + std::to_string(a[1]) + "," + std::to_string(a[2]) + ")";
    EXPECT_NE(cells[5].find(axis), std::string::npos) << g.name();
    EXPECT_EQ(std::stoi(cells[6]), g.angle_deg()) << g.name();
    EXPECT_NE(cells[7].find(g.admissible() ? "admissible" : "compound"), std::string::npos);
    ++rows;
  }
  EXPECT_EQ(rows, 24);
}
