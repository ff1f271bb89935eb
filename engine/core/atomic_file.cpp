#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace evo {

void write_file_atomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(input_message(path, "", std::string("cannot write: ") + std::strerror(errno)));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw InputError(input_message(path, "", std::string("cannot write: ") + std::strerror(e)));
    }
    done += size_t(n);
  }
  // fsync so a crash right after the rename cannot leave an empty file under the real name.
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw InputError(input_message(path, "", std::string("cannot write: ") + std::strerror(e)));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw InputError(input_message(path, "", std::string("cannot write: ") + std::strerror(e)));
  }
}

std::string read_file(const std::string& path, size_t max_bytes) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(input_message(path, "", std::string("cannot read: ") + std::strerror(errno)));
  std::string out;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    out.append(buf, n);
    if (out.size() > max_bytes) {
      std::fclose(f);
      throw InputError(input_message(path, "", "file is too large"));
    }
  }
  const bool err = std::ferror(f);
  std::fclose(f);
  if (err) throw InputError(input_message(path, "", "read error"));
  return out;
}

}  // namespace evo
