#include "convoy/common/data_files.h"

#include <filesystem>

namespace convoy {

std::string find_data_file(std::string_view relative) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path rel(relative);
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path bin = exe.parent_path();
    for (const fs::path& p :
         {bin / ".." / "share" / "convoy-dds" / rel, bin / ".." / ".." / rel, bin / ".." / rel}) {
      if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec).string();
    }
  }
  return std::string(relative);
}

}  // namespace convoy
