#include "slamnav/common/MarkedSection.h"

#include <fstream>
#include <sstream>

#include "slamnav/common/AtomicFile.h"

namespace slamnav::common {

void replaceMarkedSection(const std::string& path, const std::string& name, const std::string& content) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::stringstream ss;
      ss << in.rdbuf();
      text = ss.str();
    }
  }
  const std::string begin = "<!-- BEGIN " + name + " -->", end = "<!-- END " + name + " -->";
  std::string block = begin + "\n" + content;
  if (block.back() != '\n') block += '\n';
  block += end;
  const auto b = text.find(begin);
  const auto e = b == std::string::npos ? std::string::npos : text.find(end, b);
  if (b != std::string::npos && e != std::string::npos) {
    text.replace(b, e + end.size() - b, block);
  } else {
    if (!text.empty() && text.back() != '\n') text += '\n';
    text += "\n" + block + "\n";
  }
  writeFileAtomically(path, text);
}

}  // namespace slamnav::common
