#include "file_loader.h"

#include <exception>

#include "versor/error.h"

FileLoader::~FileLoader() {
  if (worker_.joinable()) worker_.join();
}

void FileLoader::start(const std::filesystem::path& file, const ViewingChoices& choices) {
  if (worker_.joinable()) worker_.join();
  file_ = file;
  busy_ = true;
  done_ = false;
  primitives_done_ = 0;
  primitives_ = 0;
  result_.reset();
  error_.clear();
  worker_ = std::thread([this, choices] {
    try {
      result_ = open_for_viewing(file_, choices, [this](size_t done, size_t total) {
        primitives_ = total;
        primitives_done_ = done;
      });
    } catch (const std::exception& e) {
      // A versor::Error names the file; anything else is still a message, never a crash.
      error_ = dynamic_cast<const versor::Error*>(&e)
                   ? std::string(e.what())
                   : file_.string() + ": unexpected error: " + e.what();
    }
    done_ = true;
  });
}

float FileLoader::progress() const {
  const size_t total = primitives_;
  return total ? float(primitives_done_) / float(total) : 0.0f;
}

ViewedFile FileLoader::take() {
  worker_.join();
  busy_ = false;
  if (!error_.empty()) throw versor::Error(error_);
  return std::move(*result_);
}
