// Whole-file text I/O: read, and write-then-rename.
#include "keepaway_agent/file_text.hpp"

#include <fstream>
#include <sstream>

#include "keepaway_agent/policy_file.hpp"

namespace keepaway {

std::string read_file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PolicyFileError(path.string(), "cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw PolicyFileError(path.string(), "read error");
  return text.str();
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  const std::string source = path.string();
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw PolicyFileError(source, "cannot open " + tmp.string() + " for writing");
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw PolicyFileError(source, "write error");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw PolicyFileError(source, "cannot rename the temporary file into place");
  }
}

}  // namespace keepaway
