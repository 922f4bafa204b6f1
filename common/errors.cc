#include "common/errors.h"

namespace hv {

std::string echo(const std::string& value, size_t max) {
  if (value.size() <= max) return value;
  const size_t keep = max > 40 ? max - 30 : max / 2;
  return value.substr(0, keep) + "... (" + std::to_string(value.size()) + " characters)";
}

std::string located(const std::string& file, int line, const std::string& what) {
  std::string s;
  s.reserve(file.size() + what.size() + 16);
  s.append(file).append(":").append(std::to_string(line)).append(": ").append(what);
  return s;
}

}  // namespace hv
