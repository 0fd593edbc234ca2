#include "io/atomic_file.h"

#include <fstream>
#include <random>
#include <system_error>

#include "vcrf/error.h"

namespace vcrf {

void write_file_atomically(const std::filesystem::path& target, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::random_device rd;
  std::string name = target.filename().string();
  name.insert(0, 1, '.');
  name.append(".tmp").append(std::to_string(rd()));
  const fs::path tmp = dir / name;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write output file '" + target.string() + "' (cannot create a file in '" + dir.string() + "')");
    out << contents;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError("cannot write output file '" + target.string() + "' (write failed)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError("cannot write output file '" + target.string() + "': " + ec.message());
  }
}

}  // namespace vcrf
