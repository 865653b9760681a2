// The include rules of docs/architecture.md, checked on a source tree: the
// module table is parsed from the document itself, so the document stays true.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace camanim::testing {

struct ModuleRule {
  std::set<std::string> may_include;  // camanim modules
  std::set<std::string> third_party;  // library names as the table writes them
};

// The "| `module` | owns | may include | third-party |" rows after the heading
// "## Modules and their dependencies". Throws std::runtime_error when there is no table.
std::map<std::string, ModuleRule> read_module_table(const std::filesystem::path& architecture_doc);

// Every violation under `source_root` (the folder holding camanim/ and app/),
// one line each, starting with the file (relative to source_root) and line:
//   camanim/image/x.cpp:3: includes camanim/render/... but image may include only: base
// Also reports cycles in the table, module folders missing from it, and
// third-party headers outside the modules allowed to use them.
std::vector<std::string> check_layers(const std::filesystem::path& source_root,
                                      const std::map<std::string, ModuleRule>& table);

}  // namespace camanim::testing
