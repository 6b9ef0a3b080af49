// Every line of every real rcssserver transcript decodes with zero errors; client commands parse as s-expressions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

#include "rcss_client/protocol/decoder.hpp"

namespace rcss::protocol {
namespace {

namespace fs = std::filesystem;

struct FileCounts {
  int decoded = 0;   // server lines decoded
  int commands = 0;  // client lines parsed
  int errors = 0;
  std::map<std::string, int> by_kind;
};

/// Splits a proxy line "< 12 (see ...)" into direction and message; false when the line has another form.
bool split_proxy(const std::string& line, char& dir, std::string_view& msg) {
  if (line.size() < 4 || (line[0] != '<' && line[0] != '>') || line[1] != ' ') return false;
  const auto sp = line.find(' ', 2);
  if (sp == std::string::npos) return false;
  dir = line[0];
  msg = std::string_view(line).substr(sp + 1);
  return true;
}

TEST(Transcripts, EveryLineDecodes) {
  const fs::path root = fs::path(KA_TEST_DATA_DIR) / "transcripts";
  ASSERT_TRUE(fs::is_directory(root)) << root;
  MessageDecoder decoder;
  SParser parser;
  SDocument doc;
  Message msg;
  int total_lines = 0, total_files = 0;
  std::map<std::string, FileCounts> per_file;
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".txt") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& path : files) {
    const std::string rel = fs::relative(path, root).string();
    const bool sent = path.filename().string().ends_with("_sent.txt");
    const bool proxy = path.filename().string().ends_with("_proxy.txt");
    FileCounts& counts = per_file[rel];
    std::ifstream in(path);
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line.empty()) continue;
      ++total_lines;
      std::string_view text = line;
      bool is_command = sent;
      if (sent) {
        const auto tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << rel << ":" << line_no;
        text = std::string_view(line).substr(tab + 1);
      } else if (proxy) {
        char dir = 0;
        ASSERT_TRUE(split_proxy(line, dir, text)) << rel << ":" << line_no;
        is_command = dir == '>';
      }
      if (is_command) {
        ++counts.commands;
        if (auto err = parser.parse(text, doc)) {
          ++counts.errors;
          ADD_FAILURE() << rel << ":" << line_no << ": " << err->to_string();
        }
        continue;
      }
      ++counts.decoded;
      if (auto err = decoder.decode(text, msg)) {
        ++counts.errors;
        if (counts.errors <= 5) ADD_FAILURE() << rel << ":" << line_no << ": " << err->to_string();
        continue;
      }
      ++counts.by_kind[std::string(message_name(msg))];
    }
    ++total_files;
    EXPECT_EQ(counts.errors, 0) << rel;
  }
  for (const auto& [rel, c] : per_file) {
    std::cout << "  " << rel << ": " << c.decoded << " decoded, " << c.commands << " commands parsed, " << c.errors
              << " errors (";
    bool first = true;
    for (const auto& [kind, n] : c.by_kind) {
      std::cout << (first ? "" : " ") << kind << "=" << n;
      first = false;
    }
    std::cout << ")\n";
  }
  std::cout << "  total: " << total_files << " files, " << total_lines << " lines\n";
  EXPECT_GE(total_files, 40);
  EXPECT_GT(total_lines, 90000);
}

}  // namespace
}  // namespace rcss::protocol
