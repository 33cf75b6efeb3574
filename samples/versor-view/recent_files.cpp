#include "recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>

namespace {

constexpr size_t kKept = 10;

std::filesystem::path list_file() {
  if (const char* config = std::getenv("XDG_CONFIG_HOME"); config && *config)
    return std::filesystem::path(config) / "versor" / "recent-files";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".config" / "versor" / "recent-files";
  return {};
}

}  // namespace

std::vector<std::string> read_recent_files() {
  std::vector<std::string> recent;
  const std::filesystem::path file = list_file();
  if (file.empty()) return recent;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line) && recent.size() < kKept;)
    if (!line.empty()) recent.push_back(line);
  return recent;
}

void remember_recent_file(std::vector<std::string>& recent, const std::filesystem::path& file) {
  std::error_code error;
  const std::string path = std::filesystem::absolute(file, error).string();
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > kKept) recent.resize(kKept);
  const std::filesystem::path list = list_file();
  if (list.empty()) return;
  std::filesystem::create_directories(list.parent_path(), error);
  std::ofstream out(list);
  for (const std::string& r : recent) out << r << "\n";
}
