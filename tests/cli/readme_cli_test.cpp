// Every command README.md shows runs: the `build/hexable` and `snakemake` lines of its ```sh
// blocks under "The command line" must be exactly the README column below, and each runs, in
// order, in one scratch folder (so later commands read what earlier ones wrote), as the run
// column says: the README's command itself where it is quick, else the same command on a small
// input (named in the column), the workflow as a dry run. Each must exit 0 within its limit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;

struct ReadmeCommand {
  std::string readme, run;  // run "" = the README's line as it stands
};

// In README order. Options in brackets run with the option given.
const std::vector<ReadmeCommand> kCommands = {
    {"build/hexable smooth data/fields/s02c_prism_repaired.vtk -o aligned.vtk", ""},
    {"build/hexable repair aligned.vtk -o repaired.vtk", ""},
    {"build/hexable check repaired.vtk", ""},
    {"build/hexable merge repaired.vtk --from-field -o merged.vtk", ""},
    {"build/hexable field merged.vtk", ""},
    {"build/hexable verify", "build/hexable verify --claim group_closure"},  // every claim: minutes
    {"build/hexable verify --list", ""},
    {"build/hexable verify --claim group_closure --seed 7 --json report.json", ""},
    {"build/hexable group [--json]", "build/hexable group --json"},
    {"build/hexable enumerate -o data/vertex_types --svg docs/vertex_types",
     "build/hexable enumerate -o tables --svg drawings"},  // not into the source tree
    {"build/hexable enumerate -o /tmp/t --interior-valences 3,4,5,6 --max-hexahedra 10",
     "build/hexable enumerate -o t --interior-valences 3,4,5,6 --max-hexahedra 10"},
    {"build/hexable hexmesh data/meshes/valence5_edge.ovm [--json] [--graph-out graph.vtk]",
     "build/hexable hexmesh data/meshes/valence5_edge.ovm --json --graph-out graph.vtk"},
    {"build/hexable hexgen --kind pillow --size 8 --seed 3 -o pillow.vtk", ""},
    {"build/hexable field data/meshes/valence5_edge_tets.vtk --random 3 [--json] [--graph-out g.vtk]",
     "build/hexable field data/meshes/valence5_edge_tets.vtk --random 3 --json --graph-out random_graph.vtk"},
    {"build/hexable hex2tet data/meshes/valence3_edge.vtk -o tets.vtk", ""},
    {"build/hexable mesh ball --cell-size 0.1 --seed 1 -o ball.vtk",
     "build/hexable mesh ball --cell-size 0.4 --seed 1 -o ball.vtk"},  // the repairs below on a small ball
    {"build/hexable merge data/meshes/valence5_edge.ovm --from-hex [--json] [-o field.vtk]",
     "build/hexable merge data/meshes/valence5_edge.ovm --from-hex --json -o field.vtk"},
    {"build/hexable merge data/meshes/valence5_edge.ovm --from-hex --write-graph g.json --write-libscof g.ovm", ""},
    {"build/hexable merge g.json [--json]", "build/hexable merge g.json --json"},
    {"build/hexable merge g.ovm [--json]", "build/hexable merge g.ovm --json"},
    {"build/hexable merge data/libscof/kuhn_cube.ovm --json", ""},
    {"build/hexable merge field.vtk --from-field --write-graph fg.json --write-libscof fg.ovm [--json]",
     "build/hexable merge field.vtk --from-field --write-graph fg.json --write-libscof fg.ovm --json"},
    {"build/hexable merge field.vtk --from-field --hint-source --json", ""},
    {"build/hexable repair ball.vtk --random 1 [--json] [-o repaired.vtk] [--no-tighten]",
     "build/hexable repair ball.vtk --random 1 --json -o repaired.vtk --no-tighten"},
    {"build/hexable smooth data/fields/s02c_prism_repaired.vtk -o aligned.vtk [--json]",
     "build/hexable smooth data/fields/s02c_prism_repaired.vtk -o aligned.vtk --json"},
    {"build/hexable repair data/fields/s02c_prism_repaired.vtk --aligned", ""},
    {"build/hexable check repaired.vtk [--json] [--graph-out g.vtk]",
     "build/hexable check repaired.vtk --json --graph-out check_graph.vtk"},
    {"build/hexable check field.vtk --one-ring [--vertices all|nodes|singular] [--json]",
     "build/hexable check field.vtk --one-ring --vertices nodes --json"},
    {"build/hexable repair ball.vtk --random 1 --one-ring [--json]",
     "build/hexable repair ball.vtk --random 1 --one-ring --vertices nodes --json"},
    {"build/hexable frames repaired.vtk -o reframed.vtk [--json]", "build/hexable frames repaired.vtk -o reframed.vtk --json"},
    {"build/hexable param field.vtk -o map.vtk [--json]", "build/hexable param field.vtk -o map.vtk --json"},
    {"build/hexable repair ball.vtk --random 1 --method llx12", ""},
    {"snakemake -s workflow/Snakefile --cores 2 --config meshes=data/hexme out=results",
     "snakemake -n -s workflow/Snakefile --cores 2 --config meshes=hexme out=results"},
    {"snakemake -s workflow/Snakefile --cores 2 --config hexme=HEXME_CHECKOUT select='n0*b_*' out=results",
     "snakemake -n -s workflow/Snakefile --cores 2 --config hexme=checkout select='s01c_*' out=results_checkout"},
    {"snakemake -s workflow/Snakefile --cores 2 stress", "snakemake -n -s workflow/Snakefile --cores 2 stress"},
};

