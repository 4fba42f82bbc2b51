// Every file that the gate, the reports and the sweep write goes through
// here: opened, written, flushed, closed and checked, so that a missing
// directory or a full disk is an error that names the path instead of a
// report silently cut short.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ominus::verify {

// A file or directory that could not be written; what() names the path.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::filesystem::path& path, const std::string& reason);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Creates `directory` and its parents for output; throws OutputError naming it.
void create_output_directory(const std::filesystem::path& directory);

// A file written as a stream (large CSVs) and checked on close(): creates its
// directory, opens it, and throws OutputError when any step fails.  A file
// never closed (an exception on the way) is left as it is, unchecked.
class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path file);
  std::ostream& stream() { return out_; }
  const std::filesystem::path& path() const { return file_; }
  // Flushes and closes; throws OutputError when anything written was lost.
  void close();

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

template <typename T>
OutputFile& operator<<(OutputFile& file, const T& value) {
  file.stream() << value;
  return file;
}

// The whole file at once: `text`, checked as above.
void write_output_file(const std::filesystem::path& file, std::string_view text);

}  // namespace ominus::verify
