#include "layer_check.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <functional>
#include <regex>
#include <stdexcept>
#include <string_view>

namespace fs = std::filesystem;

namespace camanim::testing {

namespace {

// Third-party headers by the name the table gives their library. GLM and
// nlohmann/json_fwd.hpp are vocabulary headers, allowed everywhere.
struct Library {
  std::string_view name;
  std::string_view header_prefix;
};
constexpr std::array<Library, 6> kLibraries{{
    {"OpenImageIO", "OpenImageIO/"},
    {"tinygltf", "tiny_gltf.h"},
    {"Embree", "embree3/"},
    {"TBB", "tbb/"},
    {"CLI11", "CLI/"},
    {"nlohmann-json", "nlohmann/json.hpp"},
}};

std::vector<std::string> split_cells(const std::string& row) {
  std::vector<std::string> cells;
  std::size_t begin = row.find('|');
  while (begin != std::string::npos) {
    const std::size_t end = row.find('|', begin + 1);
    if (end == std::string::npos) break;
    cells.push_back(row.substr(begin + 1, end - begin - 1));
    begin = end;
  }
  return cells;
}

std::set<std::string> backticked(const std::string& cell) {
  std::set<std::string> names;
  static const std::regex word("`([a-z_]+)`");
  for (std::sregex_iterator it(cell.begin(), cell.end(), word), end; it != end; ++it) names.insert((*it)[1]);
  return names;
}

std::set<std::string> listed(const std::string& cell) {
  std::set<std::string> names;
  std::string name;
  for (const char c : cell + ",") {
    if (c == ',') {
      const auto first = name.find_first_not_of(' ');
      if (first != std::string::npos) {
        name = name.substr(first, name.find_last_not_of(' ') - first + 1);
        if (name != "—" && name != "-") names.insert(name);
      }
      name.clear();
    } else {
      name += c;
    }
  }
  return names;
}

struct Include {
  int line = 0;
  std::string target;  // the text between the quotes or brackets
  bool angled = false;
};

std::vector<Include> includes_of(const fs::path& file) {
  std::vector<Include> found;
  std::ifstream in(file);
  static const std::regex directive(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    std::smatch match;
    if (std::regex_search(text, match, directive)) found.push_back({line, match[2], match[1] == "<"});
  }
  return found;
}

// "camanim/render/x.hpp" -> "render"; "app/commands.hpp" -> "app"; otherwise "".
std::string module_of_include(const std::string& target) {
  if (target.rfind("camanim/", 0) == 0) {
    const std::size_t slash = target.find('/', 8);
    return slash == std::string::npos ? "" : target.substr(8, slash - 8);
  }
  if (target.rfind("app/", 0) == 0) return "app";
  return "";
}

std::string library_of(const std::string& target) {
  for (const Library& library : kLibraries)
    if (target.rfind(library.header_prefix, 0) == 0) return std::string(library.name);
  return "";
}

std::string joined(const std::set<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "nothing" : text;
}

struct SourceFile {
  fs::path relative;  // to the source root
  std::string module;
  std::vector<Include> includes;
};

std::vector<SourceFile> source_files(const fs::path& root) {
  std::vector<SourceFile> files;
  const auto scan = [&](const fs::path& folder, const std::function<std::string(const fs::path&)>& module_of) {
    if (!fs::is_directory(folder)) return;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      const fs::path& file = entry.path();
      if (!entry.is_regular_file() || (file.extension() != ".cpp" && file.extension() != ".hpp")) continue;
      const fs::path relative = fs::relative(file, root);
      files.push_back({relative, module_of(relative), includes_of(file)});
    }
  };
  scan(root / "camanim", [](const fs::path& relative) { return (*std::next(relative.begin())).string(); });
  scan(root / "app", [](const fs::path&) { return std::string("app"); });
  std::sort(files.begin(), files.end(), [](const SourceFile& a, const SourceFile& b) { return a.relative < b.relative; });
  return files;
}

void check_table_is_acyclic(const std::map<std::string, ModuleRule>& table, std::vector<std::string>& problems) {
  std::map<std::string, int> state;  // 0 unvisited, 1 on the stack, 2 done
  std::vector<std::string> stack;
  const std::function<void(const std::string&)> visit = [&](const std::string& module) {
    state[module] = 1;
    stack.push_back(module);
    const auto rule = table.find(module);
    if (rule != table.end())
      for (const std::string& next : rule->second.may_include) {
        if (state[next] == 1) {
          std::string cycle;
          for (auto it = std::find(stack.begin(), stack.end(), next); it != stack.end(); ++it) cycle += *it + " -> ";
          problems.push_back("docs/architecture.md: the module table has a cycle: " + cycle + next);
        } else if (state[next] == 0) {
          visit(next);
        }
      }
    stack.pop_back();
    state[module] = 2;
  };
  for (const auto& [module, rule] : table)
    if (state[module] == 0) visit(module);
}

}  // namespace

