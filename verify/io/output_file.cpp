#include "io/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

namespace ominus::verify {
namespace {

// errno's text when the failing call set it, else a generic one (ofstream
// does not promise errno).
std::string reason(const char* what) {
  const int error = errno;
  return error != 0 ? std::string(what) + ": " + std::strerror(error) : std::string(what);
}

}  // namespace

OutputError::OutputError(const std::filesystem::path& path, const std::string& reason)
    : std::runtime_error("cannot write " + path.string() + " (" + reason + ")"), path_(path) {}

void create_output_directory(const std::filesystem::path& directory) {
  if (directory.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw OutputError(directory, error.message());
  if (!std::filesystem::is_directory(directory, error)) throw OutputError(directory, "not a directory");
}

OutputFile::OutputFile(std::filesystem::path file) : file_(std::move(file)) {
  create_output_directory(file_.parent_path());
  errno = 0;
  out_.open(file_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out_.is_open()) throw OutputError(file_, reason("cannot open"));
}

void OutputFile::close() {
  errno = 0;
  out_.flush();
  if (!out_) throw OutputError(file_, reason("write failed"));
  out_.close();
  if (out_.fail()) throw OutputError(file_, reason("close failed"));
}

void write_output_file(const std::filesystem::path& file, std::string_view text) {
  OutputFile out(file);
  out.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
}

}  // namespace ominus::verify
