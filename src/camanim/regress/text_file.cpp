#include "camanim/regress/text_file.hpp"

#include <atomic>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "camanim/base/errors.hpp"

namespace camanim {
namespace fs = std::filesystem;

void write_text_file(const fs::path& file, std::string_view contents) {
  static std::atomic<unsigned> counter{0};
  std::error_code error;
  if (!file.parent_path().empty()) {
    fs::create_directories(file.parent_path(), error);
    if (error) throw OutputError(located_message(file.parent_path().string(), "", "cannot create folder: " + error.message()));
  }
  const fs::path temporary = file.parent_path() / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                                                   "-" + std::to_string(counter++));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) {
      fs::remove(temporary, error);
      throw OutputError(located_message(file.string(), "", "cannot write file"));
    }
  }
  fs::rename(temporary, file, error);
  if (error) {
    const std::string problem = error.message();
    fs::remove(temporary, error);
    throw OutputError(located_message(file.string(), "", "cannot write file: " + problem));
  }
}

std::string read_text_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(located_message(file.string(), "", "cannot open"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace camanim
