#pragma once
// A whole input file as one read-only view, mapped when it is a regular file.
#include <string>
#include <string_view>

namespace ontoplan::base {

/// The bytes of a file, read in one piece into memory backed by huge pages where the kernel
/// allows it (no zero fill, few TLB misses while parsing); pipes are read incrementally.
/// Throws InputError naming the file when it cannot be opened or read.
class FileContents {
 public:
  explicit FileContents(const std::string& path);
  ~FileContents();
  FileContents(const FileContents&) = delete;
  FileContents& operator=(const FileContents&) = delete;
  std::string_view view() const { return mapped_ ? std::string_view(mapped_, size_) : data_; }

 private:
  const char* mapped_ = nullptr;
  std::size_t size_ = 0;
  std::size_t mappedSize_ = 0;
  std::string data_;
};

}  // namespace ontoplan::base