// The command lines of the ```sh blocks in the section "The command line" of README.md.
std::vector<std::string> readme_commands(const fs::path& readme) {
  std::ifstream in(readme);
  std::vector<std::string> out;
  std::string line;
  bool section = false, block = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) section = line == "## The command line";
    if (!section) continue;
    if (line.rfind("```", 0) == 0) {
      block = line == "```sh";
      continue;
    }
    if (!block || !(line.rfind("build/hexable ", 0) == 0 || line.rfind("snakemake ", 0) == 0)) continue;
    const auto hash = line.find(" #");
    if (hash != std::string::npos) line.erase(hash);
    line.erase(line.find_last_not_of(' ') + 1);
    out.push_back(line);
  }
  return out;
}

TEST(ReadmeCli, Every_command_the_readme_shows_runs) {
  const fs::path source = fs::path(HEXABLE_DATA_DIR).parent_path();
  std::vector<std::string> listed;
  for (const ReadmeCommand& c : kCommands) listed.push_back(c.readme);
  ASSERT_EQ(readme_commands(source / "README.md"), listed);

  const fs::path dir = hexable::test::scratch_dir("readme");
  fs::create_directories(dir / "build");
  fs::create_symlink(HEXABLE_BINARY, dir / "build" / "hexable");
  fs::create_symlink(HEXABLE_DATA_DIR, dir / "data");
  fs::create_symlink(source / "workflow", dir / "workflow");
  fs::create_directories(dir / "hexme");
  fs::copy_file(std::string(HEXABLE_DATA_DIR) + "/meshes/valence5_edge_tets.vtk", dir / "hexme" / "s00_small.vtk");
  // A HexMe checkout's layout (meta/*.yaml naming the CAD in original/) for the dry run of the
  // gmsh rule: the recipe of data/hexme/ and an empty CAD file (a dry run reads no CAD).
  fs::create_directories(dir / "checkout" / "meta");
  fs::create_directories(dir / "checkout" / "original");
  fs::copy_file(std::string(HEXABLE_DATA_DIR) + "/hexme/meta/s01c_cube.yaml", dir / "checkout" / "meta" / "s01c_cube.yaml");
  int ran = 0;
  for (const ReadmeCommand& c : kCommands) {
    const std::string command = c.run.empty() ? c.readme : c.run;
    SCOPED_TRACE(command);
    const std::string cmd = "cd " + dir.string() + " && timeout 300 " + command + " >out.txt 2>err.txt </dev/null";
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(status, 0) << hexable::test::slurp(dir / "out.txt") << hexable::test::slurp(dir / "err.txt");
    ++ran;
  }
  EXPECT_EQ(ran, static_cast<int>(kCommands.size()));
  // What the pipeline wrote was read back by its last commands; the files are there.
  for (const char* f : {"aligned.vtk", "repaired.vtk", "merged.vtk", "g.json", "g.vtk", "fg.json", "tables/interior.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
}

}  // namespace
