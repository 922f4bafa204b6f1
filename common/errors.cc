#include "common/errors.h"

namespace hv {

std::string located(const std::string& file, int line, const std::string& what) {
  std::string s;
  s.reserve(file.size() + what.size() + 16);
  s.append(file).append(":").append(std::to_string(line)).append(": ").append(what);
  return s;
}

}  // namespace hv
