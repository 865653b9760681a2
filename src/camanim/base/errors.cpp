#include "camanim/base/errors.hpp"

namespace camanim {

std::string located_message(const std::string& file, const std::string& item,
                            const std::string& problem) {
  std::string message;
  if (!file.empty()) message += file + ": ";
  if (!item.empty()) message += item + ": ";
  return message + problem;
}

}  // namespace camanim
