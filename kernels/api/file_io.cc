// Atomic writes through a unique temporary, and reads of regular files only (file_io.h).
#include "kernels/api/file_io.h"

#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <new>
#include <string>

#include "kernels/api/error_detail.h"
#include "rvk/rvk.h"

namespace rvk {
namespace {

std::atomic<uint64_t> g_temp_counter{0};

// A name unlikely to exist (pid, a per-process counter, clock and address bits); O_EXCL makes
// an existing one a retry, never a reuse.
std::string temp_name(const std::string& dir, unsigned attempt) {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  uint64_t mix = static_cast<uint64_t>(ts.tv_nsec) ^ (static_cast<uint64_t>(ts.tv_sec) << 30) ^
                 (reinterpret_cast<uintptr_t>(&ts) << 7) ^
                 (uint64_t{attempt} * 0x9E3779B97F4A7C15ull);
  mix ^= mix >> 31;
  mix *= 0xBF58476D1CE4E5B9ull;
  mix ^= mix >> 29;
  char tail[80];
  std::snprintf(tail, sizeof tail, ".rvk-tmp-%ld-%llu-%08llx", static_cast<long>(getpid()),
                static_cast<unsigned long long>(g_temp_counter.fetch_add(1)),
                static_cast<unsigned long long>(mix & 0xFFFFFFFFull));
  return dir + tail;
}

bool write_all(int fd, const uint8_t* p, size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

}  // namespace

int32_t write_file_atomic(const char* path, const uint8_t* data, size_t n) {
  std::string dir, tmp;
  int fd = -1;
  try {
    const std::string p(path);
    if (p.empty()) return fail(RVK_ERR_IO, "path is empty");  // no such file can be created
    const size_t slash = p.rfind('/');
    dir = slash == std::string::npos ? std::string("./") : p.substr(0, slash + 1);
    for (unsigned attempt = 0; attempt < 100 && fd < 0; ++attempt) {
      tmp = temp_name(dir, attempt);
      fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (fd < 0 && errno != EEXIST && errno != EINTR)
        return fail_io("create a temporary beside", path, errno);
    }
  } catch (const std::bad_alloc&) {
    if (fd >= 0) {
      ::close(fd);
      ::unlink(tmp.c_str());
    }
    return fail(RVK_ERR_OUT_OF_MEMORY, "cannot allocate the temporary's name for \"%s\"", path);
  }
  if (fd < 0) return fail_io("create a temporary beside", path, EEXIST);
  bool ok = write_all(fd, data, n) && ::fsync(fd) == 0;
  int err = ok ? 0 : errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  const char* what = "write";
  if (ok && ::rename(tmp.c_str(), path) != 0) {
    ok = false;
    err = errno;
    what = "rename the written file over";
  }
  if (ok) {
    // Make the rename itself durable (best effort: some file systems refuse fsync on a directory).
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
      (void)::fsync(dfd);
      ::close(dfd);
    }
    return RVK_OK;
  }
  ::unlink(tmp.c_str());  // ours: created above with O_EXCL
  return fail_io(what, path, err);
}

int32_t read_regular_file(const char* path, uint8_t* buf, size_t cap, size_t* n) {
  *n = 0;
  int fd;
  do {
    fd = ::open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) return fail_io("open", path, errno);
  struct stat st;
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return fail_io("stat", path, err);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return fail(RVK_ERR_IO, "\"%s\" is not a regular file", path);
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    const int err = errno;
    ::close(fd);
    return fail_io("read", path, err);
  }
  size_t got = 0;
  while (got < cap) {
    const ssize_t k = ::read(fd, buf + got, cap - got);
    if (k < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return fail_io("read", path, err);
    }
    if (k == 0) break;
    got += static_cast<size_t>(k);
  }
  ::close(fd);
  *n = got;
  return RVK_OK;
}

}  // namespace rvk