std::map<std::string, ModuleRule> read_module_table(const fs::path& architecture_doc) {
  std::ifstream in(architecture_doc);
  if (!in) throw std::runtime_error(architecture_doc.string() + ": cannot open");
  std::map<std::string, ModuleRule> table;
  bool in_section = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Modules and their dependencies";
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> cells = split_cells(line);
    if (cells.size() != 4) continue;
    const std::set<std::string> module = backticked(cells[0]);
    if (module.size() != 1) continue;
    table[*module.begin()] = {backticked(cells[2]), listed(cells[3])};
  }
  if (table.empty()) throw std::runtime_error(architecture_doc.string() + ": no module table");
  return table;
}

std::vector<std::string> check_layers(const fs::path& source_root, const std::map<std::string, ModuleRule>& table) {
  std::vector<std::string> problems;
  check_table_is_acyclic(table, problems);
  for (const auto& [module, rule] : table)
    for (const std::string& other : rule.may_include)
      if (!table.count(other))
        problems.push_back("docs/architecture.md: " + module + " may include '" + other + "', which is not in the table");

  const std::vector<SourceFile> files = source_files(source_root);
  std::set<std::string> seen_modules;
  for (const SourceFile& file : files) seen_modules.insert(file.module);
  for (const std::string& module : seen_modules)
    if (!table.count(module))
      problems.push_back(module + ": a module folder missing from the table in docs/architecture.md");

  // Headers that bring a third-party library with them must stay inside their module.
  std::map<std::string, std::string> header_library;  // "camanim/scene/gltf_context.hpp" -> "tinygltf"
  for (const SourceFile& file : files) {
    if (file.relative.extension() != ".hpp") continue;
    for (const Include& include : file.includes)
      if (include.angled && !library_of(include.target).empty()) header_library[file.relative.generic_string()] = library_of(include.target);
  }

  for (const SourceFile& file : files) {
    const auto rule = table.find(file.module);
    if (rule == table.end()) continue;
    const std::string where = file.relative.generic_string();
    for (const Include& include : file.includes) {
      const std::string location = where + ":" + std::to_string(include.line) + ": ";
      if (include.angled) {
        const std::string library = library_of(include.target);
        if (!library.empty() && !rule->second.third_party.count(library))
          problems.push_back(location + "includes <" + include.target + "> (" + library + "), but " + file.module +
                             " may use only: " + joined(rule->second.third_party));
        continue;
      }
      const std::string target_module = module_of_include(include.target);
      if (target_module.empty() || target_module == file.module) continue;
      if (!rule->second.may_include.count(target_module))
        problems.push_back(location + "includes " + include.target + ", but " + file.module +
                           " may include only: " + joined(rule->second.may_include));
      else if (const auto carried = header_library.find(include.target); carried != header_library.end())
        problems.push_back(location + "includes " + include.target + ", which brings " + carried->second +
                           " out of its module " + target_module);
    }
  }
  return problems;
}

}  // namespace camanim::testing
