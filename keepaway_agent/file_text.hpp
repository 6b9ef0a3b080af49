// Whole-file text I/O for the agents' JSON files (policies, Sarsa weights): read, and write through a temporary
// file renamed into place, so a reader never sees half a file. Errors are PolicyFileErrors naming the file. And the
// check every program makes of its output paths before it starts work.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace keepaway {

/// The file's bytes; throws PolicyFileError when it cannot be opened or read.
std::string read_file_text(const std::filesystem::path& path);
/// Writes `text` to `path`.tmp and renames it to `path`; throws PolicyFileError on any failure (nothing is left).
void write_file_atomically(const std::filesystem::path& path, std::string_view text);
/// Throws std::invalid_argument "`flag` `path`: ..." unless `path` can be written: its folder exists and is
/// writable, and it is not a folder or a read-only file. Programs call it for every output before any work, so a
/// bad output path exits 2 without side effects (the README's exit codes).
void require_writable(const std::filesystem::path& path, const std::string& flag);

}  // namespace keepaway
