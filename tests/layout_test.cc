// The source tree's layering: no #include cycle between files, and each library includes only
// the libraries below it (each folder's README says what it may depend on).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/files.h"

namespace codi {
namespace {

namespace fs = std::filesystem;

// The project's libraries from the bottom up, with the files of each (a path prefix; the
// longest prefix that matches wins) and what each may include besides itself.
struct Library {
  const char* name;
  std::vector<const char*> prefixes;
  std::vector<const char*> uses;
};

const std::vector<Library>& Libraries() {
  static const std::vector<Library> kLibraries = {
      {"codi_common", {"common/"}, {}},
      {"codi_format", {"format/"}, {"codi_common"}},
      {"codi_rule", {"sim/reference_rule"}, {"codi_common", "codi_format"}},
      {"codi_engines", {"sim/"}, {"codi_common", "codi_format", "codi_rule", "codi_engine_types"}},
      {"codi_verilator",
       {"sim/verilator_engine"},
       {"codi_common", "codi_format", "codi_engines", "codi_engine_types"}},
      {"codi_engine_factory",
       {"sim/engine_factory"},
       {"codi_common", "codi_format", "codi_engines", "codi_verilator", "codi_engine_types"}},
      {"codi_robot", {"robot/"}, {"codi_common"}},
      {"codi_analysis", {"analysis/"}, {"codi_common", "codi_format", "codi_rule"}},
      {"codi_io", {"host/io/"}, {"codi_common", "codi_format", "codi_robot"}},
      {"codi_ranks", {"host/mpi/"}, {"codi_common"}},
      {"codi_regress",
       {"host/regress/"},
       {"codi_common", "codi_format", "codi_rule", "codi_engines", "codi_engine_factory",
        "codi_engine_types"}},
      {"codi_params",
       {"host/ga/evolve_options", "host/ga/run_setup"},
       {"codi_common", "codi_format", "codi_robot", "codi_io", "codi_engine_types"}},
      {"codi_engine_types", {"sim/engine_types"}, {"codi_common", "codi_format"}},
      {"codi_episode",
       {"host/episode/"},
       {"codi_common", "codi_format", "codi_engines", "codi_engine_factory", "codi_robot",
        "codi_io", "codi_engine_types", "codi_ranks"}},
      {"codi_ga",
       {"host/ga/"},
       {"codi_common", "codi_format", "codi_engines", "codi_engine_factory", "codi_robot",
        "codi_io", "codi_params", "codi_episode", "codi_engine_types", "codi_ranks"}},
      {"codi_args",
       {"host/cli/cli", "host/cli/options"},
       {"codi_common", "codi_format", "codi_robot", "codi_io", "codi_params", "codi_engine_types",
        "codi_ranks"}},
      {"codi_cli",
       {"host/cli/"},
       {"codi_common", "codi_format", "codi_engines", "codi_engine_factory", "codi_robot",
        "codi_analysis", "codi_io", "codi_params", "codi_episode", "codi_ga", "codi_args",
        "codi_engine_types", "codi_ranks", "codi_regress"}},
      // The platform runs no engine of sim/: the I/O mapping and the robot only.
      {"codi_platform",
       {"platform/"},
       {"codi_common", "codi_format", "codi_robot", "codi_io", "codi_engine_types"}},
      // Nor does its program: its options are the run's parameters.
      {"codi_sc",
       {"platform/codi_sc"},
       {"codi_common", "codi_format", "codi_robot", "codi_io", "codi_params", "codi_args",
        "codi_platform", "codi_engine_types", "codi_ranks"}},
  };
  return kLibraries;
}

// The library of a source path (relative to the tree), or "" for tests and benchmarks.
std::string LibraryOf(const std::string& path) {
  std::string best;
  std::size_t best_len = 0;
  for (const Library& lib : Libraries()) {
    for (const char* prefix : lib.prefixes) {
      const std::string p = prefix;
      if (path.compare(0, p.size(), p) == 0 && p.size() > best_len) {
        best = lib.name;
        best_len = p.size();
      }
    }
  }
  return best;
}

// A file's unit: its path without the extension, so that x.h and x.cc are one node.
std::string UnitOf(const std::string& path) { return path.substr(0, path.rfind('.')); }

struct Tree {
  std::map<std::string, std::vector<std::string>> includes;  // file -> project files included
  std::set<std::string> models;  // files that include the generated Verilator models
};

Tree ReadTree() {
  Tree tree;
  const fs::path root = CODI_SOURCE_DIR;
  for (const char* dir :
       {"common", "format", "sim", "robot", "analysis", "host", "platform", "tests", "bench"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cc") continue;
      const std::string rel = fs::relative(entry.path(), root).generic_string();
      std::vector<std::string>& out = tree.includes[rel];
      const std::string text = ReadTextFile(entry.path().string());
      std::size_t at = 0;
      while ((at = text.find("#include \"", at)) != std::string::npos) {
        at += 10;
        const std::size_t end = text.find('"', at);
        const std::string inc = text.substr(at, end - at);
        // Generated at build time: the Verilator models.
        if (inc.size() > 4 && inc.compare(inc.size() - 4, 4, ".inc") == 0) {
          tree.models.insert(rel);
        } else {
          out.push_back(inc);
        }
      }
    }
  }
  return tree;
}

TEST(Layout, EveryProjectIncludeNamesAFileOfTheTree) {
  const Tree tree = ReadTree();
  ASSERT_GT(tree.includes.size(), 40u);
  for (const auto& [file, incs] : tree.includes) {
    for (const std::string& inc : incs)
      EXPECT_TRUE(tree.includes.count(inc)) << file << ": " << inc;
  }
}

using Graph = std::map<std::string, std::set<std::string>>;

// One cycle of the graph as "a -> b -> a", or "" when it has none (depth-first search: a node
// met again while still on the path closes a cycle).
std::string FindCycle(const Graph& graph) {
  std::map<std::string, int> state;  // 1 on the path, 2 done
  std::vector<std::string> path;
  std::string cycle;
  std::function<void(const std::string&)> visit = [&](const std::string& u) {
    state[u] = 1;
    path.push_back(u);
    auto it = graph.find(u);
    if (it != graph.end()) {
      for (const std::string& v : it->second) {
        if (!cycle.empty()) break;
        if (state[v] == 1) {
          for (auto p = std::find(path.begin(), path.end(), v); p != path.end(); ++p) {
            cycle += *p + " -> ";
          }
          cycle += v;
        } else if (state[v] == 0) {
          visit(v);
        }
      }
    }
    path.pop_back();
    state[u] = 2;
  };
  for (const auto& [u, deps] : graph) {
    if (cycle.empty() && state[u] == 0) visit(u);
  }
  return cycle;
}

TEST(Layout, FindCycleFindsOneAndOnlyOne) {
  EXPECT_EQ(FindCycle({{"a", {"b"}}, {"b", {"c"}}, {"c", {}}}), "");
  EXPECT_EQ(FindCycle({{"a", {"b"}}, {"b", {"c"}}, {"c", {"a"}}}), "a -> b -> c -> a");
  EXPECT_EQ(FindCycle({{"a", {"b", "c"}}, {"b", {"c"}}, {"c", {}}}), "");
}

TEST(Layout, NoIncludeCycleBetweenFiles) {
  const Tree tree = ReadTree();
  Graph graph;  // unit -> units it includes
  for (const auto& [file, incs] : tree.includes) {
    std::set<std::string>& out = graph[UnitOf(file)];
    for (const std::string& inc : incs) {
      if (UnitOf(inc) != UnitOf(file)) out.insert(UnitOf(inc));
    }
  }
  EXPECT_EQ(FindCycle(graph), "") << "include cycle";
}

TEST(Layout, LibrariesIncludeOnlyTheLibrariesBelowThem) {
  const Tree tree = ReadTree();
  std::map<std::string, std::set<std::string>> allowed;
  for (const Library& lib : Libraries()) allowed[lib.name] = {lib.uses.begin(), lib.uses.end()};
  int checked = 0;
  for (const auto& [file, incs] : tree.includes) {
    const std::string from = LibraryOf(file);
    if (from.empty()) continue;  // tests and benchmarks may use anything
    for (const std::string& inc : incs) {
      const std::string to = LibraryOf(inc);
      ++checked;
      if (to == from) continue;
      EXPECT_TRUE(allowed[from].count(to))
          << file << " (" << from << ") includes " << inc << " (" << to << ")";
    }
  }
  EXPECT_GT(checked, 50);
}

// Verilator's headers stay in one file per program: the engine and the platform's target.
TEST(Layout, OnlyTheEngineAndThePlatformTargetIncludeVerilatedModels) {
  const Tree tree = ReadTree();
  EXPECT_EQ(tree.models,
            (std::set<std::string>{"platform/machine_target.cc", "sim/verilator_engine.cc"}));
  const std::string runtime = std::string("#include <") + "verilated";
  for (const auto& [file, incs] : tree.includes) {
    const std::string text = ReadTextFile(std::string(CODI_SOURCE_DIR) + "/" + file);
    if (text.find(runtime) != std::string::npos) {
      EXPECT_EQ(file, "sim/verilator_engine.cc");
    }
  }
}

TEST(Layout, TheLibraryTableSeesAViolation) {
  // The check above is only as good as the mapping: a robot file including an engine header
  // must be a violation, and a format file including common must not.
  EXPECT_EQ(LibraryOf("robot/world.cc"), "codi_robot");
  EXPECT_EQ(LibraryOf("sim/engine.h"), "codi_engines");
  EXPECT_EQ(LibraryOf("sim/reference_rule.h"), "codi_rule");
  EXPECT_EQ(LibraryOf("sim/verilator_engine.cc"), "codi_verilator");
  EXPECT_EQ(LibraryOf("host/ga/evolution.h"), "codi_ga");
  EXPECT_EQ(LibraryOf("host/io/controller_io.h"), "codi_io");
  EXPECT_EQ(LibraryOf("host/episode/episode.h"), "codi_episode");
  EXPECT_EQ(LibraryOf("host/cli/run_command.cc"), "codi_cli");
  EXPECT_EQ(LibraryOf("platform/machine_target.cc"), "codi_platform");
  EXPECT_EQ(LibraryOf("tests/x.cc"), "");
  const Library& robot =
      *std::find_if(Libraries().begin(), Libraries().end(),
                    [](const Library& l) { return std::string(l.name) == "codi_robot"; });
  EXPECT_EQ(LibraryOf("analysis/network.cc"), "codi_analysis");
  ASSERT_STREQ(robot.name, "codi_robot");
  EXPECT_EQ(std::count_if(robot.uses.begin(), robot.uses.end(),
                          [](const char* u) { return std::string(u) == "codi_engines"; }),
            0);
}

}  // namespace
}  // namespace codi
