#include "core/common/text_file.h"

#include <fstream>
#include <sstream>

namespace cicerone {

Status writeTextFile(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Error{"cannot write " + path};
  out.write(contents.data(), std::streamsize(contents.size()));
  out.close();
  if (!out) return Error{"cannot write " + path};
  return Ok{};
}

Result<std::string> readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot read " + path};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{"cannot read " + path};
  return text.str();
}

}  // namespace cicerone
