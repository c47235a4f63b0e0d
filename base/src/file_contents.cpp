#include "ontoplan/base/file_contents.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "ontoplan/base/diagnostic.hpp"

namespace ontoplan::base {

FileContents::FileContents(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError({{path, 0, 0, std::string("cannot open: ") + std::strerror(errno)}});
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw InputError({{path, 0, 0, "is a directory"}});
  }
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    // Anonymous memory on huge pages, filled by read(): one copy, but far fewer TLB misses than
    // scanning a mapping of the page cache in 4 KiB pages.
    auto size = static_cast<std::size_t>(st.st_size);
    void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p != MAP_FAILED) {
      ::madvise(p, size, MADV_HUGEPAGE);
      std::size_t got = 0;
      while (got < size) {
        ssize_t n = ::read(fd, static_cast<char*>(p) + got, size - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        got += static_cast<std::size_t>(n);
      }
      mapped_ = static_cast<const char*>(p);
      mappedSize_ = size;
      size_ = got;
      ::close(fd);
      return;
    }
  }
  char buf[1 << 16];
  while (true) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      throw InputError({{path, 0, 0, std::string("read error: ") + std::strerror(err)}});
    }
    data_.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
}

FileContents::~FileContents() {
  if (mapped_) ::munmap(const_cast<char*>(mapped_), mappedSize_);
}

}  // namespace ontoplan::base
