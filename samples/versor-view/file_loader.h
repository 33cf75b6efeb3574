// Reads a file for viewing on a worker thread (open_for_viewing), so that the window keeps
// drawing the previous scene meanwhile; its progress is the primitives processed so far.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>

#include "viewed_file.h"

class FileLoader {
 public:
  FileLoader() = default;
  ~FileLoader();
  FileLoader(const FileLoader&) = delete;
  FileLoader& operator=(const FileLoader&) = delete;

  // Starts reading `file`. Precondition: !busy().
  void start(const std::filesystem::path& file, const ViewingChoices& choices);
  // Started and not yet taken.
  bool busy() const { return busy_; }
  // The worker is done: take() returns at once.
  bool finished() const { return busy_ && done_; }
  // 0 to 1: the share of the file's primitives processed.
  float progress() const;
  const std::filesystem::path& file() const { return file_; }
  // Waits for the worker and returns what it read, or throws its versor::Error. Leaves the
  // loader idle. Precondition: busy().
  ViewedFile take();

 private:
  std::thread worker_;
  std::atomic<bool> done_{false};
  std::atomic<size_t> primitives_done_{0}, primitives_{0};
  std::optional<ViewedFile> result_;
  std::string error_;
  std::filesystem::path file_;
  bool busy_ = false;
};
