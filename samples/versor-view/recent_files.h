// The viewer's recent files: the last ten opened, newest first, kept in
// $XDG_CONFIG_HOME/versor/recent-files (else ~/.config/versor/recent-files), one path a line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

// The list as last written; empty when there is none or it cannot be read.
std::vector<std::string> read_recent_files();
// Puts `file` first in `recent` (once) and writes the list; a list that cannot be written is
// kept in memory only.
void remember_recent_file(std::vector<std::string>& recent, const std::filesystem::path& file);
