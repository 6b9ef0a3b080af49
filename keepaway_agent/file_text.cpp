// Whole-file text I/O: read, and write-then-rename.
#include "keepaway_agent/file_text.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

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

void require_writable(const std::filesystem::path& path, const std::string& flag) {
  namespace fs = std::filesystem;
  const std::string where = flag + " " + path.string() + ": ";
  if (path.empty()) throw std::invalid_argument(flag + ": empty path");
  std::error_code ec;
  const fs::path folder = fs::absolute(path, ec).parent_path();
  if (ec || !fs::is_directory(folder, ec)) throw std::invalid_argument(where + "no folder " + folder.string());
  if (fs::is_directory(path, ec)) throw std::invalid_argument(where + "is a folder");
  if (fs::exists(path, ec) ? ::access(path.c_str(), W_OK) != 0 : ::access(folder.c_str(), W_OK) != 0) {
    throw std::invalid_argument(where + "not writable");
  }
}

}  // namespace keepaway
